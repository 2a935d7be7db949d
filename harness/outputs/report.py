"""A self-contained HTML report of one or more runs of a scenario and their comparison.

Figures are embedded as ``data:image/png;base64`` URIs, so the single file can be mailed or
archived. Content: the summary per plant (outcome, reason, touchdown metrics), the criteria
verdicts (pass green, fail red), the events, and, for two logs, the comparison (per-signal
RMS and largest difference on the x and t views, touchdown side by side, event timing,
tolerance verdicts), plus the h-x overlay with the commanded path and the signal overlays.
"""

from __future__ import annotations

import base64
import html
import math
import tempfile
from pathlib import Path

from linear_model.atomic import write_atomic

from harness.verify.compare.align import log_events
from harness.verify.compare.overlay import labelled_logs, log_labels, overlay_signals
from harness.verify.compare.result import Comparison
from harness.outputs.log import RunLog

_CSS = """body{font-family:sans-serif;margin:2em;max-width:1100px}
table{border-collapse:collapse;margin:0.5em 0 1.5em}
th,td{border:1px solid #bbb;padding:3px 8px;text-align:right}
th{background:#eee} td.l{text-align:left}
.pass{background:#c8f0c8} .fail{background:#f6c0c0} img{max-width:100%}"""


def _e(v) -> str:
    return html.escape(str(v))


def _n(v, fmt=".3f") -> str:
    if v is None:
        return "-"
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        if not math.isfinite(v):
            return "-"
        return format(v, fmt)
    return _e(v)


def _table(head: list[str], rows: list[list[str]], cls: list[str] | None = None) -> str:
    out = ["<table>", "<tr>" + "".join(f"<th>{_e(h)}</th>" for h in head) + "</tr>"]
    for k, r in enumerate(rows):
        c = f' class="{cls[k]}"' if cls and cls[k] else ""
        cells = "".join((f'<td class="l">{v}</td>' if j == 0 else f"<td>{v}</td>")
                        for j, v in enumerate(r))
        out.append(f"<tr{c}>{cells}</tr>")
    out.append("</table>")
    return "\n".join(out)


