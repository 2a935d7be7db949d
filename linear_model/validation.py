"""Input validation shared by every layer: one exception type, one-line messages.

Every user-facing file (scenario, aircraft, training config, campaign) is checked with these
helpers, so a bad value is reported the same way everywhere: the file, the dotted key, what was
expected and what was found. The CLI turns :class:`InputError` into that line and exit code 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml


@dataclass
class InputError(Exception):
    """A user-supplied file or value is invalid.

    Parameters
    ----------
    file : str
        Path of the offending file (or ``"<command line>"``).
    key : str
        Dotted key inside the file, e.g. ``"gusts.w20_fps"``.
    expected : str
        What a valid value looks like.
    found : Any
        What was found instead.
    """

    file: str
    key: str
    expected: str
    found: Any

    def __str__(self) -> str:
        return f"{self.file}: {self.key}: expected {self.expected}, found {self.found!r}"


def require_number(value: Any, *, file: str, key: str, lo: float | None = None,
                   hi: float | None = None, lo_open: bool = False, hi_open: bool = False) -> float:
    """Return ``value`` as a finite float inside ``[lo, hi]`` or raise :class:`InputError`.

    ``lo_open``/``hi_open`` make the bound strict (e.g. a time step must be ``> 0``).
    Booleans are rejected: YAML turns ``yes`` into ``True``, which is never a number here.
    """
    lo_s = "" if lo is None else (f"> {lo}" if lo_open else f">= {lo}")
    hi_s = "" if hi is None else (f"< {hi}" if hi_open else f"<= {hi}")
    bounds = " and ".join(s for s in (lo_s, hi_s) if s)
    expected = "a finite number" + (f" {bounds}" if bounds else "")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(file, key, expected, value)
    v = float(value)
    if not math.isfinite(v):
        raise InputError(file, key, expected, value)
    if lo is not None and (v <= lo if lo_open else v < lo):
        raise InputError(file, key, expected, value)
    if hi is not None and (v >= hi if hi_open else v > hi):
        raise InputError(file, key, expected, value)
    return v


def require_int(value: Any, *, file: str, key: str, lo: int | None = None,
                hi: int | None = None) -> int:
    """Return ``value`` as an int inside ``[lo, hi]`` or raise :class:`InputError`."""
    bounds = " and ".join(s for s in ((f">= {lo}" if lo is not None else ""),
                                       (f"<= {hi}" if hi is not None else "")) if s)
    expected = "an integer" + (f" {bounds}" if bounds else "")
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(file, key, expected, value)
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        raise InputError(file, key, expected, value)
    return value


def require_mapping(value: Any, *, file: str, key: str, allowed: set[str] | frozenset[str],
                    required: set[str] | frozenset[str] = frozenset()) -> dict:
    """Check ``value`` is a mapping whose keys are all in ``allowed`` and include ``required``.

    Unknown keys are refused (a misspelt key silently ignored is a wrong result).
    """
    if not isinstance(value, dict):
        raise InputError(file, key or "<top level>", "a mapping", type(value).__name__)
    for k in value:
        if k not in allowed:
            where = f"{key}.{k}" if key else str(k)
            raise InputError(file, where, f"one of {sorted(allowed)}", "unknown key")
    for k in required:
        if k not in value:
            where = f"{key}.{k}" if key else str(k)
            raise InputError(file, where, "a value", "missing key")
    return value


def require_choice(value: Any, *, file: str, key: str, choices: tuple[str, ...] | list[str]) -> str:
    """Return ``value`` if it is one of ``choices`` or raise :class:`InputError`."""
    if not isinstance(value, str) or value not in choices:
        raise InputError(file, key, f"one of {list(choices)}", value)
    return value


def read_yaml(path: str | Path, *, what: str) -> Any:
    """Parse a user's YAML file with ``yaml.safe_load`` (never executes tags).

    ``what`` names the kind of file for the error ("scenario", "aircraft", ...). A missing
    file, an unreadable one or a syntax error is an :class:`InputError` on key ``<file>``.
    """
    file = str(path)
    p = Path(path)
    if not p.is_file():
        raise InputError(file, "<file>", f"an existing {what} YAML file", "no such file")
    try:
        return yaml.safe_load(p.read_text())
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(file, "<file>", f"a readable {what} YAML file",
                         type(exc).__name__) from None
    except yaml.YAMLError as exc:
        raise InputError(file, "<file>", "valid YAML", str(exc).splitlines()[0]) from None
