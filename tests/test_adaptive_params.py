"""Dhp_adaptive params are validated strictly (one-line InputError, exit code 2)."""

import json
import shutil

import pytest

from harness.cli import main
from harness.runner import run
from harness.scenario import parse_scenario
from linear_model.validation import InputError

CK = "dhp_single_2p75"


def _fly(repo_root, **params):
    raw = {"name": "p", "controller": {"type": "dhp_adaptive", "params": params},
           "outputs": {"plots": False}, "sim": {"t_max_s": 1.0}}
    return run(parse_scenario(raw, file="s.yaml", base_dir=repo_root / "scenarios"), "linear")


@pytest.mark.parametrize("params, key, found", [
    ({"checkpoint": CK, "forgeting": 0.9}, "controller.params.forgeting", "unknown key"),
    ({}, "controller.params.checkpoint", "missing key"),
    ({"checkpoint": CK, "forgetting": 1.5}, "controller.params.forgetting", 1.5),
    ({"checkpoint": CK, "forgetting": True}, "controller.params.forgetting", True),
    ({"checkpoint": CK, "lr_action": -0.1}, "controller.params.lr_action", -0.1),
    ({"checkpoint": CK, "model_bound": 0.0}, "controller.params.model_bound", 0.0),
    ({"checkpoint": CK, "rls_p0": float("nan")}, "controller.params.rls_p0", None),
    ({"checkpoint": CK, "adapt_action": ["skip", "outptu"]},
     "controller.params.adapt_action[1]", "outptu"),
    ({"checkpoint": CK, "adapt_action": ["skip", "skip"]}, "controller.params.adapt_action",
     ["skip", "skip"]),
    ({"checkpoint": CK, "adapt_critic": "skip"}, "controller.params.adapt_critic", "skip"),
    ({"checkpoint": CK, "adapt_modes": ["approach"]}, "controller.params.adapt_modes[0]",
     "approach"),
    ({"checkpoint": CK, "next_state": "predicted"}, "controller.params.next_state", "predicted"),
    ({"checkpoint": CK, "next_state": 1}, "controller.params.next_state", 1),
    ({"checkpoint": CK, "step_rule": "newton"}, "controller.params.step_rule", "newton"),
    ({"checkpoint": CK, "max_rate_dps": 0.0}, "controller.params.max_rate_dps", 0.0),
    ({"checkpoint": CK, "speed_signal": "ground"}, "controller.params.speed_signal", "ground"),
    ({"checkpoint": CK, "speed_input": True, "speed_signal": "inertial"},
     "controller.params.speed_signal", "inertial"),
    ({"checkpoint": "checkpoints/none"}, "controller.params.checkpoint", None),
])
def test_bad_params_refused(repo_root, params, key, found):
    with pytest.raises(InputError) as exc:
        _fly(repo_root, **params)
    assert exc.value.key == key
    if found is not None:
        assert exc.value.found == found


def test_defaults_fly(repo_root):
    r = _fly(repo_root, checkpoint=CK, adapt_action=[], adapt_critic=["hidden"])
    assert r.summary["adapt_state"] == "on"


def test_incremental_checkpoint_flies(repo_root):
    """dhp_best (incremental, 0.05 s) adapts: the normalised step rule by default."""
    raw = {"name": "p", "controller": {"type": "dhp_adaptive", "params": {
        "checkpoint": "dhp_best", "max_rate_dps": 60.0}}, "outputs": {"plots": False},
        "sim": {"t_max_s": 4.0}, "flare": {"h_f_ft": None, "tau_x_ft": 800.0,
                                           "hdot_td_fps": -1.0}}
    r = run(parse_scenario(raw, file="s.yaml", base_dir=repo_root / "scenarios"), "linear")
    # 33 of the 80 samples step the networks: the push-over from the paper's initial state
    # runs on the 60 deg/s limit, and a rate-limited sample is not the network's action
    assert r.summary["adapt_state"] == "on" and r.summary["adapt_updates"] >= 15


def test_speed_checkpoint_refused(repo_root, tmp_path):
    """A speed design (6-state flare with the retard) is refused in one line."""
    src = repo_root / "checkpoints" / CK
    ck = tmp_path / "speed_ck"
    shutil.copytree(src, ck)
    meta = json.loads((ck / "metadata.json").read_text())
    meta["design"] = {"speed": True, "incremental": False, "retard": None}
    (ck / "metadata.json").write_text(json.dumps(meta))
    with pytest.raises(InputError) as exc:
        _fly(repo_root, checkpoint=str(ck))
    assert exc.value.key == "controller.params.checkpoint" and "speed" in str(exc.value.found)


def test_cli_one_line_exit_2(tmp_path, capsys):
    """``autoland run`` in this process (its subprocess tests: test_plugin_controllers.py)."""
    f = tmp_path / "bad.yaml"
    f.write_text(f"controller:\n  type: dhp_adaptive\n  params:\n    checkpoint: {CK}\n"
                 "    max_step: -1\n")
    assert main(["run", str(f), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.strip().count("\n") == 0 and "controller.params.max_step" in err
    assert "Traceback" not in err and not (tmp_path / "out").exists()
