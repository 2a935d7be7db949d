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

Times are the process's CPU time (all its threads) and the wall time, with the load average
beside them: on a shared machine the wall time depends on the other work.

``--profile [CONFIG] [--engine reference|fused]``: cProfile's and torch.profiler's top entries
for a reduced run of CONFIG (default ``configs/dhp_margin.yaml``; 10^5 points, 2 cycles, one
thread).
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


def engines(name: str, config: str) -> None:
    """One config on both engines: times, errors, the ratio and the 60 s verdict."""
    ref = train(config)
    row(f"{name}, reference", ref)
    fus = train(config, training={"engine": "fused"})
    verdict = "meets" if fus["wall"] <= TARGET_S else "misses"
    row(f"{name}, fused", fus, f"  [wall {ref['wall'] / fus['wall']:.1f}x, cpu "
        f"{ref['cpu'] / fus['cpu']:.1f}x faster; {verdict} the {TARGET_S:.0f} s target]")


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
    ap.add_argument("--engine", choices=("reference", "fused"), default="reference",
                    help="the engine --profile runs")
    args = ap.parse_args(argv)
    if args.profile:
        profile(args.profile, args.engine)
        return 0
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
