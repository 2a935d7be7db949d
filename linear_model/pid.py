"""The paper's PID baseline (Figs. 1-2): pitch stability augmentation plus an altitude loop.

Inner loop (pitch SAS, proportional plus rate)::

    de = k_theta (dtheta - dtheta_cmd) + k_q q                (deg; + = nose down)

Outer loop (altitude, from h_cmd and hdot_cmd)::

    dtheta_cmd = k_h e_h + k_i int(e_h) dt + k_hdot e_hdot + gamma_ff
    gamma_ff = (180/pi) (hdot_cmd - V sin g0) / (V cos g0)

with ``e_h = h_cmd - h`` (ft), ``e_hdot = hdot_cmd - hdot`` (ft/s) and ``g0`` the trim
flight-path angle (0 for the paper's level trim). ``gamma_ff`` feeds the commanded
flight-path angle *relative to the trim's* forward, so the integrator only trims out what the
short period's alpha change leaves. The integrator is clamped to ``+-i_limit_deg`` of pitch.

The default gains were chosen by a grid search on the 737 linear model (flare 50 ft, target
sink 2.5 ft/s, W20 = 25 ft/s, gust seeds 1-10): 7 of those 10 landings fall inside the
benchmark window (the misses are hdot_TD of -3.0 to -3.3 ft/s and one x_TD of 1127 ft).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from schemas.controllers import PIDParams

from .signals import Observation

#: The PID gains and their defaults (units: :class:`schemas.controllers.PIDParams`).
PID_DEFAULTS = PIDParams().model_dump()


@dataclass
class PIDController:
    """Pitch SAS with altitude-hold outer loop; gains in :data:`PID_DEFAULTS` units.

    ``batched``: the observation's fields may be arrays of N aircraft (the runner's batch);
    the law is elementwise and the integrator holds one value per aircraft.
    """

    v_fps: float
    gamma0_deg: float = 0.0
    k_theta: float = PID_DEFAULTS["k_theta"]
    k_q: float = PID_DEFAULTS["k_q"]
    k_h: float = PID_DEFAULTS["k_h"]
    k_i: float = PID_DEFAULTS["k_i"]
    k_hdot: float = PID_DEFAULTS["k_hdot"]
    i_limit_deg: float = PID_DEFAULTS["i_limit_deg"]
    name: str = "pid"
    batched = True

    def __post_init__(self):
        self.reset()

    def reset(self) -> None:
        self._integral = 0.0

    def select(self, idx) -> None:
        """Keep the integrators of aircraft ``idx`` of a batch."""
        if isinstance(self._integral, np.ndarray):
            self._integral = self._integral[idx]

    @classmethod
    def gain_names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in fields(cls) if f.name in PID_DEFAULTS)

    def __call__(self, obs: Observation, dt_s: float) -> float:
        if type(obs.h_ft) is np.ndarray and obs.h_ft.shape == (1,):
            c = obs.cmd
            h_cmd, hdot_cmd = c.h_cmd_ft, c.hdot_cmd_fps
            if type(h_cmd) is np.ndarray:
                hdot_cmd, h_cmd = float(hdot_cmd[0]), float(h_cmd[0])
            return np.array((self._law_one(h_cmd, hdot_cmd, float(obs.h_ft[0]),
                                           float(obs.hdot_fps[0]), float(obs.dtheta_deg[0]),
                                           float(obs.q_dps[0]), dt_s),))
        c = obs.cmd
        e_h = c.h_cmd_ft - obs.h_ft
        e_hdot = c.hdot_cmd_fps - obs.hdot_fps
        lim = self.i_limit_deg / self.k_i if self.k_i > 0 else 0.0
        self._integral = np.minimum(np.maximum(self._integral + e_h * dt_s, -lim), lim)
        g0 = math.radians(self.gamma0_deg)
        gamma_ff = (c.hdot_cmd_fps - self.v_fps * math.sin(g0)) / (self.v_fps * math.cos(g0))
        theta_cmd = (self.k_h * e_h + self.k_i * self._integral + self.k_hdot * e_hdot
                     + np.degrees(gamma_ff))
        return self.k_theta * (obs.dtheta_deg - theta_cmd) + self.k_q * obs.q_dps

    def call_one(self, obs: Observation, dt_s: float) -> float:
        """``de`` (deg) of one aircraft from an observation whose fields are floats (the
        runner's one-aircraft loop): the law of :meth:`__call__`, in floats."""
        c = obs.cmd
        return self._law_one(c.h_cmd_ft, c.hdot_cmd_fps, obs.h_ft, obs.hdot_fps,
                             obs.dtheta_deg, obs.q_dps, dt_s)

    def _law_one(self, h_cmd: float, hdot_cmd: float, h: float, hdot: float, dtheta: float,
                 q: float, dt_s: float) -> float:
        """The law for one aircraft in floats: the same operations in the same order as the
        arrays (``math.degrees`` and ``np.degrees`` multiply by the same ``180 / pi``), so the
        same bits, without NumPy's per-call cost on one element."""
        e_h = h_cmd - h
        e_hdot = hdot_cmd - hdot
        lim = self.i_limit_deg / self.k_i if self.k_i > 0 else 0.0
        i = self._integral
        i = min(max((float(i[0]) if type(i) is np.ndarray else i) + e_h * dt_s, -lim), lim)
        self._integral = i
        g0 = math.radians(self.gamma0_deg)
        gamma_ff = (hdot_cmd - self.v_fps * math.sin(g0)) / (self.v_fps * math.cos(g0))
        theta_cmd = (self.k_h * e_h + self.k_i * i + self.k_hdot * e_hdot
                     + math.degrees(gamma_ff))
        return self.k_theta * (dtheta - theta_cmd) + self.k_q * q
