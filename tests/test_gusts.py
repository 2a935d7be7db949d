"""Statistics, parameters, validation and speed of linear_model.gusts.

Statistical tolerances (fixed seeds, so the tests are deterministic; 4 standard errors):

* Sample variance s^2 of N samples of a stationary Gaussian process with correlation rho_k:
  Var(s^2) ~= (2 sigma^4 / N) sum_{k=-inf}^{inf} rho_k^2 (Bartlett). For a first-order process
  with time constant tau this is 2 sigma^4 / N_eff, N_eff = N dt / tau (as dt/tau -> 0).
* Integral time scale T_int = integral_0^inf rho(s) ds, estimated by the trapezoid sum
  T_hat = dt (1/2 + sum_{k=1}^{M} rho_hat_k), M = 6 tau / dt, and compared with the *same
  truncated sum* of the exact discrete rho_k (so truncation is not a bias). T_hat/dt is half a
  rectangular lag-window spectral estimate at zero frequency, whose relative standard error is
  sqrt(2 (2M + 1) / N) (Priestley 1981, sec. 6.2).
* The exact discrete values are then compared with continuous Dryden (deterministically):
  dryden2 has var = sigma^2 exactly and T_int within 2 % of L_u/V and L_w/(2V); dryden1 (JSBSim's
  Euler recursion) inflates the variance by 1/(1 - T/(2 tau_u)) and 1/(1 - T/tau_w) and shortens
  T_int by T/2, keeping var * T_int (the zero-frequency PSD) exact.

The Dryden w integral scale is L_w/(2V), not L_w/V: with the one-sided spectrum
Phi_w(w) = sigma^2 (L/(pi V)) (1 + 3 (L w/V)^2) / (1 + (L w/V)^2)^2 (integral over w > 0 is sigma^2),
T_int = (pi/2) Phi(0) / sigma^2 = L/(2V); equivalently rho_w(s) = (1 - s/(2 tau)) exp(-s/tau).
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from linear_model.gusts import MODELS, dryden_parameters, dryden_series

V = 235.6
DT = 0.05
W20 = 50.0
N = 2_000_000


def _acf(x: np.ndarray, m: int) -> np.ndarray:
    """Biased sample autocorrelation rho_hat_0..rho_hat_m (FFT)."""
    x = x - x.mean()
    nfft = 1 << (2 * x.size - 1).bit_length()
    f = np.fft.rfft(x, nfft)
    r = np.fft.irfft(f * np.conj(f), nfft)[: m + 1]
    return r / r[0]


def _rho(model: str, comp: str, U: float, k: np.ndarray) -> np.ndarray:
    """Exact discrete autocorrelation at lags k of each recursion, U = dt / tau."""
    if model == "dryden1":
        return (1.0 - U) ** k if comp == "u" else (1.0 - 2.0 * U) ** k
    if comp == "u":
        return np.exp(-k * U)
    return (1.0 - k * U / 2.0) * np.exp(-k * U)


def _var_factor(model: str, comp: str, U: float) -> float:
    """Exact stationary variance of the recursion divided by sigma^2."""
    if model == "dryden2":
        return 1.0
    return 1.0 / (1.0 - U / 2.0) if comp == "u" else 1.0 / (1.0 - U)


def _tint(model, comp, U, m) -> float:
    k = np.arange(1, m + 1, dtype=float)
    return DT * (0.5 + _rho(model, comp, U, k).sum())


@pytest.fixture(scope="module", params=[(m, h) for m in ("dryden1", "dryden2") for h in (100.0, 500.0)],
                ids=lambda p: f"{p[0]}-h{p[1]:g}")
def long_series(request):
    model, h = request.param
    g = dryden_series(seed=20240601, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=np.full(N, h), model=model)
    return model, h, g


@pytest.mark.parametrize("comp", ["u", "w"])
def test_variance_and_integral_time_scale(long_series, comp):
    model, h, g = long_series
    x = g.ug_fps if comp == "u" else g.wg_fps
    sigma = float((g.sigma_u_fps if comp == "u" else g.sigma_w_fps)[0])
    L = float((g.L_u_ft if comp == "u" else g.L_w_ft)[0])
    tau = L / V
    U = DT / tau

    # variance against the recursion's exact stationary variance
    var_th = sigma**2 * _var_factor(model, comp, U)
    kk = np.arange(1, int(60 * tau / DT), dtype=float)
    se_var = var_th * math.sqrt(2.0 / N * (1.0 + 2.0 * np.sum(_rho(model, comp, U, kk) ** 2)))
    var_hat = float(np.var(x))
    assert abs(var_hat - var_th) < 4.0 * se_var, (model, h, comp, var_hat / sigma**2)

    # integral time scale against the exact truncated discrete sum
    m = int(math.ceil(6.0 * tau / DT))
    t_hat = DT * (0.5 + _acf(x, m)[1:].sum())
    t_th = _tint(model, comp, U, m)
    se_t = t_th * math.sqrt(2.0 * (2 * m + 1) / N)
    dryden_tint = tau if comp == "u" else tau / 2.0
    assert abs(t_hat - t_th) < 4.0 * se_t, (model, h, comp, t_hat / dryden_tint)


@pytest.mark.parametrize("model", ["dryden1", "dryden2"])
@pytest.mark.parametrize("h", [100.0, 500.0])
@pytest.mark.parametrize("comp", ["u", "w"])
def test_exact_discrete_statistics_against_continuous_dryden(model, h, comp):
    su, sw, Lu, Lw = (float(a[0]) for a in dryden_parameters(np.array([h]), W20))
    tau = (Lu if comp == "u" else Lw) / V
    U = DT / tau
    dryden_tint = tau if comp == "u" else tau / 2.0
    var_ratio = _var_factor(model, comp, U)
    tint_ratio = _tint(model, comp, U, int(200 * tau / DT)) / dryden_tint
    if model == "dryden2":
        assert var_ratio == 1.0
        assert tint_ratio == pytest.approx(1.0, rel=0.02)
    else:
        # Euler recursion: zero-frequency PSD (var * T_int) exact, variance inflated by O(T/tau)
        assert var_ratio * tint_ratio == pytest.approx(1.0, rel=1e-9)
        assert 1.0 < var_ratio < 1.0 + 2.0 * U


def test_sigma_u_exponent_is_0_4_not_1_2():
    g = dryden_series(seed=3, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=np.full(10, 100.0))
    expected = 1.0 / (0.177 + 0.0823) ** 0.4
    assert g.sigma_w_fps[0] == pytest.approx(0.1 * W20, rel=1e-15)
    assert g.sigma_u_fps[0] / g.sigma_w_fps[0] == pytest.approx(expected, rel=1e-12)
    assert g.sigma_u_fps[0] / g.sigma_w_fps[0] != pytest.approx(1.0 / (0.177 + 0.0823) ** 1.2, rel=0.1)
    assert g.L_u_ft[0] == pytest.approx(100.0 / (0.177 + 0.0823) ** 1.2, rel=1e-12)
    assert g.L_w_ft[0] == 100.0


def test_height_clipping_and_clamp():
    su, sw, Lu, Lw = dryden_parameters(np.array([-5.0, 0.0, 10.0, 1000.0, 5000.0]), W20)
    assert np.all(Lw[:3] == 10.0) and np.all(Lu[:3] == Lu[2]) and np.all(su[:3] == su[2])
    assert Lw[3] == Lw[4] == 1000.0
    assert Lu[3] == pytest.approx(1000.0, rel=1e-12) and Lu[4] == Lu[3]
    assert su[3] == pytest.approx(sw[3], rel=1e-12) and su[4] == su[3]


def test_none_gives_zeros_and_wind_kept_separate():
    g = dryden_series(seed=1, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=np.full(100, 200.0),
                      model="none", wind_fps=-12.0)
    assert np.all(g.ug_fps == 0.0) and np.all(g.wg_fps == 0.0)
    assert np.all(g.sigma_u_fps == 0.0) and np.all(g.sigma_w_fps == 0.0)
    assert g.wind_fps == -12.0 and len(g) == 100
    assert np.allclose(g.t_s, DT * np.arange(100))
    t = dryden_series(seed=1, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=np.full(100, 200.0),
                      model="dryden2", wind_fps=-12.0)
    z = dryden_series(seed=1, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=np.full(100, 200.0),
                      model="dryden2")
    assert np.array_equal(t.ug_fps, z.ug_fps)  # wind is not added to the turbulence


def test_zero_w20_gives_zeros():
    for model in MODELS:
        g = dryden_series(seed=1, w20_fps=0.0, v_fps=V, dt_s=1 / 120, h_ft=np.linspace(300, 0, 50),
                          model=model)
        assert np.all(g.ug_fps == 0.0) and np.all(g.wg_fps == 0.0)


@pytest.mark.parametrize("model", ["dryden1", "dryden2"])
def test_loop_matches_lfilter_for_constant_parameters(model):
    h = np.full(5000, 150.0)
    a = dryden_series(seed=9, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=h, model=model)
    b = dryden_series(seed=9, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=h, model=model, _force_loop=True)
    np.testing.assert_allclose(a.ug_fps, b.ug_fps, rtol=0, atol=1e-10)
    np.testing.assert_allclose(a.wg_fps, b.wg_fps, rtol=0, atol=1e-10)


def test_dryden2_time_varying_marginal_variance():
    """With h varying, dryden2 keeps var = sigma(h_k)^2: mean of (x/sigma)^2 is 1 within 4 SE.

    SE bound: sqrt((2/N) sum rho^2) evaluated at the slowest parameters along the profile.
    """
    n = 400_000
    h = 425.0 + 375.0 * np.sin(2 * np.pi * np.arange(n) * DT / 120.0)  # 50..800 ft
    g = dryden_series(seed=77, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=h, model="dryden2")
    for comp, x, s, L in (("u", g.ug_fps, g.sigma_u_fps, g.L_u_ft), ("w", g.wg_fps, g.sigma_w_fps, g.L_w_ft)):
        U = DT * V / L.max()
        kk = np.arange(1, int(60 / U), dtype=float)
        se = math.sqrt(2.0 / n * (1.0 + 2.0 * np.sum(_rho("dryden2", comp, U, kk) ** 2)))
        assert abs(np.mean((x / s) ** 2) - 1.0) < 4.0 * se, comp


def test_dryden1_refuses_coarse_dt_near_ground():
    with pytest.raises(ValueError, match="dryden1.*dt_s <= L_w/\\(2 V\\)"):
        dryden_series(seed=1, w20_fps=W20, v_fps=V, dt_s=0.05, h_ft=np.linspace(300, 0, 100))
    g = dryden_series(seed=1, w20_fps=W20, v_fps=V, dt_s=1 / 120, h_ft=np.linspace(300, 0, 100))
    assert np.all(np.isfinite(g.wg_fps))


@pytest.mark.parametrize("model,dt", [("dryden1", 1 / 120), ("dryden2", DT)])
def test_time_varying_3000_samples_is_fast(model, dt):
    h = np.linspace(300.0, 0.0, 3000)
    best = math.inf
    for _ in range(5):
        t0 = time.perf_counter()
        dryden_series(seed=5, w20_fps=W20, v_fps=V, dt_s=dt, h_ft=h, model=model)
        best = min(best, time.perf_counter() - t0)
    assert best < 0.050, best


@pytest.mark.parametrize("kwargs,match", [
    (dict(dt_s=-0.01), "dt_s"),
    (dict(dt_s=0.0), "dt_s"),
    (dict(w20_fps=-1.0), "w20_fps"),
    (dict(w20_fps=float("nan")), "w20_fps"),
    (dict(v_fps=0.0), "v_fps"),
    (dict(v_fps=float("inf")), "v_fps"),
    (dict(wind_fps=float("nan")), "wind_fps"),
    (dict(h_ft=np.array([100.0, np.nan])), "h_ft"),
    (dict(h_ft=np.ones((3, 2))), "h_ft"),
    (dict(h_ft=np.array([])), "h_ft"),
    (dict(model="dryden3"), "model"),
    (dict(seed=-1), "seed"),
    (dict(seed=True), "seed"),
    (dict(seed=1.5), "seed"),
])
def test_bad_arguments_raise_value_error(kwargs, match):
    args = dict(seed=1, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=np.full(10, 100.0), model="dryden2")
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        dryden_series(**args)


def test_seed_is_keyword_only():
    with pytest.raises(TypeError):
        dryden_series(1, W20, V, DT, np.ones(3))  # type: ignore[misc]


@pytest.mark.parametrize("model", ["dryden1", "dryden2"])
def test_initial_value_drawn_from_stationary_distribution(model):
    """Across 2000 seeds the first and a later sample both have the stationary variance.

    Independent seeds, so s^2 has relative SE sqrt(2/(K-1)); tolerance 4 SE (12.7 %).
    """
    k_seeds = 2000
    h = np.full(40, 100.0)
    first_u, first_w, last_w = [], [], []
    for s in range(k_seeds):
        g = dryden_series(seed=s, w20_fps=W20, v_fps=V, dt_s=DT, h_ft=h, model=model)
        first_u.append(g.ug_fps[0])
        first_w.append(g.wg_fps[0])
        last_w.append(g.wg_fps[-1])
    su, sw = float(g.sigma_u_fps[0]), float(g.sigma_w_fps[0])
    Uu, Uw = DT * V / float(g.L_u_ft[0]), DT * V / float(g.L_w_ft[0])
    tol = 4.0 * math.sqrt(2.0 / (k_seeds - 1))
    for x, var_th in ((first_u, su**2 * _var_factor(model, "u", Uu)),
                      (first_w, sw**2 * _var_factor(model, "w", Uw)),
                      (last_w, sw**2 * _var_factor(model, "w", Uw))):
        assert abs(np.var(x) / var_th - 1.0) < tol
