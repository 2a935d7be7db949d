"""The result of comparing two logs: per-signal differences, verdicts, and the whole."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np


@dataclass
class SignalDiff:
    """B - A for one signal in one view/segment."""

    signal: str
    view: str  # "x" or "t"
    segment: str  # "all", "glideslope", "flare"
    n: int
    rms: float
    max_abs: float
    at_x_ft: float | None
    at_t_s: float | None


@dataclass
class Verdict:
    name: str
    value: float | None
    tolerance: float
    passed: bool
    detail: str = ""


@dataclass
class Comparison:
    """The comparison of log B against log A (the reference grid)."""

    log_a: str
    log_b: str
    plant_a: str
    plant_b: str
    scenario_a: str
    scenario_b: str
    same_scenario: bool
    x_range_ft: tuple[float, float]
    t_range_s: tuple[float, float]
    signals: list[SignalDiff]
    touchdown: dict[str, dict[str, float | None]]
    events: list[dict[str, Any]]
    tolerances: dict[str, float] = field(default_factory=dict)
    verdicts: list[Verdict] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return all(v.passed for v in self.verdicts)

    @property
    def signal_names(self) -> list[str]:
        """Compared signals in first-seen order."""
        return list(dict.fromkeys(d.signal for d in self.signals))

    def diff(self, signal: str, view: str = "x", segment: str = "all") -> SignalDiff | None:
        for d in self.signals:
            if d.signal == signal and d.view == view and d.segment == segment:
                return d
        return None

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["passed"] = self.passed
        sig: dict[str, Any] = {}
        for s in self.signals:
            key = s.view if s.segment == "all" else f"{s.view}_{s.segment}"
            sig.setdefault(s.signal, {})[key] = {"n": s.n, "rms": s.rms, "max_abs": s.max_abs,
                                                 "at_x_ft": s.at_x_ft, "at_t_s": s.at_t_s}
        d["signals"] = sig
        d["verdicts"] = {v.name: {"value": v.value, "tolerance": v.tolerance, "pass": v.passed,
                                  "detail": v.detail} for v in self.verdicts}
        return _no_nan(d)


def _no_nan(obj):
    """NaN/inf -> None, so the JSON is strict."""
    if isinstance(obj, dict):
        return {k: _no_nan(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_no_nan(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, np.generic):
        return _no_nan(obj.item())
    return obj
