"""The campaign's fast paths give what the per-run definitions give, bit for bit.

* the draws of every index made together (:func:`gust_seeds`, :func:`dispersion_draws`) are
  :func:`gust_seed_for` and :func:`draw` of :func:`dispersion_rng` of each index;
* a run parsed from its plan's first (:func:`harness.scenario.parse_run`) is
  :func:`parse_scenario` of its mapping (the same resolved dict, key order and types too), or
  the same refusal;
* the plan's scenario text (:class:`harness.campaign.execute._Plans`) is the mapping's
  :func:`canonical_json`, and :func:`compact_json` is ``json.dumps``;
* a summary row added from its record (:meth:`SummaryTable.add_record`) is
  :func:`summary_row`'s, and a CSV cell made by its value's type the generic cell.
"""

import copy
import json

import numpy as np
import pytest

from _campaign_util import write_campaign
from _envelope_util import write_envelope
from harness.campaign.envelope import load_envelope
from harness.campaign.execute import _Plans
from harness.campaign.spec import (DISPERSION_KEYS, dispersion_draws, dispersion_rng, draw,
                                   gust_seed_for, gust_seeds, load_campaign)
from harness.scenario import canonical_json, parse_run, parse_scenario
from linear_model.validation import InputError
from pathlib import Path

DISTS = [{"dist": "uniform", "lo": -3.0, "hi": 30.0},
         {"dist": "normal", "mean": 1.0, "std": 4.0},
         {"dist": "normal", "mean": 0.0, "std": 4.0, "lo": -2.0, "hi": 2.0},
         {"dist": "choice", "values": [2.5, 2.75, 3.0]},
         {"dist": "choice", "values": [-1.0, 0.5, 7.0], "weights": [0.2, 0.5, 0.3]},
         {"dist": "constant", "value": 3.5}]


@pytest.mark.parametrize("seed", [0, 7, 1997, 2**32 - 1, 2**32, 2**47 + 3, 2**63 - 1])
def test_vectorised_draws_are_the_per_index_draws(seed):
    n = 600
    assert [int(g) for g in gust_seeds(seed, n)] == [gust_seed_for(seed, i) for i in range(n)]
    for j, key in enumerate(DISPERSION_KEYS):
        d = DISTS[(j + seed) % len(DISTS)]
        got = dispersion_draws(seed, n, key, d)
        assert [float(v) for v in got] == [draw(d, dispersion_rng(seed, i, key))
                                           for i in range(n)], (key, d)


def test_campaign_draws_are_the_per_index_draws(tmp_path):
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=300))
    assert [camp.draws(i) for i in range(300)] == [camp._draw(i) for i in range(300)]


def _same(fast, slow):
    assert fast.file == slow.file and fast.aircraft is slow.aircraft
    assert json.dumps(fast.resolved) == json.dumps(slow.resolved)  # key order, 3 vs 3.0
    assert fast.resolved == slow.resolved


def _campaigns(tmp_path):
    yield load_campaign(write_campaign(tmp_path / "a.yaml", runs=40))
    fine = {"controller_period_s": 0.02}  # what dryden1's recursion needs
    yield load_campaign(write_campaign(tmp_path / "b.yaml", runs=40, gust_model="dryden1",
                                       on_path={"x_td_cmd_ft": 700.0}, controllers=[
                                           {"name": "pid", "type": "pid", "sim": fine},
                                           {"name": "lqr", "type": "lqr", "sim": fine}]))
    disp = {"weight_delta_lbs": {"dist": "uniform", "lo": -8000.0, "hi": 8000.0},
            "cg_delta_in": {"dist": "normal", "mean": 0.0, "std": 5.0},
            "w20_fps": {"dist": "uniform", "lo": 0.0, "hi": 30.0}}
    yield load_campaign(write_campaign(tmp_path / "j.yaml", runs=20, plants=["jsbsim"],
                                       dispersions=disp, gust_components="u"))
    yield load_envelope(write_envelope(tmp_path / "e.yaml", axes={
        "gamma_deg": [2.75, 5.0], "w20_fps": [0.0, 25.0], "stop.max_h_ft": [3000.0, 4000.0]}))


def test_parse_run_is_parse_scenario_for_every_job(tmp_path):
    n = 0
    for camp in _campaigns(tmp_path):
        first: dict = {}
        for job in camp.iter_jobs():
            j = job.to_dict()
            slow = parse_scenario(j["scenario"], file=j["scenario_file"],
                                  base_dir=Path(j["base_dir"]))
            plan = (j["controller"], j["plant"], j.get("cell"))
            if plan not in first:
                first[plan] = slow
                continue
            _same(parse_run(first[plan], j["scenario"]), slow)
            n += 1
    assert n > 200


