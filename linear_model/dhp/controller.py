"""The ``dhp`` controller: the trained action networks behind the Controller protocol.

Each call builds the error-coordinate state of the observation's mode with
:func:`linear_model.lqr.error_state` (from the command the observation carries, so a
glideslope change or re-anchored path needs nothing extra), scales it, appends the glideslope
feature ``(gamma - 4.5)/2.5`` for a multi-trajectory network, and returns
``dE = U_SCALE * action(zs)``. The glideslope network flies until ``obs.cmd.mode`` is
``"flare"``, then the flare network (the switch at ``h_f`` made by the command generator).
``period_s`` is the training sample time.

Issue-10 designs: an incremental checkpoint (``incremental``) appends the elevator it last
commanded to the state and outputs ``de = de_prev + U_SCALE * action``; a speed checkpoint
(``retard``) flies the flare in the coordinates of :func:`linear_model.lqr.speed_flare_state`.
"""

from __future__ import annotations

import numpy as np
import torch

from ..dynamics import LongitudinalModel
from ..lqr import Retard, error_state, limit_rate, speed_flare_state
from ..signals import FLARE, Observation
from .problems import U_SCALE, gamma_feature


class DHPController:
    """Glideslope and flare DHP action networks (see module docstring)."""

    name = "dhp"

    def __init__(self, model: LongitudinalModel, actions: dict, *, period_s: float,
                 with_gamma: bool, scales: dict, incremental: bool = False,
                 retard: Retard | None = None):
        self.model, self.actions = model, actions
        self.period_s, self.with_gamma = float(period_s), with_gamma
        self.scales = {m: np.asarray(s, float) for m, s in scales.items()}
        self.incremental, self.retard = incremental, retard
        self._de_prev, self._t_flare = 0.0, None
        self.max_rate_dps = None  # optional command rate limit (lqr.limit_rate)

    def reset(self) -> None:
        self._de_prev, self._t_flare = 0.0, None

    @torch.no_grad()
    def __call__(self, obs: Observation, dt_s: float) -> float:
        flare = obs.cmd.mode == FLARE
        if flare and self._t_flare is None:
            self._t_flare = obs.t_s
        if flare and self.retard is not None:
            z = speed_flare_state(obs, self.model, self._t_flare, self.retard)
        else:
            z = error_state(obs, self.model)
        if self.incremental:
            z = np.append(z, self._de_prev)
        z = z / self.scales["flare" if flare else "glideslope"]
        if self.with_gamma:
            z = np.append(z, gamma_feature(obs.cmd.gamma_gs_deg))
        net = self.actions["flare" if flare else "glideslope"]
        out = float(net(torch.tensor(z, dtype=torch.float32)[None])[0, 0]) * U_SCALE
        if self.incremental:
            out += self._de_prev
        out = limit_rate(out, self._de_prev, self.max_rate_dps, self.period_s)
        self._de_prev = out
        return out
