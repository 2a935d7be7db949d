"""Running a campaign: the worker, the resumable store, the executors and ``rerun``.

Layout of a campaign folder ``DIR``::

    DIR/campaign.json        the resolved campaign, its base scenario and hash (resume guard)
    DIR/records/             one record per finished run (run_id, index, controller, plant,
                             gust seed, dispersions, the resolved scenario and its hash,
                             outcome, reason, touchdown metrics, verdicts, events), by chunk:
                             :mod:`harness.campaign.records`
    DIR/summary.csv          one row per run (written at the end)
    DIR/statistics.json      per controller/plant statistics
    DIR/report.html, *.png   dispersion plots and the side-by-side report

A restarted campaign reads the records (:meth:`Store.records`; a record whose scenario hash
differs from the plan's is stale and flown again) and only flies what is missing. Records hold no timing or host
data, so the same campaign gives the same records and summary whichever executor ran it.
"""

from __future__ import annotations

import gc
import itertools
import json
import os
import signal
import sys
import threading
import time
import traceback
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator

from linear_model.validation import InputError
from linear_model.atomic import write_atomic

from harness.scenario import Scenario, load_scenario, parse_run, parse_scenario, scenario_hash
from harness.campaign.records import Store, compact_json
from harness.campaign.spec import DRAWN_SECTIONS, Campaign, Job

#: Test hook: comma-separated run ids whose worker raises (to test crash recording).
CRASH_ENV = "AUTOLAND_CAMPAIGN_CRASH"


def _jsonable(obj: Any) -> Any:
    return json.loads(json.dumps(obj, default=float))


class Record(dict):
    """A run record that also carries its scenario's canonical JSON
    (:func:`harness.scenario.canonical_json`, made for the scenario hash) in
    ``scenario_text``, for the store to put into the record's text instead of encoding the
    scenario again (:meth:`Store.write`)."""

    scenario_text: str | None = None


def record_head(job: dict, scenario_text: str | None = None) -> dict[str, Any]:
    """The fields every run record starts with (an envelope's job adds its cell).

    ``scenario_text``: the job's scenario as canonical JSON (:func:`harness.scenario.canonical_json`), when
    the caller has it: its sha256 is the scenario hash."""
    rec: dict[str, Any] = {k: job[k] for k in ("run_id", "index", "controller", "plant",
                                                "gust_seed", "dispersions")}
    for k in ("cell", "axes"):
        if k in job:
            rec[k] = job[k]
    rec["scenario_hash"] = scenario_hash(job["scenario"], text=scenario_text)
    rec["scenario"] = job["scenario"]
    return rec


#: :func:`harness.scenario.canonical_json` (one C encoder for every call)
_canonical = compact_json()


class _Plan:
    """What the jobs of one plan (a controller on a plant in a cell) share: the scenario of
    its first job, parsed in full (the others are parsed from it: :func:`parse_run`), its
    group key (batch key and aircraft) and the canonical JSON of its shared sections."""

    def __init__(self, raw: dict, template: Scenario):
        from harness.runner import batch_key

        self.raw = raw  # held, so the identities that name the plan are not reused
        self.template = template
        self.group = (batch_key(template.resolved), str(template.aircraft.path))
        # The canonical JSON of a mapping is its items' in sorted key order: a run's text is
        # the shared sections' items, made once, and its drawn sections' between them, each
        # stretch of consecutive drawn keys encoded as one mapping (its items without the
        # braces): (items' JSON, None) or (None, drawn keys), in key order.
        self._parts: list[tuple[str | None, tuple[str, ...] | None]] = []
        for drawn, keys in itertools.groupby(sorted(raw), key=DRAWN_SECTIONS.__contains__):
            keys = tuple(keys)
            self._parts.append((None, keys) if drawn else
                               (_canonical({k: raw[k] for k in keys})[1:-1], None))

    def text(self, raw: dict) -> str:
        """:func:`harness.scenario.canonical_json` of ``raw``, a job of this plan."""
        return "{" + ",".join(fixed if keys is None else
                              _canonical({k: raw[k] for k in keys})[1:-1]
                              for fixed, keys in self._parts) + "}"


