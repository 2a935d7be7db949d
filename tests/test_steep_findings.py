"""The steep 7 deg scenario on JSBSim: the nonlinear findings that explain why it disagrees
with the linear model (speed growth with the throttle at idle, the speedbrake, the elevator
limits) are there.

Measured (JSBSim 1.3.3, PID, calm): airspeed +13.0 ft/s over V_ref at t = 5.5 s, throttle at
idle 8.8 s on the glideslope (first at t = 7.7 s), speedbrake out at t = 9.8 s (h 318 ft) and
still out in the flare, elevator at its -17.2 deg surface limit 7.6 % and rate limited 11.8 %
of the flight; touchdown hdot -13.0 ft/s (linear plant: -2.9)."""

import pytest

from harness.verify.diagnostics import nonlinear_findings
from harness.runner import run
from harness.scenario import load_scenario

pytestmark = pytest.mark.jsbsim


def test_steep_7deg_findings(repo_root):
    sc = load_scenario(repo_root / "scenarios" / "steep_7deg.yaml")
    f = nonlinear_findings(run(sc, "jsbsim"))
    assert f["airspeed_max_excess_fps"] > 8.0
    assert f["throttle_idle_time_glideslope_s"] > 4.0
    assert f["speedbrake_deployed"] is True
    assert f["t_speedbrake_first_deployed_s"] is not None
    assert f["elevator_sat_fraction"] > 0.02
    assert f["elevator_pos_max_abs_deg"] == pytest.approx(17.19, abs=0.05)
    text = " ".join(f["notes"])
    assert "too steep for idle thrust" in text and "speedbrake deployed" in text
