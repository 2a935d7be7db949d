"""A reduced envelope (2 x 2 cells, 2 seeds, both plants) through the CLI: every number in
envelope.json, the maps and the report, common random numbers across plants and cells, and
the per-cell verdicts printed with --json."""

import json

from _campaign_util import autoland
from _envelope_util import write_envelope
from harness.campaign.records import Store
from harness.cli import main


def test_reduced_envelope_cli(tmp_path):
    f = write_envelope(tmp_path / "e.yaml")
    out = tmp_path / "out"
    p = autoland("envelope", f, "--out", out, "--workers", "2", "--json", "--quiet")
    assert p.returncode == 0, p.stderr
    res = json.loads(p.stdout)
    assert res == json.loads((out / "envelope.json").read_text()) | {
        "files": res["files"]}
    assert res["n_runs"] == 16 and len(Store(out).records()) == 16
    assert [c["axes"] for c in res["cells"]] == [
        {"gamma_deg": 2.75, "w20_fps": 0.0}, {"gamma_deg": 2.75, "w20_fps": 25.0},
        {"gamma_deg": 5.0, "w20_fps": 0.0}, {"gamma_deg": 5.0, "w20_fps": 25.0}]
    for cell in res["cells"]:
        cs = cell["controllers"]["pid"]
        assert cs["verdict"] in ("holds", "breaks")
        assert (cs["cause"] is None) == (cs["verdict"] == "holds")
        for plant in ("linear", "jsbsim"):
            st = cs["plants"][plant]
            lo, hi = st["landing_cp95"]
            assert st["n"] == 2 and 0 <= lo <= st["landing_fraction"] <= hi <= 1
            assert set(st["criteria_failures"]) == {"x_td_ft", "xdot_td_fps", "hdot_td_fps",
                                                    "theta_td_deg"}
        for m in ("x_td_ft", "xdot_td_fps", "hdot_td_fps", "theta_td_deg", "t_td_s"):
            d = cs["paired_jsbsim_minus_linear"][m]
            assert d["n"] == cs["n_pairs"]
            if d["n"] >= 2:
                assert d["lo"] <= d["mean"] <= d["hi"]
    assert {(w["controller"], w["plant"], w["axes"]["gamma_deg"]) for w in
            res["wind_tolerance"]} == {("pid", p, g) for p in ("linear", "jsbsim")
                                       for g in (2.75, 5.0)}
    for k in ("landing_linear_png", "landing_jsbsim_png", "verdict_png", "report_html"):
        assert (out / res["files"][k].split("/")[-1]).stat().st_size > 1000
    assert "Verdicts" in (out / "report.html").read_text()


def test_common_random_numbers_across_plants_and_cells(tmp_path):
    # the records only: no maps (drawn and checked above); in this process, on no workers
    f = write_envelope(tmp_path / "e.yaml", outputs={"plots": False, "report": False})
    out = tmp_path / "out"
    assert main(["envelope", str(f), "--out", str(out), "--workers", "0", "--quiet"]) == 0
    recs = Store(out).records()
    by_index = {}
    for r in recs:
        by_index.setdefault(r["index"], set()).add((r["gust_seed"], r["scenario"]["gusts"]["seed"],
                                                    r["dispersions"]["dh0_ft"],
                                                    r["scenario"]["initial"]["h_ft"]))
        assert r["run_id"].startswith(f"c{r['cell']:03d}-{r['index']:06d}-pid-")
        assert r["scenario"]["glideslope"]["gamma_deg"] == r["axes"]["gamma_deg"]
        assert r["scenario"]["gusts"]["w20_fps"] == r["axes"]["w20_fps"]
    # one gust seed and one draw per index, whatever the plant and the cell
    assert all(len(v) == 1 for v in by_index.values()) and len(by_index) == 2
    # the JSBSim records carry the plant's diagnostics the causes are read from
    assert all(r["nonlinear_findings"] for r in recs if r["plant"] == "jsbsim")
