"""DHP training times and final errors against Riccati, both engines side by side.

Run: ``.venv/bin/python benchmarks/bench_dhp.py [--skip-multi] [--skip-single]``.
Glideslope and flare are both trained; times include both. Prints one line per run:

* the single-trajectory configs (``configs/dhp_single_2p75.yaml``, the default and the
  paper's architecture);
* ``configs/dhp_margin.yaml`` and ``configs/dhp_multi_2to7.yaml`` (10^6 points x 17 cycles,
  the paper's size) with ``training.engine: reference`` (the committed checkpoints' engine:
  the line says whether the retrained weights are bit-identical to the committed ones) and
  ``fused`` (:mod:`linear_model.dhp.fused`), against the 60 s target;
* the paper-size multi with eq. 3.9 alone and one critic sweep.

``--engine fused`` (without ``--profile``): only the paper-size rows of the fused engine.

Times are the process's CPU time (all its threads) and the wall time, with the load average
beside them: on a shared machine the wall time depends on the other work.

``--profile [CONFIG] [--engine reference|fused]``: cProfile's and torch.profiler's top entries
for a reduced run of CONFIG (default ``configs/dhp_margin.yaml``; 10^5 points, 2 cycles, one
thread).

``--split [CONFIG] [--engine ...] [--points N] [--cycles K]``: where a run's time goes, on the
config's threads, unprofiled: the L-BFGS closures (fused engine), the Python of the fits
between them, the critic targets, the action targets (Newton), the training sets, the rest.
"""

from __future__ import annotations

import os

# Before torch loads OpenMP (as the autoland command does): idle threads sleep, not spin.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import argparse  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import torch  # noqa: E402
import yaml  # noqa: E402
from safetensors.torch import load_file  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from harness.training.dhp import run_train  # noqa: E402
from linear_model.dhp.checkpoint import TENSORS, load  # noqa: E402

TARGET_S = 60.0  # paper-size training, either multi config, on this 2-core machine


def _load_average() -> str:
    return "load average %.2f %.2f %.2f" % os.getloadavg()


def _config(config: str, override: dict, d: str) -> Path:
    raw = yaml.safe_load((ROOT / config).read_text())
    for k, v in override.items():
        if isinstance(v, dict):
            raw.setdefault(k, {}).update(v)
        else:
            raw[k] = v
    cfg = Path(d, Path(config).name)
    cfg.write_text(yaml.safe_dump(raw))
    return cfg


def train(config: str, **override) -> dict:
    """Train ``config`` with ``override`` in a temporary folder: times, errors, bit check."""
    with tempfile.TemporaryDirectory() as d:
        cfg = _config(config, override, d)
        out = Path(d, "out")
        c0, t0 = time.process_time(), time.perf_counter()
        run_train(str(cfg), str(out), quiet=True)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        meta, _ = load(out)
        committed = ROOT / "checkpoints" / yaml.safe_load((ROOT / config).read_text())["output"]
        same = None
        if not override and (committed / TENSORS).is_file():
            a, b = load_file(str(out / TENSORS)), load_file(str(committed / TENSORS))
            same = a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    return {"wall": wall, "cpu": cpu, "errors": meta["final_errors"], "identical": same,
            "load": _load_average()}


def _errors(fe: dict) -> str:
    return "  ".join(f"{m}: costate {fe[m]['costate_error']:.4f} gain {fe[m]['gain_error']:.4f}"
                     for m in fe)


def row(name: str, r: dict, extra: str = "") -> None:
    same = {True: "bit-identical to the committed checkpoint",
            False: "NOT bit-identical to the committed checkpoint", None: ""}[r["identical"]]
    extra = (f"  [{same}]" if same else "") + extra
    print(f"{name:40s} wall {r['wall']:6.1f} s  cpu {r['cpu']:6.1f} s  {_errors(r['errors'])}"
          f"{extra}  ({r['load']})", flush=True)


def engines(name: str, config: str, *, reference: bool = True) -> None:
    """One config on both engines (or the fused alone): times, errors, the ratio and the 60 s
    verdict."""
    ref = train(config) if reference else None
    if ref:
        row(f"{name}, reference", ref)
    fus = train(config, training={"engine": "fused"})
    verdict = "meets" if fus["wall"] <= TARGET_S else "misses"
    ratio = (f"wall {ref['wall'] / fus['wall']:.1f}x, cpu {ref['cpu'] / fus['cpu']:.1f}x "
             "faster; " if ref else "")
    row(f"{name}, fused", fus, f"  [{ratio}{verdict} the {TARGET_S:.0f} s target]")