#: Changes to a run's sections, each refused by parse_scenario or resolved differently
#: from the plan's first (a null section, on_path, the gust components).
CHANGES = [
    ("initial", "h_ft", -1.0), ("initial", "x_ft", 10.0), ("initial", "w_fps", "1"),
    ("gusts", "w20_fps", 151.0), ("gusts", "seed", -1), ("gusts", "model", "dryden1"),
    ("gusts", "components", "w"), ("gusts", "components", "uw"), ("gusts", "extra", 1),
    ("glideslope", "gamma_deg", 0.6), ("glideslope", "gamma_deg", 11.0),
    ("glideslope", "schedule", [{"h_ft": 100.0, "gamma_deg": 0.6}]),
    ("wind", "tailwind_fps", float("nan")), ("wind", None, None), ("initial", None, None),
    ("jsbsim", "turbulence", "milspec"), ("jsbsim", "no_such_option", 1),
    ("name", None, None), ("name", None, 3),
]


@pytest.mark.parametrize("on_path", [False, True])
@pytest.mark.parametrize("section, key, value", CHANGES, ids=str)
def test_parse_run_refuses_and_resolves_as_parse_scenario(tmp_path, section, key, value,
                                                          on_path):
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=3))
    jobs = [j.to_dict() for j in camp.iter_jobs() if j.controller == "pid"]
    tpl = jobs[0]["scenario"]
    if on_path:
        tpl = dict(tpl, on_path=True, initial={k: v for k, v in tpl["initial"].items()
                                               if k != "x_ft"})
    raw = copy.deepcopy(dict(tpl, name=jobs[1]["scenario"]["name"]))
    if key is None:
        raw[section] = value
    else:
        raw[section][key] = value
    file, base_dir = jobs[0]["scenario_file"], Path(jobs[0]["base_dir"])
    template = parse_scenario(tpl, file=file, base_dir=base_dir)
    try:
        slow = parse_scenario(raw, file=file, base_dir=base_dir)
    except InputError as exc:
        with pytest.raises(InputError) as fast:
            parse_run(template, raw)
        assert str(fast.value) == str(exc)
    else:
        _same(parse_run(template, raw), slow)


def test_plan_text_and_scenario_are_the_per_job_ones(tmp_path):
    for camp in _campaigns(tmp_path):
        plans = _Plans()
        for job in camp.iter_jobs():
            j = job.to_dict()
            sc, _, text = plans.parse(j)
            assert text == canonical_json(j["scenario"])
            _same(sc, parse_scenario(j["scenario"], file=j["scenario_file"],
                                     base_dir=Path(j["base_dir"])))


def test_summary_row_of_a_record_is_the_row_added(tmp_path):
    """:meth:`SummaryTable.add_record` adds what ``add(summary_row(rec))`` adds, for records
    as flown (NumPy numbers, a crash without touchdown) and as read back."""
    from harness.campaign.execute import run_campaign
    from harness.campaign.records import Store
    from harness.campaign.stats import SummaryTable, summary_row

    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=8))
    run_campaign(camp, tmp_path / "out", workers=0, quiet=True)
    recs = Store(tmp_path / "out").records()
    crashed = dict(recs[0], run_id="000099-pid-linear", outcome="crashed", touchdown=None,
                   criteria={}, reason="RuntimeError: x, \"y\"\n")
    odd = dict(recs[1], run_id="000098-pid-linear", index=np.int64(98),
               dispersions={k: np.float64(v) for k, v in recs[1]["dispersions"].items()},
               touchdown={k: np.float32(v) for k, v in recs[1]["touchdown"].items()})
    crit = list(camp.base.criteria)
    fast, slow = SummaryTable(crit), SummaryTable(crit)
    for r in recs + [crashed, odd]:
        fast.add_record(r)
        slow.add(summary_row(r, crit))
    assert fast.csv() == slow.csv()
    assert [json.dumps(r) for r in fast.rows()] == [json.dumps(r) for r in slow.rows()]


def test_csv_cells_are_the_generic_cells():
    from harness.campaign.stats import _cell, _other_cell

    for v in [None, True, False, 0, -3, 2**63, 1.5, -0.0, float("nan"), float("inf"), "a",
              "a,b", 'say "x"', "two\nlines", np.float64(2.5), np.int64(4), np.bool_(True),
              np.float32(0.1), [1, 2], {"a": 1}]:
        assert _cell(v) == _other_cell(v), v


def test_compact_json_is_json_dumps():
    from harness.campaign.records import compact_json

    obj = {"b": [1, 2.5, None, True, "é\n\"q\""], "a": {"z": -0.0, "y": float("nan"),
                                                       "x": 1e-7, "w": 2**70},
           "c": np.float64(0.1), "d": np.float32(0.1), "e": (1, 2), "": {}}
    assert compact_json(default=float)(obj) == json.dumps(obj, sort_keys=True,
                                                          separators=(",", ":"), default=float)
    plain = {k: v for k, v in obj.items() if k not in ("d",)}
    assert compact_json()(plain) == canonical_json(plain)


def test_compact_json_without_the_c_encoder_is_the_library_encoder(monkeypatch):
    import harness.campaign.records as records

    monkeypatch.setattr(records, "c_make_encoder", None)
    obj = {"b": [1, 2.5, None], "a": {"z": -0.0, "y": float("nan")}, "c": np.float64(0.1)}
    assert records.compact_json(default=float)(obj) == json.dumps(
        obj, sort_keys=True, separators=(",", ":"), default=float)
