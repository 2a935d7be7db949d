"""JSBSim plant speed: the harness closed loop against a bare ``fdm.run()`` loop, and a landing.

Run: ``.venv/bin/python benchmarks/bench_jsbsim.py`` (or ``make bench``). Prints a table.

* **Loop ratio** (target <= 1.5): the same aircraft, trim and duration (30 s of flight at the
  JSBSim step of 1/120 s). *bare*: ``fdm.run()`` in a Python loop, nothing else. *harness*:
  :class:`harness.jsbsim_plant.JSBSimPlant` with a trivial pitch controller at a 0.05 s period,
  reading ``state`` and ``extras()`` every period as the runner logs them (autothrottle,
  rate limiter, gear checks included). Setup (load, trim) is outside both timings. Each is
  the best of ``REPEATS`` runs, interleaved.
* **Landing** (target <= 0.2 s): build the plant, load and trim (a fresh ``FGFDMExec``), fly
  the paper's IC down the 2.75 deg glideslope and the flare to main-gear contact with a small
  PD controller and the eq. 2.2 command generator, then the default 5 s rollout. Reported
  cold (the first in the process, including the one-off sanitized model copy) and warm
  (best of ``REPEATS``).
"""

from __future__ import annotations

import math
import time

from aircraft import B737, load_aircraft
from harness.fdm import make_fdm, trim
from harness.jsbsim_plant import build_jsbsim_plant
from harness.plants import InitialState
from linear_model.commands import CommandGenerator

REPEATS = 5
DURATION_S = 30.0
PERIOD_S = 0.05
AC = load_aircraft(B737)
IC = InitialState(0.243, 0.1, 0.01, -6245.0, 300.0)


def bare_loop() -> float:
    fdm = make_fdm(AC.jsbsim["model"])
    trim(fdm, AC.condition)
    n = round(DURATION_S / fdm.get_delta_t())
    run = fdm.run
    t0 = time.perf_counter()
    for _ in range(n):
        run()
    return time.perf_counter() - t0


def harness_loop() -> float:
    p = build_jsbsim_plant(AC, {}, wind_fps=0.0, scenario_file="bench")
    s = p.reset(IC)
    n = round(DURATION_S / PERIOD_S)
    t0 = time.perf_counter()
    for _ in range(n):
        de = 2.0 * s.dtheta_deg + 1.0 * s.q_dps
        p.advance(de, 0.0, 0.0, PERIOD_S)
        s = p.state
        p.extras()
    return time.perf_counter() - t0


def landing() -> tuple[float, dict]:
    t0 = time.perf_counter()
    p = build_jsbsim_plant(AC, {}, wind_fps=0.0, scenario_file="bench")
    s = p.reset(IC)
    v = AC.condition.vt_fps
    cmd = CommandGenerator(gamma_deg=2.75, v_fps=v)
    mode, t_td = None, None
    while s.t_s < 90.0:
        c = cmd.update(s.t_s, s.x_ft, s.h_ft, s.xdot_fps)
        if c.mode != mode:
            mode = c.mode
            p.set_mode(mode)
        th = (math.degrees(c.hdot_cmd_fps / v) + 0.15 * (c.h_cmd_ft - s.h_ft)
              + 0.6 * (c.hdot_cmd_fps - s.hdot_fps))
        ev = p.advance(3.0 * (s.dtheta_deg - th) + 2.0 * s.q_dps, 0.0, 0.0, PERIOD_S)
        s = p.state
        p.extras()
        if ev is not None and ev.kind == "failure":
            break
        if ev is not None and ev.kind == "touchdown":
            t_td = s.t_s
        if t_td is not None and p.rollout_complete():
            break
    wall = time.perf_counter() - t0
    return wall, {"t_td_s": t_td, "t_end_s": s.t_s}


def main() -> None:
    cold, info = landing()
    bares, harnesses, warm = [], [], []
    for _ in range(REPEATS):
        bares.append(bare_loop())
        harnesses.append(harness_loop())
        warm.append(landing()[0])
    bare, harn = min(bares), min(harnesses)
    steps = round(DURATION_S * 120)
    ratio = harn / bare
    rows = [
        ("bare fdm.run() loop, 30 s", f"{bare * 1e3:8.2f} ms", f"{bare / steps * 1e6:6.2f} us/step", ""),
        ("harness closed loop, 30 s", f"{harn * 1e3:8.2f} ms", f"{harn / steps * 1e6:6.2f} us/step", ""),
        ("ratio harness / bare", f"{ratio:8.3f}", "", "target <= 1.5 " + ("OK" if ratio <= 1.5 else "MISSED")),
        ("landing incl. load+trim, cold", f"{cold * 1e3:8.2f} ms",
         f"t_TD {info['t_td_s']:.2f} s, end {info['t_end_s']:.2f} s", ""),
        ("landing incl. load+trim, warm", f"{min(warm) * 1e3:8.2f} ms", "",
         "target <= 200 ms " + ("OK" if min(warm) <= 0.2 else "MISSED")),
    ]
    w = max(len(r[0]) for r in rows)
    print(f"{'case':<{w}}  {'time':>11}  {'detail':<32}  verdict")
    for r in rows:
        print(f"{r[0]:<{w}}  {r[1]:>11}  {r[2]:<32}  {r[3]}")


if __name__ == "__main__":
    main()
