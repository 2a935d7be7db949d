r"""An LQR gain schedule over a model family: the optimal gain of each member, interpolated in gamma.

At member ``k`` (glideslope ``gamma_k``) the gains are the member's own LQR optimum
(:func:`linear_model.family.member_glideslope_problem`, ``member_flare_problem``); between
members they are interpolated linearly,

.. math:: K(\gamma) = (1 - w) K_i + w K_{i+1}, \quad w = (\gamma - \gamma_i)/(\gamma_{i+1}
          - \gamma_i),

and held at the end members outside the family's range: exact at the members, a blend of
two optimal gains between them (not the optimum of the blended model). The states are
brought into the member-trim frame of the glideslope in force and the elevator back to the
flown aircraft's trim (:class:`linear_model.family.TrimFrame`), as the family DHP does.
"""

from __future__ import annotations

import numpy as np

from .family import FamilyModel, TrimFrame
from .lqr import A1, A2, A3
from .signals import FLARE, Observation


class LQRScheduleController:
    """Gain-scheduled LQR over a :class:`FamilyModel` (see module docstring).

    Parameters
    ----------
    frame : TrimFrame
        The family and the flown aircraft's trim.
    dt_s : float
        Design sample time (the controller period; the runner holds the output).
    weights : (a1, a2, a3)
        Eq. 3.7.
    """

    name = "lqr"

    def __init__(self, frame: TrimFrame, dt_s: float = 1.0, weights=(A1, A2, A3)):
        self.frame, self.period_s, self.weights = frame, float(dt_s), tuple(weights)
        fam: FamilyModel = frame.family
        self.K_gs = np.array([p.K[0] for p in fam.member_problems("glideslope", dt_s,
                                                                    self.weights)])
        self._K_flare: dict[float, np.ndarray] = {}

    def reset(self) -> None:
        pass

    def flare_gains(self, tau_x_ft: float) -> np.ndarray:
        key = round(tau_x_ft, 6)
        if key not in self._K_flare:
            self._K_flare[key] = np.array([p.K[0] for p in self.frame.family.member_problems(
                "flare", self.period_s, self.weights, tau_x_ft)])
        return self._K_flare[key]

    def gain(self, gamma_deg: float, mode: str, tau_x_ft: float = 0.0) -> np.ndarray:
        """The scheduled gain row at ``gamma_deg`` (``de = -K z`` in the member frame)."""
        Ks = self.flare_gains(tau_x_ft) if mode == FLARE else self.K_gs
        return self.frame.family.blend(Ks, gamma_deg)

    def __call__(self, obs: Observation, dt_s: float) -> float:
        z, tr = self.frame.error_state(obs)
        K = self.gain(obs.cmd.gamma_gs_deg, obs.cmd.mode, obs.cmd.tau_x_ft)
        return self.frame.elevator(float(-(K @ z)), tr)