class _Plans:
    """The plans of the jobs flown (:class:`_Plan`).

    :meth:`Campaign.iter_jobs` gives the jobs of a plan the same section objects, except
    those their draws set (:data:`harness.campaign.spec.DRAWN_SECTIONS`), which hold only
    per-run values of the flight (:data:`harness.runner.PER_RUN`) and sections not flown:
    the jobs of a plan have one batch key and are parsed from its first. A plan is known by
    the identity of the shared objects (and the job's file and anchor).
    """

    def __init__(self):
        self._plans: dict[tuple, _Plan] = {}

    def parse(self, job: dict) -> tuple[Scenario, tuple, str]:
        """The job's parsed scenario, its group key and its scenario's canonical JSON."""
        raw = job["scenario"]
        key = (job["scenario_file"], job["base_dir"],
               *[id(v) for k, v in raw.items() if k not in DRAWN_SECTIONS])
        plan = self._plans.get(key)
        if plan is None:
            sc = parse_scenario(raw, file=job["scenario_file"], base_dir=Path(job["base_dir"]))
            if len(self._plans) >= 64:  # jobs that share nothing (not from a plan)
                self._plans.clear()
            plan = self._plans[key] = _Plan(raw, sc)
        else:
            sc = parse_run(plan.template, raw)
        return sc, plan.group, plan.text(raw)


def execute_job(job: dict) -> dict:
    """Fly one job (a :meth:`Job.to_dict`); never raises: a crash is a record."""
    os.environ.setdefault("JSBSIM_DEBUG", "0")
    rec = record_head(job)
    try:
        if job["run_id"] in os.environ.get(CRASH_ENV, "").split(","):
            raise RuntimeError(f"injected crash ({CRASH_ENV})")
        from harness.runner import run

        sc = parse_scenario(job["scenario"], file=job["scenario_file"],
                            base_dir=Path(job["base_dir"]))
        _fill_record(rec, run(sc, job["plant"]).summary)
    except Exception as exc:  # noqa: BLE001 - a crash is a result, never the campaign's end
        rec.update(outcome="crashed", reason=f"{type(exc).__name__}: {exc}", touchdown=None,
                   criteria=_no_touchdown_verdicts(job), events=[], max_abs_de_deg=None,
                   touchdown_details={}, nonlinear_findings={}, error=traceback.format_exc())
    return _jsonable(rec)


def _fill_record(rec: dict, s: dict) -> dict:
    rec.update(outcome=s["outcome"], reason=s["reason"], touchdown=s["touchdown"],
               criteria=s["criteria"], events=s["events"], max_abs_de_deg=s["max_abs_de_deg"],
               max_de_step_deg=s["max_de_step_deg"],
               touchdown_details=s.get("touchdown_details") or {},
               nonlinear_findings=s.get("nonlinear_findings") or {},
               error=s.get("controller_traceback"))  # a controller that raised mid-flight
    return rec


#: Linear runs per batch (memory: the gust arrays are 2 x n_steps x CHUNK floats). Not a
#: speed knob: 5000 flew 10,000 PID landings in about 8 % less CPU time, but the DHP's
#: batched network evaluation (torch) rounds an aircraft's products by its place in the
#: batch, and 5 of 3000 DHP records changed in their last digits (measured).
CHUNK = 2500


