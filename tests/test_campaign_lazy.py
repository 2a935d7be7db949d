"""A campaign plans lazily: jobs are made one at a time as they fly (the same jobs as the whole
plan), linear batches fly as their group fills, the pool is fed a window of jobs, and the
summary is kept by column, so neither the plan nor the records are held."""

import json
import math
import types

import numpy as np
import pytest

import harness.campaign.execute as ex
from _campaign_util import SMALL, write_campaign
from harness.campaign.records import Store
from harness.campaign.spec import DRAWN_SECTIONS, load_campaign
from harness.campaign.stats import SummaryTable, summary_columns, summary_csv
from harness.runner import _NOT_FLOWN, PER_RUN, batch_key


def test_iter_jobs_is_a_generator_of_the_plan(tmp_path):
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=5))
    it = camp.iter_jobs()
    assert isinstance(it, types.GeneratorType)
    lazy = [j.to_dict() for j in it]
    assert len(lazy) == camp.n_jobs == 10
    for j in lazy:  # each job is the run's own scenario_for
        c = next(c for c in camp.controllers if c["name"] == j["controller"])
        raw, gs, vals = camp.scenario_for(j["index"], c, j["plant"])
        assert json.dumps(j["scenario"]) == json.dumps(raw)  # key order too
        assert (j["gust_seed"], j["dispersions"]) == (gs, vals)
    assert [j["run_id"] for j in lazy] == [j.run_id for j in camp.jobs()]


def test_drawn_sections_hold_only_per_run_values(tmp_path):
    """Every section a draw sets holds only :data:`PER_RUN` values or is not flown: the jobs
    of a plan share one batch key (what run_linear_batches relies on)."""
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=6,
                                        on_path={"x_td_cmd_ft": 700.0}))
    jobs = [j for j in camp.iter_jobs() if j.controller == "pid"]
    a = jobs[0].scenario
    per_run = {p.split(".")[0] if "." not in p else p for p in PER_RUN}
    for j in jobs[1:]:
        b = j.scenario
        assert batch_key(a) == batch_key(b)
        for k in a:
            if k not in DRAWN_SECTIONS:
                assert a[k] is b[k]  # shared with the plan, not copied
            elif a[k] != b[k] and k not in _NOT_FLOWN:
                diff = {f"{k}.{s}" for s in a[k] if a[k][s] != b[k][s]} if isinstance(
                    a[k], dict) else {k}
                assert all(d in per_run or d.split(".")[0] in per_run for d in diff), diff


def test_linear_batches_fly_as_groups_fill(tmp_path, monkeypatch):
    """With batches of 4, at most 4 jobs a group (2 controllers) are made before their
    records are written; the records are those of one whole-plan campaign."""
    f = write_campaign(tmp_path / "c.yaml", runs=20)
    ref = Store(tmp_path / "ref")
    ex.run_campaign(load_campaign(f), tmp_path / "ref", workers=0, quiet=True)

    made, written, most = [0], [0], [0]
    orig_iter, orig_write = ex.Campaign.iter_jobs, Store.write

    def iter_jobs(self, *a, **k):
        for j in orig_iter(self, *a, **k):
            made[0] += 1
            most[0] = max(most[0], made[0] - written[0])
            yield j

    def write(self, rec, **k):
        written[0] += 1
        orig_write(self, rec, **k)

    monkeypatch.setattr(ex.Campaign, "iter_jobs", iter_jobs)
    monkeypatch.setattr(Store, "write", write)
    monkeypatch.setattr(ex, "CHUNK", 4)
    ex.run_campaign(load_campaign(f), tmp_path / "lazy", workers=0, quiet=True)
    assert written[0] == made[0] == 40
    assert most[0] <= 2 * 4 + 1
    assert Store(tmp_path / "lazy").records() == ref.records()  # PID: the same bits
    assert (tmp_path / "lazy" / "summary.csv").read_text() == \
        (tmp_path / "ref" / "summary.csv").read_text()


def test_pool_is_fed_a_window_of_jobs(tmp_path, monkeypatch):
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=10,
                                        controllers=[{"name": "pid", "type": "pid"}]))
    taken, out, most = [0], [], [0]

    def jobs():
        for j in camp.iter_jobs():
            taken[0] += 1
            most[0] = max(most[0], taken[0] - len(out))
            yield j.to_dict()

    monkeypatch.setattr(ex, "IN_FLIGHT_PER_WORKER", 3)
    ex.run_process_pool(jobs(), out.append, 1)
    assert len(out) == 10 and most[0] <= 3 + 1
    assert sorted(r["run_id"] for r in out) == [j.run_id for j in camp.jobs()]


def test_summary_table_gives_back_the_rows_added():
    crit = ["x_td_ft", "hdot_td_fps"]
    cols = summary_columns(crit)
    rows = []
    for i, (x, outcome, reason) in enumerate([(500.0, "landed", ""), (None, "crashed", "a, b"),
                                              (math.nan, "failed", "diverged"),
                                              (3, "landed", None)]):
        r = {c: None for c in cols}
        r.update(run_id=f"{9 - i:06d}-pid-linear", index=9 - i, controller="pid",
                 plant="linear", gust_seed=2**62 + i, x_td_ft=x, w20_fps=np.float64(1.5),
                 pass_x_td_ft=bool(i % 2), pass_hdot_td_fps=True, outcome=outcome,
                 reason=reason)
        rows.append(r)
    t = SummaryTable(crit)
    for r in rows:
        t.add(r)
    back = list(t.rows())
    # as the rows of records read back from their JSON would be (a NumPy float: a float)
    want = sorted(json.loads(json.dumps(rows, default=float)), key=lambda r: r["run_id"])
    assert [b["run_id"] for b in back] == [w["run_id"] for w in want]
    for b, w in zip(back, want):
        assert set(b) == set(w)
        for c in cols:
            assert type(b[c]) is type(w[c]), c
            assert b[c] == w[c] or (b[c] != b[c] and w[c] != w[c]), c
    assert t.csv() == summary_csv(want, cols)


def test_summary_parquet_by_row_groups_is_the_same_table(tmp_path, monkeypatch):
    pq = pytest.importorskip("pyarrow.parquet")
    f = write_campaign(tmp_path / "c.yaml", runs=6)
    ex.run_campaign(load_campaign(f), tmp_path / "one", workers=0, quiet=True)
    monkeypatch.setattr(ex, "SUMMARY_BLOCK", 5)
    ex.run_campaign(load_campaign(f), tmp_path / "groups", workers=0, quiet=True)
    a = pq.read_table(tmp_path / "one" / "summary.parquet")
    b = pq.read_table(tmp_path / "groups" / "summary.parquet")
    assert pq.ParquetFile(tmp_path / "groups" / "summary.parquet").metadata.num_row_groups == 3
    assert a.num_rows == 12 and a.equals(b)
