"""Issue 11 targets from a finished frozen-vs-adaptive campaign folder (run records).

    python benchmarks/adaptive_targets.py campaigns_out/adaptive_vs_frozen_jsbsim [--json]

Per controller (``dhp_frozen``, ``dhp_adaptive``): window misses on JSBSim (a run that is not
``landed``), the paired JSBSim-minus-linear touchdown sink rate ``hdot_TD`` (mean over the
draws where both plants touched down), and on the linear plant the relative change of the
adaptive controller's touchdown metrics against the frozen one's (mean over draws of
``|m_ad - m_fr| / |m_fr|`` and the largest) and of their means over the draws. Then the
ratios of the targets.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

METRICS = ("x_td_ft", "hdot_td_fps", "theta_td_deg", "xdot_td_fps")


def load_records(folder: Path) -> dict[tuple[str, str], dict[int, dict]]:
    out: dict[tuple[str, str], dict[int, dict]] = {}
    for f in sorted((folder / "runs").glob("*.json")):
        r = json.loads(f.read_text())
        out.setdefault((r["controller"], r["plant"]), {})[r["index"]] = r
    return out


def targets(recs: dict, frozen: str = "dhp_frozen", adaptive: str = "dhp_adaptive") -> dict:
    res: dict = {}
    for c in (frozen, adaptive):
        js, li = recs.get((c, "jsbsim"), {}), recs.get((c, "linear"), {})
        miss = sum(r["outcome"] != "landed" for r in js.values())
        miss_lin = sum(r["outcome"] != "landed" for r in li.values())
        d = [js[i]["touchdown"]["hdot_td_fps"] - li[i]["touchdown"]["hdot_td_fps"]
             for i in sorted(js) if i in li and js[i]["touchdown"] and li[i]["touchdown"]]
        res[c] = {"jsbsim_runs": len(js), "jsbsim_misses": miss, "linear_runs": len(li),
                  "linear_misses": miss_lin, "paired_draws": len(d),
                  "mean_dhdot_jsbsim_minus_linear_fps": float(np.mean(d)) if d else None}
    fr, ad = recs.get((frozen, "linear"), {}), recs.get((adaptive, "linear"), {})
    rel = {m: [] for m in METRICS}
    for i in sorted(fr):
        if i in ad and fr[i]["touchdown"] and ad[i]["touchdown"]:
            for m in METRICS:
                a, b = ad[i]["touchdown"][m], fr[i]["touchdown"][m]
                rel[m].append(abs(a - b) / max(abs(b), 1e-9))
    res["linear_rel_change"] = {m: {"mean": float(np.mean(v)), "max": float(np.max(v))}
                                for m, v in rel.items() if v}
    both = [i for i in sorted(fr) if i in ad and fr[i]["touchdown"] and ad[i]["touchdown"]]
    res["linear_mean_rel_change"] = {}
    for m in METRICS:
        mf = np.mean([fr[i]["touchdown"][m] for i in both]) if both else float("nan")
        ma = np.mean([ad[i]["touchdown"][m] for i in both]) if both else float("nan")
        res["linear_mean_rel_change"][m] = {"frozen_mean": float(mf), "adaptive_mean": float(ma),
                                            "rel": float(abs(ma - mf) / abs(mf))}
    f, a = res[frozen], res[adaptive]
    res["ratios"] = {
        "misses_adaptive_over_frozen": a["jsbsim_misses"] / max(f["jsbsim_misses"], 1),
        "dhdot_adaptive_over_frozen": (a["mean_dhdot_jsbsim_minus_linear_fps"]
                                       / f["mean_dhdot_jsbsim_minus_linear_fps"]
                                       if f["mean_dhdot_jsbsim_minus_linear_fps"] else None),
    }
    return res


def print_targets(res: dict, file=sys.stdout) -> None:
    print(f"{'controller':14s} {'JSBSim misses':>14s} {'linear misses':>14s} "
          f"{'mean dhdot_TD (JSBSim-linear) ft/s':>36s}", file=file)
    for c, v in res.items():
        if c in ("linear_rel_change", "linear_mean_rel_change", "ratios"):
            continue
        dh = v["mean_dhdot_jsbsim_minus_linear_fps"]
        print(f"{c:14s} {v['jsbsim_misses']:>6d} / {v['jsbsim_runs']:<5d} "
              f"{v['linear_misses']:>6d} / {v['linear_runs']:<5d} "
              f"{dh if dh is None else round(dh, 3)!s:>36s}  ({v['paired_draws']} pairs)",
              file=file)
    print("linear plant, adaptive vs frozen |relative change| of touchdown metrics:", file=file)
    for m, v in res["linear_rel_change"].items():
        print(f"  {m:14s} mean {100 * v['mean']:.3f} %  max {100 * v['max']:.3f} %", file=file)
    print("linear plant, mean over the draws, adaptive vs frozen:", file=file)
    for m, v in res["linear_mean_rel_change"].items():
        print(f"  {m:14s} frozen {v['frozen_mean']:9.3f}  adaptive {v['adaptive_mean']:9.3f}  "
              f"|change| {100 * v['rel']:.2f} % (target <= 1 %)", file=file)
    r = res["ratios"]
    print(f"misses adaptive/frozen {r['misses_adaptive_over_frozen']:.3f} (target <= 0.5); "
          f"dhdot adaptive/frozen {r['dhdot_adaptive_over_frozen']:.3f} (target <= 0.5)",
          file=file)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    res = targets(load_records(Path(a.folder)))
    print(json.dumps(res, indent=1)) if a.json else print_targets(res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