def run_linear_batches(jobs: Iterable[dict], on_record: "OnRecord",
                       chunk: int = CHUNK) -> None:
    """Fly linear-plant jobs through :func:`harness.runner.run_batch` in this process.

    Jobs are grouped by :func:`harness.runner.batch_key` (they may differ in the per-run
    values: initial state, glideslope, wind, gusts) and a group flies as soon as it holds
    ``chunk`` jobs (the rest at the end), so ``jobs`` may be a generator of any length: at
    most ``chunk`` jobs a group are held. A group's k-th batch is its k-th ``chunk`` jobs in
    the order given, whatever else the stream holds. The records are those
    :func:`execute_job` gives (an aircraft's numbers do not depend on the batch it flies in).
    A job that cannot be parsed, or a batch that raises, falls back to :func:`execute_job`
    per job, which records the crash.
    """
    from harness.runner import run_batch

    groups: dict[tuple, list] = {}
    plans = _Plans()
    crash = set(os.environ.get(CRASH_ENV, "").split(","))

    def fly(part: list) -> None:
        try:
            results = run_batch([sc for _, sc, _ in part], "linear", log=False)
        except Exception:  # noqa: BLE001
            for j, _, _ in part:
                on_record(execute_job(j))
            return
        for (j, _, text), res in zip(part, results):
            rec = Record(_fill_record(record_head(j, text), res.summary))  # the store: JSON
            rec.scenario_text = text
            on_record(rec)

    for j in jobs:
        try:
            if j["run_id"] in crash:
                raise RuntimeError("injected crash")
            sc, key, text = plans.parse(j)  # the text is hashed, and the record holds it
        except Exception:  # noqa: BLE001 - recorded by the per-run path
            on_record(execute_job(j))
            continue
        grp = groups.setdefault(key, [])
        grp.append((j, sc, text))
        if len(grp) >= chunk:
            fly(grp)
            groups[key] = []
    for grp in groups.values():
        if grp:
            fly(grp)


def _no_touchdown_verdicts(job: dict) -> dict:
    try:
        from harness.verify.criteria import judge, resolve_criteria

        return judge(None, resolve_criteria(job["scenario"]["criteria"], file="<run>"))
    except Exception:  # noqa: BLE001
        return {}


def crash_record(job: dict, reason: str) -> dict:
    rec = record_head(job)
    rec.update(outcome="crashed", reason=reason, touchdown=None,
               criteria=_no_touchdown_verdicts(job), events=[], max_abs_de_deg=None,
               touchdown_details={}, nonlinear_findings={}, error=reason)
    return _jsonable(rec)


# ---------------------------------------------------------------- the store
def claim(store: Store, camp: Campaign, n_jobs: int) -> None:
    """Write the folder's ``campaign.json``, or refuse a folder of a different campaign."""
    store.claim({"name": camp.name, "hash": camp.hash, "campaign": camp.resolved,
                 "campaign_file": camp.file, "base_scenario": camp.base.resolved,
                 "seed_derivation": "gust seed: SeedSequence([seed, index]).generate_state(1, "
                 "uint64)[0] >> 1; dispersion key j: default_rng(SeedSequence([seed, index, "
                 "1 + j]))", "n_jobs": n_jobs}, file_hash=camp.hash)


# ---------------------------------------------------------------- executors
OnRecord = Callable[[dict], None]


def _ignore_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    os.environ.setdefault("JSBSIM_DEBUG", "0")


def run_serial(jobs: Iterable[dict], on_record: OnRecord) -> None:
    for j in jobs:
        on_record(execute_job(j))


#: Jobs in flight per worker of the pool or Dask: enough to keep every worker busy while the
#: campaign process writes records, few enough that the plan is not held (a generator).
IN_FLIGHT_PER_WORKER = 8


def run_process_pool(jobs: Iterable[dict], on_record: OnRecord, workers: int) -> None:
    """A local process pool fed ``workers`` x :data:`IN_FLIGHT_PER_WORKER` jobs at a time from
    ``jobs`` (a generator is read as jobs finish); a worker death (BrokenProcessPool)
    restarts the pool and the unfinished jobs are resubmitted; a job lost in two pool
    breaks is recorded as crashed."""
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    source = iter(jobs)
    retry: list[dict] = []
    strikes: dict[str, int] = {}
    window = max(1, workers) * IN_FLIGHT_PER_WORKER
    while True:
        pending = sorted(retry, key=lambda j: j["run_id"])
        retry = []
        pool = ProcessPoolExecutor(max_workers=workers, initializer=_ignore_sigint)
        futs: dict = {}
        broken = False
        try:
            while True:
                while len(futs) < window and not broken:
                    j = pending.pop(0) if pending else next(source, None)
                    if j is None:
                        break
                    futs[pool.submit(execute_job, j)] = j
                if not futs:
                    break
                finished, _ = wait(futs, return_when=FIRST_COMPLETED)
                for f in sorted(finished, key=lambda f: futs[f]["run_id"]):
                    j = futs.pop(f)
                    try:
                        rec = f.result()
                    except BrokenProcessPool:
                        broken = True
                        strikes[j["run_id"]] = strikes.get(j["run_id"], 0) + 1
                        if strikes[j["run_id"]] >= 2:
                            rec = crash_record(j, "worker process died (BrokenProcessPool)")
                        else:
                            retry.append(j)
                            continue
                    on_record(rec)
        except BaseException:
            for p in list(getattr(pool, "_processes", {}).values()):
                p.terminate()
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown(wait=True)
        retry += pending  # taken from the plan but not submitted before the break
        if not retry:
            return


