"""`autoland run --json`: CSV with unit-named columns, sidecar, PNGs, criteria verdicts."""

import json

from harness.cli import main
from harness.outputs.log import CORE_COLUMNS, load_log


def test_fig4_run_writes_everything(tmp_path, capsys, repo_root):
    out = tmp_path / "run"
    assert main(["run", str(repo_root / "scenarios/paper_fig4_pid_gust.yaml"), "--out", str(out),
                 "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    lin = payload["plants"]["linear"]
    for name in ("x_td_ft", "xdot_td_fps", "hdot_td_fps", "theta_td_deg"):
        c = lin["criteria"][name]
        assert set(c) == {"value", "lo", "hi", "pass"}
        assert isinstance(c["pass"], bool)
    for f in ("paper_fig4_pid_gust_linear.csv", "paper_fig4_pid_gust_linear.json",
              "paper_fig4_pid_gust_linear_h_x.png", "paper_fig4_pid_gust_linear_elevator.png"):
        assert (out / f).stat().st_size > 0, f
    log = load_log(out / "paper_fig4_pid_gust_linear.csv")
    assert set(CORE_COLUMNS) <= set(log.columns)
    assert log.meta["scenario"]["gusts"]["seed"] == 1
    assert log.meta["scenario_hash"] == payload["scenario_hash"]
    assert log.meta["trim"]["alpha_deg"] > 0
    assert log.h_ft[0] == 300.0 and abs(log.h_ft[-1]) < 1e-9
    assert {"glideslope", "flare"} == set(log["mode"])
