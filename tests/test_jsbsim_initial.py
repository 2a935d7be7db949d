"""The JSBSim initial state on top of the trim keeps the trim's airspeed in any along-track wind."""

import math

import pytest

from harness.jsbsim.initial import initial_conditions
from harness.plants import InitialState


@pytest.mark.parametrize("wind", [-20.0, 0.0, 15.0])
@pytest.mark.parametrize("dalpha, dtheta", [(0.0, 0.0), (0.8, -1.5), (-1.2, 2.0)])
def test_airspeed_and_angles(wind, dalpha, dtheta):
    alpha0, theta0, v = 4.1, 1.3, 230.0
    ic = initial_conditions(InitialState(dalpha, 0.5, dtheta, -6000.0, 300.0), alpha0_deg=alpha0,
                            theta0_deg=theta0, v_fps=v, wind_fps=wind, h_cg_ft=308.0)
    u, w, th = ic["ic/u-fps"], ic["ic/w-fps"], ic["ic/theta-rad"]
    assert math.degrees(math.atan2(w, u)) == pytest.approx(alpha0 + dalpha, abs=1e-12)
    assert math.degrees(th) == pytest.approx(theta0 + dtheta, abs=1e-12)
    # Ground velocity in the earth frame (x forward, z up), minus the wind: the trim airspeed.
    g = th - math.atan2(w, u)
    vg = math.hypot(u, w)
    assert math.hypot(vg * math.cos(g) - wind, vg * math.sin(g)) == pytest.approx(v, rel=1e-12)
    assert ic["ic/vw-mag-fps"] == abs(wind)
    assert ic["ic/vw-dir-deg"] == (0.0 if wind >= 0 else 180.0)
    assert ic["ic/q-rad_sec"] == pytest.approx(math.radians(0.5))
    assert ic["ic/h-agl-ft"] == 308.0
