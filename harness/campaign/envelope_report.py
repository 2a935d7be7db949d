"""Envelope maps (PNG) and ``report.html``: landing fraction per controller and plant, and
holds/breaks with the cause written in breaking cells, over the envelope's two map axes
(one set of maps per value of any further axis). Reuses the HTML helpers of
:mod:`harness.outputs.report`."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np

from harness.outputs.log import write_atomic
from harness.campaign.envelope import CAUSE_LABELS, CAUSES, verdict_rows
from harness.campaign.report import _plt


def _slices(payload: dict) -> list[dict]:
    maps = payload["maps"]
    rest = [(k, vs) for k, vs in payload["axes"] if k not in (maps["rows"], maps["columns"])]
    return [dict(zip([k for k, _ in rest], combo))
            for combo in itertools.product(*[vs for _, vs in rest])]


def _grid(payload: dict, fixed: dict, value) -> tuple[list, list, dict]:
    """``{controller: (rows x cols) array of value(cell, controller stats) or None}``."""
    maps = payload["maps"]
    axes = dict((k, vs) for k, vs in payload["axes"])
    rows, cols = axes[maps["rows"]], axes[maps["columns"]]
    names = [c["name"] for c in payload["controllers"]]
    out = {n: [[None] * len(cols) for _ in rows] for n in names}
    for cell in payload["cells"]:
        a = cell["axes"]
        if any(a[k] != v for k, v in fixed.items()):
            continue
        i, j = rows.index(a[maps["rows"]]), cols.index(a[maps["columns"]])
        for n, cs in cell["controllers"].items():
            out[n][i][j] = value(cs)
    return rows, cols, out


def _label(k: str) -> str:
    return {"gamma_deg": "glideslope (deg)", "w20_fps": "W20 (ft/s)",
            "tailwind_fps": "tailwind (ft/s)"}.get(k, k)


def _axes_grid(plt, n: int):
    ncol = min(n, 2)
    nrow = (n + ncol - 1) // ncol
    fig, axs = plt.subplots(nrow, ncol, figsize=(5.2 * ncol, 3.6 * nrow), squeeze=False,
                            layout="constrained")
    for ax in axs.flat[n:]:
        ax.set_visible(False)
    return fig, list(axs.flat[:n])


def _frame(ax, rows, cols, payload):
    ax.set_xticks(range(len(cols)), [f"{c:g}" if isinstance(c, float) else str(c)
                                     for c in cols])
    ax.set_yticks(range(len(rows)), [f"{r:g}" if isinstance(r, float) else str(r)
                                     for r in rows])
    ax.set_xlabel(_label(payload["maps"]["columns"]))
    ax.set_ylabel(_label(payload["maps"]["rows"]))


def plot_landing(payload: dict, fixed: dict, plant: str, path: Path, suffix: str) -> None:
    plt = _plt()
    rows, cols, g = _grid(payload, fixed, lambda cs: cs["plants"][plant])
    fig, axs = _axes_grid(plt, len(g))
    for ax, (name, grid) in zip(axs, g.items()):
        frac = np.array([[np.nan if s is None else s["landing_fraction"] for s in r]
                         for r in grid], dtype=float)
        im = ax.imshow(frac, origin="lower", cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
        for i, j in itertools.product(range(len(rows)), range(len(cols))):
            s = grid[i][j]
            if s is not None:
                ax.text(j, i, f"{s['landed']}/{s['n']}", ha="center", va="center", fontsize=7)
        _frame(ax, rows, cols, payload)
        ax.set_title(f"{name}, {plant}", fontsize=9)
    fig.colorbar(im, ax=axs, shrink=0.8, label="landing fraction")
    fig.suptitle(f"{payload['envelope']}: landing fraction ({plant}){suffix}", fontsize=10)
    fig.savefig(path, dpi=72)
    plt.close(fig)


def plot_verdict(payload: dict, fixed: dict, path: Path, suffix: str) -> None:
    plt = _plt()
    rows, cols, g = _grid(payload, fixed, lambda cs: cs)
    fig, axs = _axes_grid(plt, len(g))
    for ax, (name, grid) in zip(axs, g.items()):
        v = np.array([[np.nan if cs is None else float(cs["verdict"] == "holds") for cs in r]
                      for r in grid], dtype=float)
        ax.imshow(v, origin="lower", cmap="RdYlGn", vmin=-0.3, vmax=1.3, aspect="auto")
        for i, j in itertools.product(range(len(rows)), range(len(cols))):
            cs = grid[i][j]
            if cs is None:
                continue
            txt = "holds" if cs["verdict"] == "holds" else \
                f"{CAUSE_LABELS[cs['cause']]}\n{cs['cause_count']}/{cs['plants']['jsbsim']['n']}"
            ax.text(j, i, txt, ha="center", va="center", fontsize=6)
        _frame(ax, rows, cols, payload)
        ax.set_title(f"{name}: holds (green) / breaks (red, dominant cause)", fontsize=9)
    fig.suptitle(f"{payload['envelope']}: does the linear prediction hold on JSBSim?{suffix}",
                 fontsize=10)
    fig.savefig(path, dpi=72)
    plt.close(fig)


def verdict_markdown(payload: dict) -> str:
    """Per controller (and value of any further axis), a rows x columns Markdown table: in
    each cell the landings on the linear model and on JSBSim and the verdict, or the dominant
    cause with its count where it breaks."""
    maps = payload["maps"]
    out = []
    for fixed in _slices(payload):
        rows, cols, g = _grid(payload, fixed, lambda cs: cs)
        for name, grid in g.items():
            extra = "".join(f", {k} = {v}" for k, v in fixed.items())
            out.append(f"**{name}**{extra} (linear landed / JSBSim landed: verdict; rows "
                       f"{maps['rows']}, columns {maps['columns']})\n")
            out.append("| " + " | ".join([maps["rows"]] + [f"{c:g}" if isinstance(c, float)
                                                            else str(c) for c in cols]) + " |")
            out.append("|" + "---|" * (len(cols) + 1))
            for r, line in zip(rows, grid):
                if all(cs is None for cs in line):
                    continue
                cells = []
                for cs in line:
                    if cs is None:
                        cells.append("")
                        continue
                    lin, jsb = cs["plants"]["linear"], cs["plants"]["jsbsim"]
                    v = "holds" if cs["verdict"] == "holds" else \
                        f"{CAUSE_LABELS[cs['cause']]} {cs['cause_count']}"
                    cells.append(f"{lin['landed']} / {jsb['landed']}: {v}")
                out.append("| " + " | ".join([f"{r:g}" if isinstance(r, float) else str(r)]
                                             + cells) + " |")
            out.append("")
    wt = payload["wind_tolerance"]
    if wt:
        groups = list(dict.fromkeys((w["controller"], w["plant"]) for w in wt))
        rests = list(dict.fromkeys(json.dumps(w["axes"]) for w in wt))
        val = {(w["controller"], w["plant"], json.dumps(w["axes"])): w["w20_tolerance_fps"]
               for w in wt}
        out.append("**Wind tolerance**: largest W20 (ft/s) with every run of the cell and of "
                   "the calmer cells landed (-: not even the calmest)\n")
        out.append("| " + " | ".join(["cell"] + [f"{c} {p}" for c, p in groups]) + " |")
        out.append("|" + "---|" * (len(groups) + 1))
        for r in rests:
            label = ", ".join(f"{v:g}" if isinstance(v, float) else str(v)
                              for v in json.loads(r).values())
            cells = []
            for c, p in groups:
                v = val.get((c, p, r), "")
                cells.append("" if v == "" else "-" if v is None else f"{v:g}")
            out.append("| " + " | ".join([label] + cells) + " |")
        out.append("")
    return "\n".join(out)


def write_envelope_report(camp, out_dir: Path, payload: dict, *, html: bool = True) -> dict:
    from harness.outputs.report import _CSS, _e, _n, _table

    files: dict[str, Path] = {}
    files["verdicts_md"] = out_dir / "verdicts.md"
    write_atomic(files["verdicts_md"], verdict_markdown(payload))
    for n, fixed in enumerate(_slices(payload)):
        tag = "" if not fixed else f"_s{n}"
        suffix = "" if not fixed else " [" + ", ".join(f"{k} = {v}" for k, v in
                                                       fixed.items()) + "]"
        for plant in ("linear", "jsbsim"):
            files[f"landing_{plant}{tag}_png"] = out_dir / f"landing_{plant}{tag}.png"
            plot_landing(payload, fixed, plant, files[f"landing_{plant}{tag}_png"], suffix)
        files[f"verdict{tag}_png"] = out_dir / f"verdict{tag}.png"
        plot_verdict(payload, fixed, files[f"verdict{tag}_png"], suffix)
    if html:
        axes = [k for k, _ in payload["axes"]]
        tol = ", ".join(f"|d {m}| <= {v:g}" for m, v in payload["tolerances"].items())
        parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>"
                 f"{_e(payload['envelope'])}</title><style>{_CSS}</style></head><body>",
                 f"<h1>Envelope {_e(payload['envelope'])}</h1>"
                 f"<p>{_e(payload['description'])}</p>",
                 f"<p>{payload['seeds_per_cell']} seeds per cell, seed {payload['seed']}, "
                 f"{payload['n_runs']} runs; base scenario {_e(payload['base_scenario'])}; "
                 f"tolerances {_e(tol)}. {_e(payload['verdict_rule'])}.</p>",
                 "<h2>Maps</h2>"]
        for k, f in files.items():
            if not k.endswith("_png"):
                continue
            parts.append(f"<figure><img alt='{_e(k)}' src='{_e(Path(f).name)}'>"
                         f"<figcaption>{_e(Path(f).name)}</figcaption></figure>")
        parts.append("<h2>Verdicts</h2>")
        vr = verdict_rows(payload)
        parts.append(_table(axes + ["controller", "landed linear", "landed JSBSim",
                                    "mean d hdot_TD (ft/s)", "verdict", "cause"],
                            [[_e(r[a]) for a in axes] + [
                                _e(r["controller"]), r["landed_linear"], r["landed_jsbsim"],
                                _n(r["d_hdot_td_fps"], "+.2f"), r["verdict"],
                                _e(f"{r['cause']} ({r['cause_count']})" if r["cause"] else "")]
                             for r in vr]))
        parts.append("<h2>Paired differences JSBSim - linear (mean [95 % interval])</h2>")
        body = []
        mets = list(payload["tolerances"]) + ["xdot_td_fps", "t_td_s"]
        mets = list(dict.fromkeys(mets))
        for cell in payload["cells"]:
            for name, cs in cell["controllers"].items():
                p = cs["paired_jsbsim_minus_linear"]
                body.append([_e(cell["axes"][a]) for a in axes] + [_e(name), str(cs["n_pairs"])]
                            + [_e(_iv(p.get(m))) for m in mets])
        parts.append(_table(axes + ["controller", "pairs"] + mets, body))
        parts.append("<h2>Wind tolerance (largest W20 with every run landed, ft/s)</h2>")
        parts.append(_table(["controller", "plant", "cell axes", "W20 tolerance"], [
            [_e(w["controller"]), _e(w["plant"]), _e(w["axes"]),
             _e("none" if w["w20_tolerance_fps"] is None else f"{w['w20_tolerance_fps']:g}")]
            for w in payload["wind_tolerance"]]))
        parts.append("<h2>Causes (one per JSBSim run, the first that applies)</h2>")
        parts.append(_table(["cause", "rule"], [[_e(k), _e(v)] for k, v in CAUSES.items()]))
        parts.append("</body></html>")
        files["report_html"] = out_dir / "report.html"
        write_atomic(files["report_html"], "\n".join(parts) + "\n")
    return {k: str(v) for k, v in files.items()}


def _iv(p: dict | None) -> str:
    if not p or p.get("mean") is None:
        return ""
    if p["lo"] is None:
        return f"{p['mean']:.3g}"
    return f"{p['mean']:.3g} [{p['lo']:.3g}, {p['hi']:.3g}]"
