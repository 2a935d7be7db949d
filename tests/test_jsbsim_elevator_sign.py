"""JSBSim plant: positive de_deg (TE down) pitches the nose down, as the linear model's MdE.

The sign convention is stated in linear_model/signals.py; the aircraft file's MdE < 0 says
the same thing for the linear plant. Both plants must agree in sign and roughly in size.
"""

import pytest

from aircraft import B737, load_aircraft
from harness.jsbsim.plant import build_jsbsim_plant
from harness.linear_plant import LinearPlant
from harness.plants import InitialState

pytestmark = pytest.mark.jsbsim

AC = load_aircraft(B737)
IC = InitialState(0.0, 0.0, 0.0, -6245.0, 300.0)


def _cols(p):
    return dict(zip(p.extra_columns, p.extras()))


@pytest.mark.parametrize("de_deg", [2.0, -2.0])
def test_elevator_sign_matches_linear_model(de_deg):
    assert AC.derivatives["MdE"] < 0  # the linear model: TE down -> nose-down moment
    p = build_jsbsim_plant(AC, {}, wind_fps=0.0, scenario_file="test.yaml")
    lin = LinearPlant(AC, dt_s=1.0 / 120.0)
    p.reset(IC)
    lin.reset(IC)
    trim_surface = _cols(p)["elevator_pos_deg"]
    assert p.advance(de_deg, 0.0, 0.0, 0.2) is None
    lin.advance(de_deg, 0.0, 0.0, 0.2)
    q_j, q_l = p.state.q_dps, lin.state.q_dps
    # Sign: positive de -> negative (nose-down) pitch rate on both plants.
    assert q_j * de_deg < 0 and q_l * de_deg < 0
    # Size: within 25 % (JSBSim has the 60 deg/s rate limit, the linear plant has none).
    assert q_j == pytest.approx(q_l, rel=0.25)
    # The surface moved by de from the trimmed deflection, TE down positive.
    c = _cols(p)
    assert c["elevator_pos_deg"] - trim_surface == pytest.approx(de_deg, abs=1e-9)
    assert p.state.de_deg == de_deg
    assert c["elevator_sat"] == 0.0


def test_elevator_limits_and_rate_limit_are_applied_and_flagged():
    p = build_jsbsim_plant(AC, {}, wind_fps=0.0, scenario_file="test.yaml")
    p.reset(IC)
    trim_surface = _cols(p)["elevator_pos_deg"]
    p.advance(-40.0, 0.0, 0.0, 0.1)  # far beyond the TE-up stop, faster than the rate limit
    c = _cols(p)
    assert c["elevator_sat"] == 1.0 and c["elevator_rate_sat"] == 1.0
    # 0.1 s at 60 deg/s = 6 deg of travel.
    assert c["elevator_pos_deg"] - trim_surface == pytest.approx(-6.0, abs=1e-6)
    p.advance(-40.0, 0.0, 0.0, 1.0)
    c = _cols(p)
    assert c["elevator_pos_deg"] == pytest.approx(AC.elevator.min_deg, abs=1e-6)
    assert p.state.de_deg == pytest.approx(AC.elevator.min_deg - trim_surface, abs=1e-6)
