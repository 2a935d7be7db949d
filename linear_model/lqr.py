"""The paper's LQR (section 3.3) in error coordinates, solved from the symplectic matrix.

Why error coordinates
---------------------
The paper trains on ``X = [w, q, theta, x, x', h, h']`` with the constant ground speed
``x' = V`` as a state (it is how the affine drift of eq. 2.1 enters a linear model). The
utility of eq. 3.7 is quadratic in X::

    U = a1 (h + x tan g)^2 + a2 (h' + x' tan g)^2 + a3 dE^2.

In X the problem is not a well-posed LQR: ``x`` and ``x'`` form an uncontrollable Jordan block
at eigenvalue 1, and (on a level trim, where ``alpha = q = 0``, ``theta = theta*`` is an
equilibrium with ``dE = 0``) flying the glideslope is a zero-cost trajectory, i.e. an
*unobservable* unit-circle mode. The symplectic matrix then has eigenvalues on the unit circle
and no stabilising Riccati solution exists; the paper's heavily weighted fictitious control on
``V`` makes ``(A, B)`` stabilisable but does not remove the unobservable mode. The cost-to-go
depends on X only through the invariant combinations below, so we solve the problem where it
is well posed: with only the elevator, in the minimal error coordinates ::

    glideslope  z = [dalpha_deg, q_dps, theta_e_deg, e_ft]
                e = h - h_cmd,  theta_e = dtheta - theta*(gamma),
                theta* = -(180/pi) (sin g0 + tan gamma) / cos g0,
    flare       z = [dalpha_deg, q_dps, dtheta_deg, e_ft, r_fps]
                e = h - h_cmd(x),  r = hdot_cmd,  r_dot = -(V/tau_x) r.

``z = T X`` is linear in the paper's X (``theta*`` is ``-(180/pi)(...) x'/V``), so the paper's
7-state costate is ``lambda_X = T^T lambda_z`` and its gain ``K_X = K_z T``: the 7-state
formulation and this one give the same control. In both modes the height-rate error is linear
in z, ``edot = k_h (theta_e - dalpha)`` (glideslope) or ``k_h (dtheta - dalpha) - r`` (flare),
``k_h = (pi/180) V cos g0``, so eq. 3.7 is ``z^T Q z + a3 dE^2``, also in the flare: the
exponential flare command is the output of the stable first-order generator ``r``, so the flare
is an LQ problem in z even though it is not quadratic in x.

Steady state needs ``dE = 0`` on the path, true when ``Ztheta = 0`` (a level trim). With
``Ztheta != 0`` the infinite-horizon cost of eq. 3.7 diverges; :func:`glideslope_problem`
refuses it rather than silently change the problem.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from .dynamics import D2R, LongitudinalModel
from .signals import FLARE, Observation

A1, A2, A3 = 0.01, 1.0, 0.009  # paper eq. 3.7 weights
GS_STATES = ("dalpha_deg", "q_dps", "theta_e_deg", "e_ft")
FLARE_STATES = ("dalpha_deg", "q_dps", "dtheta_deg", "e_ft", "r_fps")


def dare_hamiltonian(A: np.ndarray, B: np.ndarray, Q: np.ndarray, R: np.ndarray) -> np.ndarray:
    r"""Stabilising solution of the discrete algebraic Riccati equation by eigenvectors.

    Solves :math:`P = A^T P A - A^T P B (R + B^T P B)^{-1} B^T P A + Q` from the
    :math:`2n \times 2n` symplectic (discrete Hamiltonian) matrix of the costate recursion
    :math:`x_{k+1} = A x_k - B R^{-1} B^T \lambda_{k+1}`, :math:`\lambda_k = Q x_k + A^T
    \lambda_{k+1}` (Lewis 1986 ch. 2, the paper's ref. [4]):

    .. math::

        H = \begin{bmatrix} A + G A^{-T} Q & -G A^{-T} \\ -A^{-T} Q & A^{-T} \end{bmatrix},
        \qquad G = B R^{-1} B^T,

    so that :math:`[x_{k+1}; \lambda_{k+1}] = H [x_k; \lambda_k]`. Its eigenvalues come in pairs :math:`(\mu, 1/\mu)`. Stacking the eigenvectors
    of the n stable ones (:math:`|\mu| < 1`) as :math:`[U_1; U_2]`, the stable invariant
    subspace is :math:`\lambda = P x` with :math:`P = U_2 U_1^{-1}` (here :math:`\lambda` is
    the costate of the cost :math:`\tfrac12\sum x^TQx + u^TRu`; the costate of
    :math:`\sum x^TQx + u^TRu` is :math:`2Px`).

    Parameters
    ----------
    A : (n, n) ndarray
        Discrete state matrix; must be invertible (true for any ZOH discretisation).
    B : (n, m) ndarray
    Q : (n, n) ndarray, symmetric positive semi-definite
    R : (m, m) ndarray, symmetric positive definite

    Returns
    -------
    P : (n, n) ndarray, symmetric

    Raises
    ------
    ValueError
        If the symplectic matrix has eigenvalues on the unit circle (no stabilising solution:
        an unobservable or uncontrollable mode on the unit circle).
    """
    A, B, Q, R = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, Q, R))
    n = A.shape[0]
    Ait = np.linalg.inv(A).T
    G = B @ np.linalg.solve(R, B.T)
    H = np.block([[A + G @ Ait @ Q, -G @ Ait], [-Ait @ Q, Ait]])
    mu, V = np.linalg.eig(H)
    mag = np.abs(mu)
    if np.min(np.abs(mag - 1.0)) < 1e-9:
        raise ValueError("symplectic matrix has eigenvalues on the unit circle: "
                         "no stabilising Riccati solution")
    stable = np.argsort(mag)[:n]
    U1, U2 = V[:n, stable], V[n:, stable]
    P = np.real(U2 @ np.linalg.inv(U1))
    return 0.5 * (P + P.T)


def lqr_gain(A: np.ndarray, B: np.ndarray, R: np.ndarray, P: np.ndarray) -> np.ndarray:
    """``K = (R + B^T P B)^-1 B^T P A`` so that ``u = -K x`` is optimal."""
    return np.linalg.solve(np.atleast_2d(R) + B.T @ P @ B, B.T @ P @ A)


@dataclass(frozen=True)
class LQProblem:
    """A discrete LQ problem ``z+ = A z + B u``, cost ``sum z^T Q z + a3 u^2`` (eq. 3.7).

    Attributes
    ----------
    A, B, Q : ndarray
        Discrete matrices at ``dt_s`` (exact ZOH) and the state weight from eq. 3.7.
    R : ndarray, (1, 1)
        ``[[a3]]``.
    c_edot : ndarray
        ``edot = c_edot @ z`` (ft/s).
    states : tuple of str
    dt_s : float
    P, K : ndarray
        Riccati solution (Hamiltonian method) and optimal gain; the DHP fixed point is
        ``lambda(z) = 2 P z``, ``u(z) = -K z``.
    """

    A: np.ndarray
    B: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    c_edot: np.ndarray
    states: tuple[str, ...]
    dt_s: float
    P: np.ndarray
    K: np.ndarray


def _discretize(Ac: np.ndarray, Bc: np.ndarray, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    n = Ac.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n:] = Ac, Bc
    E = expm(M * dt_s)
    return E[:n, :n], E[:n, n:]


def _problem(Ac, Bc, c_edot, e_index, states, dt_s, weights) -> LQProblem:
    a1, a2, a3 = weights
    A, B = _discretize(Ac, Bc, dt_s)
    Q = a2 * np.outer(c_edot, c_edot)
    Q[e_index, e_index] += a1
    R = np.array([[a3]])
    P = dare_hamiltonian(A, B, Q, R)
    return LQProblem(A, B, Q, R, c_edot, states, dt_s, P, lqr_gain(A, B, R, P))


def _attitude(model: LongitudinalModel) -> np.ndarray:
    """The [dalpha, q, dtheta] block of A with the theta column of the alpha and q rows zeroed.

    On a level trim those entries are linearisation residue (1e-9 or less); zeroing them makes
    ``theta*`` an exact equilibrium with ``dE = 0``, as the error coordinates assume.
    """
    A3 = model.A[:3, :3].copy()
    A3[:2, 2] = 0.0
    return A3


def _check_model(model: LongitudinalModel) -> None:
    if model.n != 5:
        raise ValueError("the optimal-control problems use the 5-state model (keep_speed=False)")
    if abs(model.A[0, 2]) > 1e-6 or abs(model.A[1, 2]) > 1e-6:
        raise ValueError("Ztheta != 0: the glideslope needs a steady elevator and the "
                         "infinite-horizon eq. 3.7 cost diverges; use a level-trim model")


def k_h(model: LongitudinalModel) -> float:
    """``dh/d(theta - alpha)`` in ft/s per deg."""
    return D2R * model.v_fps * math.cos(model.gamma0_deg * D2R)


def theta_star_deg(model: LongitudinalModel, gamma_deg: float) -> float:
    """Pitch perturbation that flies the glideslope ``gamma_deg`` at ``dalpha = q = 0``."""
    g0 = model.gamma0_deg * D2R
    return -(math.sin(g0) + math.tan(gamma_deg * D2R)) / (math.cos(g0) * D2R)


def glideslope_problem(model: LongitudinalModel, dt_s: float,
                       weights: tuple[float, float, float] = (A1, A2, A3)) -> LQProblem:
    """Glideslope mode in ``z = [dalpha, q, theta_e, e]`` (independent of gamma)."""
    _check_model(model)
    kh = k_h(model)
    Ac = np.zeros((4, 4))
    Ac[:3, :3] = _attitude(model)
    c = np.array([-kh, 0.0, kh, 0.0])
    Ac[3] = c
    Bc = np.zeros((4, 1))
    Bc[:3] = model.B[:3]
    return _problem(Ac, Bc, c, 3, GS_STATES, dt_s, weights)


def flare_tau_ft(model: LongitudinalModel, gamma_deg: float, h_f_ft: float = 50.0,
                 hdot_td_fps: float = -2.5) -> float:
    """Default (tangent) flare distance constant, as :class:`commands.FlareLaw`."""
    sink = model.v_fps * math.tan(gamma_deg * D2R)
    return h_f_ft * model.v_fps / (sink + hdot_td_fps)


def flare_problem(model: LongitudinalModel, dt_s: float, tau_x_ft: float,
                  weights: tuple[float, float, float] = (A1, A2, A3)) -> LQProblem:
    """Flare mode in ``z = [dalpha, q, dtheta, e, r]``, ``r = hdot_cmd``, ``r_dot = -V r/tau``.

    The flare command of eq. 2.2 obeys ``hdot_cmd = -(V/tau_x)(h_cmd - h_inf)``, so its rate
    ``r`` is a stable exogenous first-order state; ``e_dot = k_h (dtheta - dalpha) + V sin g0 - r``
    (``g0 = 0`` enforced by the level-trim check). ``r`` is uncontrollable but stable, so the
    problem is stabilisable and the Riccati solution exists.
    """
    _check_model(model)
    if abs(model.gamma0_deg) > 1e-9:
        raise ValueError("flare problem needs a level trim (gamma0 = 0)")
    kh = k_h(model)
    Ac = np.zeros((5, 5))
    Ac[:3, :3] = _attitude(model)
    c = np.array([-kh, 0.0, kh, 0.0, -1.0])
    Ac[3] = c
    Ac[4, 4] = -model.v_fps / tau_x_ft
    Bc = np.zeros((5, 1))
    Bc[:3] = model.B[:3]
    return _problem(Ac, Bc, c, 3, FLARE_STATES, dt_s, weights)


def error_state(obs: Observation, model: LongitudinalModel) -> np.ndarray:
    """The error-coordinate state of the observation's mode (see module docstring).

    ``theta_e`` is built from the measured height-rate error, ``theta_e = dalpha + edot/k_h``,
    identical to ``dtheta - theta*`` on the linear plant and robust to wind on JSBSim.
    For a batch observation (arrays of N) use :func:`error_states`.
    """
    z_gs, z_fl = error_states(obs, model)
    return z_fl if obs.cmd.mode == FLARE else z_gs


def error_states(obs: Observation, model: LongitudinalModel) -> tuple[np.ndarray, np.ndarray]:
    """Both modes' error states, ``(z_glideslope (..., 4), z_flare (..., 5))``, elementwise
    over the observation's fields (scalars or arrays of N aircraft)."""
    c = obs.cmd
    e = obs.h_ft - c.h_cmd_ft
    edot = obs.hdot_fps - c.hdot_cmd_fps
    z_gs = np.stack(np.broadcast_arrays(obs.dalpha_deg, obs.q_dps,
                                        obs.dalpha_deg + edot / k_h(model), e), axis=-1)
    z_fl = np.stack(np.broadcast_arrays(obs.dalpha_deg, obs.q_dps, obs.dtheta_deg, e,
                                        c.hdot_cmd_fps), axis=-1).astype(float)
    return z_gs.astype(float), z_fl


def gain_product(K: np.ndarray, z: np.ndarray) -> np.ndarray:
    """``K z`` for one gain row ``K`` (n,) and states ``z`` (..., n), summed in a fixed order
    (elementwise, so a batch of N gives each aircraft the bits it gets alone)."""
    out = K[0] * z[..., 0]
    for j in range(1, K.shape[0]):
        out = out + K[j] * z[..., j]
    return out


def paper_state_map(model: LongitudinalModel, gamma_deg: float) -> np.ndarray:
    """``T`` (4 x 7) with ``z_glideslope = T X`` for the paper's ``X = [w,q,theta,x,x',h,h']``.

    ``w = V dalpha (pi/180)`` ft/s; valid on ``x' = V`` (``theta*`` is scaled by ``x'/V``).
    The paper-form gain is ``K_X = K T`` and the costate ``lambda_X = T^T lambda_z``.
    """
    V = model.v_fps
    T = np.zeros((4, 7))
    T[0, 0] = 1.0 / (V * D2R)
    T[1, 1] = 1.0
    T[2, 2] = 1.0
    T[2, 4] = -theta_star_deg(model, gamma_deg) / V
    T[3, 3] = math.tan(gamma_deg * D2R)
    T[3, 5] = 1.0
    return T


class LQRController:
    """The LQR of section 3.3 as a :class:`signals.Controller`, glideslope and flare.

    ``de = -K_gs z_gs`` on the glideslope; in the flare (``obs.cmd.mode == 'flare'``) the
    flare-specific LQR ``de = -K_f z_f`` of :func:`flare_problem` for the distance constant of
    the flare law in force (``obs.cmd.tau_x_ft``). Its first four gains equal the glideslope
    gains (``r`` is exogenous); the ``r`` gain is the feed-forward of the exponential command.
    Called every ``period_s`` (the design sample time); the runner holds the output.
    ``batched``: accepts an observation of N aircraft (arrays) and returns N elevators.
    """

    name = "lqr"
    batched = True

    def __init__(self, model: LongitudinalModel, dt_s: float = 1.0,
                 weights: tuple[float, float, float] = (A1, A2, A3)):
        self.model, self.period_s, self.weights = model, float(dt_s), tuple(weights)
        self.gs = glideslope_problem(model, dt_s, weights)
        self._flare_K: dict[float, np.ndarray] = {}

    def reset(self) -> None:
        pass

    def select(self, idx) -> None:
        """A batch dropped aircraft: nothing per aircraft to keep (the law is static)."""

    def flare_gain(self, tau_x_ft: float) -> np.ndarray:
        key = round(tau_x_ft, 6)
        if key not in self._flare_K:
            self._flare_K[key] = flare_problem(self.model, self.period_s, tau_x_ft,
                                               self.weights).K
        return self._flare_K[key]

    def __call__(self, obs: Observation, dt_s: float):
        """``de`` (deg) for one observation, or an array for a batch observation."""
        z_gs, z_fl = error_states(obs, self.model)
        flare = np.asarray(obs.cmd.mode) == FLARE
        de = -gain_product(self.gs.K[0], z_gs)
        if flare.any():
            tau = np.broadcast_to(np.asarray(obs.cmd.tau_x_ft, dtype=float), flare.shape)
            for t in np.unique(tau[flare]):
                m = flare & (tau == t)
                de = np.where(m, -gain_product(self.flare_gain(float(t))[0], z_fl), de)
        return float(de) if de.ndim == 0 else de
