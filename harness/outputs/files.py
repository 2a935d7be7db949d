"""Writing a run's files (CSV log, JSON sidecar, PNGs) and its printed summary table."""

from __future__ import annotations

import hashlib
import json
import platform
import subprocess
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

from harness.outputs.log import csv_text, write_atomic
from harness.runner import RunResult

_PACKAGES = ("autoland", "numpy", "scipy", "torch", "jsbsim", "pyyaml", "matplotlib")


def package_versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for p in _PACKAGES:
        try:
            out[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            out[p] = "not installed"
    return out


def git_revision() -> str:
    here = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                             text=True, timeout=5)
        dirty = subprocess.run(["git", "status", "--porcelain"], cwd=here, capture_output=True,
                               text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    if rev.returncode != 0:
        return "unknown"
    return rev.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")


def file_sha256(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def sidecar(result: RunResult) -> dict[str, Any]:
    sc = result.scenario
    return {
        "scenario_file": sc.file, "scenario_name": sc.name, "scenario_hash": sc.hash,
        "scenario": sc.resolved, "seed": sc.resolved["gusts"]["seed"], "plant": result.plant,
        "aircraft_file": sc.aircraft.path, "aircraft_sha256": file_sha256(sc.aircraft.path),
        "trim": sc.aircraft.to_dict()["trim"], "plant_info": result.plant_info,
        "versions": package_versions(), "git_revision": git_revision(),
        "columns": list(result.columns), "summary": result.summary,
    }


def log_arrays(result: RunResult) -> dict[str, np.ndarray]:
    return {c: result.column(c) for c in result.columns if c != "mode"}


def write_run(result: RunResult, out_dir: Path) -> dict[str, str]:
    """Write ``<name>_<plant>.csv/.json`` (+ PNGs) into ``out_dir``; return the paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    stem = f"{result.scenario.name}_{result.plant}"
    paths = {"csv": out_dir / f"{stem}.csv", "json": out_dir / f"{stem}.json"}
    write_atomic(paths["csv"], csv_text(result.columns, result.rows))
    write_atomic(paths["json"], json.dumps(sidecar(result), indent=2, default=float) + "\n")
    if result.scenario.resolved["outputs"]["plots"] and len(result.rows) > 1:
        from harness.outputs.plots import plot_h_x, plot_signals  # matplotlib: ~0.5 s, only for plots

        arrays = {result.plant: log_arrays(result)}
        events = {result.plant: result.summary["events"]}
        paths["h_x_png"] = out_dir / f"{stem}_h_x.png"
        plot_h_x(arrays, events, paths["h_x_png"], f"{result.scenario.name}: {result.plant}")
        paths["elevator_png"] = out_dir / f"{stem}_elevator.png"
        plot_signals(arrays, ["de_deg", "dtheta_deg", "h_ft"], paths["elevator_png"],
                     f"{result.scenario.name}: {result.plant}")
    return {k: str(v) for k, v in paths.items()}


def _fmt(v) -> str:
    if v is None:
        return "-"
    return f"{v:.2f}" if isinstance(v, float) else str(v)


def summary_table(results: list[RunResult]) -> str:
    """A short plain-text table: outcome and each criterion per plant."""
    lines = []
    for res in results:
        s = res.summary
        head = f"{res.scenario.name} [{res.plant}, {s['controller']}]: {s['outcome'].upper()}"
        if s["reason"]:
            head += f" ({s['reason']})"
        lines.append(head)
        flare = [e for e in s["events"] if e["event"] == "flare"]
        if flare:
            lines.append(f"  flare engaged at t = {flare[0]['t_s']:.2f} s, "
                         f"x = {flare[0]['x_ft']:.0f} ft")
        for ev in s["events"]:
            if ev["event"] == "glideslope_change":
                lines.append(f"  glideslope change at t = {ev['t_s']:.2f} s, "
                             f"h = {ev['h_ft']:.1f} ft")
        lines.append(f"  {'criterion':<14}{'value':>10}{'lo':>10}{'hi':>10}  verdict")
        for m, v in s["criteria"].items():
            lines.append(f"  {m:<14}{_fmt(v['value']):>10}{v['lo']:>10.1f}{v['hi']:>10.1f}  "
                         f"{'pass' if v['pass'] else 'FAIL'}")
        td = s["touchdown"]
        if td:
            lines.append(f"  t_td_s = {td['t_td_s']:.2f}, max |de| = {s['max_abs_de_deg']:.2f} deg")
        det = s.get("touchdown_details") or {}
        if det.get("bounced"):
            lines.append(f"  bounced {det['bounce_count']} time(s), up to "
                         f"{det['max_bounce_h_ft']:.1f} ft")
        for note in (s.get("nonlinear_findings") or {}).get("notes", []):
            lines.append(f"  note: {note}")
    return "\n".join(lines)