def run_dask(jobs: Iterable[dict], on_record: OnRecord, address: str) -> None:
    """Through an existing Dask distributed scheduler at ``address``: up to
    :data:`IN_FLIGHT_PER_WORKER` jobs per worker thread in flight, taken from ``jobs`` and
    submitted as one ``map`` each time half of them have finished (a submission per job cost
    the scheduler about 20 ms each, measured: a worker's share of a 2-core machine)."""
    from dask.distributed import Client, as_completed

    try:
        client = Client(address, timeout="20s")
    except Exception as exc:  # noqa: BLE001
        raise InputError("<command line>", "--scheduler", "a reachable Dask scheduler address",
                         f"{address} ({type(exc).__name__}: {exc})") from None
    source = iter(jobs)
    by_key: dict = {}
    stamp = f"{os.getpid()}-{time.time_ns()}"

    def submit(n: int) -> list:
        part = list(itertools.islice(source, n))
        if not part:
            return []
        futs = client.map(execute_job, part, pure=False,
                          key=[f"autoland-{j['run_id']}-{stamp}" for j in part])
        by_key.update({f.key: j for f, j in zip(futs, part)})
        return futs

    try:
        window = max(1, sum((client.nthreads() or {}).values())) * IN_FLIGHT_PER_WORKER
        done = as_completed(submit(window))
        for f in done:
            j = by_key.pop(f.key)
            try:
                rec = f.result()
            except Exception as exc:  # noqa: BLE001 - e.g. KilledWorker
                rec = crash_record(j, f"dask: {type(exc).__name__}: {exc}")
            on_record(rec)
            f.release()
            if len(by_key) <= window // 2:
                done.update(submit(window - len(by_key)))
    except BaseException:
        if by_key:
            client.cancel(list(by_key))
        raise
    finally:
        client.close()


# ---------------------------------------------------------------- the campaign
class _Stopped(BaseException):
    """Raised in the linear batches' thread by a record that comes after the campaign was
    stopped (an interrupt, or the other executor failing)."""


#: New objects between collections of the youngest generation while a campaign flies.
GC_YOUNG_OBJECTS = 50_000


def run_campaign(camp: Campaign, out_dir: Path, *, workers: int | None = None,
                 scheduler: str | None = None, batch: bool = True, quiet: bool = False,
                 progress: bool | None = None,
                 finish: Callable[[Campaign, Path, list[dict]], dict] | None = None) -> dict:
    """Fly every missing run of ``camp`` into ``out_dir``; return the statistics.

    ``workers``: process-pool size (default ``os.cpu_count()``; 0 = in this process).
    ``scheduler``: a Dask scheduler address instead of the pool. ``batch`` (default): the
    linear-plant jobs fly in this process as batches of the one runner
    (:func:`run_linear_batches`); JSBSim jobs (one aircraft per run) go to the pool or Dask.
    ``batch=False`` sends every job to the pool/Dask one by one (the same records).
    ``finish``: what to make of the complete records (default :func:`finish_campaign`:
    summary, statistics, report; an envelope passes its own, which is given the records).

    The plan is made as it flies (:meth:`Campaign.iter_jobs`: a job at a time), the records
    go to the store as they come and are not held: what stays in memory is one batch a
    group, the jobs in flight and the summary table (:class:`SummaryTable`, about 200 bytes
    a run), whatever the number of runs.
    """
    # What this process holds by now (modules, torch, the campaign) is not garbage the
    # cycle collector must find while the campaign flies: frozen, its full collections walk
    # only what the campaign makes (they took 1.1 s of a 3 x 10,000 linear campaign,
    # measured); unfrozen at the end, so a caller's own garbage is collected as before.
    # The youngest generation is collected every 50,000 new objects instead of 700: the
    # campaign's jobs and records are dicts without cycles (the 848 collections of a
    # 3 x 10,000 linear campaign took 0.3 to 0.4 s and freed 57 objects; 44 collections
    # now, 0.1 s, measured).
    gc.freeze()
    threshold = gc.get_threshold()
    gc.set_threshold(max(threshold[0], GC_YOUNG_OBJECTS), *threshold[1:])
    try:
        return _run_campaign(camp, out_dir, workers=workers, scheduler=scheduler, batch=batch,
                             quiet=quiet, progress=progress, finish=finish)
    finally:
        gc.set_threshold(*threshold)
        gc.unfreeze()


