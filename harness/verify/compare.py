"""Comparing two run logs (typically the linear and the JSBSim plant flying one scenario).

Alignment
---------
Two views, both with log A as the reference grid:

* ``x``: along-track distance. ``x_ft`` increases monotonically in flight; samples where it does
  not strictly increase (a stopped rollout) are dropped. B is linearly interpolated onto A's
  ``x_ft`` samples inside the overlapping range ``[max(xA0, xB0), min(xA1, xB1)]``.
* ``t``: time. B is interpolated onto A's ``t_s`` samples over ``[0, min(tA1, tB1)]``.

Per signal (the numeric columns both logs have, plus the derived ``h_err_ft = h - h_cmd`` and
``hdot_err_fps = hdot - hdot_cmd``) and view: the RMS of ``B - A``, the largest ``|B - A|``,
and where it occurs (``x_ft`` and ``t_s`` of A there). The ``x`` view is also split by A's
``mode`` into the ``glideslope`` and ``flare`` segments.

"The same scenario"
-------------------
Two logs are comparable when their sidecars carry the same ``scenario_name`` and the same
:func:`flight_hash`: the sha256 of the resolved scenario *without* the keys that do not change
what is flown: ``plant`` (the point of a comparison), ``description``, ``outputs``, ``checks``,
``compare`` and ``golden``. Everything else (aircraft, controller, initial state, glideslope,
flare, gusts and seed, wind, sim, stop, criteria, jsbsim options) must match. A log without a
sidecar cannot be identified and is refused. ``allow_different=True`` (``--allow-different``)
skips the check.

Tolerances
----------
A mapping ``name: value`` (from the scenario's ``compare: {tolerances: ...}`` block and/or
``--tol NAME=VALUE``); the vocabulary is :func:`parse_tolerance_name`:

* ``rms_<signal>[_<segment>]``: RMS of ``B - A`` on the x view <= value
* ``max_<signal>[_<segment>]``: largest ``|B - A|`` on the x view <= value
* ``<signal>`` alone: shorthand for ``rms_<signal>``
* a touchdown metric (``x_td_ft``, ``xdot_td_fps``, ``hdot_td_fps``, ``theta_td_deg``,
  ``t_td_s``, ...): ``|B - A|`` <= value
* ``t_flare_s``, ``t_glideslope_change_s``: ``|B - A|`` of the first such event's time <= value

``segment`` is ``glideslope`` or ``flare``.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from linear_model.atomic import write_atomic
from linear_model.validation import InputError
from schemas import validate
from schemas.checks import ToleranceMap

from harness.verify.criteria import TOUCHDOWN_METRICS
from harness.outputs.log import CORE_COLUMNS, TEXT_COLUMNS, RunLog

#: Keys of a resolved scenario that do not change the flight (ignored by :func:`flight_hash`).
NON_FLIGHT_KEYS = ("plant", "description", "outputs", "checks", "compare", "golden")
#: Derived signals: name -> (signal, minus this signal)
DERIVED = {"h_err_ft": ("h_ft", "h_cmd_ft"), "hdot_err_fps": ("hdot_fps", "hdot_cmd_fps")}
SEGMENTS = ("glideslope", "flare")
EVENTS = ("flare", "glideslope_change")
EVENT_TOLERANCES = {f"t_{e}_s": e for e in EVENTS}
#: Nonlinear-only columns of the JSBSim plant (``JSBSimPlant.extra_columns``), accepted in
#: scenario tolerance/limit names although a linear log lacks them.
KNOWN_EXTRA_SIGNALS = (
    "airspeed_fps", "ground_speed_fps", "alpha_aero_deg", "theta_deg", "gamma_deg",
    "throttle_norm", "thrust_lbs", "speedbrake_norm", "elevator_pos_deg", "elevator_sat",
    "elevator_rate_sat", "wow_main", "wow_nose", "gear_force_lbs", "main_gear_agl_ft",
    "wind_north_fps", "wind_down_fps", "rollout_time_s",
)
NUMERIC_CORE = tuple(c for c in CORE_COLUMNS if c not in TEXT_COLUMNS)
KNOWN_SIGNALS = NUMERIC_CORE + tuple(DERIVED) + KNOWN_EXTRA_SIGNALS


def flight_hash(resolved: dict) -> str:
    """sha256 of the resolved scenario without :data:`NON_FLIGHT_KEYS`."""
    core = {k: v for k, v in resolved.items() if k not in NON_FLIGHT_KEYS}
    blob = json.dumps(core, sort_keys=True, separators=(",", ":")).encode()
    return hashlib.sha256(blob).hexdigest()


# ----------------------------------------------------------------------------- tolerances
def split_signal_segment(rest: str) -> tuple[str, str]:
    """``"h_err_ft_glideslope"`` -> ``("h_err_ft", "glideslope")``; no suffix -> ``"all"``."""
    for seg in SEGMENTS:
        if rest.endswith("_" + seg):
            return rest[: -len(seg) - 1], seg
    return rest, "all"


def parse_tolerance_name(name: str, signals: tuple[str, ...] = KNOWN_SIGNALS) -> tuple:
    """Return ``(kind, signal_or_metric, segment)`` or raise ``ValueError``.

    kind is ``"rms"``, ``"max"``, ``"touchdown"`` or ``"event"``.
    """
    if name in TOUCHDOWN_METRICS:
        return ("touchdown", name, "all")
    if name in EVENT_TOLERANCES:
        return ("event", EVENT_TOLERANCES[name], "all")
    for kind in ("rms", "max"):
        if name.startswith(kind + "_"):
            sig, seg = split_signal_segment(name[len(kind) + 1:])
            if sig in signals:
                return (kind, sig, seg)
    sig, seg = split_signal_segment(name)
    if sig in signals:
        return ("rms", sig, seg)
    raise ValueError(name)


TOLERANCE_HELP = ("rms_<signal>[_glideslope|_flare], max_<signal>[_...], a touchdown metric "
                  f"{list(TOUCHDOWN_METRICS[:5])} or {list(EVENT_TOLERANCES)}")


def validate_tolerances(tols: Any, *, file: str, key: str,
                        signals: tuple[str, ...] = KNOWN_SIGNALS) -> dict[str, float]:
    """Check a tolerance mapping ``name: value`` (sense: :class:`schemas.checks.ToleranceMap`,
    names: :func:`parse_tolerance_name`); InputError names file and key."""
    if tols is None:
        return {}
    if not isinstance(tols, dict):
        raise InputError(file, key, "a mapping name: tolerance", tols)
    validate(ToleranceMap, tols, file=file, key=key)
    for name in tols:
        try:
            parse_tolerance_name(str(name), signals)
        except ValueError:
            raise InputError(file, f"{key}.{name}", TOLERANCE_HELP, "unknown metric") from None
    return {str(name): float(val) for name, val in tols.items()}


def parse_tol_options(items: list[str] | None) -> dict[str, float]:
    """``["rms_h_ft=5", ...]`` from the command line -> mapping (names checked later)."""
    out = {}
    for item in items or []:
        name, sep, val = item.partition("=")
        try:
            v = float(val)
        except ValueError:
            v = None
        if not sep or not name or v is None or not math.isfinite(v) or v < 0:
            raise InputError("<command line>", "--tol", "NAME=VALUE with VALUE >= 0", item)
        out[name.strip()] = v
    return out


# ----------------------------------------------------------------------------- results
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


# ----------------------------------------------------------------------------- helpers
def _signal(log: RunLog, name: str) -> np.ndarray:
    if name in DERIVED:
        a, b = DERIVED[name]
        return log[a] - log[b]
    return log[name]


def _numeric_signals(log: RunLog) -> list[str]:
    return [c for c in log.columns if c not in TEXT_COLUMNS]


def _summary(log: RunLog) -> dict:
    return log.meta.get("summary") or {}


def log_events(log: RunLog) -> list[dict]:
    """Events from the sidecar summary, else from the ``mode`` column's switch to flare."""
    ev = _summary(log).get("events")
    if ev is not None:
        return list(ev)
    out = []
    if "mode" in log.columns:
        mode = log["mode"]
        for i in range(1, len(mode)):
            if mode[i] == "flare" and mode[i - 1] != "flare":
                out.append({"t_s": float(log["t_s"][i]), "event": "flare",
                            "x_ft": float(log["x_ft"][i]), "h_ft": float(log["h_ft"][i])})
                break
    return out


