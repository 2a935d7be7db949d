"""Dispersion plots (PNG) and the side-by-side report (HTML, figures beside it as files).

Reuses the HTML helpers of :mod:`harness.outputs.report` (table, escaping, CSS).
"""

from __future__ import annotations

import math
from pathlib import Path

from harness.outputs.log import write_atomic
from harness.campaign.stats import PERCENTILES

HIST_METRICS = ("x_td_ft", "hdot_td_fps", "theta_td_deg", "xdot_td_fps")


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_scatter(rows, crit, path: Path, title: str, plant: str) -> None:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 5))
    ctrls = sorted({r["controller"] for r in rows})
    for c in ctrls:
        rs = [r for r in rows if r["controller"] == c and r["plant"] == plant
              and r["x_td_ft"] is not None]
        ax.scatter([r["x_td_ft"] for r in rs], [r["hdot_td_fps"] for r in rs], s=6, alpha=0.5,
                   label=f"{c} (n={len(rs)})")
    if "x_td_ft" in crit and "hdot_td_fps" in crit:
        (x0, x1), (h0, h1) = crit["x_td_ft"], crit["hdot_td_fps"]
        ax.add_patch(plt.Rectangle((x0, h0), x1 - x0, h1 - h0, fill=False, color="k", lw=1.5,
                                   ls="--", label="criteria window"))
    ax.set_xlabel("x_TD (ft)")
    ax.set_ylabel("hdot_TD (ft/s)")
    ax.set_title(f"{title}: touchdown dispersion, {plant}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=90, format="png"))
    plt.close(fig)


def plot_hists(rows, crit, path: Path, title: str, plant: str) -> None:
    plt = _plt()
    fig, axes = plt.subplots(2, 2, figsize=(9, 6))
    ctrls = sorted({r["controller"] for r in rows})
    for ax, m in zip(axes.flat, HIST_METRICS):
        for c in ctrls:
            v = [r[m] for r in rows if r["controller"] == c and r["plant"] == plant
                 and r[m] is not None and math.isfinite(r[m])]
            if v:
                ax.hist(v, bins=40, histtype="step", label=c)
        if m in crit:
            for lim in crit[m]:
                ax.axvline(lim, color="k", ls="--", lw=1)
        ax.set_xlabel(m)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=8)
    fig.suptitle(f"{title}: touchdown histograms, {plant}")
    fig.tight_layout()
    write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=80, format="png"))
    plt.close(fig)


def write_report(camp, out_dir: Path, rows, stats, crit, *, html: bool = True) -> dict:
    from harness.outputs.report import _CSS, _e, _n, _table

    files = {}
    plants = sorted({r["plant"] for r in rows})
    for p in plants:
        files[f"scatter_{p}_png"] = out_dir / f"dispersion_{p}.png"
        plot_scatter(rows, crit, files[f"scatter_{p}_png"], camp.name, p)
        files[f"hist_{p}_png"] = out_dir / f"histograms_{p}.png"
        plot_hists(rows, crit, files[f"hist_{p}_png"], camp.name, p)
    if html:
        groups = list(stats)
        parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>{_e(camp.name)}"
                 f"</title><style>{_CSS}</style></head><body>",
                 f"<h1>Campaign {_e(camp.name)}</h1><p>{_e(camp.resolved['description'])}</p>",
                 f"<p>{camp.resolved['runs']} draws, seed {camp.resolved['seed']}, plants "
                 f"{_e(', '.join(camp.resolved['plants']))}; base scenario "
                 f"{_e(camp.resolved['base_scenario'])}; dispersions "
                 f"{_e(camp.resolved['dispersions'])}</p>",
                 "<h2>Outcomes</h2>"]
        parts.append(_table(["group", "n", "landed", "out of window", "failed", "crashed"],
                            [[_e(g), str(stats[g]["n"])] + [str(stats[g]["outcomes"][o]) for o in
                             ("landed", "out_of_window", "failed", "crashed")] for g in groups]))
        parts.append("<h2>Criteria: failure fraction (two-sided 95 % Clopper-Pearson upper "
                     "bound)</h2>")
        cnames = list(stats[groups[0]]["criteria"]) if groups else []
        parts.append(_table(["group"] + cnames, [[_e(g)] + [
            f"{stats[g]['criteria'][c]['fraction']:.4f} ({stats[g]['criteria'][c]['cp95_upper']:.4f})"
            for c in cnames] for g in groups]))
        for m in ("x_td_ft", "hdot_td_fps", "theta_td_deg", "xdot_td_fps", "airspeed_td_fps"):
            parts.append(f"<h3>{_e(m)}</h3>")
            head = ["group", "n", "mean", "std"] + [f"p{p}" for p in PERCENTILES]
            body = []
            for g in groups:
                d = stats[g]["metrics"][m]
                body.append([_e(g), str(d["n"])] + [_n(d.get(k), ".2f") for k in
                            ["mean", "std"] + [f"p{p}" for p in PERCENTILES]])
            parts.append(_table(head, body))
        parts.append("<h2>Figures</h2>")
        for k, f in files.items():
            parts.append(f"<figure><img alt='{_e(k)}' src='{_e(Path(f).name)}'>"
                         f"<figcaption>{_e(Path(f).name)}</figcaption></figure>")
        parts.append("</body></html>")
        files["report_html"] = out_dir / "report.html"
        write_atomic(files["report_html"], "\n".join(parts) + "\n")
    return {k: str(v) for k, v in files.items()}
