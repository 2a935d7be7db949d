"""The per-run summary table and the campaign statistics.

Failure of a criterion: the run has no touchdown (failed or crashed) or the criterion's value is
outside its window. The confidence bound is the **upper end of the two-sided 95 %
Clopper-Pearson interval**, ``beta.ppf(0.975, k + 1, n - k)`` (1 when ``k = n``); for 0 failures
in 1000 runs it is 0.00368 (the one-sided 95 % bound would be 0.00299).
"""

from __future__ import annotations

import json
import math
from array import array
from typing import Any, Iterator

import numpy as np

from linear_model.atomic import write_atomic

from harness.campaign.spec import DISPERSION_KEYS

#: Touchdown metrics summarised (xdot_td_fps is the ground speed).
STAT_METRICS = ("x_td_ft", "hdot_td_fps", "theta_td_deg", "xdot_td_fps", "airspeed_td_fps",
                "t_td_s")
PERCENTILES = (1, 5, 50, 95, 99)
OUTCOMES = ("landed", "out_of_window", "failed", "crashed")


def clopper_pearson(k: int, n: int, conf: float = 0.95) -> tuple[float, float]:
    """Two-sided Clopper-Pearson interval ``(lo, hi)`` for ``k`` successes in ``n`` trials."""
    if n <= 0 or not 0 <= k <= n:
        raise ValueError(f"need 0 <= k <= n and n > 0, got k={k}, n={n}")
    # The beta quantiles as the inverse regularised incomplete beta function: the same
    # function scipy.stats.beta.ppf evaluates (equal bits, checked for every k of n < 400 and
    # sampled k up to n = 10^6), without scipy.stats' 1-2 s import on every campaign.
    from scipy.special import betaincinv

    a = 1.0 - conf
    lo = 0.0 if k == 0 else float(betaincinv(k, n - k + 1, a / 2))
    hi = 1.0 if k == n else float(betaincinv(k + 1, n - k, 1 - a / 2))
    return lo, hi


def summary_columns(criteria: list[str]) -> list[str]:
    return (["run_id", "index", "controller", "plant", "gust_seed"]
            + list(DISPERSION_KEYS) + list(STAT_METRICS)
            + [f"pass_{c}" for c in criteria] + ["outcome", "reason"])


def summary_row(rec: dict, criteria: list[str]) -> dict[str, Any]:
    row: dict[str, Any] = {k: rec[k] for k in ("run_id", "index", "controller", "plant",
                                                "gust_seed")}
    for k in DISPERSION_KEYS:
        row[k] = rec["dispersions"].get(k)
    td = rec.get("touchdown") or {}
    for m in STAT_METRICS:
        row[m] = td.get(m)
    crit = rec.get("criteria") or {}
    for c in criteria:
        row[f"pass_{c}"] = bool(crit.get(c, {}).get("pass", False))
    row["outcome"], row["reason"] = rec["outcome"], rec.get("reason", "")
    return row


def as_json_value(v: Any) -> Any:
    """``v`` as it reads back from a record's JSON (``json.dumps(..., default=float)``): a
    NumPy float or integer becomes a float, the built-in types stay what they are."""
    t = type(v)
    if v is None or t is float or t is int or t is str or t is bool:
        return v
    if isinstance(v, str):
        return str(v)
    if isinstance(v, (list, tuple, dict)):
        return json.loads(json.dumps(v, default=float))
    return float(v)


_FLOAT = tuple(DISPERSION_KEYS) + STAT_METRICS


