"""Bad envelope input: one line naming the file and the key, exit 2, nothing written."""

import pytest

from _campaign_util import autoland
from _envelope_util import REPO, write_envelope
from harness.campaign.records import Store
from harness.cli import main

GS_TRIM = str(REPO / "aircraft" / "b737_glideslope_2p75.yaml")

CASES = {
    "unknown_top_key": ({"runs": 3}, "runs"),
    "unknown_axis_key": ({"axes": {"gamma": [2.75]}}, "axes.gamma"),
    "axis_unknown_scenario_key": ({"axes": {"flare.h_flare_ft": [40.0]}},
                                  "axes.flare.h_flare_ft"),
    "axis_unknown_jsbsim_option": ({"axes": {"jsbsim.autothrotle": [False]}},
                                   "axes.jsbsim.autothrotle"),
    "empty_axis": ({"axes": {"gamma_deg": [2.75], "w20_fps": []}}, "axes.w20_fps"),
    "no_axes": ({"axes": {}}, "axes"),
    "axis_value_out_of_range": ({"axes": {"gamma_deg": [2.75, 45.0]}}, "axes.gamma_deg"),
    "axis_also_dispersed": ({"axes": {"dh0_ft": [0.0]}}, "axes.dh0_ft"),
    "unknown_controller": ({"controllers": [{"name": "mpc", "type": "mpc"}]},
                           "controllers[0].type"),
    "only_value_not_on_axis": ({"controllers": [{"type": "pid",
                                                 "only": {"gamma_deg": [3.0]}}]},
                               "controllers[0].only.gamma_deg"),
    "only_unknown_axis": ({"controllers": [{"type": "pid", "only": {"tailwind_fps": [0]}}]},
                          "controllers[0].only.tailwind_fps"),
    "checkpoint_missing": ({"controllers": [{"type": "dhp", "params": {
        "checkpoint": "checkpoints/nope"}}]}, "controllers[0]: controller.params.checkpoint"),
    "one_plant": ({"plants": ["jsbsim"]}, "plants"),
    "bad_tolerance": ({"tolerances": {"hdot_td_fps": -1}}, "tolerances.hdot_td_fps"),
    "unknown_tolerance": ({"tolerances": {"sink": 0.5}}, "tolerances.sink"),
    "seeds_zero": ({"seeds": 0}, "seeds"),
    "map_not_an_axis": ({"maps": {"rows": "gamma_deg", "columns": "tailwind_fps"}},
                        "maps.columns"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_envelope(tmp_path, capsys, name):
    changes, key = CASES[name]
    f = write_envelope(tmp_path / "e.yaml", **changes)
    out = tmp_path / "out"
    assert main(["envelope", str(f), "--out", str(out)]) == 2
    cap = capsys.readouterr()
    lines = cap.err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in cap.err, cap.err
    assert lines[0].startswith(f"autoland: error: {f}: {key}: expected "), lines[0]
    assert cap.out == "" and not out.exists()


def test_bad_envelope_from_the_command_line(tmp_path):
    f = write_envelope(tmp_path / "e.yaml", axes={"gamma": [2.75]})
    p = autoland("envelope", f, "--out", tmp_path / "out")
    assert p.returncode == 2 and p.stdout == ""
    assert p.stderr.startswith(f"autoland: error: {f}: axes.gamma: expected ")
    assert len(p.stderr.strip().splitlines()) == 1 and not (tmp_path / "out").exists()


def test_checkpoint_of_another_model_is_refused(tmp_path, capsys):
    base = tmp_path / "base.yaml"
    base.write_text((REPO / "envelopes" / "base_fixed_tau.yaml").read_text()
                    .replace("aircraft: b737_approach", f"aircraft: {GS_TRIM}"))
    f = write_envelope(tmp_path / "e.yaml", base_scenario=str(base), controllers=[
        {"name": "dhp", "type": "dhp", "params": {"checkpoint": "dhp_multi_2to7"}}])
    assert main(["envelope", str(f), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    assert f"{f}: controllers[0]: controller.params.checkpoint: expected a checkpoint trained " \
           "on this aircraft file" in err
    assert not (tmp_path / "out").exists()


def test_bad_seeds_option(tmp_path, capsys):
    f = write_envelope(tmp_path / "e.yaml")
    assert main(["envelope", str(f), "--seeds", "0", "--out", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err.strip() == (
        "autoland: error: <command line>: --seeds: expected an integer >= 1 and <= 100000, "
        "found 0")
    assert not (tmp_path / "out").exists()


def test_resume_into_a_folder_of_another_envelope_is_refused(tmp_path, capsys):
    out = tmp_path / "out"
    small = dict(axes={"gamma_deg": [2.75], "w20_fps": [0.0]}, seeds=1,
                 outputs={"plots": False, "report": False})
    assert main(["envelope", str(write_envelope(tmp_path / "a.yaml", **small)), "--out",
                 str(out), "--workers", "0"]) == 0
    before = Store(out).records()
    capsys.readouterr()
    assert main(["envelope", str(write_envelope(tmp_path / "b.yaml", seed=12, **small)),
                 "--out", str(out), "--workers", "0"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1
    assert "campaign.json: hash: expected" in err
    assert Store(out).records() == before and len(before) == 2
