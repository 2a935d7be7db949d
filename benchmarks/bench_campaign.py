"""Campaign throughput: JSBSim landings with 1 and 2 workers (parallel efficiency t1/(2 t2)),
the vectorised linear batch and the per-run linear path, printed as one table; and a whole
``autoland campaign`` process of 3 x 10,000 linear landings against its flying alone.

    .venv/bin/python benchmarks/bench_campaign.py [--jsbsim-n 1000] [--batch-n 10000]
                                                  [--linear-n 200] [--whole-n 10000]
    .venv/bin/python benchmarks/bench_campaign.py --only-whole   # the last comparison only
    .venv/bin/python benchmarks/bench_campaign.py --profile-whole  # where that campaign's time goes
    .venv/bin/python benchmarks/bench_campaign.py --largest 100000 # 3 x N landings: time, memory
    .venv/bin/python benchmarks/bench_campaign.py --dask [N]       # pool vs Dask scheduler/workers

**Whole campaign against flying** (target <= 1.5): ``autoland campaign`` of
``campaigns/compare_controllers_linear.yaml`` (PID, LQR, DHP; Dryden gusts and dispersions)
with ``runs`` = ``--whole-n``, 1 worker, plots off, as a child process: its CPU time (user +
system, ``getrusage``) and peak resident memory. *Flying alone*: the same jobs' scenarios,
parsed beforehand, flown through :func:`harness.runner.run_batch` in the campaign's chunks
in this process, CPU time of the ``run_batch`` calls only.

``--profile-whole``: cProfile of that whole campaign (in this process, through the CLI's
entry point), by cumulative and by own time. ``--largest N``: a whole campaign of 3 x ``N``
linear landings as a child process, wall and CPU seconds and peak memory (3 x 100,000 takes
about 4 minutes here, so it is not part of the default run). ``--dask [N]``: the JSBSim
campaign of ``N`` runs on the local pool and through ``--scheduler`` on ``dask scheduler`` /
``dask worker`` processes on 127.0.0.1, 1 and 2 workers, records compared
(:func:`dask_scale_out`).

Each figure is a whole ``run_campaign`` (plan, up-front validation, flying, atomic per-run
records, summary and statistics; plots off) of campaigns/pid_jsbsim_small.yaml or
campaigns/pid_linear_1000.yaml with ``runs`` overridden. A smaller N is scaled linearly to the
target N and labelled "scaled". Targets: 1000 JSBSim <= 120 s with 2 workers,
efficiency >= 85 %, batch of 10,000 <= 10 s.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
os.environ.setdefault("JSBSIM_DEBUG", "0")

from harness.campaign.execute import run_campaign  # noqa: E402
from harness.campaign.spec import load_campaign  # noqa: E402
from linear_model.paths import resolve_path  # noqa: E402


def campaign(src: str, runs: int, tmp: Path):
    path = REPO / "campaigns" / src
    spec = yaml.safe_load(path.read_text())
    spec.update(runs=runs, outputs={"plots": False, "report": False},
                base_scenario=str(resolve_path(spec["base_scenario"], kind="scenario",
                                               file=str(path), key="base_scenario")))
    f = tmp / f"{runs}_{src}"
    f.write_text(yaml.safe_dump(spec))
    return load_campaign(f)


def timed(camp, out: Path, **kw) -> float:
    t = time.perf_counter()
    run_campaign(camp, out, quiet=True, **kw)
    return time.perf_counter() - t


def whole_vs_flying(n: int, tmp: Path) -> list[tuple]:
    """CPU seconds of a whole 3 x ``n`` linear campaign process, of its flying alone, and
    the process's peak memory (see module docstring)."""
    import resource
    import subprocess

    from harness.campaign.execute import CHUNK
    from harness.runner import batch_key, run_batch
    from harness.scenario import parse_scenario

    camp = campaign("compare_controllers_linear.yaml", n, tmp)
    jobs = [j.to_dict() for j in camp.jobs()]
    groups: dict = {}
    for j in jobs:
        sc = parse_scenario(j["scenario"], file=j["scenario_file"], base_dir=Path(j["base_dir"]))
        groups.setdefault((batch_key(sc.resolved), str(sc.aircraft.path)), []).append(sc)
    fly = 0.0
    for grp in groups.values():
        for a in range(0, len(grp), CHUNK):
            t = time.process_time()
            run_batch(grp[a:a + CHUNK], "linear", log=False)
            fly += time.process_time() - t
    del groups
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([sys.executable, "-m", "harness.cli", "campaign", camp.file, "--out",
                        str(tmp / "whole"), "--workers", "1", "--quiet"], cwd=REPO,
                       capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode not in (0, 1):
        raise RuntimeError(p.stderr)
    whole = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    mem = after.ru_maxrss / 1024  # KiB on Linux
    return [(f"3 x {n:,} linear landings, flying alone (run_batch)", fly, ""),
            (f"3 x {n:,} linear landings, whole autoland campaign, 1 worker", whole,
             f"peak RSS {mem:.0f} MiB"),
            ("ratio whole campaign / flying", None,
             f"{whole / fly:.2f} (target <= 1.5 {'OK' if whole / fly <= 1.5 else 'MISSED'})")]


def largest(n: int, tmp: Path) -> list[tuple]:
    """A whole ``autoland campaign`` of 3 x ``n`` linear landings (1 worker, plots off) as a
    child process: wall and CPU seconds, peak resident memory (``getrusage`` maxrss), and
    the records it left (read back through the store's index)."""
    import resource
    import subprocess

    from harness.campaign.records import Store

    camp = campaign("compare_controllers_linear.yaml", n, tmp)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "harness.cli", "campaign", camp.file, "--out",
                        str(tmp / "largest"), "--workers", "1", "--quiet"], cwd=REPO,
                       capture_output=True, text=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode not in (0, 1):
        raise RuntimeError(p.stderr)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    store = Store(tmp / "largest")
    n_rec, n_shards = len(store.index()), len(store.shards())
    return [(f"3 x {n:,} linear landings, whole autoland campaign, 1 worker: wall", wall, ""),
            ("  the same: CPU (user + system)", cpu,
             f"peak RSS {after.ru_maxrss / 1024:.0f} MiB; {n_rec:,} records in "
             f"{n_shards} shards; {cpu / (3 * n) * 1e3:.2f} ms CPU a landing")]


