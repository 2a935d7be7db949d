"""The flare law belongs to the design.

A DHP checkpoint states the flare law it was trained with (metadata ``flare``: ``h_f_ft``,
``tau_x_ft``, ``hdot_td_fps``); flying it under another flare law is refused with one line
(exit 2) unless ``controller.params.allow_flare_mismatch: true``.
"""

import json
from pathlib import Path

import pytest
import yaml

from aircraft.model import load_aircraft
from harness.cli import main
from harness.controllers.optimal import build_dhp
from harness.runner import check_flare_law
from harness.scenario import load_scenario
from linear_model.commands import FLARE_LAW_KEYS
from linear_model.validation import InputError

REPO = Path(__file__).resolve().parents[1]
SINGLE = "dhp_single_2p75"  # packaged, by name


@pytest.mark.parametrize("ckpt", ["dhp_single_2p75", "dhp_multi_2to7"])
def test_checkpoints_state_their_flare_law(ckpt):
    meta = json.loads((REPO / "checkpoints" / ckpt / "metadata.json").read_text())
    assert set(FLARE_LAW_KEYS) <= set(meta["flare"])
    assert meta["flare"]["hdot_td_fps"] is not None


def _scenario(tmp_path, flare, params=None):
    sc = {"name": "flare_law", "controller": {"type": "dhp", "params": dict(
        {"checkpoint": SINGLE}, **(params or {}))}, "flare": flare,
        "sim": {"t_max_s": 1.0}, "outputs": {"plots": False}}
    p = tmp_path / "flare_law.yaml"
    p.write_text(yaml.safe_dump(sc))
    return p


def _run(path, out, capsys) -> tuple[int, str]:
    """``autoland run`` in this process (the command's own subprocess tests are in
    test_plugin_controllers.py and test_torchscript_policy.py): exit status and stderr."""
    capsys.readouterr()
    rc = main(["run", str(path), "--plant", "linear", "--out", str(out)])
    return rc, capsys.readouterr().err


def test_mismatch_refused_one_line_exit_2(tmp_path, capsys):
    p = _scenario(tmp_path, {"h_f_ft": 40.0, "hdot_td_fps": -2.5})
    rc, err = _run(p, tmp_path / "out", capsys)
    assert rc == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err
    assert str(p) in lines[0] and "flare.h_f_ft" in lines[0]
    assert "allow_flare_mismatch" in lines[0] and "40.0" in lines[0]
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_mismatch_allowed_with_the_flag(tmp_path, capsys):
    p = _scenario(tmp_path, {"h_f_ft": 40.0, "hdot_td_fps": -2.5},
                  {"allow_flare_mismatch": True})
    rc, err = _run(p, tmp_path / "out", capsys)
    assert rc in (0, 1), err  # flies (1 s: no touchdown, a failed landing)


@pytest.mark.parametrize("flare, key", [({"hdot_td_fps": -2.0}, "flare.hdot_td_fps"),
                                        ({"h_f_ft": None, "tau_x_ft": 1178.0}, "flare.h_f_ft")])
def test_each_key_is_checked(tmp_path, flare, key):
    sc = load_scenario(_scenario(tmp_path, flare))
    ac = load_aircraft(REPO / "aircraft/b737_approach.yaml")
    ctrl = build_dhp({"checkpoint": SINGLE}, aircraft=ac, scenario_file=sc.file)
    with pytest.raises(InputError) as ei:
        check_flare_law(ctrl, sc.resolved["flare"], sc.file)
    assert ei.value.key == key


def test_matching_law_and_disabled_flare_fly(tmp_path):
    ac = load_aircraft(REPO / "aircraft/b737_approach.yaml")
    ctrl = build_dhp({"checkpoint": SINGLE}, aircraft=ac, scenario_file="s.yaml")
    check_flare_law(ctrl, load_scenario(_scenario(tmp_path, {})).resolved["flare"], "s.yaml")
    off = {"enabled": False, "h_f_ft": 40.0, "hdot_td_fps": -2.5, "tau_x_ft": None}
    check_flare_law(ctrl, off, "s.yaml")  # the flare network never flies


def test_campaign_refuses_before_flying(tmp_path):
    from harness.campaign.spec import load_campaign

    c = {"base_scenario": str(REPO / "scenarios/paper_fig4_pid_gust.yaml"), "runs": 2,
         "seed": 1, "plants": ["linear"],
         "controllers": [{"name": "dhp", "type": "dhp", "params": {"checkpoint": SINGLE},
                          "flare": {"hdot_td_fps": -1.5}}]}
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(c))
    with pytest.raises(InputError) as ei:
        load_campaign(p)
    assert "flare.hdot_td_fps" in ei.value.key
    c["controllers"][0]["params"]["allow_flare_mismatch"] = True
    p.write_text(yaml.safe_dump(c))
    camp = load_campaign(p)
    assert camp.jobs()[0].scenario["flare"]["hdot_td_fps"] == -1.5