def increasing_mask(x: np.ndarray) -> np.ndarray:
    """Samples where x strictly exceeds every earlier sample (drops a stopped rollout)."""
    keep = np.zeros(len(x), dtype=bool)
    best = -np.inf
    for i, v in enumerate(x):
        if np.isfinite(v) and v > best:
            keep[i] = True
            best = v
    return keep


def _stats(diff: np.ndarray, xs: np.ndarray, ts: np.ndarray, signal: str, view: str,
           segment: str) -> SignalDiff:
    ok = np.isfinite(diff)
    if not ok.any():
        return SignalDiff(signal, view, segment, 0, math.nan, math.nan, None, None)
    d, x, t = diff[ok], xs[ok], ts[ok]
    i = int(np.argmax(np.abs(d)))
    return SignalDiff(signal, view, segment, int(len(d)), float(np.sqrt(np.mean(d * d))),
                      float(abs(d[i])), float(x[i]), float(t[i]))


def identify(log: RunLog) -> tuple[str, str]:
    """(scenario name, flight hash) from the sidecar; InputError without one."""
    meta = log.meta
    if not meta or "scenario" not in meta or "scenario_name" not in meta:
        raise InputError(log.path, "<sidecar>", "a JSON sidecar (same name, .json) naming the "
                         "scenario (or use --allow-different)", "none")
    return meta["scenario_name"], flight_hash(meta["scenario"])