def _free_port() -> int:
    import socket

    with socket.socket() as sk:
        sk.bind(("127.0.0.1", 0))
        return sk.getsockname()[1]


def _cli_campaign(camp, out: Path, *args: str) -> tuple[float, int]:
    """Wall seconds of ``autoland campaign`` of ``camp`` into ``out`` as a child process."""
    import subprocess

    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "harness.cli", "campaign", camp.file, "--out",
                        str(out), "--quiet", *args], cwd=REPO, capture_output=True, text=True,
                       env=dict(os.environ, JSBSIM_DEBUG="0"))
    if p.returncode not in (0, 1):
        raise RuntimeError(p.stderr)
    return time.perf_counter() - t, p.returncode


def dask_scale_out(n: int, tmp: Path) -> list[tuple]:
    """The JSBSim campaign ``campaigns/pid_jsbsim_small.yaml`` with ``runs`` = ``n`` as
    ``autoland campaign`` processes: on the local pool with 1 and 2 workers, and through
    ``--scheduler`` on a Dask scheduler and 1, then 2, single-threaded worker processes
    started with Dask's own command line (``dask scheduler`` / ``dask worker``, bound to
    127.0.0.1) as a cluster's machines would run them. Every run's records must equal the
    local pool's; prints wall seconds, landings a second, the CPU seconds of the processes
    that ran (the campaign process and its pool, or it and the Dask workers with their
    start-up) and the parallel efficiency t1 / (2 t2) of each executor. The scheduler and
    workers are stopped at the end (each started as the leader of its own process group,
    stopped by it)."""
    import signal
    import subprocess

    from dask.distributed import Client

    from harness.campaign.records import Store

    camp = campaign("pid_jsbsim_small.yaml", n, tmp)
    dask = str(Path(sys.executable).with_name("dask"))
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    env = dict(os.environ, JSBSIM_DEBUG="0")
    procs: list[subprocess.Popen] = []

    def start(*args: str) -> subprocess.Popen:
        p = subprocess.Popen([dask, *args], cwd=REPO, env=env, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, process_group=0)
        procs.append(p)
        return p

    def stop(p: subprocess.Popen) -> None:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)  # its process group: the nanny and its worker
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()

    import resource

    def children_cpu() -> float:
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        return r.ru_utime + r.ru_stime

    times: dict[str, float] = {}
    cpu: dict[str, float] = {}  # the campaign process, its pool or its Dask workers
    try:
        for k in (1, 2):
            c0 = children_cpu()
            times[f"pool {k}"], _ = _cli_campaign(camp, tmp / f"pool{k}", "--workers", str(k))
            cpu[f"pool {k}"] = children_cpu() - c0
        start("scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard")
        for k in (1, 2):
            c0 = children_cpu()
            w = start("worker", addr, "--nworkers", str(k), "--nthreads", "1", "--host",
                      "127.0.0.1", "--no-dashboard", "--local-directory", str(tmp / "dask"))
            with Client(addr, timeout="60s") as c:
                c.wait_for_workers(k, timeout=120)
            times[f"dask {k}"], _ = _cli_campaign(camp, tmp / f"dask{k}", "--scheduler", addr)
            stop(w)  # its CPU (start-up included) is counted once it has exited
            cpu[f"dask {k}"] = children_cpu() - c0
    finally:
        for p in reversed(procs):
            stop(p)
    ref = Store(tmp / "pool1").records()
    same = {k: Store(tmp / k.replace(" ", "")).records() == ref for k in times}
    if not all(same.values()):
        raise AssertionError(f"records differ from the 1-worker pool's: {same}")
    rows = []
    for ex in ("pool", "dask"):
        t1, t2 = times[f"{ex} 1"], times[f"{ex} 2"]
        what = "local process pool" if ex == "pool" else f"Dask --scheduler {addr}"
        c1, c2 = cpu[f"{ex} 1"], cpu[f"{ex} 2"]
        rows += [(f"{n} JSBSim landings, {what}, 1 worker", t1,
                  f"{n / t1:.2f} landings/s; CPU {c1:.1f} s"),
                 (f"{n} JSBSim landings, {what}, 2 workers", t2,
                  f"{n / t2:.2f} landings/s; CPU {c2:.1f} s"),
                 (f"  parallel efficiency t1/(2 t2), {ex}", None, f"{t1 / (2 * t2):.1%}")]
    rows.append(("records of every run equal the 1-worker pool's", None,
                 f"{len(ref)} records: yes"))
    return rows


