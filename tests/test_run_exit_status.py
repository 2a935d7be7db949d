"""``autoland run`` exit status: 0 all pass, 1 any criterion/check/tolerance fails
(the summary names it), 2 bad input; ``--no-fail`` keeps 0; the demo reports, exit 0."""

import json

from harness.cli import main

# No figures: what is asserted is the exit status and the summary, and drawing the figures
# is most of a linear run's time (they are checked in test_run_outputs.py, test_report.py
# and by the demo below, which draws its own).
BASE = """\
name: ex
controller: {type: pid}
gusts: {model: none}
outputs: {plots: false}
"""


def _write(tmp_path, extra=""):
    f = tmp_path / "ex.yaml"
    f.write_text(BASE + extra)
    return str(f)


def test_all_pass_exits_0(tmp_path, capsys):
    f = _write(tmp_path, "checks: {plants: [linear], limits: {x_td_ft: [600, 800]}}\n")
    assert main(["run", f, "--out", str(tmp_path / "o")]) == 0
    assert "verdict: PASS" in capsys.readouterr().out


def test_failing_criterion_exits_1_and_names_it(tmp_path, capsys):
    f = _write(tmp_path, "criteria: {hdot_td_fps: [-1.0, 0.0]}\n")
    assert main(["run", f, "--out", str(tmp_path / "o")]) == 1
    out = capsys.readouterr().out
    assert "verdict: FAIL (1)" in out and "linear::criteria: criterion hdot_td_fps" in out
    assert (tmp_path / "o" / "ex_linear.csv").is_file()  # the outputs are still written
    assert main(["run", f, "--out", str(tmp_path / "o2"), "--no-fail"]) == 0
    assert "--no-fail: exit status 0" in capsys.readouterr().out


def test_failing_check_limit_exits_1(tmp_path, capsys):
    f = _write(tmp_path, "checks: {plants: [linear], limits: {x_td_ft: [0, 100]}}\n")
    assert main(["run", f, "--out", str(tmp_path / "o"), "--json"]) == 1
    v = json.loads(capsys.readouterr().out)["verdict"]
    assert v["passed"] is False
    assert [x["item"] for x in v["failures"]] == ["linear::x_td_ft"]
    assert "limit in [0, 100]" in v["failures"][0]["message"]


def test_breaking_agreement_exits_1_and_says_why(tmp_path, capsys):
    f = _write(tmp_path, "agreement: {tolerances: {x_td_ft: 1.0, rms_h_ft: 100.0, "
               "hdot_td_fps: 5.0}}\n")
    assert main(["run", f, "--plant", "both", "--out", str(tmp_path / "o")]) == 1
    out = capsys.readouterr().out
    assert "agreement::x_td_ft" in out and "agreement::rms_h_ft" not in out
    assert "agreement: BREAKS (x_td " in out and " ft > 1 ft)" in out


def test_failing_golden_exits_1(tmp_path, capsys):
    f = _write(tmp_path, "golden: {linear: {file: g.csv, pins: {x_td_ft: 0.5}}}\n")
    assert main(["run", f, "--update-golden"]) == 0
    assert main(["run", f, "--out", str(tmp_path / "o")]) == 0
    # k_h 10 % up: the golden touchdown point catches it
    (tmp_path / "ex.yaml").write_text(
        BASE.replace("{type: pid}", "{type: pid, params: {k_h: 0.33}}")
        + "golden: {linear: {file: g.csv, pins: {x_td_ft: 0.5}}}\n")
    capsys.readouterr()
    assert main(["run", f, "--out", str(tmp_path / "o2")]) == 1
    assert ("linear::golden: regression: drifted from the golden log: touchdown x_td_ft"
            in capsys.readouterr().out)


def test_bad_input_exits_2(tmp_path, capsys):
    f = _write(tmp_path, "checks: {limits: {no_such_metric: 1}}\n")
    assert main(["run", f, "--out", str(tmp_path / "o")]) == 2
    assert "checks.limits.no_such_metric" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_demo_reports_but_exits_0(tmp_path, capsys):
    """The demo's JSBSim Fig. 8 lands out of the window: it says so, and still exits 0."""
    assert main(["demo", "--out", str(tmp_path / "demo")]) == 0
    out = capsys.readouterr().out
    assert "verdict: FAIL" in out and "jsbsim::criteria" in out
    assert "--no-fail: exit status 0" in out
    # one line says the miss is the documented finding, and the design that survives is
    # flown beside it on both plants, in the summary and in the report
    lines = out.splitlines()
    finding = [ln for ln in lines if ln.startswith("expected finding: ")]
    assert len(finding) == 1 and "dhp_best" in finding[0], out
    assert lines.index(finding[0]) < next(k for k, ln in enumerate(lines)
                                          if ln.startswith("verdict: "))
    side = out.split("side by side", 1)[1]
    assert "dhp_best_calm: 2.75 deg, calm air" in side
    assert side.count("(in the window)") >= 3 and "OUTSIDE the window" in side
    report = (tmp_path / "demo" / "report.html").read_text()
    assert "<h2>Beside: dhp_best_calm</h2>" in report and "expected finding" in report
    assert (tmp_path / "demo" / "dhp_best_calm" / "report.html").is_file()
    assert 'href="dhp_best_calm/report.html"' in report