def check_same_scenario(a: RunLog, b: RunLog) -> bool:
    na, ha = identify(a)
    nb, hb = identify(b)
    if na != nb:
        raise InputError(b.path, "scenario_name", f"the scenario of {a.path} ({na!r}; "
                         "--allow-different to compare anyway)", nb)
    if ha != hb:
        ra, rb = a.meta["scenario"], b.meta["scenario"]
        keys = sorted(k for k in set(ra) | set(rb)
                      if k not in NON_FLIGHT_KEYS and ra.get(k) != rb.get(k))
        raise InputError(b.path, "scenario", f"the same scenario settings as {a.path} "
                         "(--allow-different to compare anyway)", f"differs in {keys}")
    return True


def _tolerances_from_meta(log: RunLog) -> dict[str, float]:
    sc = log.meta.get("scenario") or {}
    block = (sc.get("compare") or {})
    return validate_tolerances(block.get("tolerances"), file=log.meta.get("scenario_file",
                                                                           log.path),
                               key="compare.tolerances")


# ----------------------------------------------------------------------------- compare
def compare_logs(a: RunLog, b: RunLog, *, tolerances: dict[str, float] | None = None,
                 allow_different: bool = False, use_scenario_tolerances: bool = True
                 ) -> Comparison:
    """Compare log ``b`` against log ``a``.

    Tolerances: the scenario's ``compare.tolerances`` (from A's sidecar) updated with
    ``tolerances``. Raises :class:`InputError` for logs of different scenarios (unless
    ``allow_different``), logs too short to align, or a tolerance naming a signal the two
    logs do not share.
    """
    for log in (a, b):
        if len(log) < 2:
            raise InputError(log.path, "<rows>", "at least two data rows", len(log))
    same = True
    if allow_different:
        try:
            check_same_scenario(a, b)
        except InputError:
            same = False
    else:
        check_same_scenario(a, b)

    shared = [c for c in _numeric_signals(a) if c in set(_numeric_signals(b))]
    shared += [d for d, (p, q) in DERIVED.items() if all(c in shared for c in (p, q))]

    # x view
    ma, mb = increasing_mask(a["x_ft"]), increasing_mask(b["x_ft"])
    xa, xb = a["x_ft"][ma], b["x_ft"][mb]
    if len(xa) < 2 or len(xb) < 2:
        raise InputError(a.path if len(xa) < 2 else b.path, "x_ft",
                         "an increasing along-track distance", "fewer than 2 increasing samples")
    x_lo, x_hi = max(xa[0], xb[0]), min(xa[-1], xb[-1])
    sel_x = (xa >= x_lo) & (xa <= x_hi)
    if x_hi <= x_lo or sel_x.sum() < 2:
        raise InputError(b.path, "x_ft", f"an x range overlapping {a.path}'s "
                         f"[{xa[0]:.0f}, {xa[-1]:.0f}] ft", f"[{xb[0]:.0f}, {xb[-1]:.0f}] ft")
    xs = xa[sel_x]
    ts_at_x = a["t_s"][ma][sel_x]
    mode_a = a["mode"][ma][sel_x] if "mode" in a.columns else np.array(["?"] * len(xs))

    # t view
    ta, tb = a["t_s"], b["t_s"]
    t_lo, t_hi = max(ta[0], tb[0]), min(ta[-1], tb[-1])
    sel_t = (ta >= t_lo) & (ta <= t_hi)
    ts = ta[sel_t]
    xs_at_t = a["x_ft"][sel_t]

    diffs: list[SignalDiff] = []
    for sig in shared:
        va, vb = _signal(a, sig), _signal(b, sig)
        if sig != "x_ft":
            d = np.interp(xs, xb, vb[mb]) - va[ma][sel_x]
            diffs.append(_stats(d, xs, ts_at_x, sig, "x", "all"))
            for seg in SEGMENTS:
                m = mode_a == seg
                if m.any():
                    diffs.append(_stats(d[m], xs[m], ts_at_x[m], sig, "x", seg))
        if sig != "t_s" and len(ts) >= 1:
            d = np.interp(ts, tb, vb) - va[sel_t]
            diffs.append(_stats(d, xs_at_t, ts, sig, "t", "all"))

    tda, tdb = _summary(a).get("touchdown") or {}, _summary(b).get("touchdown") or {}
    touchdown = {}
    for m in TOUCHDOWN_METRICS:
        va, vb = tda.get(m), tdb.get(m)
        if va is None and vb is None:
            continue
        touchdown[m] = {"a": va, "b": vb,
                        "delta": (vb - va) if va is not None and vb is not None else None}

    ea, eb = log_events(a), log_events(b)
    events = []
    for name in EVENTS:
        la = [e for e in ea if e["event"] == name]
        lb = [e for e in eb if e["event"] == name]
        for k in range(max(len(la), len(lb))):
            e1 = la[k] if k < len(la) else None
            e2 = lb[k] if k < len(lb) else None
            row = {"event": name, "index": k}
            for q in ("t_s", "x_ft", "h_ft"):
                v1 = e1[q] if e1 else None
                v2 = e2[q] if e2 else None
                row[f"a_{q}"], row[f"b_{q}"] = v1, v2
                row[f"delta_{q}"] = (v2 - v1) if v1 is not None and v2 is not None else None
            events.append(row)

    tols = _tolerances_from_meta(a) if use_scenario_tolerances else {}
    tols.update(tolerances or {})
    comp = Comparison(a.path, b.path, a.meta.get("plant", "?"), b.meta.get("plant", "?"),
                      a.meta.get("scenario_name", "?"), b.meta.get("scenario_name", "?"), same,
                      (float(x_lo), float(x_hi)), (float(t_lo), float(t_hi)), diffs, touchdown,
                      events, tols)
    comp.verdicts = [judge_tolerance(comp, n, v, tuple(shared)) for n, v in tols.items()]
    return comp


