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

from schemas.controllers import A1, A2, A3  # the paper's eq. 3.7 weights (one place)

from .dynamics import D2R, LongitudinalModel
from .signals import FLARE, Observation

GS_STATES = ("dalpha_deg", "q_dps", "theta_e_deg", "e_ft")
FLARE_STATES = ("dalpha_deg", "q_dps", "dtheta_deg", "e_ft", "r_fps")
DE_PREV = "de_prev_deg"  # the incremental designs' extra state (see rate_augment)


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
    discount: float = 1.0  # A, B hold sqrt(discount) x the model's (see speed_flare_problem)


def _discretize(Ac: np.ndarray, Bc: np.ndarray, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    n = Ac.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n:] = Ac, Bc
    E = expm(M * dt_s)
    return E[:n, :n], E[:n, n:]


def _problem(Ac, Bc, c_edot, e_index, states, dt_s, weights, rate_weight=None) -> LQProblem:
    a1, a2, a3 = weights
    A, B = _discretize(Ac, Bc, dt_s)
    Q = a2 * np.outer(c_edot, c_edot)
    Q[e_index, e_index] += a1
    R = np.array([[a3]])
    if rate_weight is not None:
        A, B, Q, R = rate_augment(A, B, Q, a3, rate_weight)
        states = states + (DE_PREV,)
        c_edot = np.append(c_edot, 0.0)
    P = dare_hamiltonian(A, B, Q, R)
    return LQProblem(A, B, Q, R, c_edot, states, dt_s, P, lqr_gain(A, B, R, P))


def rate_augment(A: np.ndarray, B: np.ndarray, Q: np.ndarray, a3: float, a4: float
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    r"""The incremental (elevator-rate) form of a discrete problem.

    The held elevator becomes a state and the control its change per sample,
    :math:`\delta_{k} = \delta_{k-1} + v_k`::

        [z; d]+ = [[A, B], [0, 1]] [z; d] + [B; 1] v,    U = z^T Q z + a3 d^2 + a4 v^2

    (``d`` is the elevator held over the previous sample, deg; ``a4`` per deg^2 of change per
    sample). The step between two controller periods is then a weighted cost, not free: at
    0.05 s the plain eq. 3.7 optimum commands 20 deg steps at the flare engagement.
    """
    n, m = A.shape[0], B.shape[1]
    Aa = np.block([[A, B], [np.zeros((m, n)), np.eye(m)]])
    Ba = np.vstack([B, np.eye(m)])
    Qa = np.zeros((n + m, n + m))
    Qa[:n, :n] = Q
    Qa[n:, n:] = a3 * np.eye(m)
    return Aa, Ba, Qa, np.array([[a4]])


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
                       weights: tuple[float, float, float] = (A1, A2, A3),
                       rate_weight: float | None = None) -> LQProblem:
    """Glideslope mode in ``z = [dalpha, q, theta_e, e]`` (independent of gamma)."""
    Ac, c = _mode_dynamics(model, None)
    return _problem(Ac, _input(model.B[:3, 0], 4), c, 3, GS_STATES, dt_s, weights,
                    rate_weight)


