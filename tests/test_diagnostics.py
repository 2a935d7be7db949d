"""harness.verify.diagnostics.nonlinear_findings on synthetic logs with known answers, and on the
linear plant (no nonlinear columns: empty)."""

from types import SimpleNamespace

import pytest

from harness.verify.diagnostics import nonlinear_findings
from harness.outputs.log import CORE_COLUMNS

EXTRA = ("airspeed_fps", "throttle_norm", "thrust_lbs", "speedbrake_norm", "elevator_pos_deg",
         "elevator_sat", "elevator_rate_sat", "wow_main")
V_REF = 235.6
DT = 0.05


def _result(n=400, t_td=19.0, *, steep=True, extra=EXTRA):
    """20 s log at 0.05 s: glideslope to t = 15 s, flare after, main gear contact at t_td.

    steep: from t = 5 s the throttle is at idle, the airspeed ramps up 1 ft/s per s to
    +10 ft/s at t = 15 s; the speedbrake deploys at t = 8 s; the elevator sits at its
    -17.19 deg limit for t in [10, 12) s and is rate limited for t in [10, 11) s.
    Not steep: everything at its trim value."""
    cols = CORE_COLUMNS + extra
    rows = []
    for k in range(n):
        t = k * DT
        mode = "glideslope" if t < 15.0 - 1e-9 else "flare"
        v = V_REF + (min(max(t - 5.0, 0.0), 10.0) if steep else 0.0)
        thr = (0.0 if t >= 5.0 - 1e-9 else 0.3) if steep else 0.47
        sb = 1.0 if steep and t >= 8.0 - 1e-9 else 0.0
        sat = 1.0 if steep and 10.0 - 1e-9 <= t < 12.0 - 1e-9 else 0.0
        rsat = 1.0 if steep and 10.0 - 1e-9 <= t < 11.0 - 1e-9 else 0.0
        epos = -17.19 if sat else -7.0
        core = {"t_s": t, "x_ft": -6000 + 235 * t, "h_ft": 300 - 15 * t, "hdot_fps": -11.0,
                    "xdot_fps": 235.0, "dalpha_deg": 0.0, "q_dps": 0.0, "dtheta_deg": 0.0, "de_cmd_deg": 0.0,
                    "de_deg": 0.0, "h_cmd_ft": 0.0, "hdot_cmd_fps": 0.0, "mode": mode, "gamma_gs_deg": 2.75,
                    "ug_fps": 0.0, "wg_fps": 0.0}
        ex = {"airspeed_fps": v, "throttle_norm": thr, "thrust_lbs": 1000.0 + t, "speedbrake_norm": sb,
                  "elevator_pos_deg": epos, "elevator_sat": sat, "elevator_rate_sat": rsat,
                  "wow_main": float(t >= t_td - 1e-9)}
        rows.append(tuple(core[c] if c in core else ex[c] for c in cols))
    scen = SimpleNamespace(resolved={"sim": {"controller_period_s": DT}},
                           aircraft=SimpleNamespace(condition=SimpleNamespace(vt_fps=V_REF)))
    summary = {"touchdown_details": {"t_first_contact_s": t_td}, "touchdown": {"t_td_s": t_td}}
    return SimpleNamespace(columns=cols, rows=rows, summary=summary,
                           plant_info={"trim": {"vt_fps": V_REF}}, scenario=scen)


def test_steep_synthetic_findings():
    f = nonlinear_findings(_result())
    # airborne rows: t < 19 s -> 380 rows
    assert f["airborne_time_s"] == pytest.approx(19.0)
    assert f["airspeed_max_excess_fps"] == pytest.approx(10.0)
    assert f["airspeed_min_fps"] == pytest.approx(V_REF)
    assert f["airspeed_max_fps"] == pytest.approx(V_REF + 10.0)
    assert f["throttle_idle_time_s"] == pytest.approx(14.0)  # 5 .. 19 s
    assert f["throttle_idle_fraction"] == pytest.approx(14.0 / 19.0)
    assert f["throttle_idle_time_glideslope_s"] == pytest.approx(10.0)  # 5 .. 15 s
    assert f["speedbrake_deployed"] is True
    assert f["t_speedbrake_first_deployed_s"] == pytest.approx(8.0)
    assert f["speedbrake_out_at_flare"] is True
    assert f["elevator_sat_fraction"] == pytest.approx(40 / 380)
    assert f["elevator_rate_sat_fraction"] == pytest.approx(20 / 380)
    assert f["elevator_pos_max_abs_deg"] == pytest.approx(17.19)
    assert f["thrust_td_lbs"] == pytest.approx(1019.0)
    assert f["airspeed_td_fps"] == pytest.approx(V_REF + 10.0)
    text = " ".join(f["notes"])
    assert "10.0 ft/s above reference" in text and "idle" in text
    assert "speedbrake deployed at t = 8.0 s" in text
    assert "surface limit" in text and "rate-limited" in text


def test_benign_synthetic_has_no_findings():
    f = nonlinear_findings(_result(steep=False))
    assert f["airspeed_max_excess_fps"] == pytest.approx(0.0)
    assert f["throttle_idle_time_s"] == 0.0
    assert f["speedbrake_deployed"] is False
    assert f["t_speedbrake_first_deployed_s"] is None
    assert f["elevator_sat_fraction"] == 0.0
    assert len(f["notes"]) == 1 and f["notes"][0].startswith("no speed")


def test_missing_columns_give_none_and_linear_gives_empty():
    f = nonlinear_findings(_result(extra=("airspeed_fps",)))
    assert f["airspeed_max_excess_fps"] == pytest.approx(10.0)
    assert f["throttle_idle_time_s"] is None and f["speedbrake_deployed"] is None
    assert f["elevator_sat_fraction"] is None and f["thrust_td_lbs"] is None
    assert nonlinear_findings(_result(extra=())) == {}


def test_linear_plant_run_gives_empty(repo_root):
    from harness.runner import run
    from harness.scenario import load_scenario

    sc = load_scenario(repo_root / "scenarios" / "calm_small_perturbation.yaml")
    assert nonlinear_findings(run(sc, "linear")) == {}
