"""JSBSim plant: two runs with the same inputs give bit-identical states and extras."""

import math

import pytest

from aircraft import B737, load_aircraft
from harness.jsbsim.plant import build_jsbsim_plant
from harness.plants import InitialState

pytestmark = pytest.mark.jsbsim

AC = load_aircraft(B737)
IC = InitialState(0.243, 0.1, 0.01, -6245.0, 300.0)


def _run(options, n=100, dt=0.05):
    p = build_jsbsim_plant(AC, options, wind_fps=-5.0, scenario_file="test.yaml")
    s = p.reset(IC)
    out = []
    for k in range(n):
        t = k * dt
        de = -0.5 * s.dtheta_deg + 0.3 * s.q_dps
        ev = p.advance(de, 2.0 * math.sin(0.7 * t), 1.5 * math.cos(1.3 * t), dt)
        st = p.state
        out.append((st.t_s, st.dalpha_deg, st.q_dps, st.dtheta_deg, st.x_ft, st.h_ft,
                    st.hdot_fps, st.xdot_fps, st.de_deg) + p.extras())
        if ev is not None:
            break
    return out


def test_same_inputs_bit_identical():
    a, b = _run({}), _run({})
    assert len(a) == len(b) == 100
    assert a == b  # exact float equality, every column


def test_milspec_turbulence_is_seeded():
    opts = {"turbulence": "milspec", "turbulence_seed": 7, "milspec_w20_fps": 25.0}
    a, b = _run(opts, n=40), _run(opts, n=40)
    c = _run(dict(opts, turbulence_seed=8), n=40)
    assert a == b
    assert a != c
