"""Autothrottle PI (anti-windup, retard, bumpless resume) and the speedbrake logic."""

import pytest

from harness.jsbsim.autothrottle import Autothrottle, Speedbrake


def test_pi_pushes_throttle_against_the_speed_error_and_does_not_wind_up():
    at = Autothrottle(235.6, 0.6, kp=0.03, ki=0.005, retard_time_s=8.0)
    assert at.update(235.6, 0.05) == pytest.approx(0.6)
    assert at.update(230.6, 0.05) > 0.6  # slow: more throttle
    for _ in range(2000):  # 100 s far too fast: pinned at idle, integral frozen
        at.update(300.0, 0.05)
    assert at.cmd == 0.0 and at.at_idle_s > 90.0
    assert at.update(235.6, 0.05) == pytest.approx(0.6 + at.ki * at.integral)
    assert at.ki * at.integral > -0.6 - 0.03 * 64.4 - 1e-9  # bounded by the saturation point


def test_retard_ramps_to_idle_and_resume_is_bumpless():
    at = Autothrottle(235.6, 0.6, kp=0.03, ki=0.005, retard_time_s=3.0)
    at.retard()
    at.update(200.0, 1.5)  # the speed error is ignored while retarding
    assert at.cmd == pytest.approx(0.3)
    at.update(200.0, 2.0)
    assert at.cmd == 0.0
    at.resume(230.0)
    assert at.update(230.0, 0.0) == pytest.approx(0.0, abs=1e-12)


def test_speedbrake_auto_deploys_at_idle_overspeed_and_stows_at_vref():
    sb = Speedbrake("auto", 235.6, 0.0, margin_fps=5.0, delay_s=1.0)
    assert sb.update(245.0, 0.5, False) == 0.0  # not yet at idle long enough
    assert sb.update(245.0, 1.0, True) == 0.0  # never deploys in the flare
    assert sb.update(245.0, 1.0, False) == 1.0
    assert sb.update(238.0, 0.0, False) == 1.0  # hysteresis
    assert sb.update(235.0, 0.0, False) == 0.0
    assert sb.deployments == 1
    assert Speedbrake("on", 235.6, 0.0, margin_fps=5.0).update(200.0, 0.0, True) == 1.0
    assert Speedbrake("off", 235.6, 0.0, margin_fps=5.0).update(300.0, 9.0, False) == 0.0
