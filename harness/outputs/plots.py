"""Figures beside the log (matplotlib, Agg backend): the paper's Fig. 4 style h-x plot and
elevator against time."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # before pyplot: no GUI backend is looked for
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from linear_model.atomic import write_atomic  # noqa: E402

from harness.verify.criteria import X_TD_WINDOW_FT  # noqa: E402

#: Fixed margins (inches) around the axes: left (y tick labels and label), right, bottom (x
#: tick labels and label), top (title), and the gap between stacked axes. A layout engine
#: (constrained or tight) measures every text by drawing the figure once more before the real
#: draw: that was 40 % of each PNG's time, for margins these fixed ones match.
_MARGINS_IN = {"left": 0.8, "right": 0.15, "bottom": 0.5, "top": 0.35, "gap": 0.15}


def _layout(fig, n_rows: int) -> None:
    """Place ``n_rows`` stacked axes with :data:`_MARGINS_IN`, whatever the figure size."""
    w, h = fig.get_size_inches()
    m = _MARGINS_IN
    axes_h = (h - m["top"] - m["bottom"] - (n_rows - 1) * m["gap"]) / n_rows
    fig.subplots_adjust(left=m["left"] / w, right=1.0 - m["right"] / w, bottom=m["bottom"] / h,
                        top=1.0 - m["top"] / h, hspace=m["gap"] / axes_h)


def _save(fig, path: Path) -> None:
    # zlib level 3 instead of PIL's 6: the same pixels, 12 % more bytes, 40 % less time
    # encoding (26 against 41 ms of CPU for a 4-axes figure, measured)
    write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=110, format="png",
                                               pil_kwargs={"compress_level": 3}))
    plt.close(fig)


def plot_h_x(logs: dict[str, dict[str, np.ndarray]], events: dict[str, list], path: Path,
             title: str) -> None:
    """Height against along-track distance for each plant, the commanded path and events."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    _layout(fig, 1)
    first = True
    for plant, d in logs.items():
        if first:
            ax.plot(d["x_ft"], d["h_cmd_ft"], "k--", lw=1, label="commanded")
            first = False
        ax.plot(d["x_ft"], d["h_ft"], lw=1.5, label=f"h ({plant})")
        for ev in events.get(plant, []):
            marker = "o" if ev["event"] == "flare" else "s"
            ax.plot(ev["x_ft"], ev["h_ft"], marker, ms=6, mfc="none",
                    label=f"{ev['event']} ({plant}) t={ev['t_s']:.1f} s")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.axvspan(*X_TD_WINDOW_FT, ymax=0.04, color="tab:green", alpha=0.3, label="x_TD window")
    ax.set_xlabel("x (ft)")
    ax.set_ylabel("h (ft)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    _save(fig, path)


def plot_signals(logs: dict[str, dict[str, np.ndarray]], signals: list[str], path: Path,
                 title: str) -> None:
    """Stacked time histories of ``signals`` for each plant (signals a plant lacks are skipped)."""
    fig, axes = plt.subplots(len(signals), 1, figsize=(8, 2.2 * len(signals)), sharex=True,
                             squeeze=False)
    _layout(fig, len(signals))
    for ax, sig in zip(axes[:, 0], signals):
        for plant, d in logs.items():
            if sig in d:
                ax.plot(d["t_s"], d[sig], lw=1.2, label=plant)
        ax.set_ylabel(sig)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[-1, 0].set_xlabel("t (s)")
    axes[0, 0].set_title(title)
    _save(fig, path)
