"""`autoland rerun DIR RUN_ID` reproduces a run exactly: the CSV is byte-identical to a single
`autoland run` of the saved resolved scenario, and its summary equals the campaign record."""

import json

from _campaign_util import autoland, write_campaign
from harness.campaign.execute import run_campaign
from harness.campaign.records import Store
from harness.campaign.spec import load_campaign
from harness.cli import main


def test_rerun_is_byte_identical_to_autoland_run(tmp_path, capsys):
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=3))
    out = tmp_path / "camp"
    run_campaign(camp, out, workers=0, quiet=True)
    rid = "000002-pid_soft-linear"
    p = autoland("rerun", out, rid, "--json")
    assert p.returncode == 0, p.stderr
    res = json.loads(p.stdout)
    assert res["matches_record"] is True
    rec = Store(out).load(rid)
    assert res["summary"]["touchdown"] == rec["touchdown"]
    assert res["summary"]["outcome"] == rec["outcome"]
    single = tmp_path / "single"  # `autoland run` in this process: the rerun's was another
    assert main(["run", res["scenario"], "--plant", "linear", "--out", str(single),
                 "--no-fail", "--no-plots"]) == 0, capsys.readouterr().err
    a = (out / "rerun" / rid / f"{rid}_linear.csv").read_bytes()
    b = (single / f"{rid}_linear.csv").read_bytes()
    assert a == b and len(a) > 1000
    # the saved scenario carries the derived seed and the drawn dispersions
    sc = rec["scenario"]
    assert sc["gusts"]["seed"] == rec["gust_seed"]
    assert sc["gusts"]["w20_fps"] == rec["dispersions"]["w20_fps"]


def test_rerun_unknown_run_id_is_input_error(tmp_path, capsys):
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=1))
    run_campaign(camp, tmp_path / "camp", workers=0, quiet=True)
    assert main(["rerun", str(tmp_path / "camp"), "999999-pid-linear"]) == 2
    assert "no such run record" in capsys.readouterr().err
