"""Overlay plots of several logs of one scenario (one curve per plant), and their labels."""

from __future__ import annotations

import numpy as np

from linear_model.atomic import write_atomic

from harness.outputs.log import TEXT_COLUMNS, RunLog
from harness.verify.compare.align import log_events


#: Overlay signals against time, in order; those in neither log are skipped.
OVERLAY_SIGNALS = ("de_deg", "dalpha_deg", "dtheta_deg", "airspeed_fps")


def overlay_signals(logs: list[RunLog]) -> list[str]:
    return [s for s in OVERLAY_SIGNALS if any(s in lg.columns for lg in logs)]


def log_dict(log: RunLog) -> dict[str, np.ndarray]:
    return {c: v for c, v in log.data.items() if c not in TEXT_COLUMNS}


def plant_label(log: RunLog, k: int) -> str:
    p = log.meta.get("plant") or f"log{k + 1}"
    return p


def controller_label(log: RunLog) -> str:
    """The controller type, with its checkpoint where it has one (``dhp dhp_best``)."""
    c = (log.meta.get("scenario") or {}).get("controller") or {}
    ckpt = (c.get("params") or {}).get("checkpoint")
    return " ".join(str(x) for x in (c.get("type"), ckpt) if x) or "?"


def log_labels(logs: list[RunLog]) -> list[str]:
    """One distinct label per log: the plant; with the controller where plants repeat (two
    controllers flown on one plant); with ``#k`` where even that repeats."""
    labels = [plant_label(lg, k) for k, lg in enumerate(logs)]
    if len(set(labels)) < len(labels):
        labels = [f"{lab} {controller_label(lg)}" for lab, lg in zip(labels, logs)]
    seen: list[str] = []
    for k, lab in enumerate(labels):
        seen.append(lab if lab not in seen else f"{lab} #{k + 1}")
    return seen


def labelled_logs(logs: list[RunLog]) -> tuple[dict, dict]:
    """Arrays and events of each log keyed by its :func:`log_labels` label (overlay plots)."""
    labels = log_labels(logs)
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
    labels = log_labels([a, b])
    fig, axes = plt.subplots(1 + len(sigs), 1, figsize=(8, 3 + 2 * len(sigs)), squeeze=False)
    ax = axes[0, 0]
    ax.plot(a["x_ft"], a["h_cmd_ft"], "k--", lw=1, label="commanded")
    for k, lg in enumerate((a, b)):
        ax.plot(lg["x_ft"], lg["h_ft"], lw=1.4, label=f"h ({labels[k]})")
    ax.set_xlabel("x (ft)")
    ax.set_ylabel("h (ft)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    for ax, s in zip(axes[1:, 0], sigs):
        for k, lg in enumerate((a, b)):
            if s in lg.columns:
                ax.plot(lg["t_s"], lg[s], lw=1.2, label=labels[k])
        ax.set_ylabel(s)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[-1, 0].set_xlabel("t (s)")
    fig.tight_layout()
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(p, lambda tmp: fig.savefig(tmp, dpi=100, format="png"))
    plt.close(fig)
