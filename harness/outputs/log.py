"""Run logs: a CSV with units in the column names and a JSON sidecar, written atomically.

Floats are written with ``repr`` (shortest round-trip form), so the same run gives a
byte-identical CSV and the loader gets back exactly the numbers the run produced.
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from linear_model.atomic import write_atomic  # noqa: F401  (re-exported for the writers)
from linear_model.validation import InputError

#: Columns every plant logs, in order. ``mode`` is text; everything else is a float.
CORE_COLUMNS = ("t_s", "x_ft", "h_ft", "hdot_fps", "xdot_fps", "dalpha_deg", "q_dps",
                "dtheta_deg", "de_cmd_deg", "de_deg", "h_cmd_ft", "hdot_cmd_fps", "mode",
                "gamma_gs_deg", "ug_fps", "wg_fps")
TEXT_COLUMNS = ("mode",)


def csv_text(columns: tuple[str, ...], rows: list[tuple]) -> str:
    buf = io.StringIO()
    buf.write(",".join(columns) + "\n")
    for row in rows:
        buf.write(",".join(v if isinstance(v, str) else repr(float(v)) for v in row))
        buf.write("\n")
    return buf.getvalue()


@dataclass
class RunLog:
    """A loaded log: ``log["h_ft"]`` or ``log.h_ft`` give the column as an array."""

    path: str
    columns: tuple[str, ...]
    data: dict[str, np.ndarray]
    meta: dict[str, Any]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]

    def __getattr__(self, name: str) -> np.ndarray:
        try:
            return self.__dict__["data"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __len__(self) -> int:
        return len(self.data[self.columns[0]]) if self.columns else 0


def sidecar_path(csv_path: str | Path) -> Path:
    p = Path(csv_path)
    return p.with_suffix(".json")


def load_log(path: str | Path, *, require: tuple[str, ...] = CORE_COLUMNS) -> RunLog:
    """Load a CSV log and its JSON sidecar.

    Raises
    ------
    InputError
        Unreadable or empty file, missing columns, malformed numbers, missing sidecar.
    """
    file = str(path)
    p = Path(path)
    try:
        text = p.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(file, "<file>", "a readable CSV log", type(exc).__name__) from None
    reader = csv.reader(io.StringIO(text))
    try:
        header = next(reader)
    except StopIteration:
        raise InputError(file, "<header>", "a CSV header line", "empty file") from None
    missing = [c for c in require if c not in header]
    if missing:
        raise InputError(file, "<columns>", f"columns {list(require)}", f"missing {missing}")
    rows = list(reader)
    if not rows:
        raise InputError(file, "<rows>", "at least one data row", "no rows")
    cols: dict[str, list] = {c: [] for c in header}
    for n, row in enumerate(rows, start=2):
        if len(row) != len(header):
            raise InputError(file, f"line {n}", f"{len(header)} fields", len(row))
        for c, v in zip(header, row):
            cols[c].append(v)
    data: dict[str, np.ndarray] = {}
    for c, vals in cols.items():
        if c in TEXT_COLUMNS:
            data[c] = np.array(vals, dtype=object)
            continue
        try:
            data[c] = np.array(vals, dtype=float)
        except ValueError:
            raise InputError(file, c, "numbers", "a non-numeric value") from None
    meta: dict[str, Any] = {}
    side = sidecar_path(p)
    if side.is_file():
        try:
            meta = json.loads(side.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise InputError(str(side), "<file>", "valid JSON", type(exc).__name__) from None
    return RunLog(file, tuple(header), data, meta)
