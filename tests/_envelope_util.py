"""Helpers shared by the tests/test_envelope_*.py files (not a test module)."""

from __future__ import annotations

from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parent.parent
BASE = REPO / "envelopes" / "base_fixed_tau.yaml"

#: 2 x 2 cells, 2 seeds, both plants, PID: 16 landings.
REDUCED = {
    "name": "reduced",
    "base_scenario": str(BASE),
    "seed": 11,
    "seeds": 2,
    "plants": ["linear", "jsbsim"],
    "on_path": {"x_td_cmd_ft": 700.0},
    "axes": {"gamma_deg": [2.75, 5.0], "w20_fps": [0.0, 25.0]},
    "controllers": [{"name": "pid", "type": "pid"}],
    "dispersions": {"dh0_ft": {"dist": "normal", "mean": 0.0, "std": 5.0}},
    "outputs": {"plots": True, "report": True},
}


def write_envelope(path: Path, **changes) -> Path:
    spec = {**REDUCED, **changes}
    spec = {k: v for k, v in spec.items() if v is not None}
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path