class SummaryTable:
    """The summary rows of a campaign (:func:`summary_row`), kept by column.

    A row costs about 200 bytes instead of a dict of Python objects (about 2 KB), so a
    campaign of 10^6 runs keeps its summary, and the values its exact percentiles need, in a
    few hundred MB while the records stay on disk. Floats are kept in ``array('d')`` (a
    ``None`` as a mask bit), the few distinct texts of a column as codes; a value of another
    type than its column's is kept as it is, so :meth:`rows` gives back exactly the rows
    added (checked by ``tests/test_campaign_stats.py``).

    Parameters
    ----------
    criteria : list of str
        The criteria names (the ``pass_<name>`` columns).
    """

    def __init__(self, criteria: list[str]):
        self.criteria = list(criteria)
        self.columns = summary_columns(self.criteria)
        self._run_ids: list[str] = []
        self._ints = {c: array("q") for c in ("index",)}
        self._seeds: list[int] = []  # gust seeds fill 63 bits: any int
        self._floats = {c: array("d") for c in _FLOAT}
        self._none = {c: bytearray() for c in _FLOAT}
        self._bools = {f"pass_{c}": bytearray() for c in self.criteria}
        self._texts = {c: (array("l"), {}, []) for c in ("controller", "plant", "outcome",
                                                          "reason")}
        self._odd: dict[tuple[str, int], Any] = {}  # (column, row) -> a value of another type

    def __len__(self) -> int:
        return len(self._run_ids)

    def add_record(self, rec: dict) -> None:
        """Add the row of the run record ``rec`` (as written, or as read back): what
        ``add(summary_row(rec, criteria))`` adds, without making the row."""
        disp, td = rec["dispersions"], rec.get("touchdown") or {}
        crit = rec.get("criteria") or {}
        self._append(rec["run_id"], rec["index"], rec["gust_seed"],
                     [disp.get(k) for k in DISPERSION_KEYS] + [td.get(m) for m in STAT_METRICS],
                     [crit.get(c, {}).get("pass", False) for c in self.criteria],
                     (rec["controller"], rec["plant"], rec["outcome"], rec.get("reason", "")))

    def add(self, row: dict) -> None:
        """Add one summary row (its values as :func:`as_json_value` gives them; a column it
        lacks is ``None``)."""
        self._append(row.get("run_id"), row.get("index"), row.get("gust_seed"),
                     [row.get(c) for c in _FLOAT], [row.get(c) for c in self._bools],
                     [row.get(c) for c in self._texts])

    def _append(self, run_id, index, gust_seed, floats: list, passes: list, texts) -> None:
        """Add a row: ``floats`` in :data:`_FLOAT` order, ``passes`` (true or false) in
        criteria order, ``texts`` in the text columns' (controller, plant, outcome, reason)."""
        n = len(self._run_ids)
        self._run_ids.append(run_id)
        v = index
        if type(v) is not int:
            v = as_json_value(v)
        if type(v) is int:
            self._ints["index"].append(v)
        else:
            self._ints["index"].append(0)
            self._odd["index", n] = v
        self._seeds.append(as_json_value(gust_seed))
        for c, v in zip(_FLOAT, floats):  # a float, int or text is its own as_json_value
            if type(v) is not float:
                v = as_json_value(v)
            if type(v) is float:
                self._floats[c].append(v)
                self._none[c].append(0)
            else:
                self._floats[c].append(math.nan)
                self._none[c].append(1 if v is None else 2)
                if v is not None:
                    self._odd[c, n] = v
        for col, v in zip(self._bools.values(), passes):
            col.append(1 if v else 0)
        for (c, (codes, index_of, values)), v in zip(self._texts.items(), texts):
            if type(v) is not str:
                v = as_json_value(v)
            k = index_of.get(v) if type(v) is str else None
            if k is None:
                if type(v) is str:
                    k = index_of[v] = len(values)
                    values.append(v)
                else:
                    k = -1
                    self._odd[c, n] = v
            codes.append(k)

    def order(self) -> list[int]:
        """Row numbers in ``run_id`` order."""
        return sorted(range(len(self._run_ids)), key=lambda i: self._run_ids[i] or "")

    def column(self, c: str, order: list[int]) -> list:
        """Column ``c`` of the rows ``order``, as the rows hold it."""
        odd = self._odd
        if c == "run_id":
            return [self._run_ids[i] for i in order]
        if c == "gust_seed":
            return [self._seeds[i] for i in order]
        if c in self._ints:
            a = self._ints[c]
            return [odd[c, i] if (c, i) in odd else a[i] for i in order]
        if c in self._floats:
            a, none = self._floats[c], self._none[c]
            return [a[i] if not none[i] else (None if none[i] == 1 else odd[c, i])
                    for i in order]
        if c in self._bools:
            a = self._bools[c]
            return [bool(a[i]) for i in order]
        codes, _, values = self._texts[c]
        return [values[codes[i]] if codes[i] >= 0 else odd[c, i] for i in order]

    def rows(self, order: list[int] | None = None) -> Iterator[dict]:
        """The rows (dicts keyed by :attr:`columns`), in ``run_id`` order by default."""
        order = self.order() if order is None else order
        cols = [self.column(c, order) for c in self.columns]
        for vals in zip(*cols):
            yield dict(zip(self.columns, vals))

    def csv(self, order: list[int] | None = None) -> str:
        """The summary as CSV text (:func:`summary_csv` of :meth:`rows`)."""
        return "".join(self.csv_lines(order))

    def csv_lines(self, order: list[int] | None = None, block: int = 20000) -> Iterator[str]:
        """:meth:`csv` in pieces of ``block`` rows (a large summary is written without its
        whole text in memory)."""
        order = self.order() if order is None else order
        yield ",".join(self.columns) + "\n"
        for a in range(0, len(order), block):
            part = order[a:a + block]
            cols = [[_cell(v) for v in self.column(c, part)] for c in self.columns]
            yield "".join(",".join(r) + "\n" for r in zip(*cols))

    def write_csv(self, path, order: list[int] | None = None) -> None:
        """Write :meth:`csv` to ``path`` atomically, a block of rows at a time."""
        def write(tmp: str) -> None:
            with open(tmp, "w", encoding="utf-8", newline="") as f:
                for piece in self.csv_lines(order):
                    f.write(piece)

        write_atomic(path, write)


def _text_cell(s: str) -> str:
    if "," in s or '"' in s or "\n" in s:
        return '"' + s.replace('"', '""') + '"'
    return s


