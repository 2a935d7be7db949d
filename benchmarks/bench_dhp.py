"""DHP training times and final errors: single trajectory, paper architecture, multi (10^6 x 17).

Run: ``.venv/bin/python benchmarks/bench_dhp.py [--skip-multi]``. Glideslope and flare are
both trained; times include both. Prints one line per run.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from harness.training.dhp import run_train  # noqa: E402
from linear_model.dhp.checkpoint import load  # noqa: E402


def bench(name: str, config: str, **override) -> None:
    raw = yaml.safe_load((ROOT / config).read_text())
    for k, v in override.items():
        if isinstance(v, dict):
            raw.setdefault(k, {}).update(v)
        else:
            raw[k] = v
    with tempfile.TemporaryDirectory() as d:
        cfg = Path(d, "c.yaml")
        cfg.write_text(yaml.safe_dump(raw))
        t0 = time.perf_counter()
        run_train(str(cfg), str(Path(d, "out")), quiet=True)
        dt = time.perf_counter() - t0
        meta, _ = load(Path(d, "out"))
    fe = meta["final_errors"]
    print(f"{name:34s} {dt:7.1f} s  " + "  ".join(
        f"{m}: costate {fe[m]['costate_error']:.4f} gain {fe[m]['gain_error']:.4f}"
        for m in fe), flush=True)


if __name__ == "__main__":
    bench("single 2.75 (default)", "configs/dhp_single_2p75.yaml")
    bench("single 2.75 paper N(4,2,2,n)", "configs/dhp_single_2p75.yaml",
          network={"linear_skip": False})
    if "--skip-multi" not in sys.argv:
        bench("multi 2..7, 1e6 x 17 (paper size)", "configs/dhp_multi_2to7.yaml")
        bench("multi 1e6 x 17, eq. 3.9 only, 1 sweep", "configs/dhp_multi_2to7.yaml",
              training={"critic_sweeps": 1, "critic_target": "eq39"})