def _mode_dynamics(model: LongitudinalModel, tau_x_ft: float | None
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Continuous ``A`` of the glideslope (``tau_x_ft`` None) or flare error coordinates and
    the ``e_dot`` row ``c``."""
    _check_model(model)
    kh = k_h(model)
    if tau_x_ft is None:
        c = np.array([-kh, 0.0, kh, 0.0])
    else:
        if abs(model.gamma0_deg) > 1e-9:
            raise ValueError("flare problem needs a level trim (gamma0 = 0)")
        c = np.array([-kh, 0.0, kh, 0.0, -1.0])
    Ac = np.zeros((len(c), len(c)))
    Ac[:3, :3] = _attitude(model)
    Ac[3] = c
    if tau_x_ft is not None:
        Ac[4, 4] = -model.v_fps / tau_x_ft
    return Ac, c


def _input(rates: np.ndarray, n: int) -> np.ndarray:
    Bc = np.zeros((n, 1))
    Bc[:3, 0] = rates
    return Bc


def input_column(model: LongitudinalModel, dt_s: float, rates: np.ndarray,
                 tau_x_ft: float | None = None) -> np.ndarray:
    """The discrete (zero-order hold) column of an extra input in a mode's error coordinates.

    Parameters
    ----------
    rates : ndarray
        ``(dalpha_dot, q_dot, dtheta_dot)`` per unit of the input (deg/s, deg/s^2, deg/s),
        the continuous column it adds to the model's attitude rows (the elevator's is
        ``model.B[:3]``).
    tau_x_ft : float or None
        None for the glideslope coordinates of :func:`glideslope_problem`, else the flare's
        (:func:`flare_problem`).

    Returns
    -------
    ndarray
        ``(n, 1)``: the state change over ``dt_s`` per unit of the input held over it.
    """
    Ac, c = _mode_dynamics(model, tau_x_ft)
    return _discretize(Ac, _input(np.asarray(rates, float), len(c)), dt_s)[1]


def flare_tau_ft(model: LongitudinalModel, gamma_deg: float, h_f_ft: float = 50.0,
                 hdot_td_fps: float = -2.5) -> float:
    """Default (tangent) flare distance constant, as :class:`commands.FlareLaw`."""
    sink = model.v_fps * math.tan(gamma_deg * D2R)
    return h_f_ft * model.v_fps / (sink + hdot_td_fps)


def flare_problem(model: LongitudinalModel, dt_s: float, tau_x_ft: float,
                  weights: tuple[float, float, float] = (A1, A2, A3),
                  rate_weight: float | None = None) -> LQProblem:
    """Flare mode in ``z = [dalpha, q, dtheta, e, r]``, ``r = hdot_cmd``, ``r_dot = -V r/tau``.

    The flare command of eq. 2.2 obeys ``hdot_cmd = -(V/tau_x)(h_cmd - h_inf)``, so its rate
    ``r`` is a stable exogenous first-order state; ``e_dot = k_h (dtheta - dalpha) + V sin g0 - r``
    (``g0 = 0`` enforced by the level-trim check). ``r`` is uncontrollable but stable, so the
    problem is stabilisable and the Riccati solution exists.
    """
    Ac, c = _mode_dynamics(model, tau_x_ft)
    return _problem(Ac, _input(model.B[:3, 0], 5), c, 3, FLARE_STATES, dt_s, weights,
                    rate_weight)


SPEED_FLARE_STATES = ("u_fps", "dalpha_deg", "q_dps", "dtheta_deg", "e_ft", "r_fps",
                      "s_retard", "c_one")


@dataclass(frozen=True)
class Retard:
    """The flare throttle retard as a design model sees it (normalised throttle, both engines).

    The plant's autothrottle ramps the throttle linearly from its glideslope value to idle in
    ``time_s`` from the flare engagement (:mod:`harness.jsbsim.autothrottle`). The design model
    replaces the ramp by the first-order ``dT(t) = idle_delta + (start_delta - idle_delta) s``,
    ``s = exp(-t/tau_r)``, ``tau_r = time_s / 2`` (the ramp's mean delay), so the retard is the
    output of two exogenous states, ``s`` (stable) and the constant ``c = 1``.

    Attributes
    ----------
    time_s : float
        Ramp duration of the plant's retard (s).
    idle_delta : float
        Idle minus the level-trim throttle.
    start_delta : float
        Glideslope throttle minus the level-trim throttle (the u row's equilibrium at the
        design glideslope).
    """

    time_s: float
    idle_delta: float
    start_delta: float

    @property
    def tau_s(self) -> float:
        return 0.5 * self.time_s


def retard_for(model6: LongitudinalModel, throttle_trim: float, gamma_deg: float = 2.75,
               time_s: float = 8.0, idle: float = 0.0) -> Retard:
    """:class:`Retard` of ``model6`` (the 6-state model) from its level-trim throttle.

    The glideslope throttle balances the along-path gravity, ``Xtheta theta* + XdT dT = 0``.
    """
    dT_gs = -model6.A[0, 3] * theta_star_deg(model6, gamma_deg) / model6.B[0, 1]
    return Retard(float(time_s), float(idle - throttle_trim), float(dT_gs))


def speed_flare_problem(model6: LongitudinalModel, dt_s: float, tau_x_ft: float,
                        weights: tuple[float, float, float] = (A1, A2, A3),
                        rate_weight: float | None = None, *, retard: Retard,
                        horizon_s: float = 10.0) -> LQProblem:
    r"""Flare with the speed kept: ``z = [u, dalpha, q, dtheta, e, r, s, c]``.

    The 6-state model's ``u, alpha, q, theta`` rows (``Xu, Zu, Mu`` and the throttle column),
    the flare's ``e, r`` as in :func:`flare_problem`, and the retard of :class:`Retard` as
    exogenous ``s_dot = -s/tau_r`` and ``c = 1``: the design sees the airspeed bleed of the
    throttle going to idle and the lift it costs. ``u`` is the air-relative speed
    perturbation (ft/s). With idle thrust there is no equilibrium, so the cost is discounted,
    :math:`\sum_k \gamma^k U_k`, :math:`\gamma = e^{-dt/T_h}` (``horizon_s`` = ``T_h``, about
    the flare's duration); the problem is solved as the undiscounted one with
    :math:`\sqrt\gamma A, \sqrt\gamma B` (same gain), which is what ``A``, ``B`` hold.
    """
    if model6.n != 6:
        raise ValueError("the speed flare needs the 6-state model (keep_speed=True)")
    if abs(model6.gamma0_deg) > 1e-9:
        raise ValueError("flare problem needs a level trim (gamma0 = 0)")
    kh = k_h(model6)
    Ac = np.zeros((8, 8))
    Ac[:4, :4] = model6.A[:4, :4]
    Ac[1:3, 3] = 0.0  # as _attitude: theta* is an equilibrium of the alpha and q rows
    bT = model6.B[:4, 1]
    Ac[:4, 6] = bT * (retard.start_delta - retard.idle_delta)
    Ac[:4, 7] = bT * retard.idle_delta
    c = np.array([0.0, -kh, 0.0, kh, 0.0, -1.0, 0.0, 0.0])
    Ac[4] = c
    Ac[5, 5] = -model6.v_fps / tau_x_ft
    Ac[6, 6] = -1.0 / retard.tau_s
    Bc = np.zeros((8, 1))
    Bc[:4, 0] = model6.B[:4, 0]
    a1, a2, a3 = weights
    A, B = _discretize(Ac, Bc, dt_s)
    Q = a2 * np.outer(c, c)
    Q[4, 4] += a1
    R = np.array([[a3]])
    states = SPEED_FLARE_STATES
    if rate_weight is not None:
        A, B, Q, R = rate_augment(A, B, Q, a3, rate_weight)
        states, c = states + (DE_PREV,), np.append(c, 0.0)
    gam = math.exp(-dt_s / horizon_s)
    A, B = math.sqrt(gam) * A, math.sqrt(gam) * B
    P = dare_hamiltonian(A, B, Q, R)
    return LQProblem(A, B, Q, R, c, states, dt_s, P, lqr_gain(A, B, R, P), gam)


def speed_flare_state(obs: Observation, model: LongitudinalModel, t_flare_s: float,
                      retard: Retard) -> np.ndarray:
    """``[u, dalpha, q, dtheta, e, r, s, 1]`` of :func:`speed_flare_problem`.

    ``u`` is the measured airspeed minus V and ``s = exp(-(t - t_flare)/tau_r)``. A plant
    without an airspeed (the linear model) holds the speed at V: its throttle never retards,
    so ``u``, ``s`` and ``c`` are 0 there (the design's retard does not exist on that plant).
    """
    c = obs.cmd
    e = obs.h_ft - c.h_cmd_ft
    if obs.airspeed_fps is None:  # the plant holds the speed: no airspeed, no retard
        return np.array([0.0, obs.dalpha_deg, obs.q_dps, obs.dtheta_deg, e, c.hdot_cmd_fps,
                         0.0, 0.0])
    s = math.exp(-max(obs.t_s - t_flare_s, 0.0) / retard.tau_s)
    return np.array([obs.airspeed_fps - model.v_fps, obs.dalpha_deg, obs.q_dps,
                     obs.dtheta_deg, e, c.hdot_cmd_fps, s, 1.0])


def error_state(obs: Observation, model: LongitudinalModel) -> np.ndarray:
    """The error-coordinate state of the observation's mode (see module docstring).

    ``theta_e`` is built from the measured height-rate error, ``theta_e = dalpha + edot/k_h``,
    identical to ``dtheta - theta*`` on the linear plant and robust to wind on JSBSim.
    For a batch observation (arrays of N) use :func:`error_states`.
    """
    if _has_arrays(obs):
        z_gs, z_fl = error_states(obs, model)
        return z_fl if obs.cmd.mode == FLARE else z_gs
    return np.array(error_values(obs, model), dtype=float)


def _has_arrays(obs: Observation) -> bool:
    c = obs.cmd
    return any(type(v) is np.ndarray for v in (obs.dalpha_deg, obs.q_dps, obs.dtheta_deg,
                                                obs.h_ft, obs.hdot_fps, c.h_cmd_ft,
                                                c.hdot_cmd_fps))


def error_values(obs: Observation, model: LongitudinalModel) -> tuple[float, ...]:
    """:func:`error_state` of one aircraft as a tuple of floats: on scalar fields the
    operations of :func:`error_states` on scalars, so the same bits, without building both
    modes' arrays (fields that are arrays of one go through :func:`error_states`)."""
    c = obs.cmd
    if _has_arrays(obs):
        return tuple(np.ravel(error_state(obs, model)).tolist())
    e = obs.h_ft - c.h_cmd_ft
    if c.mode == FLARE:
        return (float(obs.dalpha_deg), float(obs.q_dps), float(obs.dtheta_deg), float(e),
                float(c.hdot_cmd_fps))
    edot = obs.hdot_fps - c.hdot_cmd_fps
    return (float(obs.dalpha_deg), float(obs.q_dps), float(obs.dalpha_deg + edot / k_h(model)),
            float(e))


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


def limit_rate(de: float, de_prev: float, max_rate_dps: float | None, period_s: float) -> float:
    """Limit the change of the elevator command to ``max_rate_dps * period_s`` per sample.

    A command faster than the surface can follow (the 737's actuator: 60 deg/s) only winds up
    the difference between command and surface; an incremental design then holds the limited
    value as its state, so design and plant agree on what was commanded.
    """
    if max_rate_dps is None:
        return de
    step = max_rate_dps * period_s
    return min(max(de, de_prev - step), de_prev + step)


class LQRController:
    """The LQR of section 3.3 as a :class:`signals.Controller`, glideslope and flare.

    ``de = -K_gs z_gs`` on the glideslope; in the flare (``obs.cmd.mode == 'flare'``) the
    flare-specific LQR ``de = -K_f z_f`` of :func:`flare_problem` for the distance constant of
    the flare law in force (``obs.cmd.tau_x_ft``). Its first four gains equal the glideslope
    gains (``r`` is exogenous); the ``r`` gain is the feed-forward of the exponential command.
    With ``rate_weight`` (``a4``) it is the incremental design of :func:`rate_augment`: the
    state carries the elevator it last commanded and ``de = de_prev - K [z; de_prev]``.
    ``flare_weights`` (``(a1, a2, a3)``, default ``weights``): the flare mode's own eq. 3.7
    weights (a heavier height weight in the flare only).
    Called every ``period_s`` (the design sample time); the runner holds the output.
    ``batched``: accepts an observation of N aircraft (arrays) and returns N elevators.
    """

    name = "lqr"

    def __init__(self, model: LongitudinalModel, dt_s: float = 1.0,
                 weights: tuple[float, float, float] = (A1, A2, A3),
                 rate_weight: float | None = None, *, speed: tuple | None = None,
                 flare_weights: tuple[float, float, float] | None = None):
        self.model, self.period_s, self.weights = model, float(dt_s), tuple(weights)
        self.flare_weights = tuple(flare_weights) if flare_weights else self.weights
        self.rate_weight = rate_weight
        self.gs = glideslope_problem(model, dt_s, weights, rate_weight)
        self._flare_K: dict[float, np.ndarray] = {}
        self._de_prev = 0.0
        # speed: (6-state model, Retard, horizon_s): the flare of speed_flare_problem
        self.speed = speed
        self._t_flare = None
        self.max_rate_dps = None  # optional command rate limit (see limit_rate)

    def reset(self) -> None:
        self._de_prev = 0.0
        self._t_flare = None

    def select(self, idx) -> None:
        """A batch dropped aircraft: nothing per aircraft to keep (the law is static)."""

    def flare_gain(self, tau_x_ft: float) -> np.ndarray:
        key = round(tau_x_ft, 6)
        if key not in self._flare_K:
            if self.speed is None:
                p = flare_problem(self.model, self.period_s, tau_x_ft, self.flare_weights,
                                  self.rate_weight)
            else:
                m6, retard, horizon = self.speed
                p = speed_flare_problem(m6, self.period_s, tau_x_ft, self.flare_weights,
                                        self.rate_weight, retard=retard, horizon_s=horizon)
            self._flare_K[key] = p.K
        return self._flare_K[key]

    @property
    def batched(self) -> bool:
        """A law without memory flies N aircraft as one batch; the incremental, rate-limited
        or speed design (state carried between samples) one instance per aircraft."""
        return self.rate_weight is None and self.speed is None and self.max_rate_dps is None

    def _static(self, obs: Observation):
        """The law without memory, for one observation or a batch of them (arrays)."""
        z_gs, z_fl = error_states(obs, self.model)
        flare = np.asarray(obs.cmd.mode) == FLARE
        de = -gain_product(self.gs.K[0], z_gs)
        if flare.any():
            tau = np.broadcast_to(np.asarray(obs.cmd.tau_x_ft, dtype=float), flare.shape)
            for t in np.unique(tau[flare]):
                m = flare & (tau == t)
                de = np.where(m, -gain_product(self.flare_gain(float(t))[0], z_fl), de)
        return float(de) if de.ndim == 0 else de

    def __call__(self, obs: Observation, dt_s: float):
        """``de`` (deg); an array for a batch observation (only when :attr:`batched`)."""
        if self.batched:
            return self._static(obs)
        flare = obs.cmd.mode == FLARE
        if flare and self._t_flare is None:
            self._t_flare = obs.t_s
        if flare and self.speed is not None:
            z = speed_flare_state(obs, self.model, self._t_flare, self.speed[1])
        else:
            z = error_state(obs, self.model)
        K = self.flare_gain(obs.cmd.tau_x_ft) if flare else self.gs.K
        if self.rate_weight is None:
            de = float(-(K @ z)[0])
        else:
            de = self._de_prev - float((K @ np.append(z, self._de_prev))[0])
        de = limit_rate(de, self._de_prev, self.max_rate_dps, self.period_s)
        self._de_prev = de
        return de