def judge_tolerance(comp: Comparison, name: str, tol: float,
                    shared: tuple[str, ...] | None = None) -> Verdict:
    """One tolerance against a comparison. A signal absent from either log is an InputError."""
    signals = tuple(shared) if shared is not None else KNOWN_SIGNALS
    try:
        kind, what, seg = parse_tolerance_name(name, signals)
    except ValueError:
        try:
            parse_tolerance_name(name)
            found = "a signal missing from one of the logs"
        except ValueError:
            found = "unknown metric"
        raise InputError("<tolerances>", name, TOLERANCE_HELP, found) from None
    if kind in ("rms", "max"):
        d = comp.diff(what, "x", seg)
        if d is None:  # segment not flown by A
            return Verdict(name, None, tol, False, f"no {seg} segment in {comp.log_a}")
        val = d.rms if kind == "rms" else d.max_abs
        where = f"max |B-A| {d.max_abs:.4g} at x = {d.at_x_ft:.0f} ft, t = {d.at_t_s:.2f} s" \
            if d.at_x_ft is not None else "no overlapping samples"
        ok = val is not None and math.isfinite(val) and val <= tol
        return Verdict(name, val, tol, bool(ok), where)
    if kind == "touchdown":
        row = comp.touchdown.get(what)
        delta = None if row is None else row["delta"]
        if delta is None:
            return Verdict(name, None, tol, False, "touchdown missing in one log")
        return Verdict(name, abs(delta), tol, abs(delta) <= tol,
                       f"A {row['a']:.4g}, B {row['b']:.4g}")
    rows = [e for e in comp.events if e["event"] == what and e["index"] == 0]
    if not rows or rows[0]["delta_t_s"] is None:
        return Verdict(name, None, tol, False, f"{what} event missing in one log")
    r = rows[0]
    return Verdict(name, abs(r["delta_t_s"]), tol, abs(r["delta_t_s"]) <= tol,
                   f"A t = {r['a_t_s']:.2f} s, B t = {r['b_t_s']:.2f} s")


