"""ZOH discretisation and RK4 agree for held inputs; the drift gives V along track."""

import numpy as np

from aircraft import B737, load_aircraft
from linear_model.dynamics import model_for_aircraft


def test_zoh_matches_rk4_with_gust_and_control():
    m = model_for_aircraft(load_aircraft(B737))
    X0 = np.array([0.24, 0.1, 0.01, -6245.0, 300.0])
    u, g = np.array([1.5]), np.array([3.0, -2.0])
    d = m.discretize(0.5)
    X_zoh = d.Ad @ X0 + d.Bd @ u + d.Gd @ g + d.cd
    X = X0.copy()
    for _ in range(500):
        X = m.rk4_step(X, u, g, 0.001)
    assert np.allclose(X, X_zoh, rtol=1e-9, atol=1e-8)


def test_level_trim_flies_level_at_reference_speed():
    m = model_for_aircraft(load_aircraft(B737))
    X = np.array([0.0, 0.0, 0.0, -1000.0, 300.0])
    for _ in range(100):
        X = m.rk4_step(X, np.zeros(1), np.zeros(2), 0.01)
    assert abs(X[3] - (-1000.0 + 235.6)) < 1e-9
    assert abs(X[4] - 300.0) < 1e-12


def test_gust_and_elevator_signs():
    """Eq. 2.1 forces act on the air-relative alpha, alpha - wg/V: a downdraft (wg > 0) lowers
    the aerodynamic alpha, so the aircraft sinks and its inertial alpha rises. Positive (TE
    down) elevator gives a nose-down pitch acceleration."""
    m = model_for_aircraft(load_aircraft(B737))
    X = np.zeros(5)
    wg = 5.0
    dX_gust = m.derivative(X, np.zeros(1), np.array([0.0, wg]))
    equivalent = m.derivative(np.array([-np.degrees(wg / 235.6), 0, 0, 0, 0]), np.zeros(1),
                              np.zeros(2))
    assert np.allclose(dX_gust[:2], equivalent[:2], rtol=1e-12)
    assert dX_gust[0] > 0
    dX_elev = m.derivative(X, np.array([1.0]), np.zeros(2))
    assert dX_elev[1] < 0
