"""The ``dhp`` controller: the trained action networks behind the Controller protocol.

Each call builds the error-coordinate state of the observation's mode with
:func:`linear_model.lqr.error_state` (from the command the observation carries, so a
glideslope change or re-anchored path needs nothing extra), scales it, appends the glideslope
feature ``(gamma - 4.5)/2.5`` for a multi-trajectory network, and returns
``dE = U_SCALE * action(zs)``. The glideslope network flies until ``obs.cmd.mode`` is
``"flare"``, then the flare network (the switch at ``h_f`` made by the command generator).
``period_s`` is the training sample time.

Designs beyond the paper: an incremental checkpoint (``incremental``) appends the elevator it last
commanded to the state and outputs ``de = de_prev + U_SCALE * action``; a speed checkpoint
(``retard``) flies the flare in the coordinates of :func:`linear_model.lqr.speed_flare_state`.

:meth:`DHPController.batch` is the same law for N aircraft at once (the runner's batch, also
for one aircraft) for the designs without memory; an incremental, rate-limited or speed
design flies one instance per aircraft (``batched`` is False), its networks in float32 one row
at a time (:class:`.networks.Float32Forward`, the module's bits); the batch evaluates them in
float64.
"""

from __future__ import annotations

import numpy as np
import torch

from ..dynamics import LongitudinalModel
from ..lqr import Retard, error_states, error_values, limit_rate, speed_flare_state
from ..signals import FLARE, Observation
from .networks import Float32Forward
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

    def __call__(self, obs: Observation, dt_s: float) -> float:
        flare = obs.cmd.mode == FLARE
        mode = "flare" if flare else "glideslope"
        if flare and self._t_flare is None:
            self._t_flare = obs.t_s
        if flare and self.retard is not None:
            z = tuple(speed_flare_state(obs, self.model, self._t_flare, self.retard).tolist())
        else:
            z = error_values(obs, self.model)
        if self.incremental:
            z = z + (self._de_prev,)
        # In floats: a float64 quotient is the same whether NumPy or Python divides, and
        # the network's input is rounded to float32 once, as before.
        x = [a / b for a, b in zip(z, self._scale_of(mode))]
        if self.with_gamma:
            g = obs.cmd.gamma_gs_deg
            x.append(float(gamma_feature(float(np.ravel(g)[0]) if type(g) is np.ndarray else g)))
        out = self._forward(mode).scalar(x) * U_SCALE
        if self.incremental:
            out += self._de_prev
        out = limit_rate(out, self._de_prev, self.max_rate_dps, self.period_s)
        self._de_prev = out
        return out

    def _scale_of(self, mode: str) -> tuple[float, ...]:
        scale = self.__dict__.setdefault("_scale_tuples", {})
        if mode not in scale:
            scale[mode] = tuple(self.scales[mode].tolist())
        return scale[mode]

    def _forward(self, mode: str) -> Float32Forward:
        """The action network of ``mode`` without its module call (the same bits)."""
        fwd = self.__dict__.setdefault("_forwards", {})
        if mode not in fwd:
            fwd[mode] = Float32Forward(self.actions[mode])
        return fwd[mode]

    @property
    def batched(self) -> bool:
        """A law without memory flies N aircraft as one batch (:meth:`batch`)."""
        return not self.incremental and self.retard is None and self.max_rate_dps is None

    def select(self, idx) -> None:
        """A batch dropped aircraft: nothing per aircraft to keep (the law is static)."""

    @torch.no_grad()
    def batch(self, obs: Observation, dt_s: float) -> np.ndarray:
        """``de`` (deg) for an observation whose fields are arrays of N aircraft."""
        if not hasattr(self, "_actions64"):
            import copy

            self._actions64 = {m: copy.deepcopy(n).double() for m, n in self.actions.items()}
        z_gs, z_fl = error_states(obs, self.model)
        flare = np.asarray(obs.cmd.mode) == FLARE
        de = np.zeros(flare.shape)
        for mode, z, rows in (("glideslope", z_gs, ~flare), ("flare", z_fl, flare)):
            if not rows.any():
                continue
            zs = z[rows] / self.scales[mode]
            if self.with_gamma:
                g = np.broadcast_to(np.asarray(obs.cmd.gamma_gs_deg, dtype=float), flare.shape)
                zs = np.column_stack([zs, gamma_feature(g[rows])])
            # One thread: these tensors are small, and torch's intra-op pool costs ~1000 x the
            # arithmetic on a busy machine (measured 7.6 ms against 8 us per tanh call).
            threads = torch.get_num_threads()
            torch.set_num_threads(1)
            try:
                out = self._actions64[mode](torch.from_numpy(np.ascontiguousarray(zs)))
            finally:
                torch.set_num_threads(threads)
            de[rows] = out[:, 0].numpy() * U_SCALE
        return de
