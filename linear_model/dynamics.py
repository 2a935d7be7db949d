"""The paper's longitudinal linear model (eq. 2.1) as matrices, discretisation and simulation.

State (deg, ft, s), with speed dropped as the paper does (thrust holds speed)::

    X = [dalpha_deg, q_dps, dtheta_deg, x_ft, h_ft]          inputs [de_deg]

or, with ``keep_speed=True``::

    X = [u_fps, dalpha_deg, q_dps, dtheta_deg, x_ft, h_ft]   inputs [de_deg, dthrottle]

Gust inputs ``[ug_fps, wg_fps]`` (signs in :mod:`linear_model.signals`) enter the force and
moment rows as the paper writes them (``- Z_u u_g - Z_w w_g`` ...): the aerodynamics see the
air-relative velocity while the states stay inertial. The kinematic rows are affine::

    x_dot = V + u + wind                                   (ground speed)
    h_dot = V sin(gamma0) + (pi/180) V cos(gamma0) (dtheta - dalpha) + u sin(gamma0)

so the model is ``X_dot = A X + B u + G g + c`` with a constant drift ``c``. At a level trim
(``gamma0 = 0``) the h row is the paper's ``(V pi/180)(theta - alpha)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

G_FPS2 = 32.174
D2R = np.pi / 180.0

STATES_5 = ("dalpha_deg", "q_dps", "dtheta_deg", "x_ft", "h_ft")
STATES_6 = ("u_fps",) + STATES_5


@dataclass(frozen=True)
class LongitudinalModel:
    """Continuous linear model ``X_dot = A X + B u + G [ug, wg] + c``.

    Attributes
    ----------
    A, B, G : ndarray
        State, control and gust input matrices in the units of the state names.
    c : ndarray
        Constant drift (ground speed on the x row, trim sink rate on the h row), no wind.
    states, inputs : tuple of str
        Names with units.
    v_fps, gamma0_deg : float
        Reference true airspeed and trim flight-path angle.
    """

    A: np.ndarray
    B: np.ndarray
    G: np.ndarray
    c: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    v_fps: float
    gamma0_deg: float

    @classmethod
    def from_derivatives(cls, der: dict[str, float], *, v_fps: float, gamma0_deg: float = 0.0,
                         keep_speed: bool = False) -> "LongitudinalModel":
        """Build eq. 2.1 from dimensional derivatives (units in :mod:`aircraft.model`).

        Parameters
        ----------
        der : dict
            ``Xu ... MdT`` and optionally ``Ztheta``, ``Xtheta``, ``Mtheta`` (units in
            :mod:`aircraft.model`).
        v_fps : float
            Reference true airspeed V (ft/s).
        gamma0_deg : float
            Trim flight-path angle (deg, negative descending).
        keep_speed : bool
            Keep the speed state u and the throttle input.
        """
        V = float(v_fps)
        g0 = gamma0_deg * D2R
        d = {k: float(v) for k, v in der.items()}
        r2d = 1.0 / D2R
        # Rows in the full 6-state order [u, alpha, q, theta, x, h].
        A = np.zeros((6, 6))
        B = np.zeros((6, 2))
        G = np.zeros((6, 2))
        A[0, :4] = [d["Xu"], V * D2R * d["Xw"], D2R * d["Xq"],
                   D2R * d.get("Xtheta", -G_FPS2 * np.cos(g0))]
        B[0] = [d["XdE"], d["XdT"]]
        G[0] = [-d["Xu"], -d["Xw"]]
        A[1, :4] = [r2d / V * d["Zu"], d["Zw"], (V + d["Zq"]) / V, d.get("Ztheta", 0.0)]
        B[1] = [r2d / V * d["ZdE"], r2d / V * d["ZdT"]]
        G[1] = [-r2d / V * d["Zu"], -r2d / V * d["Zw"]]
        A[2, :4] = [r2d * d["Mu"], V * d["Mw"], d["Mq"], d.get("Mtheta", 0.0)]
        B[2] = [r2d * d["MdE"], r2d * d["MdT"]]
        G[2] = [-r2d * d["Mu"], -r2d * d["Mw"]]
        A[3, 2] = 1.0
        A[4, 0] = np.cos(g0)
        A[5, 0] = np.sin(g0)
        A[5, 1] = -D2R * V * np.cos(g0)
        A[5, 3] = D2R * V * np.cos(g0)
        c = np.zeros(6)
        c[4] = V * np.cos(g0)
        c[5] = V * np.sin(g0)
        if keep_speed:
            return cls(A, B, G, c, STATES_6, ("de_deg", "dthrottle"), V, gamma0_deg)
        return cls(A[1:, 1:], B[1:, :1], G[1:], c[1:], STATES_5, ("de_deg",), V, gamma0_deg)

    @property
    def n(self) -> int:
        return len(self.states)

    def index(self, name: str) -> int:
        return self.states.index(name)

    def short_period_and_phugoid(self) -> np.ndarray:
        """Eigenvalues (1/s) of the attitude/speed block, without the x and h integrators."""
        k = self.n - 2
        return np.linalg.eigvals(self.A[:k, :k])

    def discretize(self, dt_s: float) -> "DiscreteModel":
        """Zero-order-hold discretisation with control, gusts and drift held over ``dt_s``.

        Uses the augmented matrix exponential ``expm([[A, [B G c]], [0, 0]] dt)``, exact for
        inputs held constant over the sample.
        """
        if not dt_s > 0:
            raise ValueError(f"dt_s must be > 0, got {dt_s}")
        n, m, p = self.n, self.B.shape[1], self.G.shape[1]
        M = np.zeros((n + m + p + 1, n + m + p + 1))
        M[:n, :n] = self.A
        M[:n, n:n + m] = self.B
        M[:n, n + m:n + m + p] = self.G
        M[:n, -1] = self.c
        E = expm(M * dt_s)
        return DiscreteModel(E[:n, :n], E[:n, n:n + m], E[:n, n + m:n + m + p], E[:n, -1],
                             self.states, self.inputs, dt_s)

    def derivative(self, X: np.ndarray, u: np.ndarray, gust: np.ndarray,
                   wind_fps: float = 0.0) -> np.ndarray:
        """``X_dot`` for state ``X``, inputs ``u``, gust ``[ug, wg]`` and along-track wind."""
        dX = self.A @ X + self.B @ u + self.G @ gust + self.c
        dX[self.n - 2] += wind_fps
        return dX

    def rk4_step(self, X: np.ndarray, u: np.ndarray, gust: np.ndarray, dt_s: float,
                 wind_fps: float = 0.0) -> np.ndarray:
        """One classical Runge-Kutta step with inputs held over ``dt_s``."""
        k1 = self.derivative(X, u, gust, wind_fps)
        k2 = self.derivative(X + 0.5 * dt_s * k1, u, gust, wind_fps)
        k3 = self.derivative(X + 0.5 * dt_s * k2, u, gust, wind_fps)
        k4 = self.derivative(X + dt_s * k3, u, gust, wind_fps)
        return X + (dt_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)

    def rk4_maps(self, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
        """The classical RK4 step of :meth:`rk4_step` written as matrices.

        For ``X_dot = A X + F`` with the forcing ``F = B u + G g + c (+ wind)`` held over the
        step, the four stages collapse to ``X+ = M X + N F`` with (``h = dt_s``)::

            M = I + hA + (hA)^2/2 + (hA)^3/6 + (hA)^4/24
            N = h (I + hA/2 + (hA)^2/6 + (hA)^3/24)

        the same step up to rounding (the batched linear plant uses it: two small products
        per step instead of four stage evaluations).
        """
        hA = dt_s * self.A
        I = np.eye(self.n)
        hA2 = hA @ hA
        hA3 = hA2 @ hA
        M = I + hA + hA2 / 2.0 + hA3 / 6.0 + hA3 @ hA / 24.0
        N = dt_s * (I + hA / 2.0 + hA2 / 6.0 + hA3 / 24.0)
        return M, N


@dataclass(frozen=True)
class DiscreteModel:
    """``X[k+1] = Ad X[k] + Bd u[k] + Gd g[k] + cd`` at sample time ``dt_s``."""

    Ad: np.ndarray
    Bd: np.ndarray
    Gd: np.ndarray
    cd: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    dt_s: float


def model_for_aircraft(ac, *, keep_speed: bool = False) -> LongitudinalModel:
    """The eq. 2.1 model of a loaded :class:`aircraft.Aircraft` at its condition."""
    return LongitudinalModel.from_derivatives(ac.derivatives, v_fps=ac.condition.vt_fps,
                                              gamma0_deg=ac.trim.gamma_deg,
                                              keep_speed=keep_speed)


def speed_rates(ac) -> np.ndarray:
    """``(dalpha_dot, q_dot, dtheta_dot)`` per ft/s of airspeed deviation from V (deg/s,
    deg/s^2, deg/s): the ``u`` column of the 6-state model of :func:`model_for_aircraft`
    (``Zu``, ``Mu``), the one the paper's 5-state model drops by holding the speed at V."""
    return model_for_aircraft(ac, keep_speed=True).A[1:4, 0].copy()