def split(config: str, engine: str, points: int, cycles: int) -> None:
    """Wall and CPU time of a run's parts (calls timed in place, not profiled)."""
    from linear_model.dhp import fused
    from linear_model.dhp.trainer import DHPTrainer

    acc = {}

    def timed(owner, name, key):
        f = getattr(owner, name)

        def g(*a, **k):
            c0, t0 = time.process_time(), time.perf_counter()
            try:
                return f(*a, **k)
            finally:
                e = acc.setdefault(key, [0, 0.0, 0.0])
                e[0] += 1
                e[1] += time.perf_counter() - t0
                e[2] += time.process_time() - c0
        setattr(owner, name, g)
        return f

    parts = [(fused.LeastSquares, "evaluate", "closures"), (DHPTrainer, "_fit", "fits"),
             (DHPTrainer, "critic_targets", "critic targets"),
             (DHPTrainer, "action_targets", "action targets (Newton)"),
             (DHPTrainer, "data", "training sets"), (DHPTrainer, "_use_data", "training sets")]
    saved = [(owner, name, timed(owner, name, key)) for owner, name, key in parts]
    override = {"training": {"points": points, "cycles": cycles, "engine": engine}}
    try:
        with tempfile.TemporaryDirectory() as d:
            cfg = _config(config, override, d)
            c0, t0 = time.process_time(), time.perf_counter()
            run_train(str(cfg), str(Path(d, "out")), quiet=True)
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    finally:
        for owner, name, f in saved:
            setattr(owner, name, f)
    if "closures" in acc:  # the fits' own Python: L-BFGS between the closures
        fit, clo = acc["fits"], acc["closures"]
        acc["fits"] = [fit[0], fit[1] - clo[1], fit[2] - clo[2]]
    acc["rest"] = [1, wall - sum(e[1] for e in acc.values()),
                   cpu - sum(e[2] for e in acc.values())]
    print(f"== {config}, engine {engine}, {points} points x {cycles} cycles: wall {wall:.1f} s, "
          f"cpu {cpu:.1f} s ({_load_average()})")
    names = {"fits": "fits, between the closures"}
    for key, (n, w, c) in acc.items():
        print(f"  {names.get(key, key):28s} {n:6d} calls  wall {w:7.2f} s  cpu {c:7.2f} s  "
              f"{1e3 * w / n:8.2f} ms wall a call")


def profile(config: str, engine: str) -> None:
    """cProfile and torch.profiler tables of a reduced run (10^5 points, 2 cycles)."""
    import cProfile
    import pstats

    from torch.profiler import ProfilerActivity
    from torch.profiler import profile as torch_profile

    # one thread: cProfile sees the main thread only, where the fused engine's chunks then run
    override = {"training": {"points": 100_000, "cycles": 2, "engine": engine, "threads": 1}}
    with tempfile.TemporaryDirectory() as d:
        cfg = _config(config, override, d)
        pr = cProfile.Profile()
        with torch_profile(activities=[ProfilerActivity.CPU]) as tp:
            pr.enable()
            run_train(str(cfg), str(Path(d, "out")), quiet=True)
            pr.disable()
    print(f"== cProfile: {config}, engine {engine}, 10^5 points x 2 cycles, 1 thread "
          f"({_load_average()})")
    pstats.Stats(pr, stream=sys.stdout).sort_stats("tottime").print_stats(20)
    print("== torch.profiler: operators by self CPU time")
    print(tp.key_averages().table(sort_by="self_cpu_time_total", row_limit=20))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skip-multi", action="store_true", help="only the single-trajectory runs")
    ap.add_argument("--skip-single", action="store_true", help="no single-trajectory runs")
    ap.add_argument("--profile", nargs="?", const="configs/dhp_margin.yaml", metavar="CONFIG",
                    help="profile a reduced run of CONFIG instead of benchmarking")
    ap.add_argument("--split", nargs="?", const="configs/dhp_margin.yaml", metavar="CONFIG",
                    help="time the parts of a run of CONFIG instead of benchmarking")
    ap.add_argument("--points", type=int, default=1_000_000, help="--split: points per cycle")
    ap.add_argument("--cycles", type=int, default=2, help="--split: cycles")
    ap.add_argument("--engine", choices=("reference", "fused"), default=None,
                    help="the engine --profile and --split run (default reference); without "
                    "them, fused: only the fused paper-size rows")
    args = ap.parse_args(argv)
    if args.profile:
        profile(args.profile, args.engine or "reference")
        return 0
    if args.split:
        split(args.split, args.engine or "reference", args.points, args.cycles)
        return 0
    if args.engine == "fused":
        print(f"DHP training, the fused engine; target: paper-size multi within {TARGET_S:.0f} s "
              f"wall on this machine ({os.cpu_count()} cores)", flush=True)
        engines("margin 2.5..3, 1e6 x 17", "configs/dhp_margin.yaml", reference=False)
        engines("multi 2..7, 1e6 x 17 (paper size)", "configs/dhp_multi_2to7.yaml",
                reference=False)
        return 0
    if args.engine == "reference":
        ap.error("--engine reference: the benchmark runs the reference engine by default")
    print(f"DHP training, both modes; target: paper-size multi within {TARGET_S:.0f} s wall "
          f"on this machine ({os.cpu_count()} cores)", flush=True)
    if not args.skip_single:
        row("single 2.75 (default)", train("configs/dhp_single_2p75.yaml"))
        row("single 2.75 paper N(4,2,2,n)", train("configs/dhp_single_2p75.yaml",
                                                  network={"linear_skip": False}))
    if not args.skip_multi:
        engines("margin 2.5..3, 1e6 x 17", "configs/dhp_margin.yaml")
        engines("multi 2..7, 1e6 x 17 (paper size)", "configs/dhp_multi_2to7.yaml")
        row("multi 1e6 x 17, eq. 3.9 only, 1 sweep", train(
            "configs/dhp_multi_2to7.yaml", training={"critic_sweeps": 1, "critic_target": "eq39"}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
