"""Issue 11's campaign, reduced: the first 30 draws of ``campaigns/adaptive_vs_frozen_jsbsim.yaml``.

The full campaign (500 draws, seed 1997, both plants) is a committed run whose table is in the
README ("Online adaptation"). Here its first 30 draws, ``dhp_frozen`` and
``dhp_adaptive_speed`` exactly as the file flies them, on both plants. Measured on them: the
paired JSBSim-minus-linear touchdown sink rate -1.34 ft/s frozen, -0.31 adaptive (ratio 0.23;
``dhp_adaptive_model``, the same without the airspeed input, -1.27); JSBSim misses 29 and 22 of
30, linear 15 and 14. With the speed column started at zero the adaptive gap stayed at -1.17
ft/s and the first test failed (watched; the single-flight form: ``test_adaptive_speed_input.py``).
"""

import copy
import json

import pytest
import yaml

from _campaign_util import REPO
from harness.campaign.execute import run_campaign
from harness.campaign.spec import parse_campaign

CAMPAIGN = REPO / "campaigns" / "adaptive_vs_frozen_jsbsim.yaml"
RUNS = 30
NAMES = ("dhp_frozen", "dhp_adaptive_speed")


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    raw = yaml.safe_load(CAMPAIGN.read_text())
    raw.update(runs=RUNS, outputs={"plots": False, "report": False})
    raw["controllers"] = [c for c in raw["controllers"] if c["name"] in NAMES]
    camp = parse_campaign(copy.deepcopy(raw), file=str(CAMPAIGN), base_dir=CAMPAIGN.parent)
    out = tmp_path_factory.mktemp("adaptive_speed_reduced")
    run_campaign(camp, out, workers=0, quiet=True)
    recs = [json.loads(p.read_text()) for p in (out / "runs").glob("*.json")]
    return {(c, p): {r["index"]: r for r in recs if r["controller"] == c and r["plant"] == p}
            for c in NAMES for p in ("linear", "jsbsim")}


def _gap(records, name):
    j, lin = records[(name, "jsbsim")], records[(name, "linear")]
    d = [j[i]["touchdown"]["hdot_td_fps"] - lin[i]["touchdown"]["hdot_td_fps"]
         for i in range(RUNS) if j[i]["touchdown"] and lin[i]["touchdown"]]
    assert len(d) >= RUNS - 2
    return sum(d) / len(d)


def _misses(rs):
    return sum(r["outcome"] != "landed" for r in rs.values())


def test_the_sink_rate_gap_at_least_halves(records):
    frozen = _gap(records, "dhp_frozen")
    assert frozen < -1.0
    assert abs(_gap(records, "dhp_adaptive_speed")) <= 0.5 * abs(frozen)


def test_no_more_misses_than_frozen_on_either_plant(records):
    for plant in ("linear", "jsbsim"):
        assert (_misses(records[("dhp_adaptive_speed", plant)])
                <= _misses(records[("dhp_frozen", plant)]))
