"""Paper Fig. 4 reproduction: PID, 2.75 deg, gusts; flare near 22 s, lands in the window."""

from harness.runner import run
from harness.scenario import load_scenario


def test_fig4_pid_gust_lands_in_the_window(repo_root):
    res = run(load_scenario(repo_root / "scenarios/paper_fig4_pid_gust.yaml"), "linear")
    s = res.summary
    assert s["outcome"] == "landed", s
    flare = [e for e in s["events"] if e["event"] == "flare"]
    assert len(flare) == 1 and 20.0 <= flare[0]["t_s"] <= 24.0


def test_calm_pid_lands_in_the_window(repo_root):
    s = run(load_scenario(repo_root / "scenarios/pid_calm.yaml"), "linear").summary
    assert s["outcome"] == "landed", s
