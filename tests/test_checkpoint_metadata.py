"""Committed DHP checkpoints match the committed aircraft file and configs (issue 3)."""

import json
import shutil
from pathlib import Path

import pytest

from aircraft.model import load_aircraft
from harness.controllers_optimal import build_dhp
from linear_model.dhp.checkpoint import sha256_file
from linear_model.validation import InputError

CKPTS = {"checkpoints/dhp_single_2p75": "configs/dhp_single_2p75.yaml",
         "checkpoints/dhp_multi_2to7": "configs/dhp_multi_2to7.yaml"}


@pytest.mark.parametrize("ckpt", sorted(CKPTS))
def test_metadata_matches_files(ckpt):
    if not Path(ckpt, "metadata.json").is_file():
        pytest.skip(f"{ckpt} not generated")
    meta = json.loads(Path(ckpt, "metadata.json").read_text())
    assert meta["aircraft_sha256"] == sha256_file(meta["aircraft_file"])
    assert meta["config_file"] == CKPTS[ckpt]
    assert meta["config_sha256"] == sha256_file(CKPTS[ckpt])
    for mode in ("glideslope", "flare"):
        assert meta["final_errors"][mode]["costate_error"] <= 0.02
        assert meta["final_errors"][mode]["gain_error"] <= 0.02


def test_mismatch_refused_unless_allowed(tmp_path):
    src = Path("aircraft/b737_approach.yaml")
    other = tmp_path / "edited.yaml"
    shutil.copy(src, other)
    other.write_text(other.read_text().replace("Mq: -0.6877948243", "Mq: -0.7"))
    ac = load_aircraft(other)
    params = {"checkpoint": "checkpoints/dhp_single_2p75"}
    with pytest.raises(InputError) as ei:
        build_dhp(params, aircraft=ac, scenario_file="s.yaml")
    assert ei.value.key == "controller.params.checkpoint"
    ctrl = build_dhp(dict(params, allow_model_mismatch=True), aircraft=ac, scenario_file="s.yaml")
    assert ctrl.period_s == 1.0
    assert isinstance(build_dhp(params, aircraft=load_aircraft(src), scenario_file="s.yaml")
                      .period_s, float)
