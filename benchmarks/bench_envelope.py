"""The paper envelope as a user runs it: ``autoland envelope`` on the local pool, and the same
envelope through a Dask ``LocalCluster`` on this machine, with the verdicts compared.

    .venv/bin/python benchmarks/bench_envelope.py               # 3 seeds a cell (make bench)
    .venv/bin/python benchmarks/bench_envelope.py --seeds 30    # the committed envelope
    .venv/bin/python benchmarks/bench_envelope.py --seeds 30 --dask

Each run is ``autoland envelope envelopes/paper_designs.yaml --workers 2 --quiet`` as a child
process into a temporary folder: wall-clock time, and the CPU time (user + system) and largest
resident memory of the processes it ran (the largest of all the runs so far: the
``RUSAGE_CHILDREN`` maximum). ``--dask`` starts a ``LocalCluster`` of 2 worker
processes with one thread each in this process (ports on 127.0.0.1 only) and runs the same
command with ``--scheduler`` at its address; the JSBSim landings then fly on the cluster's
workers, the linear batches and the records in the command's process. The two runs'
``verdicts.md`` must be identical; with 30 seeds (the file's own) both must also be the
committed ``envelopes/results/verdicts.md``. Target (full envelope, 2 workers): 4 minutes.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
ENVELOPE = REPO / "envelopes" / "paper_designs.yaml"
COMMITTED = REPO / "envelopes" / "results" / "verdicts.md"
TARGET_S = 240.0


def _autoland() -> str:
    exe = Path(sys.executable).with_name("autoland")
    return str(exe) if exe.exists() else "autoland"


def flown(out: Path, seeds: int, workers: int, scheduler: str | None = None) -> dict:
    """One whole ``autoland envelope`` process: its times, memory and verdicts."""
    cmd = [_autoland(), "envelope", str(ENVELOPE), "--workers", str(workers), "--quiet",
           "--out", str(out)]
    if seeds != 30:
        cmd += ["--seeds", str(seeds)]
    if scheduler:
        cmd += ["--scheduler", scheduler]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=dict(
        os.environ, JSBSIM_DEBUG="0"))
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stderr[-2000:]}")
    return {"wall_s": wall, "verdicts": (out / "verdicts.md").read_text()}


def _children_cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3, help="seeds per cell (the file's: 30)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--dask", action="store_true", help="also through a Dask LocalCluster")
    a = ap.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as d:
        # CPU and memory of the processes run, reaped: the command's (with its pool), and
        # for Dask also the cluster's worker processes (children of this one).
        c0 = _children_cpu_s()
        pool = flown(Path(d) / "pool", a.seeds, a.workers)
        pool["cpu_s"] = _children_cpu_s() - c0
        pool["maxrss_mib"] = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
        rows.append(("local pool", pool))
        if a.dask:
            from dask.distributed import LocalCluster

            c0 = _children_cpu_s()
            with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                              host="127.0.0.1", dashboard_address=None) as cluster:
                dask = flown(Path(d) / "dask", a.seeds, a.workers, cluster.scheduler_address)
            dask["cpu_s"] = _children_cpu_s() - c0
            dask["maxrss_mib"] = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.
            rows.append(("Dask LocalCluster", dask))
    landings = "9900" if a.seeds == 30 else f"{a.seeds} seeds a cell"
    print(f"autoland envelope envelopes/paper_designs.yaml ({landings}), {a.workers} workers; "
          f"load average {os.getloadavg()[0]:.2f}")
    print(f"{'executor':<18}  {'wall':>9}  {'CPU':>9}  {'largest process':>15}  verdicts")
    for name, r in rows:
        if a.seeds == 30:
            same = ("= committed" if r["verdicts"] == COMMITTED.read_text()
                    else "DIFFER from committed")
        else:
            same = ("= local pool" if r["verdicts"] == pool["verdicts"]
                    else "DIFFER from the local pool")
        print(f"{name:<18}  {r['wall_s']:8.1f}s  {r['cpu_s']:8.1f}s  {r['maxrss_mib']:11.0f} MiB"
              f"  {same}")
    if a.seeds == 30:
        ok = pool["wall_s"] <= TARGET_S
        print(f"target: the full envelope within {TARGET_S / 60:.0f} min on {a.workers} workers "
              f"{'OK' if ok else 'MISSED'}")
    if len(rows) == 2 and rows[1][1]["verdicts"] != pool["verdicts"]:
        print("the Dask run's verdicts differ from the local pool's")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
