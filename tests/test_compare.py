"""autoland compare: alignment on x and t, RMS / max differences, touchdown and event deltas."""

from pathlib import Path

import pytest

from harness.verify.compare import compare_logs, flight_hash
from harness.outputs.log import RunLog, load_log
from harness.pipeline import write_log
from harness.runner import run
from harness.scenario import load_scenario

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def logs(tmp_path_factory):
    out = tmp_path_factory.mktemp("cmp")
    calm = load_scenario(REPO / "scenarios" / "pid_calm.yaml")
    gusty = calm.with_overrides(gusts={"model": "dryden2", "seed": 3, "w20_fps": 25.0})
    a = load_log(write_log(run(calm, "linear"), out / "a"))
    a2 = load_log(write_log(run(calm, "linear"), out / "a2"))
    b = load_log(write_log(run(gusty, "linear"), out / "b"))
    return a, a2, b


def test_identical_logs_zero_difference(logs):
    a, a2, _ = logs
    c = compare_logs(a, a2)
    assert c.same_scenario
    for d in c.signals:
        assert d.rms == 0.0 and d.max_abs == 0.0, d
    assert all(r["delta"] == 0.0 for r in c.touchdown.values())
    assert c.events and all(e["delta_t_s"] == 0.0 for e in c.events)


def test_different_runs_nonzero_and_deltas(logs):
    a, _, b = logs
    c = compare_logs(a, b, allow_different=True, tolerances={"rms_h_ft": 1e-6, "x_td_ft": 1e6})
    assert not c.same_scenario
    h = c.diff("h_ft", "x")
    assert h.rms > 0.1 and h.max_abs >= h.rms
    assert c.x_range_ft[0] <= h.at_x_ft <= c.x_range_ft[1]
    td_a, td_b = a.meta["summary"]["touchdown"], b.meta["summary"]["touchdown"]
    assert c.touchdown["x_td_ft"]["delta"] == pytest.approx(td_b["x_td_ft"] - td_a["x_td_ft"])
    flare = [e for e in c.events if e["event"] == "flare"][0]
    assert flare["a_t_s"] == a.meta["summary"]["events"][0]["t_s"]
    v = {x.name: x for x in c.verdicts}
    assert not v["rms_h_ft"].passed and v["x_td_ft"].passed and not c.passed
    d = c.to_dict()
    assert d["signals"]["h_ft"]["x"]["rms"] == h.rms and d["verdicts"]["rms_h_ft"]["pass"] is False


def test_x_alignment_ignores_time_shift(logs):
    """B flies A's path 2 s later: zero difference at equal x, nonzero at equal t."""
    a, _, _ = logs
    data = {k: (v.copy() if k != "mode" else v) for k, v in a.data.items()}
    data["t_s"] = data["t_s"] + 2.0
    b = RunLog("shifted.csv", a.columns, data, a.meta)
    c = compare_logs(a, b)
    assert c.diff("h_ft", "x").max_abs < 1e-9
    assert c.diff("t_s", "x").rms == pytest.approx(2.0)
    assert c.diff("h_ft", "t").rms > 1.0


def test_flight_hash_ignores_plant_and_metadata(logs):
    a, _, _ = logs
    sc = dict(a.meta["scenario"])
    other = dict(sc, plant="jsbsim", description="x", checks={"slow": True})
    assert flight_hash(sc) == flight_hash(other)
    assert flight_hash(sc) != flight_hash(dict(sc, gusts={"model": "dryden2"}))
