"""Regression guard: in calm air, on the 2.75 deg glideslope from a glideslope trim with a small
initial perturbation (scenarios/calm_small_perturbation.yaml), the linear model and the JSBSim
737 agree closely on the glideslope segment.

Measured (JSBSim 1.3.3, PID, x view, glideslope segment, 443 samples):
RMS h 0.480 ft, max |h| 1.181 ft; RMS dtheta 0.089 deg, max |dtheta| 0.236 deg.
Bounds are those figures x 1.5."""

import pytest

from harness.verify.compare import compare_logs
from harness.outputs.log import load_log
from harness.pipeline import write_log
from harness.runner import run
from harness.scenario import load_scenario

pytestmark = pytest.mark.jsbsim

BOUNDS = {  # (signal, statistic): bound on the glideslope segment
    ("h_ft", "rms"): 1.5 * 0.480, ("h_ft", "max_abs"): 1.5 * 1.181,
    ("dtheta_deg", "rms"): 1.5 * 0.089, ("dtheta_deg", "max_abs"): 1.5 * 0.236,
}


def test_calm_small_perturbation_agreement(repo_root, tmp_path):
    sc = load_scenario(repo_root / "scenarios" / "calm_small_perturbation.yaml")
    lin, jsb = run(sc, "linear"), run(sc, "jsbsim")
    assert lin.summary["touchdown"] is not None and jsb.summary["touchdown"] is not None
    a, b = load_log(write_log(lin, tmp_path)), load_log(write_log(jsb, tmp_path))
    comp = compare_logs(a, b, use_scenario_tolerances=False)
    for (sig, stat), bound in BOUNDS.items():
        d = comp.diff(sig, "x", "glideslope")
        assert d is not None and d.n > 300, f"{sig}: glideslope segment missing or short"
        value = getattr(d, stat)
        assert value <= bound, f"{sig} {stat} on the glideslope {value:.3f} > {bound:.3f}"
