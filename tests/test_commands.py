"""Eq. 2.2 commands: glideslope geometry, tangent flare, latched switching, schedule anchor."""

import math

import pytest

from linear_model.commands import CommandGenerator, FlareLaw, GlideslopeChange

V = 235.6


def test_paper_geometry():
    """Paper eq. 2.2: 300 ft on 2.75 deg at x = -6245.6 ft; flare tangent; x_TD = 977 ft."""
    gen = CommandGenerator(2.75, V)
    assert gen.update(0, -6245.6, 300.0, V).h_cmd_ft == pytest.approx(300.0, abs=0.01)
    f = FlareLaw(50.0, -2.5, 2.75, V, x_f_ft=-50 / math.tan(math.radians(2.75)))
    assert f.x_f_ft == pytest.approx(-1040.9, abs=0.1)
    assert f.tau_ft == pytest.approx(1336.1, abs=0.1)
    assert f.x_td_ft == pytest.approx(976.6, abs=0.1)
    assert f.h_cmd(f.x_f_ft) == pytest.approx(50.0)
    assert f.dh_dx(f.x_f_ft) == pytest.approx(-math.tan(math.radians(2.75)), rel=1e-12)
    assert f.dh_dx(f.x_td_ft) * V == pytest.approx(-2.5, rel=1e-9)


def test_flare_engages_once_at_h_f_and_stays():
    gen = CommandGenerator(2.75, V, h_f_ft=50.0)
    assert gen.update(0, -1100, 50.5, V).mode == "glideslope"
    assert gen.update(1, -1040, 49.9, V).mode == "flare"
    assert gen.update(2, -1000, 55.0, V).mode == "flare"  # a gust lifting us does not unlatch
    assert [e[1] for e in gen.events] == ["flare"]


def test_glideslope_change_keeps_the_command_continuous():
    gen = CommandGenerator(2.75, V, schedule=(GlideslopeChange(150.0, 7.0),))
    x_s = -150 / math.tan(math.radians(2.75))
    before = gen.update(0, x_s - 1, 150.05, V)
    after = gen.update(1, x_s, 149.99, V)
    assert after.gamma_gs_deg == 7.0 and before.gamma_gs_deg == 2.75
    assert after.h_cmd_ft == pytest.approx(150.0, abs=0.05)
    later = gen.update(2, x_s + 100, 140.0, V)
    assert after.h_cmd_ft - later.h_cmd_ft == pytest.approx(100 * math.tan(math.radians(7.0)))
    assert later.hdot_cmd_fps == pytest.approx(-V * math.tan(math.radians(7.0)))


def test_flare_needs_a_sink_rate_above_touchdown_target():
    with pytest.raises(ValueError):
        FlareLaw(50.0, -2.5, 0.5, V)


def test_one_aircraft_in_floats_is_its_row_of_a_batch():
    """The float path of one aircraft (glideslope, schedule, flare engagement and the flare's
    exponential) gives the bits of that aircraft's row in a generator of three on arrays."""
    import numpy as np

    gammas, aims = (2.75, 3.0, 5.5), (0.0, -400.0, 250.0)
    kw = dict(v_fps=235.0, tau_x_ft=900.0, h_f_ft=None, hdot_td_fps=-1.5,
              schedule=(GlideslopeChange(h_ft=300.0, gamma_deg=3.5),))
    batch = CommandGenerator(gamma_deg=np.array(gammas), aim_x_ft=np.array(aims), **kw)
    ones = [CommandGenerator(gamma_deg=np.array([g]), aim_x_ft=np.array([a]), **kw)
            for g, a in zip(gammas, aims)]
    flares = 0
    for k in range(700):
        t = 0.05 * k
        x = -12000.0 + 11.75 * k + np.array([0.0, 37.0, -91.0])
        h = 600.0 - 0.9 * k + np.array([0.0, 4.0, -7.0]) + 1e-3 * np.sin(np.arange(3) + k)
        c = batch.update(t, x, h, np.full(3, 235.0))
        for i, one in enumerate(ones):
            got = one.update_one(t, float(x[i]), float(h[i]), 235.0)
            assert got == (float(c.h_cmd_ft[i]), float(c.hdot_cmd_fps[i]), str(c.mode[i]),
                           float(c.gamma_gs_deg[i]), float(c.tau_x_ft[i])), (k, i)
            flares += got[2] == "flare"
    assert [o.events[0] for o in ones] == batch.events
    assert flares > 200  # the flare's float path is what most of these periods compared
    # After a reset the float path holds nothing of the last flight's flare law.
    again, fresh = ones[0], CommandGenerator(gamma_deg=np.array([2.75]),
                                             aim_x_ft=np.array([0.0]), **kw)
    again.reset()
    for k in range(700):
        args = (0.05 * k, -11900.0 + 11.75 * k, 610.0 - 0.9 * k, 235.0)
        assert again.update_one(*args) == fresh.update_one(*args), k


def test_update_one_is_update_in_floats_and_refuses_a_batch():
    import numpy as np

    kw = dict(v_fps=235.0, schedule=(GlideslopeChange(h_ft=300.0, gamma_deg=3.5),))
    one = CommandGenerator(gamma_deg=np.array([2.75]), aim_x_ft=np.array([0.0]), **kw)
    ref = CommandGenerator(gamma_deg=np.array([2.75]), aim_x_ft=np.array([0.0]), **kw)
    for k in range(400):
        t, x, h = 0.05 * k, -12000.0 + 11.75 * k, 600.0 - 1.6 * k
        got = one.update_one(t, x, h, 235.0)
        c = ref.update(t, x, h, 235.0)
        assert got == (float(c.h_cmd_ft[0]), float(c.hdot_cmd_fps[0]), str(c.mode[0]),
                       float(c.gamma_gs_deg[0]), float(c.tau_x_ft[0])), k
    assert one.events == ref.events and any(e[1] == "flare" for e in one.events[0])
    two = CommandGenerator(gamma_deg=np.array([2.75, 3.0]), v_fps=235.0)
    with pytest.raises(ValueError, match="one aircraft"):
        two.update_one(0.0, -1000.0, 50.0, 235.0)