def _run_campaign(camp: Campaign, out_dir: Path, *, workers, scheduler, batch, quiet,
                  progress, finish) -> dict:
    from tqdm import tqdm

    from harness.campaign.stats import SummaryTable

    store = Store(out_dir)
    n_jobs = camp.n_jobs
    claim(store, camp, n_jobs)
    have = store.index()  # run_id -> scenario hash of its last record
    kept: set[str] = set()  # the runs whose record holds (the plan's scenario)

    def todo(plants: tuple[str, ...]) -> Iterator[dict]:
        for j in camp.iter_jobs(plants):
            h = have.get(j.run_id)
            if h is not None and h == scenario_hash(j.scenario):
                kept.add(j.run_id)
                continue
            yield j.to_dict()

    if progress is None:
        progress = not quiet and sys.stderr.isatty()
    bar = tqdm(total=n_jobs, unit="run", file=sys.stderr, disable=not progress,
               smoothing=0.1, desc=camp.name)
    table = SummaryTable(list(camp.base.criteria)) if finish is None else None
    lock = threading.Lock()  # the linear batches may record from their own thread
    stopped = False

    def on_record(rec: dict) -> None:
        with lock:
            if stopped:
                raise _Stopped
            store.write(rec, scenario_text=getattr(rec, "scenario_text", None))  # not held
            if table is not None:
                table.add_record(rec)
            bar.update(1)

    plants = tuple(camp.resolved["plants"])
    others = tuple(p for p in plants if p != "linear") if batch else plants
    linear = batch and "linear" in plants
    thread, failed = None, []
    try:
        if linear and others and (scheduler or workers != 0):
            # the linear batches fly in this process while the pool's or Dask's workers fly
            # the other runs (else a core waits while they fly, before the pool starts)
            def fly_linear() -> None:
                try:
                    run_linear_batches(todo(("linear",)), on_record, CHUNK)
                except BaseException as exc:  # noqa: BLE001 - re-raised by the caller
                    failed.append(exc)

            thread = threading.Thread(target=fly_linear, name="linear batches", daemon=True)
            thread.start()
        elif linear:
            run_linear_batches(todo(("linear",)), on_record, CHUNK)
        if others:
            rest = todo(others)
            if scheduler:
                run_dask(rest, on_record, scheduler)
            elif workers == 0:
                run_serial(rest, on_record)
            else:
                run_process_pool(rest, on_record, workers or os.cpu_count() or 1)
        if thread is not None:
            thread.join()
            if failed and not isinstance(failed[0], _Stopped):
                raise failed[0]
    except KeyboardInterrupt:
        with lock:
            stopped = True  # the linear thread's next record ends it; nothing more is written
            bar.close()
            store.close()
        print(f"autoland: interrupted; {len(store.index())} of {n_jobs} runs finished and "
              f"kept in {store.records_dir}; run the same command again to resume",
              file=sys.stderr)
        raise
    except BaseException:
        with lock:
            stopped = True
        raise
    finally:
        with lock:
            store.close()
    bar.update(len(kept))
    bar.close()
    if table is None:  # an envelope's finish: the records of the plan, in plan order
        recs = {r["run_id"]: r for r in store.iter_records()}
        return finish(camp, out_dir, [recs[j.run_id] for j in camp.iter_jobs()])
    for rec in store.iter_records(kept):  # the runs flown before this process
        table.add_record(rec)
    return finish_campaign(camp, out_dir, table)