# ----------------------------------------------------------------------------- output
def _f(v, fmt=".3f") -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return format(v, fmt)


def comparison_text(c: Comparison) -> str:
    """A plain-text report of a comparison."""
    lines = [f"compare {c.scenario_a}: A = {c.plant_a} ({c.log_a})",
             f"        {'' if c.same_scenario else 'DIFFERENT SCENARIO '}"
             f"B = {c.plant_b} ({c.log_b})",
             f"  overlap x [{c.x_range_ft[0]:.0f}, {c.x_range_ft[1]:.0f}] ft, "
             f"t [{c.t_range_s[0]:.2f}, {c.t_range_s[1]:.2f}] s",
             f"  {'signal (B-A)':<16}{'rms@x':>10}{'max@x':>10}{'at x ft':>9}{'at t s':>8}"
             f"{'rms@t':>10}{'max@t':>10}"]
    for n in c.signal_names:
        dx, dt = c.diff(n, "x"), c.diff(n, "t")
        lines.append(f"  {n:<16}{_f(dx and dx.rms):>10}{_f(dx and dx.max_abs):>10}"
                     f"{_f(dx and dx.at_x_ft, '.0f'):>9}{_f(dx and dx.at_t_s, '.2f'):>8}"
                     f"{_f(dt and dt.rms):>10}{_f(dt and dt.max_abs):>10}")
    if c.touchdown:
        lines.append(f"  {'touchdown':<16}{'A':>10}{'B':>10}{'B-A':>10}")
        for m, r in c.touchdown.items():
            lines.append(f"  {m:<16}{_f(r['a']):>10}{_f(r['b']):>10}{_f(r['delta']):>10}")
    for e in c.events:
        lines.append(f"  event {e['event']}[{e['index']}]: t A {_f(e['a_t_s'], '.2f')} s, "
                     f"B {_f(e['b_t_s'], '.2f')} s, delta {_f(e['delta_t_s'], '.2f')} s")
    for v in c.verdicts:
        lines.append(f"  tol {v.name:<24} {_f(v.value, '.4g'):>10} <= {v.tolerance:<8g} "
                     f"{'pass' if v.passed else 'FAIL'}  {v.detail}")
    if c.verdicts:
        lines.append(f"  comparison: {'PASS' if c.passed else 'FAIL'}")
    return "\n".join(lines)


