"""A scenario's ``checks:``, ``compare:`` and ``golden:`` blocks and its ``criteria``
(:mod:`harness.verify.checks`, :mod:`harness.verify.compare`,
:mod:`harness.verify.criteria`).

The shape, the sign and the size of every limit and tolerance are checked here; the metric
vocabulary (which names a log can evaluate) stays with the code that evaluates them. Sense:

* a range ``[lo, hi]`` has ``lo <= hi``;
* a tolerance is ``>= 0`` (``> 0`` in an envelope);
* a limit on a statistic that cannot be negative (``max_abs_*``, ``rms_*``) is ``>= 0``;
* no value or tolerance exceeds the plausible size of its unit (the name's suffix,
  :data:`UNIT_BOUNDS`): ``x_td_ft: 1e12`` is a typing error, not a check.
"""

from __future__ import annotations

import math
from typing import Annotated, Any

from pydantic import AfterValidator, ConfigDict, Field, RootModel

from ._base import Schema, fail
from .scenario import plant_list

#: The largest magnitude a value or tolerance of each unit (the name's suffix) can have in a
#: landing: 100 000 ft of track, 1000 ft/s, half a turn, an hour.
UNIT_BOUNDS = {"_ft": 1e5, "_fps": 1e3, "_deg": 180.0, "_dps": 1e3, "_s": 3600.0,
               "_norm": 1.0, "_lbs": 1e6}
#: Names without a unit suffix (flags, fractions, counts).
OTHER_BOUND = 1e6
SEGMENT_SUFFIXES = ("_glideslope", "_flare")
NON_NEGATIVE_STATS = ("max_abs_", "rms_")


def unit_bound(name: str) -> float:
    """The plausible magnitude bound of a metric or signal ``name`` (by its unit suffix)."""
    for seg in SEGMENT_SUFFIXES:
        if name.endswith(seg):
            name = name[: -len(seg)]
    for suffix, bound in UNIT_BOUNDS.items():
        if name.endswith(suffix):
            return bound
    return OTHER_BOUND


def _finite(v: Any) -> bool:
    return not isinstance(v, bool) and isinstance(v, (int, float)) and math.isfinite(v)


def _range_ok(name: str, lim: Any) -> bool:
    b = unit_bound(name)
    return (isinstance(lim, list) and len(lim) == 2 and all(map(_finite, lim))
            and lim[0] <= lim[1] and max(abs(lim[0]), abs(lim[1])) <= b)


def _check_limits(spec: dict) -> dict:
    for name, lim in spec.items():
        b = unit_bound(name)
        lo = 0.0 if name.startswith(NON_NEGATIVE_STATS) else -b
        if _finite(lim):
            if not lo <= lim <= b:
                raise fail(f"an upper bound in [{lo:g}, {b:g}] (the plausible size of its "
                           "unit)", key=name, found=lim)
        elif not (_range_ok(name, lim) and lim[1] >= lo):
            raise fail(f"a number (upper bound) or [lo, hi] with lo <= hi, within +-{b:g}"
                       + (" and hi >= 0" if lo == 0.0 else ""), key=name, found=lim)
    return spec


def _check_ranges(spec: dict) -> dict:
    for name, lim in spec.items():
        if not _range_ok(name, lim):
            raise fail(f"[lo, hi] with lo <= hi, within +-{unit_bound(name):g}", key=name,
                       found=lim)
    return spec


def _tolerance_check(positive: bool):
    def check(spec: dict) -> dict:
        for name, v in spec.items():
            b = unit_bound(name)
            ok = _finite(v) and (v > 0 if positive else v >= 0) and v <= b
            if not ok:
                raise fail(f"a finite number {'>' if positive else '>='} 0 and <= {b:g}",
                           key=name, found=v)
        return spec
    return check


#: ``metric: max`` or ``metric: [lo, hi]``.
Limits = Annotated[dict[str, Any], AfterValidator(_check_limits)]
#: ``metric: [lo, hi]``.
Ranges = Annotated[dict[str, Any], AfterValidator(_check_ranges)]
#: ``name: tolerance`` (>= 0).
Tolerances = Annotated[dict[str, Any], AfterValidator(_tolerance_check(False))]
#: ``name: tolerance`` (> 0), an envelope's.
PositiveTolerances = Annotated[dict[str, Any], AfterValidator(_tolerance_check(True))]


class _Root(RootModel):
    model_config = ConfigDict(strict=True)


class CriteriaRanges(_Root):
    """A criteria mapping ``metric: [lo, hi]`` (non-empty)."""

    root: Annotated[Ranges, Field(min_length=1)]


class LimitMap(_Root):
    root: Limits


class ToleranceMap(_Root):
    root: Tolerances


CRITERIA_TEXT = "true (the scenario's criteria), false, a set name or {metric: [lo, hi]}"


class PlantChecks(Schema):
    criteria: bool | str | dict[str, Any] | None = Field(None, json_schema_extra={
        "expected": CRITERIA_TEXT}, description="this plant's criteria")
    limits: Limits | None = Field(None, json_schema_extra={
        "expected": "a mapping metric: limit"}, description="added to checks.limits")


class ChecksBlock(Schema):
    """A scenario's ``checks:`` (every key optional)."""

    plants: Annotated[Any, AfterValidator(plant_list)] = Field(None, json_schema_extra={
        "expected": "a list of distinct plants from ['linear', 'jsbsim'] or both"},
        description="plants to check (default: the scenario's plant; both: both)")
    criteria: bool | str | dict[str, Any] | None = Field(None, json_schema_extra={
        "expected": CRITERIA_TEXT}, description="criteria to check beyond the summary's")
    limits: Limits | None = Field(None, json_schema_extra={
        "expected": "a mapping metric: limit"}, description="metric: max or metric: [lo, hi]")
    linear: PlantChecks | None = Field(None, description="per-plant overrides")
    jsbsim: PlantChecks | None = Field(None, description="per-plant overrides")
    compare: bool | Tolerances | None = Field(None, json_schema_extra={
        "expected": "true (the compare block's tolerances), false or {name: tolerance}"},
        description="linear-vs-JSBSim tolerances checked")
    slow: bool = Field(False, description="mark every item of this scenario slow")


class CompareBlock(Schema):
    """A scenario's ``compare:``."""

    tolerances: Tolerances | None = Field(None, json_schema_extra={
        "expected": "a mapping name: tolerance"}, description="name: tolerance (>= 0)")


class GoldenEntry(Schema):
    file: str = Field(min_length=1, json_schema_extra={
        "expected": "a path relative to the scenario file"}, description="the golden log")
    tolerances: Annotated[Tolerances, Field(min_length=1)] = Field(json_schema_extra={
        "expected": "a non-empty mapping signal: envelope"}, description="signal: envelope")


class GoldenPerPlant(Schema):
    linear: GoldenEntry | None = None
    jsbsim: GoldenEntry | None = None