#: A cell's text by the exact type of its value (one look-up instead of a chain of
#: isinstance; a csv of 3 x 10,000 runs is 750,000 cells): what :func:`_other_cell` gives.
_CELLS = {type(None): lambda v: "", bool: lambda v: "true" if v else "false",
          float: float.__repr__, int: int.__repr__, str: _text_cell}


def _other_cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return _text_cell(str(v))


def _cell(v) -> str:
    f = _CELLS.get(type(v))
    return _other_cell(v) if f is None else f(v)


def summary_csv(rows: list[dict], columns: list[str]) -> str:
    lines = [",".join(columns)]
    lines += [",".join(_cell(r[c]) for c in columns) for r in rows]
    return "\n".join(lines) + "\n"


def write_summary(path, records: list[dict], criteria: list[str]) -> list[dict]:
    rows = [summary_row(r, criteria) for r in sorted(records, key=lambda r: r["run_id"])]
    write_atomic(path, summary_csv(rows, summary_columns(criteria)))
    return rows


def _describe(vals) -> dict[str, Any]:
    a = np.asarray([v for v in vals if v is not None and math.isfinite(v)], dtype=float)
    if a.size == 0:
        return {"n": 0}
    out = {"n": int(a.size), "mean": float(a.mean()),
           "std": float(a.std(ddof=1)) if a.size > 1 else 0.0,
           "min": float(a.min()), "max": float(a.max())}
    for p, v in zip(PERCENTILES, np.percentile(a, PERCENTILES)):
        out[f"p{p}"] = float(v)
    return out


def statistics(rows, criteria: dict[str, tuple[float, float]]) -> dict[str, Any]:
    """Per ``controller/plant`` group: outcomes, metric moments and percentiles, failure
    fraction and Clopper-Pearson bound per criterion and for "any criterion".

    ``rows``: the summary rows (a list of dicts, in ``run_id`` order; or a
    :class:`SummaryTable`, whose columns are read in ``run_id`` order without making the
    rows)."""
    if isinstance(rows, SummaryTable):
        table, order = rows, rows.order()
    else:
        table = SummaryTable(list(criteria))
        for r in rows:
            table.add(r)
        order = list(range(len(table)))
    ctrl, plant = table.column("controller", order), table.column("plant", order)
    groups: dict[str, list[int]] = {}
    for n, (c, p) in enumerate(zip(ctrl, plant)):
        groups.setdefault(f"{c}/{p}", []).append(n)
    metrics: dict[str, dict] = {g: {} for g in groups}
    for m in STAT_METRICS:  # a column at a time: one column's values in memory
        col = table.column(m, order)
        for g, rs in groups.items():
            metrics[g][m] = _describe([col[i] for i in rs])
        del col
    failures = {g: {} for g in groups}
    for c in criteria:
        col = table.column(f"pass_{c}", order)
        for g, rs in groups.items():
            failures[g][c] = sum(not col[i] for i in rs)
    outcome = table.column("outcome", order)
    out = {}
    for g in sorted(groups):
        rs = groups[g]
        n = len(rs)
        st: dict[str, Any] = {"controller": ctrl[rs[0]], "plant": plant[rs[0]],
                              "n": n, "outcomes": {o: sum(outcome[i] == o for i in rs)
                                                   for o in OUTCOMES}}
        st["metrics"] = metrics[g]
        crit = {}
        for c, (lo, hi) in criteria.items():
            k = failures[g][c]
            crit[c] = {"lo": lo, "hi": hi, "failures": k, "n": n, "fraction": k / n,
                       "cp95_upper": clopper_pearson(k, n)[1]}
        k = sum(outcome[i] != "landed" for i in rs)
        crit["any"] = {"failures": k, "n": n, "fraction": k / n,
                       "cp95_upper": clopper_pearson(k, n)[1]}
        st["criteria"] = crit
        out[g] = st
    return out


def statistics_text(stats: dict) -> str:
    lines = []
    for g, st in stats.items():
        o = st["outcomes"]
        lines.append(f"{g}: n = {st['n']}, landed {o['landed']}, out of window "
                     f"{o['out_of_window']}, failed {o['failed']}, crashed {o['crashed']}")
        lines.append(f"  {'metric':<16}{'mean':>9}{'std':>8}{'p1':>9}{'p5':>9}{'p50':>9}"
                     f"{'p95':>9}{'p99':>9}")
        for m, d in st["metrics"].items():
            if d["n"]:
                lines.append(f"  {m:<16}{d['mean']:9.2f}{d['std']:8.2f}" + "".join(
                    f"{d[f'p{p}']:9.2f}" for p in PERCENTILES))
        lines.append(f"  {'criterion':<16}{'window':>18}{'fail':>7}{'fraction':>10}"
                     f"{'CP95 upper':>12}")
        for c, d in st["criteria"].items():
            win = f"[{d['lo']:g}, {d['hi']:g}]" if "lo" in d else "all"
            lines.append(f"  {c:<16}{win:>18}{d['failures']:>7}{d['fraction']:10.4f}"
                         f"{d['cp95_upper']:12.4f}")
    return "\n".join(lines)
