"""Overlay labels tell the logs apart (two controllers on one plant were 'jsbsim', 'jsbsim#2')."""

from harness.outputs.log import RunLog
from harness.verify.compare.overlay import labelled_logs, log_labels


def _log(plant, ctype, checkpoint=None):
    params = {"checkpoint": checkpoint} if checkpoint else {}
    meta = {"plant": plant, "scenario": {"controller": {"type": ctype, "params": params}}}
    return RunLog(path=f"{plant}.csv", columns=(), data={}, meta=meta)


def test_plants_differ_plant_labels():
    assert log_labels([_log("linear", "pid"), _log("jsbsim", "pid")]) == ["linear", "jsbsim"]


def test_one_plant_two_controllers_named_by_controller():
    logs = [_log("jsbsim", "dhp", "dhp_best"), _log("jsbsim", "dhp_adaptive", "dhp_best")]
    assert log_labels(logs) == ["jsbsim dhp dhp_best", "jsbsim dhp_adaptive dhp_best"]
    arrays, _ = labelled_logs(logs)
    assert list(arrays) == ["jsbsim dhp dhp_best", "jsbsim dhp_adaptive dhp_best"]


def test_identical_logs_still_distinct():
    assert log_labels([_log("jsbsim", "pid"), _log("jsbsim", "pid")]) == \
        ["jsbsim pid", "jsbsim pid #2"]


def test_report_heads_name_the_controllers():
    from harness.outputs.report import render_report

    logs = [_log("jsbsim", "dhp", "dhp_best"), _log("jsbsim", "dhp_adaptive", "dhp_best")]
    html = render_report(logs, title="t", with_figures=False)
    assert "<h3>jsbsim dhp dhp_best</h3>" in html
    assert "<h3>jsbsim dhp_adaptive dhp_best</h3>" in html
