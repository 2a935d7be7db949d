r"""The glideslope family as a design model: the linear model, its LQ problems and trim, per angle.

A family (:mod:`aircraft.family`) is the 737 linearized on its glideslope trims
``gamma_1 < ... < gamma_n`` (2..7 deg). At an angle ``gamma`` the design model is the one
of the neighbouring members blended linearly,

.. math:: M(\gamma) = (1 - w) M_i + w M_{i+1}, \quad w = (\gamma - \gamma_i)/(\gamma_{i+1} -
          \gamma_i),

applied to the *discrete* LQ matrices (``A``, ``B``, ``Q`` of the error coordinates at the
sample time) and to the trim point; outside ``[gamma_1, gamma_n]`` the end member is used. It
is exact at the members, which are where every error is measured.

Error coordinates (as :mod:`linear_model.lqr`, perturbations from the member's trim):

* glideslope ``z = [dalpha, q, theta_e, e]``, ``theta_e = dtheta - theta*(gamma)``. Unlike
  the level-trim problem, the member's ``Ztheta``, ``Mtheta`` (the pitch-gravity terms of a
  descending trim, 4 % of ``Zw`` at 7 deg) are kept in ``A``: on the member's own path
  ``theta*`` is ``(tan g - sin g)/cos g`` (0.05 deg at 7 deg), so their constant forcing
  ``Ztheta theta*`` (below 1e-3 deg/s) is all that is left out.
* flare ``z = [dalpha, q, theta_f, e, r]``, ``theta_f = dtheta - theta*(0)`` (pitch from the
  member's level-flight attitude, so the flare ends at ``theta_f = 0`` as on the level trim).
  The flare ends near level flight, where a steady ``Ztheta theta_f`` would need a steady
  elevator (the infinite-horizon cost would diverge), so the flare problem drops the pitch
  gravity column as the level-trim problem does.

Trim scheduling. The states a plant reports are perturbations from *its* aircraft file's
trim. :class:`TrimFrame` converts them to perturbations from the member trim at the
glideslope in force, ``dalpha_m = dalpha + alpha_0 - alpha_0(gamma)`` (theta likewise), and
the elevator back, ``de = de_m + de_0(gamma) - de_0``; flown with the member at its own
angle the offsets are zero.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from .dynamics import D2R, LongitudinalModel, model_for_aircraft
from .lqr import (
    A1,
    A2,
    A3,
    FLARE_STATES,
    GS_STATES,
    LQProblem,
    _discretize,
    dare_hamiltonian,
    k_h,
    lqr_gain,
    theta_star_deg,
)
from .signals import FLARE, Observation


def _lq(Ac, Bc, c_edot, states, dt_s, weights) -> LQProblem:
    a1, a2, a3 = weights
    A, B = _discretize(Ac, Bc, dt_s)
    Q = a2 * np.outer(c_edot, c_edot)
    Q[3, 3] += a1
    R = np.array([[a3]])
    P = dare_hamiltonian(A, B, Q, R)
    return LQProblem(A, B, Q, R, c_edot, states, dt_s, P, lqr_gain(A, B, R, P))


def member_glideslope_problem(model: LongitudinalModel, dt_s: float,
                              weights=(A1, A2, A3)) -> LQProblem:
    """Glideslope LQ problem of one member, pitch-gravity column kept (module docstring)."""
    kh = k_h(model)
    Ac = np.zeros((4, 4))
    Ac[:3, :3] = model.A[:3, :3]
    c = np.array([-kh, 0.0, kh, 0.0])
    Ac[3] = c
    Bc = np.zeros((4, 1))
    Bc[:3] = model.B[:3]
    return _lq(Ac, Bc, c, GS_STATES, dt_s, weights)


def member_flare_problem(model: LongitudinalModel, dt_s: float, tau_x_ft: float,
                         weights=(A1, A2, A3)) -> LQProblem:
    """Flare LQ problem of one member in ``[dalpha, q, theta_f, e, r]`` (module docstring)."""
    kh = k_h(model)
    Ac = np.zeros((5, 5))
    Ac[:3, :3] = model.A[:3, :3]
    Ac[:2, 2] = 0.0
    c = np.array([-kh, 0.0, kh, 0.0, -1.0])
    Ac[3] = c
    Ac[4, 4] = -model.v_fps / tau_x_ft
    Bc = np.zeros((5, 1))
    Bc[:3] = model.B[:3]
    return _lq(Ac, Bc, c, FLARE_STATES, dt_s, weights)


@dataclass(frozen=True)
class Trim:
    alpha_deg: float
    theta_deg: float
    elevator_deg: float
    gamma_deg: float  # trim flight-path angle, negative descending


class FamilyModel:
    """The members' linear models and trims, blended in gamma (see module docstring).

    Parameters
    ----------
    gammas_deg : sequence of float
        Member glideslope angles, increasing.
    aircraft : sequence of :class:`aircraft.Aircraft`
        The member files, same order.
    """

    def __init__(self, gammas_deg, aircraft):
        self.gammas_deg = [float(g) for g in gammas_deg]
        self.aircraft = list(aircraft)
        self.models = [model_for_aircraft(ac) for ac in self.aircraft]
        self.trims = [Trim(ac.trim.alpha_deg, ac.trim.theta_deg, ac.trim.elevator_deg,
                           ac.trim.gamma_deg) for ac in self.aircraft]
        self.v_fps = self.models[0].v_fps
        if any(abs(m.v_fps - self.v_fps) > 1e-9 for m in self.models):
            raise ValueError("family members at different airspeeds")

    @classmethod
    def load(cls, index_path) -> "FamilyModel":
        from aircraft.family import load_family

        fam = load_family(index_path)
        return cls(fam.gammas_deg, fam.aircraft())

    def weights(self, gamma_deg: float) -> tuple[int, int, float]:
        """``(i, j, w)``: the blend ``(1 - w) member_i + w member_j`` at ``gamma_deg``."""
        g = self.gammas_deg
        if gamma_deg <= g[0]:
            return 0, 0, 0.0
        if gamma_deg >= g[-1]:
            n = len(g) - 1
            return n, n, 0.0
        j = bisect.bisect_right(g, gamma_deg)
        i = j - 1
        return i, j, (gamma_deg - g[i]) / (g[j] - g[i])

    def blend(self, values, gamma_deg: float):
        i, j, w = self.weights(gamma_deg)
        return values[i] if w == 0.0 else (1.0 - w) * values[i] + w * values[j]

    def trim(self, gamma_deg: float) -> Trim:
        i, j, w = self.weights(gamma_deg)
        a, b = self.trims[i], self.trims[j]
        return Trim(*((1 - w) * x + w * y for x, y in zip(
            (a.alpha_deg, a.theta_deg, a.elevator_deg, a.gamma_deg),
            (b.alpha_deg, b.theta_deg, b.elevator_deg, b.gamma_deg))))

    def member_problems(self, mode: str, dt_s: float, weights=(A1, A2, A3),
                        tau_x_ft: float | None = None) -> list[LQProblem]:
        if mode == "glideslope":
            return [member_glideslope_problem(m, dt_s, weights) for m in self.models]
        return [member_flare_problem(m, dt_s, tau_x_ft, weights) for m in self.models]

    def blended_problem(self, mode: str, gamma_deg: float, dt_s: float, weights=(A1, A2, A3),
                        tau_x_ft: float | None = None) -> LQProblem:
        """The LQ problem of the blended discrete model at ``gamma_deg``, solved afresh."""
        i, j, w = self.weights(gamma_deg)
        ps = [self.member_problems(mode, dt_s, weights, tau_x_ft)[k] for k in (i, j)]
        A = (1 - w) * ps[0].A + w * ps[1].A
        B = (1 - w) * ps[0].B + w * ps[1].B
        Q = (1 - w) * ps[0].Q + w * ps[1].Q
        c = (1 - w) * ps[0].c_edot + w * ps[1].c_edot
        P = dare_hamiltonian(A, B, Q, ps[0].R)
        return LQProblem(A, B, Q, ps[0].R, c, ps[0].states, dt_s, P, lqr_gain(A, B, ps[0].R, P))


class TrimFrame:
    """Perturbations of the flown aircraft file <-> perturbations of the family member trim."""

    def __init__(self, family: FamilyModel, alpha0_deg: float, theta0_deg: float,
                 elevator0_deg: float):
        self.family = family
        self.alpha0, self.theta0, self.de0 = alpha0_deg, theta0_deg, elevator0_deg

    def error_state(self, obs: Observation) -> tuple[np.ndarray, Trim]:
        """The member-frame error state of the observation's mode (module docstring)."""
        c = obs.cmd
        fam = self.family
        tr = fam.trim(c.gamma_gs_deg)
        dalpha = obs.dalpha_deg + self.alpha0 - tr.alpha_deg
        dtheta = obs.dtheta_deg + self.theta0 - tr.theta_deg
        e = obs.h_ft - c.h_cmd_ft
        g0 = tr.gamma_deg  # the (blended) member's trim flight-path angle
        kh = D2R * fam.v_fps * math.cos(g0 * D2R)
        if c.mode == FLARE:
            theta_f = dtheta - theta_star_deg_at(g0, 0.0)
            return np.array([dalpha, obs.q_dps, theta_f, e, c.hdot_cmd_fps]), tr
        edot = obs.hdot_fps - c.hdot_cmd_fps
        return np.array([dalpha, obs.q_dps, dalpha + edot / kh, e]), tr

    def elevator(self, de_member_deg: float, tr: Trim) -> float:
        return de_member_deg + tr.elevator_deg - self.de0


def theta_star_deg_at(gamma0_deg: float, gamma_deg: float) -> float:
    """:func:`linear_model.lqr.theta_star_deg` for a trim flight-path angle ``gamma0_deg``."""
    g0 = gamma0_deg * D2R
    return -(math.sin(g0) + math.tan(gamma_deg * D2R)) / (math.cos(g0) * D2R)


def frame_for(family: FamilyModel, aircraft) -> TrimFrame:
    """The :class:`TrimFrame` of a scenario's aircraft file."""
    return TrimFrame(family, aircraft.trim.alpha_deg, aircraft.trim.theta_deg,
                     aircraft.trim.elevator_deg)


__all__ = ["FamilyModel", "TrimFrame", "frame_for", "member_glideslope_problem",
           "member_flare_problem", "theta_star_deg"]
