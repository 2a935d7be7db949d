"""The sweep behind the JSBSim autothrottle's flare retard time (default 8 s).

The flare retard ramps the throttle to idle over ``jsbsim.retard_time_s`` from flare engage.
Chosen from the paired JSBSim-minus-linear touchdown sink rate of the Fig. 4 PID twin
(``scenarios/jsbsim_fig4_pid_gust.yaml``) over gust seeds 1..10: the retard should cost as
little sink rate as possible without floating the touchdown past the window (x_TD > 1000 ft).
Printed per retard time: JSBSim hdot_TD mean and worst, the paired mean (JSBSim - linear)
of hdot_TD and of x_TD, and how many touchdowns land beyond 1000 ft; ``flare_retard: false``
(no retard) for reference. The pick is the shortest retard whose paired hdot_TD cost is
within 0.5 ft/s and that floats no landing past 1000 ft.

Run: ``python scripts/sweep_retard_time.py [--seeds 1-10 | --heldout] [--json]`` (about 70 JSBSim and 10
linear landings, a few seconds). ``README.md`` quotes its 8 s and 3 s rows;
``tests/test_readme_numbers.py`` re-runs them.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from harness.runner import run  # noqa: E402
from harness.scenario import load_scenario  # noqa: E402

SCENARIO = REPO / "scenarios" / "jsbsim_fig4_pid_gust.yaml"
RETARD_S = (3.0, 4.5, 6.0, 8.0, 10.0)
SEEDS = tuple(range(1, 11))
#: the selection rule (module docstring)
MAX_HDOT_COST_FPS = 0.5
X_FLOAT_FT = 1000.0


def _td(sc, plant):
    td = run(sc, plant).summary["touchdown"]
    return (math.nan, math.nan) if td is None else (td["x_td_ft"], td["hdot_td_fps"])


def sweep(seeds=SEEDS, retards=RETARD_S) -> dict:
    """Rows per retard time (``None``: no retard) and the chosen one."""
    base = load_scenario(SCENARIO)
    r = base.resolved

    def seeded(s, **over):
        return base.with_overrides(gusts=dict(r["gusts"], seed=s), **over)

    lin = {s: _td(seeded(s), "linear") for s in seeds}
    rows = []
    for rt in tuple(retards) + (None,):
        js = dict(r["jsbsim"], **({"flare_retard": False} if rt is None
                                  else {"retard_time_s": rt}))
        jsb = {s: _td(seeded(s, jsbsim=js), "jsbsim") for s in seeds}
        n = len(seeds)
        rows.append({
            "retard_time_s": rt,
            "jsbsim_hdot_mean_fps": sum(jsb[s][1] for s in seeds) / n,
            "jsbsim_hdot_worst_fps": min(jsb[s][1] for s in seeds),
            "paired_hdot_fps": sum(jsb[s][1] - lin[s][1] for s in seeds) / n,
            "paired_x_ft": sum(jsb[s][0] - lin[s][0] for s in seeds) / n,
            "x_beyond_1000": sum(jsb[s][0] > X_FLOAT_FT for s in seeds),
        })
    ok = [r for r in rows if r["retard_time_s"] is not None
          and r["paired_hdot_fps"] >= -MAX_HDOT_COST_FPS and r["x_beyond_1000"] == 0]
    chosen = min(ok, key=lambda r: r["retard_time_s"])["retard_time_s"] if ok else None
    return {"seeds": list(seeds), "linear_hdot_mean_fps": sum(lin[s][1] for s in seeds)
            / len(seeds), "rows": rows, "chosen_retard_time_s": chosen,
            "by_retard": {str(r["retard_time_s"]): r for r in rows}}


def _seeds(text: str) -> tuple[int, ...]:
    lo, _, hi = text.partition("-")
    return tuple(range(int(lo), int(hi or lo) + 1))


def heldout_seeds(base: int = 20261214, n: int = 20) -> tuple[int, ...]:
    """The gust seeds of campaigns/heldout_gust_seeds.yaml (runs 0..n-1 of seed ``base``)."""
    from harness.campaign.spec import gust_seed_for

    return tuple(gust_seed_for(base, i) for i in range(n))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1-10", help="gust seeds, e.g. 1-10")
    ap.add_argument("--heldout", action="store_true",
                    help="the 20 held-out gust seeds of campaigns/heldout_gust_seeds.yaml")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    if a.heldout:
        a.seeds = "held-out (campaigns/heldout_gust_seeds.yaml)"
    res = sweep(heldout_seeds() if a.heldout else _seeds(a.seeds))
    if a.json:
        print(json.dumps(res, indent=2))
        return 0
    print(f"linear hdot_TD mean {res['linear_hdot_mean_fps']:.2f} ft/s over seeds {a.seeds}")
    print(f"{'retard':>8} {'hdot mean':>10} {'worst':>7} {'paired hdot':>12} {'paired x':>9} "
          f"{'x>1000':>7}")
    for r in res["rows"]:
        rt = "none" if r["retard_time_s"] is None else f"{r['retard_time_s']:g} s"
        print(f"{rt:>8} {r['jsbsim_hdot_mean_fps']:10.2f} {r['jsbsim_hdot_worst_fps']:7.2f} "
              f"{r['paired_hdot_fps']:12.2f} {r['paired_x_ft']:9.0f} {r['x_beyond_1000']:7d}")
    print(f"chosen: {res['chosen_retard_time_s']} s (shortest retard with paired hdot_TD cost "
          f"<= {MAX_HDOT_COST_FPS} ft/s and no x_TD > {X_FLOAT_FT:g} ft)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
