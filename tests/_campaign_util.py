"""Helpers shared by the tests/test_campaign_*.py files (not a test module)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parent.parent
BASE = REPO / "scenarios" / "paper_fig4_pid_gust.yaml"

SMALL = {
    "name": "small",
    "base_scenario": str(BASE),
    "runs": 6,
    "seed": 7,
    "plants": ["linear"],
    "controllers": [{"name": "pid", "type": "pid"},
                    {"name": "pid_soft", "type": "pid", "params": {"k_h": 0.2}}],
    "gust_model": "dryden2",
    "dispersions": {
        "w20_fps": {"dist": "uniform", "lo": 0.0, "hi": 30.0},
        "tailwind_fps": {"dist": "normal", "mean": 0.0, "std": 4.0, "lo": -10, "hi": 10},
        "gamma_deg": {"dist": "choice", "values": [2.5, 2.75, 3.0]},
        "dh0_ft": {"dist": "normal", "mean": 0.0, "std": 10.0},
        "dx0_ft": {"dist": "uniform", "lo": -200.0, "hi": 200.0},
        "dw0_fps": {"dist": "normal", "mean": 0.0, "std": 2.0},
    },
    "outputs": {"plots": False, "report": False},
}


def write_campaign(path: Path, **changes) -> Path:
    spec = {**SMALL, **changes}
    spec = {k: v for k, v in spec.items() if v is not None}
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def autoland(*args, env=None, **kw) -> subprocess.CompletedProcess:
    e = dict(os.environ, JSBSIM_DEBUG="0", **(env or {}))
    return subprocess.run([sys.executable, "-m", "harness.cli", *map(str, args)], cwd=REPO,
                          env=e, capture_output=True, text=True, **kw)
