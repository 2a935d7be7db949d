"""A bad campaign file is refused up front with an InputError naming the file and the key."""

import pytest
import yaml

from _campaign_util import SMALL, autoland, write_campaign
from harness.campaign.spec import load_campaign
from linear_model.validation import InputError

BAD = [
    ({"colour": "red"}, "colour"),
    ({"runs": 0}, "runs"),
    ({"runs": "many"}, "runs"),
    ({"seed": -1}, "seed"),
    ({"plants": ["xplane"]}, "plants"),
    ({"controllers": []}, "controllers"),
    ({"controllers": [{"type": "mpc"}]}, "controllers[0].type"),
    ({"controllers": [{"type": "pid"}, {"type": "pid"}]}, "controllers[1].name"),
    ({"controllers": [{"type": "pid", "params": {"k_zz": 1.0}}]}, "controllers[0]"),
    ({"base_scenario": "nope.yaml"}, "base_scenario"),
    ({"gust_model": "karman"}, "gust_model"),
    ({"dispersions": {"mach": {"dist": "uniform", "lo": 0, "hi": 1}}}, "dispersions.mach"),
    ({"dispersions": {"w20_fps": {"dist": "lognormal"}}}, "dispersions.w20_fps.dist"),
    ({"dispersions": {"w20_fps": {"dist": "uniform", "lo": 5, "hi": 1}}},
     "dispersions.w20_fps.hi"),
    ({"dispersions": {"w20_fps": {"dist": "uniform", "lo": 0}}}, "dispersions.w20_fps.hi"),
    ({"dispersions": {"w20_fps": {"dist": "normal", "mean": 0, "std": float("nan")}}},
     "dispersions.w20_fps.std"),
    # values the scenario refuses (W20 < 0, a 20 deg glideslope) are caught before flying
    ({"dispersions": {"w20_fps": {"dist": "uniform", "lo": -10, "hi": 5}}},
     "dispersions.w20_fps"),
    ({"dispersions": {"gamma_deg": {"dist": "choice", "values": [2.75, 20.0]}}},
     "dispersions.gamma_deg"),
    ({"dispersions": {"weight_delta_lbs": {"dist": "uniform", "lo": -5000, "hi": 5000}}},
     "dispersions.weight_delta_lbs"),
    ({"outputs": {"plots": "yes"}}, "outputs.plots"),
]


@pytest.mark.parametrize("change,key", BAD, ids=[k for _, k in BAD])
def test_bad_campaign_names_file_and_key(tmp_path, change, key):
    f = write_campaign(tmp_path / "bad.yaml", **change)
    with pytest.raises(InputError) as ei:
        load_campaign(f)
    assert ei.value.file == str(f)
    assert ei.value.key.startswith(key), ei.value


def test_missing_required_key(tmp_path):
    spec = {k: v for k, v in SMALL.items() if k != "runs"}
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(spec))
    with pytest.raises(InputError) as ei:
        load_campaign(f)
    assert ei.value.key == "runs"


def test_good_campaign_loads(tmp_path):
    camp = load_campaign(write_campaign(tmp_path / "ok.yaml"))
    assert len(camp.jobs()) == 6 * 2
    assert camp.jobs()[0].run_id == "000000-pid-linear"


def test_cli_one_line_exit_2_no_output(tmp_path):
    f = write_campaign(tmp_path / "bad.yaml", runs=-3)
    out = tmp_path / "out"
    p = autoland("campaign", f, "--out", out)
    assert p.returncode == 2
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and str(f) in lines[0] and "runs" in lines[0], p.stderr
    assert "Traceback" not in p.stderr
    assert not out.exists()