#: Rows of the summary Parquet a row group (written a group at a time).
SUMMARY_BLOCK = 100_000


def finish_campaign(camp: Campaign, out_dir: Path, records) -> dict:
    """Summary CSV and Parquet, statistics JSON and the report from the complete set of
    records (a list of records, or the :class:`SummaryTable` of their rows)."""
    from harness.campaign.parquet import write_parquet_blocks
    from harness.campaign.stats import SummaryTable, statistics

    crit = camp.base.criteria
    table = records
    if not isinstance(table, SummaryTable):
        table = SummaryTable(list(crit))
        for r in records:
            table.add_record(r)
    order = table.order()
    table.write_csv(out_dir / "summary.csv", order)
    write_parquet_blocks(out_dir / "summary.parquet", table.columns,
                         ({c: table.column(c, order[a:a + SUMMARY_BLOCK]) for c in table.columns}
                          for a in range(0, max(len(order), 1), SUMMARY_BLOCK)))
    stats = statistics(table, crit)
    payload = {"campaign": camp.name, "campaign_hash": camp.hash, "n_runs": len(table),
               "criteria_bound": "two-sided 95 % Clopper-Pearson upper bound",
               "groups": stats, "files": {"summary_csv": str(out_dir / "summary.csv"),
                                          "summary_parquet": str(out_dir / "summary.parquet"),
                                          "records": str(out_dir / "records")}}
    if camp.resolved["outputs"]["plots"]:
        from harness.campaign.report import write_report

        payload["files"].update(write_report(camp, out_dir, list(table.rows(order)), stats,
                                             crit, html=camp.resolved["outputs"]["report"]))
    write_atomic(out_dir / "statistics.json", json.dumps(payload, indent=2) + "\n")
    payload["files"]["statistics_json"] = str(out_dir / "statistics.json")
    return payload


# ---------------------------------------------------------------- rerun
def _close(a, b, tol: float = 1e-9) -> bool:
    """Equal, numbers within ``tol``: a campaign flies linear runs in batches, and the DHP's
    float64 torch products may round the last bit differently in a batch than alone."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k], tol) for k in a)
    if isinstance(a, float) and isinstance(b, float) and not isinstance(a, bool):
        return a == b or abs(a - b) <= tol
    return a == b


def rerun(out_dir: Path, run_id: str, dest: Path | None = None) -> dict:
    """Fly one recorded run again from its saved resolved scenario.

    Writes ``<dest>/<run_id>.yaml`` (the scenario exactly as the campaign flew it) and the run's
    CSV/JSON/PNGs through :func:`harness.outputs.files.write_run`, i.e. what
    ``autoland run <dest>/<run_id>.yaml --plant <plant>`` gives. Returns the new summary and
    whether it matches the record.
    """
    import yaml

    from harness.outputs.files import write_run
    from harness.runner import run

    store = Store(out_dir)
    rec = store.load(run_id)
    if rec is None:
        raise InputError(str(store.records_dir), "<run id>",
                         "a finished run of this campaign", f"{run_id} (no such run record)")
    dest = Path(dest) if dest else Path(out_dir) / "rerun" / run_id
    dest.mkdir(parents=True, exist_ok=True)
    yml = dest / f"{run_id}.yaml"
    write_atomic(yml, yaml.safe_dump(rec["scenario"], sort_keys=False))
    sc = load_scenario(yml)
    if sc.hash != rec["scenario_hash"]:
        raise InputError(str(yml), "<file>", f"scenario hash {rec['scenario_hash'][:12]}",
                         sc.hash[:12])
    res = run(sc, rec["plant"])
    files = write_run(res, dest)
    new = _jsonable(res.summary)
    same = (new["outcome"] == rec["outcome"] and _close(new["touchdown"], rec["touchdown"])
            and _close(new["criteria"], rec["criteria"]))
    return {"run_id": run_id, "plant": rec["plant"], "scenario": str(yml),
            "matches_record": same, "summary": new, "recorded_outcome": rec["outcome"],
            "files": files}
