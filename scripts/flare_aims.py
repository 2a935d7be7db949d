"""The flare aims of the steep scenarios (Figs. 7 and 8): geometry and the sink-rate sweep.

Geometry (``geometry``): a fixed-tau flare (``tau_x`` ft) aiming at a touchdown sink
``hdot_aim`` engages at its tangent height ``h_f = tau_x (V tan g + hdot_aim) / V`` and
commands touchdown ``tau_x ln(V tan g / |hdot_aim|)`` beyond the flare point, i.e. at
``x_aim - h_f / tan g + tau_x ln(V tan g / |hdot_aim|)``. Each Fig. 7 scenario places the aim
point so that this is x = 700 ft and starts on its path at 300 ft (``x0 = x_aim - 300/tan g``);
Fig. 8 aims its first (2.75 deg) path so that after the change at 150 ft, which moves the aim
``150/tan 2.75 - 150/tan 7`` back, the 7 deg path aims where Fig. 7's does.
``tests/test_flare_aims.py`` checks the scenario files against this.

Sink aim (``sweep_sink_aim``): the multi-trajectory DHP on the three Fig. 7 angles with the
touchdown sink aimed at 1.5 .. 3.0 ft/s (geometry re-derived for each). The pick is the aim
closest to the paper's 2.5 ft/s whose worst linear touchdown over the three angles is inside
the window's [-3, 0] ft/s (2.5 itself lands at -3.4 ft/s at 7 deg).

Run: ``python scripts/flare_aims.py [--json]`` (12 linear landings, a few seconds).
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

V_FPS = 235.6
TAU_X_FT = 1178.0  # a 5 s flare time constant at V (see paper_fig7_dhp_multi_2p75.yaml)
X_TD_CMD_FT = 700.0
H0_FT = 300.0
FIG7 = {2.75: "paper_fig7_dhp_multi_2p75", 5.0: "paper_fig7_dhp_multi_5",
        7.0: "paper_fig7_dhp_multi_7"}
SINK_AIMS = (-1.5, -2.0, -2.5, -3.0)
PAPER_AIM_FPS = -2.5
WINDOW_HDOT_LO = -3.0


def geometry(gamma_deg: float, hdot_aim_fps: float = -2.0, tau_x_ft: float = TAU_X_FT,
             x_td_cmd_ft: float = X_TD_CMD_FT) -> dict:
    """``h_f_ft``, ``aim_x_ft`` and ``x0_ft`` of a fixed-tau flare (module docstring)."""
    tg = math.tan(math.radians(gamma_deg))
    sink = V_FPS * tg
    h_f = tau_x_ft * (sink + hdot_aim_fps) / V_FPS
    aim = x_td_cmd_ft + h_f / tg - tau_x_ft * math.log(sink / -hdot_aim_fps)
    return {"gamma_deg": gamma_deg, "h_f_ft": h_f, "aim_x_ft": aim, "x0_ft": aim - H0_FT / tg}


def fig8_geometry(hdot_aim_fps: float = -2.0, h_change_ft: float = 150.0) -> dict:
    """First-path aim and start of Fig. 8 so that its 7 deg path aims where Fig. 7's does."""
    g7 = geometry(7.0, hdot_aim_fps)
    shift = (h_change_ft / math.tan(math.radians(2.75))
             - h_change_ft / math.tan(math.radians(7.0)))
    aim = g7["aim_x_ft"] + shift
    return {"aim_x_ft": aim, "x0_ft": aim - H0_FT / math.tan(math.radians(2.75)),
            "shift_ft": shift, "aim7_x_ft": g7["aim_x_ft"]}


def sweep_sink_aim(aims=SINK_AIMS) -> dict:
    rows = []
    for aim in aims:
        worst = 0.0
        per = {}
        for gamma, name in FIG7.items():
            g = geometry(gamma, aim)
            sc = load_scenario(REPO / "scenarios" / f"{name}.yaml")
            r = sc.resolved
            sc = sc.with_overrides(
                initial=dict(r["initial"], x_ft=g["x0_ft"]),
                glideslope=dict(r["glideslope"], aim_x_ft=g["aim_x_ft"]),
                flare=dict(r["flare"], hdot_td_fps=aim),
                # the sweep flies the trained design under candidate aims on purpose
                controller=dict(r["controller"], params=dict(r["controller"]["params"],
                                                             allow_flare_mismatch=True)))
            td = run(sc, "linear").summary["touchdown"]
            h = -math.inf if td is None else td["hdot_td_fps"]
            per[str(gamma)] = {"hdot_td_fps": h, "x_td_ft": None if td is None else td["x_td_ft"]}
            worst = min(worst, h)
        rows.append({"hdot_aim_fps": aim, "worst_hdot_td_fps": worst, "per_gamma": per})
    ok = [r for r in rows if r["worst_hdot_td_fps"] >= WINDOW_HDOT_LO]
    chosen = (min(ok, key=lambda r: abs(r["hdot_aim_fps"] - PAPER_AIM_FPS))["hdot_aim_fps"]
              if ok else None)
    return {"rows": rows, "chosen_hdot_aim_fps": chosen}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    geo = {"fig7": [geometry(g) for g in FIG7], "fig8": fig8_geometry()}
    res = sweep_sink_aim()
    if a.json:
        print(json.dumps({"geometry": geo, "sink_aim": res}, indent=2))
        return 0
    for g in geo["fig7"]:
        print(f"gamma {g['gamma_deg']:5.2f} deg: h_f {g['h_f_ft']:6.1f} ft, aim_x "
              f"{g['aim_x_ft']:8.1f} ft, x0 {g['x0_ft']:8.1f} ft")
    f8 = geo["fig8"]
    print(f"fig8: first aim_x {f8['aim_x_ft']:.1f} ft, x0 {f8['x0_ft']:.1f} ft "
          f"(shift {f8['shift_ft']:.1f} ft)")
    print(f"{'aim':>6} " + " ".join(f"{g:>14g}" for g in FIG7) + f" {'worst':>7}")
    for r in res["rows"]:
        cells = " ".join(f"{p['hdot_td_fps']:6.2f} {p['x_td_ft']:7.0f}" for p in
                         r["per_gamma"].values())
        print(f"{r['hdot_aim_fps']:6.1f} {cells} {r['worst_hdot_td_fps']:7.2f}")
    print(f"chosen sink aim: {res['chosen_hdot_aim_fps']} ft/s (closest to the paper's "
          f"{PAPER_AIM_FPS} whose worst linear touchdown is >= {WINDOW_HDOT_LO} ft/s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
