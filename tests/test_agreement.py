"""Agreement (does JSBSim do what the linear design predicts?) and regression (did this log
drift from the accepted one?) are separate questions with separate keys; the agreement
tolerances come from physics and users' needs, and the agreement can fail."""

import math
from pathlib import Path

import pytest
import yaml

from harness.cli import main
from harness.verify.compare.result import Agreement, Verdict
from schemas.checks import AGREEMENT_TOLERANCES, AGREEMENT_TOUCHDOWN_TOLERANCES
from schemas.envelope import DEFAULT_TOLERANCES

REPO = Path(__file__).resolve().parent.parent
BASE = "name: ag\ncontroller: {type: pid}\ngusts: {model: none}\n"


def test_defaults_are_the_physics_values_not_measured_ones():
    assert AGREEMENT_TOUCHDOWN_TOLERANCES == {"hdot_td_fps": 0.5, "x_td_ft": 200.0,
                                              "theta_td_deg": 1.0}
    # the height offset that moves the runway intercept of a 2.75 deg path by the x_TD
    # tolerance, rounded up
    assert AGREEMENT_TOLERANCES["rms_h_ft"] == math.ceil(
        200.0 * math.tan(math.radians(2.75)))
    assert AGREEMENT_TOLERANCES["rms_dtheta_deg"] == AGREEMENT_TOLERANCES["theta_td_deg"]
    assert DEFAULT_TOLERANCES == AGREEMENT_TOUCHDOWN_TOLERANCES  # one place for the fact


def test_no_scenario_carries_its_own_measured_tolerances():
    """Every committed scenario judges agreement by the defaults; none has the old compare:
    block (the measured difference x 1.2) or an agreement: block that narrows or widens them."""
    for f in sorted((REPO / "scenarios").glob("*.yaml")):
        raw = yaml.safe_load(f.read_text())
        assert "compare" not in raw, f.name
        assert not (raw.get("agreement") or {}).get("tolerances"), f.name
        checks = raw.get("checks") or {}
        assert checks.get("agreement") in (None, True), f.name


def test_the_agreement_line():
    v = [Verdict("x_td_ft", 979.3, 200.0, False, ""), Verdict("hdot_td_fps", 0.2, 0.5, True),
         Verdict("rms_h_ft_flare", 12.04, 10.0, False), Verdict("theta_td_deg", None, 1.0,
                                                                 False, "touchdown missing")]
    ag = Agreement(tuple(v))
    assert ag.holds is False
    assert ag.line == ("agreement: BREAKS (x_td 979 ft > 200 ft; rms_h flare 12.0 ft > 10 ft; "
                       "theta_td not available (touchdown missing))")
    assert Agreement(tuple(v[1:2])).line == "agreement: HOLDS (1 tolerances)"
    assert Agreement(()).holds is None


@pytest.mark.parametrize("argv_tail, key", [
    (["--tol", "x_td_ft=-1"], "--tol"),
])
def test_negative_agreement_tolerance_on_the_command_line(tmp_path, capsys, argv_tail, key):
    f = tmp_path / "ag.yaml"
    f.write_text(BASE)
    assert main(["run", str(f), "--out", str(tmp_path / "o"), "--no-plots"]) == 0
    log = str(tmp_path / "o" / "ag_linear.csv")
    capsys.readouterr()
    assert main(["compare", log, log] + argv_tail) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and key in err[0] and "Traceback" not in err[0]


def test_negative_agreement_tolerance_in_a_scenario(tmp_path, capsys):
    f = tmp_path / "ag.yaml"
    f.write_text(BASE + "agreement: {tolerances: {x_td_ft: -5}}\n")
    assert main(["run", str(f), "--out", str(tmp_path / "o")]) == 2
    out = capsys.readouterr()
    err = out.err.strip().splitlines()
    assert len(err) == 1 and "agreement.tolerances.x_td_ft" in err[0], out.err
    assert not (tmp_path / "o").exists()  # nothing half-written


def test_the_old_compare_block_is_refused_in_one_line(tmp_path, capsys):
    f = tmp_path / "ag.yaml"
    f.write_text(BASE + "compare: {tolerances: {x_td_ft: 38.39}}\n")
    assert main(["run", str(f), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "compare" in err[0] and "agreement:" in err[0]


@pytest.mark.jsbsim
def test_the_demo_flight_breaks_agreement(tmp_path):
    """The demo's scenario lands 979 ft apart on the two plants: the default x_TD tolerance
    (200 ft) says so, where the measured-x1.2 tolerance (1180 ft) passed it."""
    from harness.pipeline import run_scenario
    from harness.scenario import load_scenario

    sc = load_scenario(REPO / "scenarios" / "paper_fig8_dhp_gs_change.yaml")
    sc = sc.with_overrides(outputs={**sc.resolved["outputs"], "plots": False})
    rs = run_scenario(sc, ["linear", "jsbsim"], tmp_path, report=False)
    ag = rs.comparison.agreement
    assert ag.holds is False
    assert "x_td 979 ft > 200 ft" in ag.line and ag.line.startswith("agreement: BREAKS (")
    assert rs.comparison.to_dict()["agreement"]["holds"] is False
