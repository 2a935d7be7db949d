"""An envelope resumes after a partial run: finished records are kept untouched and
only the missing ones are flown; the result equals an uninterrupted run's."""

import json

from _envelope_util import write_envelope
from harness.campaign.envelope import finish_envelope, load_envelope
from harness.campaign.execute import run_campaign
from harness.campaign.records import JOURNAL, Store
import harness.campaign.execute as ex


def _strip(payload: dict, out) -> str:
    return json.dumps({k: v for k, v in payload.items() if k != "files"}, sort_keys=True)


def test_partial_run_resumes(tmp_path, monkeypatch):
    f = write_envelope(tmp_path / "e.yaml", outputs={"plots": False, "report": False})
    camp = load_envelope(f)
    ref = run_campaign(camp, tmp_path / "ref", workers=0, quiet=True, finish=finish_envelope)

    out = tmp_path / "out"
    run_campaign(load_envelope(f), out, workers=0, quiet=True, finish=finish_envelope)
    store = Store(out)
    recs = store.records()
    assert len(recs) == 16
    for p in store.shards():
        p.unlink()
    kept = [r for i, r in enumerate(recs) if i % 3]  # a run killed before the others
    (out / "records" / JOURNAL).write_text(  # and a record torn by the kill mid-write
        "".join(json.dumps(r) + "\n" for r in kept) + json.dumps(recs[0])[:30])
    (out / "envelope.json").unlink()
    flown = []  # the runs flown again, on either path
    one, batch = ex.execute_job, ex.run_linear_batches
    monkeypatch.setattr(ex, "execute_job", lambda j: flown.append(j["run_id"]) or one(j))
    def batches(jobs, on_record, *chunk):  # the jobs come as a generator (a lazy plan)
        jobs = list(jobs)
        flown.extend(j["run_id"] for j in jobs)
        batch(jobs, on_record, *chunk)

    monkeypatch.setattr(ex, "run_linear_batches", batches)
    res = run_campaign(load_envelope(f), out, workers=0, quiet=True, finish=finish_envelope)
    assert sorted(flown) == sorted(r["run_id"] for i, r in enumerate(recs) if not i % 3)
    assert store.records() == recs
    assert _strip(res, out) == _strip(ref, tmp_path / "ref")
    assert json.loads((out / "envelope.json").read_text())["cells"] == ref["cells"]
