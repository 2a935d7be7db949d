"""Issue 11: the same scenario and seed give a bit-identical dhp_adaptive log, on both plants."""

import pytest

from harness.outputs.log import csv_text
from harness.runner import run
from harness.scenario import load_scenario


@pytest.mark.parametrize("plant", ["linear", "jsbsim"])
@pytest.mark.parametrize("scenario", ["adaptive_fig5_gust", "adaptive_best_gust",
                                      "adaptive_fig5_speed", "adaptive_margin_gust"],
                         ids=["paper_1s", "incremental_dhp_best", "paper_1s_speed_input",
                              "margin_ground_speed_input"])
def test_adaptive_rerun_bit_identical(repo_root, plant, scenario):
    sc = load_scenario(repo_root / f"scenarios/{scenario}.yaml")
    a, b = run(sc, plant), run(sc, plant)
    assert a.summary["adapt_updates"] > 10
    assert "adapt_k_e_deg_per_ft" in a.columns
    assert csv_text(a.columns, a.rows) == csv_text(b.columns, b.rows)
    other = run(sc.with_overrides(gusts={**sc.resolved["gusts"], "seed": 7}), plant)
    assert csv_text(a.columns, a.rows) != csv_text(other.columns, other.rows)
