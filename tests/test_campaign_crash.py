"""A run that raises inside the worker is a recorded result, never the end of the campaign."""

from _campaign_util import write_campaign
from harness.campaign.execute import CRASH_ENV, run_campaign
from harness.campaign.spec import load_campaign


def test_crashed_run_is_recorded_and_campaign_continues(tmp_path, monkeypatch):
    monkeypatch.setenv(CRASH_ENV, "000001-pid-linear")
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=3))
    res = run_campaign(camp, tmp_path / "o", workers=2, quiet=True)
    assert res["n_runs"] == 6
    g = res["groups"]["pid/linear"]
    assert g["outcomes"]["crashed"] == 1 and g["n"] == 3
    assert g["criteria"]["any"]["failures"] >= 1
    lines = (tmp_path / "o" / "summary.csv").read_text().splitlines()
    crashed = [ln for ln in lines if ln.startswith("000001-pid-linear")]
    assert crashed and "crashed" in crashed[0] and "injected crash" in crashed[0]