def _png_uri(data: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


#: The report's figures: key, caption. ``written`` (see :func:`figures`) names PNG files that
#: already hold them.
FIGURES = (("h_x", "h vs x (commanded path dashed)"),
           ("signals", "elevator, alpha, theta, airspeed vs t"))


def figures(logs: list[RunLog], title: str, written: dict[str, str] | None = None
            ) -> dict[str, bytes]:
    """PNG bytes of the h-x overlay and the signal overlays, by caption.

    ``written``: PNG files already drawn of these logs (``"h_x"``, ``"signals"``: the plots
    :func:`harness.verify.compare.overlay.write_overlay_plots` or, for one log, the run's
    ``_h_x.png`` writes), read instead of drawing the figure again (matplotlib's draw and
    save are most of a plotted run's time).
    """
    written = written or {}
    arrays = events = None
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for key, caption in FIGURES:
            sigs = overlay_signals(logs) if key == "signals" else None
            if key == "signals" and not sigs:
                continue
            if key in written:
                out[caption] = Path(written[key]).read_bytes()
                continue
            from harness.outputs.plots import plot_h_x, plot_signals

            if arrays is None:
                arrays, events = labelled_logs(logs)
            p = Path(tmp) / f"{key}.png"
            if key == "h_x":
                plot_h_x(arrays, events, p, f"{title}: h vs x")
            else:
                plot_signals(arrays, sigs, p, f"{title}: signals vs t")
            out[caption] = p.read_bytes()
    return out


def render_report(logs: list[RunLog], comparison: Comparison | None = None, *,
                  title: str | None = None, with_figures: bool = True,
                  written: dict[str, str] | None = None) -> str:
    """The HTML text of the report (``written``: figures already drawn, see :func:`figures`)."""
    name = title or (logs[0].meta.get("scenario_name") if logs else "report") or "report"
    parts = [f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>{_e(name)}</title>"
             f"<style>{_CSS}</style></head><body>", f"<h1>{_e(name)}</h1>"]
    desc = ((logs[0].meta.get("scenario") or {}).get("description") if logs else "") or ""
    if desc:
        parts.append(f"<p>{_e(desc)}</p>")

    # summary
    labels = log_labels(logs)
    head = ["", *labels]
    sums = [lg.meta.get("summary") or {} for lg in logs]
    rows = [["log", *[_e(lg.path) for lg in logs]],
            ["scenario hash", *[_e(str(lg.meta.get("scenario_hash", "-"))[:12]) for lg in logs]],
            ["controller", *[_e(s.get("controller", "-")) for s in sums]],
            ["outcome", *[_e(s.get("outcome", "-")) for s in sums]],
            ["reason", *[_e(s.get("reason") or "-") for s in sums]]]
    metrics = []
    for s in sums:
        for m in (s.get("touchdown") or {}):
            if m not in metrics:
                metrics.append(m)
    for m in metrics:
        rows.append([_e(m), *[_n((s.get("touchdown") or {}).get(m)) for s in sums]])
    rows.append(["max |de| deg", *[_n(s.get("max_abs_de_deg")) for s in sums]])
    parts += ["<h2>Summary</h2>", _table(head, rows)]

    # criteria
    parts.append("<h2>Criteria verdicts</h2>")
    for lab, s in zip(labels, sums):
        crit = s.get("criteria") or {}
        rws, cl = [], []
        for m, v in crit.items():
            rws.append([_e(m), _n(v.get("value")), _n(v.get("lo"), "g"), _n(v.get("hi"), "g"),
                        "pass" if v.get("pass") else "FAIL"])
            cl.append("pass" if v.get("pass") else "fail")
        parts.append(f"<h3>{_e(lab)}</h3>")
        parts.append(_table(["criterion", "value", "lo", "hi", "verdict"], rws, cl))

    # events
    rws = []
    for lab, lg in zip(labels, logs):
        for ev in log_events(lg):
            rws.append([_e(lab), _e(ev["event"]), _n(ev["t_s"], ".2f"),
                        _n(ev["x_ft"], ".0f"), _n(ev["h_ft"], ".1f")])
    parts += ["<h2>Events</h2>", _table(["plant", "event", "t s", "x ft", "h ft"], rws)]

    if comparison is not None:
        parts.append(comparison_html(comparison))
    if with_figures and logs:
        parts.append("<h2>Figures</h2>")
        for cap, png in figures(logs, name, written).items():
            parts.append(f"<figure><img alt=\"{_e(cap)}\" src=\"{_png_uri(png)}\">"
                         f"<figcaption>{_e(cap)}</figcaption></figure>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


def comparison_html(c: Comparison) -> str:
    parts = [f"<h2>Comparison: B = {_e(c.plant_b)} minus A = {_e(c.plant_a)}</h2>",
             f"<p>A: {_e(c.log_a)}<br>B: {_e(c.log_b)}<br>"
             f"{'same scenario' if c.same_scenario else '<b>different scenarios</b>'}; "
             f"overlap x [{c.x_range_ft[0]:.0f}, {c.x_range_ft[1]:.0f}] ft, "
             f"t [{c.t_range_s[0]:.2f}, {c.t_range_s[1]:.2f}] s</p>"]
    rows = []
    for n in c.signal_names:
        dx, dt = c.diff(n, "x"), c.diff(n, "t")
        dg, df = c.diff(n, "x", "glideslope"), c.diff(n, "x", "flare")
        rows.append([_e(n), _n(dx and dx.rms), _n(dx and dx.max_abs),
                     _n(dx and dx.at_x_ft, ".0f"), _n(dx and dx.at_t_s, ".2f"),
                     _n(dg and dg.rms), _n(df and df.rms), _n(dt and dt.rms),
                     _n(dt and dt.max_abs), _n(dt and dt.at_t_s, ".2f")])
    parts.append(_table(["signal", "rms (x)", "max |B-A| (x)", "at x ft", "at t s",
                         "rms glideslope", "rms flare", "rms (t)", "max |B-A| (t)", "at t s"],
                        rows))
    rows = [[_e(m), _n(r["a"]), _n(r["b"]), _n(r["delta"])] for m, r in c.touchdown.items()]
    parts += ["<h3>Touchdown</h3>", _table(["metric", "A", "B", "B - A"], rows)]
    rows = [[_e(f"{e['event']}[{e['index']}]"), _n(e["a_t_s"], ".2f"), _n(e["b_t_s"], ".2f"),
             _n(e["delta_t_s"], ".2f"), _n(e["a_x_ft"], ".0f"), _n(e["b_x_ft"], ".0f")]
            for e in c.events]
    parts += ["<h3>Event timing</h3>",
              _table(["event", "t A s", "t B s", "delta t s", "x A ft", "x B ft"], rows)]
    if c.verdicts:
        rows = [[_e(v.name), _n(v.value, ".4g"), _n(v.tolerance, "g"),
                 "pass" if v.passed else "FAIL", _e(v.detail)] for v in c.verdicts]
        parts += ["<h3>Tolerances</h3>",
                  _table(["tolerance", "value", "limit", "verdict", "detail"], rows,
                         ["pass" if v.passed else "fail" for v in c.verdicts])]
    return "\n".join(parts)


def write_report(path: str | Path, logs: list[RunLog], comparison: Comparison | None = None,
                 *, title: str | None = None, with_figures: bool = True,
                 written: dict[str, str] | None = None) -> str:
    """Write the report atomically; return its path."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(p, render_report(logs, comparison, title=title, with_figures=with_figures,
                                  written=written))
    return str(p)
