"""JSBSim plant: touchdown comes from the main gear; a dive ends as a failure, not an exception.

A small pitch-attitude/altitude controller written here (no project controller) flies the
paper's IC down the 2.75 deg glideslope and the eq. 2.2 flare to gear contact.
"""

import math

import pytest

from aircraft import B737, load_aircraft
from harness.jsbsim.plant import build_jsbsim_plant
from harness.plants import InitialState
from linear_model.commands import CommandGenerator

pytestmark = pytest.mark.jsbsim

AC = load_aircraft(B737)
V = AC.condition.vt_fps
DT = 0.05


def _plant(**options):
    return build_jsbsim_plant(AC, options, wind_fps=0.0, scenario_file="test.yaml")


def _cols(p):
    return dict(zip(p.extra_columns, p.extras()))


def _fly_to_contact(p, t_max=60.0):
    """Glideslope + flare with theta_cmd from h and hdot errors, de from theta and q."""
    s = p.reset(InitialState(0.243, 0.1, 0.01, -6245.0, 300.0))
    cmd = CommandGenerator(gamma_deg=2.75, v_fps=V)
    mode = None
    while s.t_s < t_max:
        c = cmd.update(s.t_s, s.x_ft, s.h_ft, s.xdot_fps)
        if c.mode != mode:
            mode = c.mode
            p.set_mode(mode)
        theta_cmd = (math.degrees(c.hdot_cmd_fps / V) + 0.15 * (c.h_cmd_ft - s.h_ft)
                     + 0.6 * (c.hdot_cmd_fps - s.hdot_fps))
        de = 3.0 * (s.dtheta_deg - theta_cmd) + 2.0 * s.q_dps
        ev = p.advance(de, 0.0, 0.0, DT)
        if ev is not None:
            return ev, de
    raise AssertionError("no touchdown within t_max")


def test_touchdown_is_main_gear_contact_and_rollout_continues():
    p = _plant(rollout_s=2.0, retard_time_s=3.0)  # a short ramp: idle before contact
    ev, de = _fly_to_contact(p)
    assert ev.kind == "touchdown", ev
    c, s, td = ev.contact, p.state, p.touchdown_details()
    cols = _cols(p)
    # The event is at the JSBSim step of first main-gear contact, not at an h_ft crossing.
    assert cols["wow_main"] == 1.0 and cols["wow_nose"] == 0.0
    assert cols["main_gear_agl_ft"] == pytest.approx(0.0, abs=0.05)
    assert td["touched_down"] and td["t_first_contact_s"] == c.t_s == s.t_s
    assert 0.0 < td["h_ft_at_contact"] < 1.5  # struts uncompressed: CG above on-gear height
    assert c.x_ft == s.x_ft and c.hdot_fps == s.hdot_fps and c.dtheta_deg == s.dtheta_deg
    assert c.theta_deg == pytest.approx(cols["theta_deg"], abs=1e-9)
    assert c.airspeed_fps == pytest.approx(cols["airspeed_fps"], abs=1e-9)
    assert -10.0 < c.hdot_fps < 0.0 and 180.0 < c.xdot_fps < 260.0
    assert -1000.0 < c.x_ft < 2000.0
    assert cols["throttle_norm"] == 0.0  # retarded in the flare
    # Rollout: the runner keeps calling advance; no further event, rollout time reported.
    for _ in range(int(2.0 / DT)):
        assert p.advance(de, 0.0, 0.0, DT) is None
    td = p.touchdown_details()
    assert td["rollout_time_flown_s"] == pytest.approx(2.0, abs=DT)
    assert p.rollout_complete()
    assert td["max_gear_force_lbs"] > 10000.0  # the gear carries the aircraft
    assert isinstance(td["bounced"], bool) and td["nose_gear_first"] is False
    assert _cols(p)["rollout_time_s"] == pytest.approx(2.0, abs=DT)


def test_forced_dive_is_a_failure_with_a_reason():
    p = _plant()
    p.reset(InitialState(0.0, 0.0, 0.0, -6245.0, 300.0))
    ev = None
    for _ in range(600):
        ev = p.advance(15.0, 0.0, 0.0, DT)  # full nose down
        if ev is not None:
            break
    assert ev is not None and ev.kind == "failure"
    assert "pitch" in ev.reason or "nose gear" in ev.reason
    assert p.advance(0.0, 0.0, 0.0, DT) is ev  # the failure sticks; nothing raised
    assert p.touchdown_details()["failure"] == ev.reason


def test_nose_gear_first_is_a_failure():
    p = _plant()
    p.reset(InitialState(0.0, -2.0, -6.0, -500.0, 12.0))  # low, nose down, pitching down
    ev = None
    for _ in range(100):
        ev = p.advance(8.0, 0.0, 0.0, DT)
        if ev is not None:
            break
    assert ev is not None and ev.kind == "failure"
    assert "nose gear first" in ev.reason
    assert p.touchdown_details()["nose_gear_first"] is True


def test_non_finite_command_is_a_failure():
    p = _plant()
    p.reset(InitialState(0.0, 0.0, 0.0, -6245.0, 300.0))
    ev = p.advance(float("nan"), 0.0, 0.0, DT)
    assert ev is not None and ev.kind == "failure" and "not finite" in ev.reason