def profile_whole(n: int, tmp: Path, top: int) -> None:
    """cProfile of a whole ``autoland campaign`` of 3 x ``n`` linear landings (1 worker,
    plots off), in this process through the CLI's entry point: the functions by cumulative
    and by own time."""
    import cProfile
    import contextlib
    import io
    import pstats

    from harness.cli import main as cli

    camp = campaign("compare_controllers_linear.yaml", n, tmp)
    prof = cProfile.Profile()
    with contextlib.redirect_stdout(io.StringIO()):
        prof.runcall(cli, ["campaign", camp.file, "--out", str(tmp / "profiled"), "--workers",
                           "1", "--quiet"])
    st = pstats.Stats(prof, stream=sys.stdout)
    st.sort_stats("cumulative").print_stats(top)
    st.sort_stats("tottime").print_stats(top)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--jsbsim-n", type=int, default=1000)
    ap.add_argument("--batch-n", type=int, default=10000)
    ap.add_argument("--linear-n", type=int, default=200)
    ap.add_argument("--whole-n", type=int, default=10000)
    ap.add_argument("--only-whole", action="store_true")
    ap.add_argument("--profile-whole", action="store_true",
                    help="cProfile the whole campaign of 3 x --whole-n (no timings)")
    ap.add_argument("--top", type=int, default=40, help="rows of --profile-whole's tables")
    ap.add_argument("--largest", type=int, metavar="N",
                    help="only a whole campaign of 3 x N linear landings: time and memory")
    ap.add_argument("--dask", type=int, nargs="?", const=150, metavar="N",
                    help="only the JSBSim campaign of N runs (default 150) on the local pool "
                    "and on Dask scheduler/worker processes, 1 and 2 workers")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        if a.profile_whole:
            profile_whole(a.whole_n, tmp, a.top)
            return 0
        if a.largest:
            _print(largest(a.largest, tmp))
            return 0
        if a.dask:
            _print(dask_scale_out(a.dask, tmp))
            return 0
        rows += whole_vs_flying(a.whole_n, tmp)
        if a.only_whole:
            _print(rows)
            return 0
        js = campaign("pid_jsbsim_small.yaml", a.jsbsim_n, tmp)
        t1 = timed(js, tmp / "js1", workers=1)
        t2 = timed(js, tmp / "js2", workers=2)
        sc = 1000 / a.jsbsim_n
        lab = "" if a.jsbsim_n == 1000 else f" (N={a.jsbsim_n}, scaled x{sc:g})"
        rows += [(f"1000 JSBSim landings, 1 worker{lab}", t1 * sc, ""),
                 (f"1000 JSBSim landings, 2 workers{lab}", t2 * sc, "<= 120 s"),
                 ("parallel efficiency t1/(2 t2)", None, f"{t1 / (2 * t2):.1%} (>= 85 %)")]
        lb = campaign("pid_linear_1000.yaml", a.batch_n, tmp)
        tb = timed(lb, tmp / "batch")
        scb = 10000 / a.batch_n
        lab = "" if a.batch_n == 10000 else f" (N={a.batch_n}, scaled x{scb:g})"
        rows.append((f"10,000 linear gusty landings, whole campaign (batch){lab}", tb * scb,
                     "<= 10 s"))
        ll = campaign("pid_linear_1000.yaml", a.linear_n, tmp)
        tl = timed(ll, tmp / "lin", workers=2, batch=False)
        rows.append((f"10,000 linear landings, per-run, 2 workers (N={a.linear_n}, scaled "
                     f"x{10000 / a.linear_n:g})", tl * 10000 / a.linear_n,
                     f"batch speed-up {tl * 10000 / a.linear_n / (tb * scb):.1f}x"))
    _print(rows)
    return 0


def _print(rows: list[tuple]) -> None:
    print(f"cpu_count = {os.cpu_count()}, load average {os.getloadavg()[0]:.2f} at the end; "
          "the whole-campaign rows are CPU seconds, the others wall seconds")
    w = max(len(r[0]) for r in rows)
    print(f"{'benchmark':<{w}}  {'s':>8}  target / note")
    for name, t, note in rows:
        print(f"{name:<{w}}  {'' if t is None else f'{t:8.1f}':>8}  {note}")


if __name__ == "__main__":
    sys.exit(main())
