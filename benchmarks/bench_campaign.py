"""Campaign throughput: JSBSim landings with 1 and 2 workers (parallel efficiency t1/(2 t2)),
the vectorised linear batch and the per-run linear path, printed as one table.

    .venv/bin/python benchmarks/bench_campaign.py [--jsbsim-n 1000] [--batch-n 10000]
                                                  [--linear-n 200]

Each figure is a whole ``run_campaign`` (plan, up-front validation, flying, atomic per-run
records, summary and statistics; plots off) of campaigns/pid_jsbsim_small.yaml or
campaigns/pid_linear_1000.yaml with ``runs`` overridden. A smaller N is scaled linearly to the
target N and labelled "scaled". Targets (issue 6): 1000 JSBSim <= 120 s with 2 workers,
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


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--jsbsim-n", type=int, default=1000)
    ap.add_argument("--batch-n", type=int, default=10000)
    ap.add_argument("--linear-n", type=int, default=200)
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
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
    print(f"cpu_count = {os.cpu_count()}, load average {os.getloadavg()[0]:.2f} at the end")
    w = max(len(r[0]) for r in rows)
    print(f"{'benchmark':<{w}}  {'wall s':>8}  target / note")
    for name, t, note in rows:
        print(f"{name:<{w}}  {'' if t is None else f'{t:8.1f}':>8}  {note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