#: Overlay signals against time, in order; those in neither log are skipped.
OVERLAY_SIGNALS = ("de_deg", "dalpha_deg", "dtheta_deg", "airspeed_fps")


def overlay_signals(logs: list[RunLog]) -> list[str]:
    return [s for s in OVERLAY_SIGNALS if any(s in lg.columns for lg in logs)]


def log_dict(log: RunLog) -> dict[str, np.ndarray]:
    return {c: v for c, v in log.data.items() if c not in TEXT_COLUMNS}


def plant_label(log: RunLog, k: int) -> str:
    p = log.meta.get("plant") or f"log{k + 1}"
    return p


def labelled_logs(logs: list[RunLog]) -> tuple[dict, dict]:
    """Arrays and events of each log keyed by a unique plant label (for overlay plots)."""
    labels: list[str] = []
    for k, lg in enumerate(logs):
        lab = plant_label(lg, k)
        labels.append(lab if lab not in labels else f"{lab}#{k + 1}")
    return ({lab: log_dict(lg) for lab, lg in zip(labels, logs)},
            {lab: log_events(lg) for lab, lg in zip(labels, logs)})


def write_overlay_plots(logs: list[RunLog], stem_path, title: str) -> dict[str, str]:
    """``<stem>_h_x.png`` (h vs x with the commanded path) and ``<stem>_signals.png``."""
    from pathlib import Path

    from harness.outputs.plots import plot_h_x, plot_signals

    stem = Path(stem_path)
    arrays, events = labelled_logs(logs)
    out = {"h_x_png": str(stem.with_name(stem.name + "_h_x.png")),
           "signals_png": str(stem.with_name(stem.name + "_signals.png"))}
    plot_h_x(arrays, events, Path(out["h_x_png"]), title)
    plot_signals(arrays, overlay_signals(logs), Path(out["signals_png"]), title)
    return out


def write_comparison_plot(a: RunLog, b: RunLog, path, title: str) -> None:
    """One PNG: h vs x (with the commanded path) above the overlay signals against time."""
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sigs = overlay_signals([a, b])
    fig, axes = plt.subplots(1 + len(sigs), 1, figsize=(8, 3 + 2 * len(sigs)), squeeze=False)
    ax = axes[0, 0]
    ax.plot(a["x_ft"], a["h_cmd_ft"], "k--", lw=1, label="commanded")
    for k, lg in enumerate((a, b)):
        ax.plot(lg["x_ft"], lg["h_ft"], lw=1.4, label=f"h ({plant_label(lg, k)})")
    ax.set_xlabel("x (ft)")
    ax.set_ylabel("h (ft)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    for ax, s in zip(axes[1:, 0], sigs):
        for k, lg in enumerate((a, b)):
            if s in lg.columns:
                ax.plot(lg["t_s"], lg[s], lw=1.2, label=plant_label(lg, k))
        ax.set_ylabel(s)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[-1, 0].set_xlabel("t (s)")
    fig.tight_layout()
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(p, lambda tmp: fig.savefig(tmp, dpi=100, format="png"))
    plt.close(fig)
