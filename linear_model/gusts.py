"""Dryden turbulence (MIL-F-8785C, low altitude) as a precomputed, plant-independent series.

The series is generated once per run from the *nominal* altitude along the commanded path, so
the linear plant and JSBSim are driven by exactly the same numbers. Sign conventions are those
of :mod:`linear_model.signals`: ``ug_fps`` is positive along +x (a tailwind component) and
``wg_fps`` is positive downwards (a downdraft), both in the runway frame.

Parameters per sample (MIL-F-8785C low altitude, as JSBSim ``src/models/atmosphere/FGWinds.cpp``), with ``h`` in ft clipped to
``[10, 1000]``::

    L_w = h                                   [ft]
    L_u = h / (0.177 + 0.000823 h)**1.2       [ft]
    sigma_w = 0.1 W20                         [ft/s]
    sigma_u = sigma_w / (0.177 + 0.000823 h)**0.4      (exponent 0.4, not 1.2)
    tau_u = L_u / V,  tau_w = L_w / V         [s]

Above 1000 ft MIL-F-8785C (and JSBSim) blend towards the medium/high-altitude model, which
needs the probability-of-exceedance table; we do not: the low-altitude formulas are clamped at
h = 1000 ft (L_u = L_w = 1000 ft, sigma_u = sigma_w there, continuous). Our runs start at
300 ft, so this only matters for unusual scenarios.

Continuous spectra (one-sided in omega [rad/s], ``integral_0^inf Phi d omega = sigma**2``)::

    Phi_u(w) = sigma_u**2 (2 L_u/(pi V)) / (1 + (L_u w/V)**2)
    Phi_w(w) = sigma_w**2 (L_w/(pi V)) (1 + 3 (L_w w/V)**2) / (1 + (L_w w/V)**2)**2

with autocorrelations ``rho_u(s) = exp(-s/tau_u)`` and
``rho_w(s) = (1 - s/(2 tau_w)) exp(-s/tau_w)``. The integral time scales
``T_int = integral_0^inf rho ds = (pi/2) Phi(0) / sigma**2`` are therefore ``tau_u = L_u/V`` for
u but ``tau_w/2 = L_w/(2V)`` for w (the transverse Dryden scale is half the longitudinal one).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

MODELS = ("none", "dryden1", "dryden2")

H_MIN_FT = 10.0  #: heights below this are clipped (JSBSim does the same)
H_MAX_FT = 1000.0  #: low-altitude formulas are clamped here (see module docstring)

_SQRT3 = math.sqrt(3.0)
_C_W = (_SQRT3, 1.0 - _SQRT3)  # output row of the normalised H_w realisation
# Cholesky factor of the stationary covariance P = [[1/2, 1/4], [1/4, 1/4]] of that realisation.
_P_CHOL = ((math.sqrt(0.5), 0.0), (math.sqrt(2.0) / 4.0, 1.0 / (2.0 * math.sqrt(2.0))))


@dataclass(frozen=True, slots=True, eq=False)
class GustSeries:
    """A precomputed gust series, one value per sample ``t_s[k] = k dt_s``.

    Attributes
    ----------
    t_s : ndarray, shape (n,)
        Sample times [s].
    ug_fps : ndarray, shape (n,)
        Along-track turbulence [ft/s], positive along +x (tailwind). Turbulence only: the
        steady wind is ``wind_fps``; the along-track air-mass velocity is ``wind_fps + ug_fps``.
    wg_fps : ndarray, shape (n,)
        Vertical turbulence [ft/s], positive downwards (downdraft).
    sigma_u_fps, sigma_w_fps : ndarray, shape (n,)
        Dryden intensities used at each sample [ft/s] (zeros for ``model="none"``).
    L_u_ft, L_w_ft : ndarray, shape (n,)
        Dryden scale lengths at each sample [ft].
    wind_fps : float
        Constant along-track wind [ft/s], positive = tailwind; *not* included in ``ug_fps``.
    model : str
        ``"none"``, ``"dryden1"`` or ``"dryden2"``.
    seed : int
        The seed the series was generated from.
    dt_s : float
        Sample interval [s].

    All arrays are read-only.
    """

    t_s: np.ndarray
    ug_fps: np.ndarray
    wg_fps: np.ndarray
    sigma_u_fps: np.ndarray
    sigma_w_fps: np.ndarray
    L_u_ft: np.ndarray
    L_w_ft: np.ndarray
    wind_fps: float
    model: str
    seed: int
    dt_s: float

    def __len__(self) -> int:
        return int(self.t_s.shape[0])


def dryden_parameters(h_ft: np.ndarray, w20_fps: float) -> tuple[np.ndarray, ...]:
    """MIL-F-8785C low-altitude Dryden parameters.

    Parameters
    ----------
    h_ft : array_like
        Height above the runway [ft]; clipped to ``[H_MIN_FT, H_MAX_FT]``.
    w20_fps : float or ndarray
        Wind speed at 20 ft [ft/s] (light 25, moderate 50, severe 75); one per column of
        ``h_ft`` for a batch.

    Returns
    -------
    sigma_u_fps, sigma_w_fps, L_u_ft, L_w_ft : ndarray
        ``sigma_w = 0.1 W20``, ``sigma_u = sigma_w / (0.177 + 0.000823 h)**0.4``,
        ``L_u = h / (0.177 + 0.000823 h)**1.2``, ``L_w = h``.
    """
    h = np.clip(np.asarray(h_ft, dtype=float), H_MIN_FT, H_MAX_FT)
    base = 0.177 + 0.000823 * h
    sigma_w = np.broadcast_to(0.1 * np.asarray(w20_fps, dtype=float), h.shape).copy()
    sigma_u = sigma_w / base**0.4
    return sigma_u, sigma_w, h / base**1.2, h.copy()


def _streams(seed: int) -> tuple[np.random.Generator, np.random.Generator]:
    """The u and w noise generators of a run: the two children of ``SeedSequence(seed)``.

    Built as ``SeedSequence(seed, spawn_key=(i,))``, which is what ``spawn(2)`` returns
    without making the parent first (a third of the cost of a batch's 2 x N generators).
    """
    s = int(seed)
    return (np.random.default_rng(np.random.SeedSequence(s, spawn_key=(0,))),
            np.random.default_rng(np.random.SeedSequence(s, spawn_key=(1,))))


def _check(seed, w20_fps, v_fps, dt_s, h_ft, model, wind_fps) -> np.ndarray:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    for name, val, lo, strict in (("w20_fps", w20_fps, 0.0, False), ("v_fps", v_fps, 0.0, True),
                                  ("dt_s", dt_s, 0.0, True), ("wind_fps", wind_fps, None, False)):
        if isinstance(val, bool) or not isinstance(val, (int, float, np.floating, np.integer)):
            raise ValueError(f"{name} must be a number, got {val!r}")
        if not math.isfinite(val):
            raise ValueError(f"{name} must be finite, got {val!r}")
        if lo is not None and (val <= lo if strict else val < lo):
            raise ValueError(f"{name} must be {'>' if strict else '>='} {lo}, got {val!r}")
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    h = np.asarray(h_ft, dtype=float)
    if h.ndim != 1 or h.shape[0] < 1:
        raise ValueError(f"h_ft must be a non-empty 1-D array (one height per sample), "
                         f"got shape {h.shape}")
    if not np.all(np.isfinite(h)):
        raise ValueError(f"h_ft must be finite, found {int(np.sum(~np.isfinite(h)))} NaN/inf")
    return h


def _ar1(a: np.ndarray, c: np.ndarray, x0: float, e: np.ndarray, loop: bool) -> np.ndarray:
    """``x[0] = x0``, ``x[k] = a[k] x[k-1] + c[k] e[k]`` (lfilter if a, c are constant)."""
    n = e.shape[0]
    if n == 1:
        return np.array([x0])
    if not loop:
        from scipy.signal import lfilter  # costs ~1.6 s to import: only for constant heights

        y = lfilter([1.0], [1.0, -a[0]], c[0] * e[1:], zi=[a[0] * x0])[0]
        return np.concatenate(([x0], y))
    out = [x0] * n
    x = x0
    for k, (ak, ck, ek) in enumerate(zip(a.tolist(), c.tolist(), e.tolist())):
        if k:
            x = ak * x + ck * ek
            out[k] = x
    return np.asarray(out)


def w_noise_cholesky(U: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cholesky factor ``[[l11, 0], [l21, l22]]`` of the dryden2 w noise covariance ``Qd``.

    ``Qd = [[P(1,2U)/2, P(2,2U)/4], [., P(3,2U)/4]]`` with the regularised incomplete gamma
    ``P`` in closed form for integer order: ``P(1,x) = 1 - e^-x``, ``P(2,x) = P(1,x) - x e^-x``,
    ``P(3,x) = P(2,x) - x^2/2 e^-x`` (``expm1`` keeps the small-x accuracy; this is several
    times cheaper than ``scipy.special.gammainc`` on long batches).
    """
    x = 2.0 * U
    ex = np.exp(-x)
    p1 = -np.expm1(-x)
    p2 = p1 - x * ex
    p3 = p2 - 0.5 * x * x * ex
    l11 = np.sqrt(0.5 * p1)
    l21 = 0.25 * p2 / l11
    l22 = np.sqrt(np.maximum(0.25 * p3 - l21 * l21, 0.0))
    return l11, l21, l22


def _dryden2_w(U: np.ndarray, xi: np.ndarray, loop: bool) -> np.ndarray:
    """Unit-variance Dryden w process, exactly discretised.

    Realisation of ``G(s) = (1 + sqrt3 tau s)/(1 + tau s)**2`` as two cascaded lags
    ``tau x1' = -x1 + n``, ``tau x2' = -x2 + x1``, ``y = sqrt3 x1 + (1 - sqrt3) x2``, with white
    noise of intensity ``tau`` so that var(y) = 1. With ``U = T/tau``:
    ``Phi = exp(-U) [[1, 0], [U, 1]]`` and ``Qd = [[P(1,2U)/2, P(2,2U)/4], [., P(3,2U)/4]]``
    (``P`` the regularised lower incomplete gamma function); the stationary covariance is
    ``[[1/2, 1/4], [1/4, 1/4]]`` for every ``U``, so the state stays stationary when ``tau`` varies.
    """
    n = U.shape[0]
    e = np.exp(-U)
    l11, l21, l22 = w_noise_cholesky(U)
    (p11, _), (p21, p22) = _P_CHOL
    x1_0 = p11 * xi[0, 0]
    x2_0 = p21 * xi[0, 0] + p22 * xi[0, 1]
    if n == 1:
        x1, x2 = np.array([x1_0]), np.array([x2_0])
    elif not loop:
        from scipy.signal import lfilter

        x1 = _ar1(e, l11, x1_0, xi[:, 0], loop=False)
        d = e[0] * U[0] * x1[:-1] + l21[0] * xi[1:, 0] + l22[0] * xi[1:, 1]
        x2 = np.concatenate(([x2_0], lfilter([1.0], [1.0, -e[0]], d, zi=[e[0] * x2_0])[0]))
    else:
        x1l, x2l = [x1_0] * n, [x2_0] * n
        a1, a2 = x1_0, x2_0
        it = zip(e.tolist(), U.tolist(), l11.tolist(), l21.tolist(), l22.tolist(),
                 xi[:, 0].tolist(), xi[:, 1].tolist())
        for k, (ek, uk, m11, m21, m22, n1, n2) in enumerate(it):
            if k:
                a1, a2 = ek * a1 + m11 * n1, ek * (uk * a1 + a2) + m21 * n1 + m22 * n2
                x1l[k], x2l[k] = a1, a2
        x1, x2 = np.asarray(x1l), np.asarray(x2l)
    return _C_W[0] * x1 + _C_W[1] * x2


def dryden_series(*, seed: int, w20_fps: float, v_fps: float, dt_s: float, h_ft: np.ndarray,
                  model: str = "dryden1", wind_fps: float = 0.0,
                  _force_loop: bool = False) -> GustSeries:
    """Generate the gust series for one run.

    Parameters
    ----------
    seed : int
        Non-negative seed. ``np.random.SeedSequence(seed).spawn(2)`` gives two independent
        streams, one for u and one for w; no global RNG is touched. Same arguments give
        bit-identical arrays, and a shorter series with the same ``h_ft`` prefix is a prefix.
    w20_fps : float
        Wind speed at 20 ft [ft/s], >= 0 (``sigma_w = 0.1 W20``).
    v_fps : float
        Airspeed used for Taylor's frozen-field hypothesis, ``tau = L / V`` [ft/s], > 0.
    dt_s : float
        Sample interval [s], > 0.
    h_ft : ndarray, shape (n,)
        Nominal height at each sample [ft] (the commanded path, so the series does not depend
        on the plant). Clipped to [10, 1000] ft for the formulas.
    model : {"none", "dryden1", "dryden2"}
        ``"none"``: zeros. ``"dryden1"``: JSBSim's turb-type 3 ("Milspec") Euler recursions::

            u_k = (1 - T/tau_u) u_{k-1} + sigma_u sqrt(2 T/tau_u) n_k
            w_k = (1 - 2T/tau_w) w_{k-1} + sigma_w sqrt(4 T/tau_w) n_k

        (first-order w with the Dryden integral scale tau_w/2). Their stationary variances are
        ``sigma_u**2/(1 - T/(2 tau_u))`` and ``sigma_w**2/(1 - T/tau_w)`` and their integral time
        scales ``tau_u - T/2`` and ``tau_w/2 - T/2``, so ``var * T_int`` (the zero-frequency PSD)
        is exact but the variance is inflated by O(T/tau). Requires ``T <= tau_w/2`` at every
        sample (else the w coefficient is negative and, for ``T >= tau_w``, unstable): a
        ValueError says so. At JSBSim's 1/120 s this holds down to the 10 ft clip.
        ``"dryden2"``: exact discretisation of the sampled stochastic processes driven by the
        shaping filters ``H_u`` (first order) and ``H_w`` (second order, see :func:`_dryden2_w`):
        at constant parameters the samples have exactly the continuous Dryden variance and
        autocorrelation at every lag kT, for any T. Unit-variance states are scaled by
        ``sigma(h_k)`` at output, so the marginal variance is ``sigma(h_k)**2`` even while h varies.
    wind_fps : float
        Constant along-track wind [ft/s], positive = tailwind; stored, not added to ``ug_fps``.

    Returns
    -------
    GustSeries

    Notes
    -----
    The initial state is drawn from the stationary distribution of the recursion at the first
    sample's parameters, so the series is stationary from t = 0 (no start-up transient).
    Coefficients at step k use the parameters at sample k. Constant parameters use
    ``scipy.signal.lfilter``; varying parameters a plain loop over precomputed coefficient
    arrays (about 1-3 ms per 3000 samples).

    Raises
    ------
    ValueError
        Bad seed, negative W20, non-positive V or dt, non-finite values, ``h_ft`` not a
        non-empty 1-D array, unknown model, or dryden1 with too coarse a ``dt_s``.
    """
    h = _check(seed, w20_fps, v_fps, dt_s, h_ft, model, wind_fps)
    n = h.shape[0]
    T, V = float(dt_s), float(v_fps)
    sigma_u, sigma_w, L_u, L_w = dryden_parameters(h, w20_fps)
    hc = np.clip(h, H_MIN_FT, H_MAX_FT)
    loop = bool(_force_loop) or not bool(np.all(hc == hc[0]))

    if model == "none":
        ug, wg = np.zeros(n), np.zeros(n)
        sigma_u, sigma_w = np.zeros(n), np.zeros(n)
    elif loop:
        _check_dryden1(model, T, V, L_w, hc)
        ug, wg = (a[:, 0] for a in _recursions([int(seed)], np.array([float(w20_fps)]), V, T,
                                               h[:, None], model))
    else:
        _check_dryden1(model, T, V, L_w, hc)
        rng_u, rng_w = _streams(seed)
        Uu = T * V / L_u  # T / tau_u
        Uw = T * V / L_w  # T / tau_w
        nu = rng_u.standard_normal(n)
        if model == "dryden1":
            au, cu = 1.0 - Uu, sigma_u * np.sqrt(2.0 * Uu)
            aw, cw = 1.0 - 2.0 * Uw, sigma_w * np.sqrt(4.0 * Uw)
            nw = rng_w.standard_normal(n)
            u0 = cu[0] / math.sqrt(1.0 - au[0] ** 2) * nu[0]
            w0 = cw[0] / math.sqrt(1.0 - aw[0] ** 2) * nw[0]
            ug = _ar1(au, cu, u0, nu, loop)
            wg = _ar1(aw, cw, w0, nw, loop)
        else:  # dryden2
            au = np.exp(-Uu)
            ug = sigma_u * _ar1(au, np.sqrt(-np.expm1(-2.0 * Uu)), float(nu[0]), nu, loop)
            wg = sigma_w * _dryden2_w(Uw, rng_w.standard_normal((n, 2)), loop)

    arrays = [np.arange(n) * T, ug, wg, sigma_u, sigma_w, L_u, L_w]
    for a in arrays:
        a.setflags(write=False)
    return GustSeries(*arrays, wind_fps=float(wind_fps), model=model, seed=int(seed), dt_s=T)


def _check_dryden1(model, T, V, L_w, hc) -> None:
    Uw = T * V / L_w
    if model == "dryden1" and np.any(Uw > 0.5):
        k = np.unravel_index(int(np.argmax(Uw)), Uw.shape)
        raise ValueError(
            f"model 'dryden1' (JSBSim's Euler recursion) needs dt_s <= L_w/(2 V) = "
            f"{L_w[k] / (2 * V):.4g} s at h = {hc[k]:.4g} ft (sample {k[0]}), got dt_s = {T}; "
            f"use a smaller dt_s (JSBSim runs at 1/120 s) or model 'dryden2'")


class DrydenBatch:
    """The dryden1/dryden2 recursions of :func:`dryden_series` for N runs, produced on demand.

    ``h`` has shape (n, N), one column of nominal heights per run; ``seeds`` and ``w20`` hold
    one value per run. Each run draws its own streams from ``SeedSequence(seed).spawn(2)``,
    in blocks of ``block`` samples as :meth:`row` asks for them (a Generator's stream drawn
    in pieces is the stream drawn at once), and every operation is elementwise, so column i
    is bit-identical to ``dryden_series`` of run i alone. A batch whose runs all land after
    600 of 1800 samples never draws the other 1200. Rows after the last change of any
    column's (clipped) height reuse that row's coefficients (they are equal).
    """

    def __init__(self, seeds, w20, V: float, T: float, h: np.ndarray, model: str,
                 block: int = 128, components=None):
        n, N = h.shape
        # components: per run "uw", "u" or "w"; a dropped component is zeroed after the
        # recursion, so the kept one is bit-identical to the both-component series
        comp = ["uw"] * N if components is None else list(components)
        self._keep = None if all(c == "uw" for c in comp) else (
            np.array(["u" in c for c in comp]), np.array(["w" in c for c in comp]))
        self.n, self.N, self.model, self.block = n, N, model, block
        self.V, self.T, self.h, self.w20 = V, T, h, np.asarray(w20, dtype=float)
        self.kc = _last_change(h)
        self._rngs = [_streams(seed) for seed in seeds]
        self.ug, self.wg = np.empty((n, N)), np.empty((n, N))
        self._done = 0  # rows filled
        self._read = 0  # the last row asked for (rows before it are not read again)

    def _coefficients(self, a: int, b: int) -> tuple[np.ndarray, ...]:
        """Recursion coefficients of rows a..b-1 (rows past ``kc`` share row kc's)."""
        rows = np.minimum(np.arange(a, b), self.kc)
        lo, hi = int(rows[0]), int(rows[-1]) + 1
        sigma_u, sigma_w, L_u, L_w = dryden_parameters(self.h[lo:hi], self.w20)
        T, V = self.T, self.V
        Uu, Uw = T * V / L_u, T * V / L_w
        if self.model == "dryden1":
            c = (1.0 - Uu, sigma_u * np.sqrt(2.0 * Uu), 1.0 - 2.0 * Uw,
                 sigma_w * np.sqrt(4.0 * Uw))
        else:
            c = (np.exp(-Uu), np.sqrt(-np.expm1(-2.0 * Uu)), np.exp(-Uw),
                 *w_noise_cholesky(Uw), Uw, sigma_u, sigma_w)
        return tuple(x[rows - lo] for x in c) if hi - lo != b - a else c

    def _draw(self, m: int) -> tuple[np.ndarray, ...]:
        """The next m samples of every run's noise streams, shape (m, N) each."""
        N = self.N
        nu = np.empty((N, m))
        w = np.empty((N, m) if self.model == "dryden1" else (N, m, 2))
        for j, (ru, rw) in enumerate(self._rngs):  # each run's streams, drawn in place
            ru.standard_normal(out=nu[j])
            rw.standard_normal(out=w[j])
        if self.model == "dryden1":
            return np.ascontiguousarray(nu.T), np.ascontiguousarray(w.T), None
        return (np.ascontiguousarray(nu.T), np.ascontiguousarray(w[:, :, 0].T),
                np.ascontiguousarray(w[:, :, 1].T))

    def _fill(self, upto: int) -> None:
        a, b = self._done, min(max(upto, self._done + self.block), self.n)
        nu, xa, xb = self._draw(b - a)
        ug, wg = self.ug, self.wg
        coef = self._coefficients(a, b)
        if self.N == 1:  # the same loop on Python floats: numpy's per-call cost dominates
            nu, xa, xb, *coef = (None if x is None else x[:, 0].tolist()
                                 for x in (nu, xa, xb, *coef))
        if self.model == "dryden1":
            au, cu, aw, cw = coef
            for c, k in enumerate(range(a, b)):
                if k == 0:
                    self._u = cu[0] / np.sqrt(1.0 - au[0] ** 2) * nu[0]
                    self._w = cw[0] / np.sqrt(1.0 - aw[0] ** 2) * xa[0]
                else:
                    self._u = au[c] * self._u + cu[c] * nu[c]
                    self._w = aw[c] * self._w + cw[c] * xa[c]
                ug[k], wg[k] = self._u, self._w
        else:
            au, cu, e, l11, l21, l22, Uw, sigma_u, sigma_w = coef
            (p11, _), (p21, p22) = _P_CHOL
            for c, k in enumerate(range(a, b)):
                r = c
                if k == 0:
                    self._u = nu[0] * 1.0
                    self._a1 = p11 * xa[0]
                    self._a2 = p21 * xa[0] + p22 * xb[0]
                else:
                    a1 = self._a1
                    self._u = au[c] * self._u + cu[c] * nu[r]
                    self._a1 = e[c] * a1 + l11[c] * xa[r]
                    self._a2 = e[c] * (Uw[c] * a1 + self._a2) + l21[c] * xa[r] + l22[c] * xb[r]
                ug[k] = sigma_u[c] * self._u
                wg[k] = sigma_w[c] * (_C_W[0] * self._a1 + _C_W[1] * self._a2)
        if self._keep is not None:
            ug[a:b] = np.where(self._keep[0], ug[a:b], 0.0)
            wg[a:b] = np.where(self._keep[1], wg[a:b], 0.0)
        self._done = b

    def select(self, idx: np.ndarray) -> None:
        """Keep only runs ``idx`` (their streams and recursion states go on unchanged).

        Of the rows drawn, those from the last one :meth:`row` gave on are kept (the runner
        asks for rows in order): copying the whole series was most of a campaign batch's
        cost of dropping its landed aircraft. :meth:`all` is for a batch that never selects.
        """
        self.N = len(idx)
        self.w20 = np.broadcast_to(self.w20, (len(self._rngs),))[idx]
        self._rngs = [self._rngs[i] for i in idx]
        a, b = self._read, self._done
        ug, wg = np.empty((self.n, self.N)), np.empty((self.n, self.N))
        ug[a:b], wg[a:b] = self.ug[a:b, idx], self.wg[a:b, idx]
        self.ug, self.wg = ug, wg
        # the heights the coefficients of rows b.. read: c..kc (rows past kc read row kc)
        c = min(b, self.kc)
        h = np.empty((self.n, self.N))
        h[c:self.kc + 1] = self.h[c:self.kc + 1, idx]
        self.h = h
        if self._keep is not None:
            self._keep = (self._keep[0][idx], self._keep[1][idx])
        for name in ("_u", "_w", "_a1", "_a2"):
            v = getattr(self, name, None)
            if isinstance(v, np.ndarray):
                setattr(self, name, v[idx])

    def row(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """``(ug_fps, wg_fps)`` of sample k for every run (arrays of N, read-only views)."""
        if k >= self._done:
            self._fill(k + 1)
        self._read = k
        return self.ug[k], self.wg[k]

    def all(self) -> tuple[np.ndarray, np.ndarray]:
        """The whole series, shape (n, N) each."""
        while self._done < self.n:
            self._fill(self.n)
        return self.ug, self.wg


class _Zeros:
    """``model: none`` with the interface of :class:`DrydenBatch`."""

    def __init__(self, n: int, N: int):
        self.ug = self.wg = np.zeros((n, N))

    def row(self, k):
        return self.ug[k], self.wg[k]

    def select(self, idx):
        self.ug = self.wg = self.ug[:, idx]

    def all(self):
        return self.ug, self.wg


def _last_change(h: np.ndarray) -> int:
    """``kc``: every row from kc on has the (clipped) heights of the last row."""
    last = np.clip(h[-1], H_MIN_FT, H_MAX_FT)
    k = h.shape[0] - 1
    if np.all(last == H_MIN_FT):  # the usual case, on the ground at the end: the row after
        # the last one (before the end) with a height above the clip
        above = np.flatnonzero(np.any(h[:k] > H_MIN_FT, axis=1))
        return int(above[-1]) + 1 if above.size else 0
    varying = np.flatnonzero(np.any(np.clip(h, H_MIN_FT, H_MAX_FT) != last, axis=1))
    return int(varying[-1]) + 1 if varying.size else 0


def _recursions(seeds, w20, V: float, T: float, h: np.ndarray, model: str):
    return DrydenBatch(seeds, w20, V, T, h, model).all()


def dryden_batch(*, seeds, w20_fps, v_fps: float, dt_s: float, h_ft: np.ndarray, model: str,
                 wind_fps=0.0, components=None) -> DrydenBatch:
    """Gust series of N runs at once, produced on demand: ``.row(k)`` gives sample k of every
    run, ``.all()`` the arrays ``(ug_fps, wg_fps)`` of shape (n, N).

    Column i equals ``dryden_series(seed=seeds[i], w20_fps=w20_fps[i], h_ft=h_ft[:, i], ...)``
    for every model (the same recursions, :class:`DrydenBatch`); the runner's batch uses it.
    ``wind_fps`` (one per run or one for all) is validated, not added, as in
    :func:`dryden_series`. ``components`` (one per run, default all ``"uw"``): ``"u"`` or
    ``"w"`` zeroes the other component of that run (the same draws otherwise).
    """
    h = np.asarray(h_ft, dtype=float)
    if h.ndim != 2:
        raise ValueError(f"h_ft must have shape (n, N), got {h.shape}")
    n, N = h.shape
    w20 = np.broadcast_to(np.asarray(w20_fps, dtype=float), (N,))
    winds = np.broadcast_to(np.asarray(wind_fps, dtype=float), (N,))
    seeds = list(seeds)
    if len(seeds) != N:
        raise ValueError(f"seeds: one per run ({N}), got {len(seeds)}")
    _check(seeds[0], float(w20[0]), v_fps, dt_s, h[:1, 0], model, float(winds[0]))
    # the first run with a bad value, checked as _check would run by run (the same message)
    bad_seed = next((i for i, s in enumerate(seeds) if isinstance(s, bool)
                     or not isinstance(s, (int, np.integer)) or s < 0), N)
    bad_value = np.flatnonzero(~np.isfinite(w20) | (w20 < 0.0) | ~np.isfinite(winds))
    first = min(bad_seed, int(bad_value[0]) if bad_value.size else N)
    if first < N:
        _check(seeds[first], float(w20[first]), v_fps, dt_s, h[:1, first], model,
               float(winds[first]))
    if not np.all(np.isfinite(h)):
        raise ValueError(f"h_ft must be finite, found {int(np.sum(~np.isfinite(h)))} NaN/inf")
    if model == "none":
        return _Zeros(n, N)
    T, V = float(dt_s), float(v_fps)
    if model == "dryden1":  # its recursion needs T <= tau_w/2, worst at the lowest height
        hmin = max(float(np.min(h)), H_MIN_FT)
        _check_dryden1(model, T, V, np.array([min(hmin, H_MAX_FT)]), np.array([hmin]))
    if components is not None and len(components) != N:
        raise ValueError(f"components: one per run ({N}), got {len(components)}")
    return DrydenBatch(seeds, w20, V, T, h, model, components=components)
