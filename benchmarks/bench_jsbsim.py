"""JSBSim plant speed: ``autoland run``'s own loop against a bare ``fdm.run()`` loop, and a landing.

Run: ``.venv/bin/python benchmarks/bench_jsbsim.py`` (or ``make bench``). Prints a table.

* **Loop ratio** (target <= 1.5): 30 s of flight at the JSBSim step of 1/120 s. *bare*:
  ``fdm.run()`` in a Python loop on the same trimmed aircraft, nothing else. *runner*:
  :func:`harness.runner.run`, the one simulation loop ``autoland run`` uses (PID controller,
  command generator, gust series, log rows, autothrottle, rate limiter, gear checks), on
  ``scenarios/pid_calm.yaml`` on the JSBSim plant, started on the same glideslope at 600 ft
  (x = -12491 ft) with ``t_max_s = 30``, so all 30 s are approach. Its setup
  (model load, trim, gust series, controller) is measured by the same call with
  ``t_max_s`` of one controller period and subtracted, so both columns are 30 s of loop.
  Each is the best of ``REPEATS`` runs, interleaved.
* **Landing** (target <= 0.2 s): :func:`harness.runner.run` of ``scenarios/pid_calm.yaml``
  on the JSBSim plant, i.e. ``autoland run`` without its file writing: a fresh
  ``FGFDMExec``, load and trim, the approach, flare, touchdown and the 5 s rollout. Reported
  cold (the first in the process, including the one-off sanitized model copy) and warm
  (best of ``REPEATS``).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

from aircraft import B737, load_aircraft
from harness.jsbsim.fdm import make_fdm, trim
from harness.runner import run
from harness.scenario import load_scenario

REPEATS = 5
DURATION_S = 30.0
SCENARIO = Path(__file__).resolve().parent.parent / "scenarios" / "pid_calm.yaml"
AC = load_aircraft(B737)


def bare_loop(duration_s: float) -> float:
    fdm = make_fdm(AC.jsbsim["model"])
    trim(fdm, AC.condition)
    n = round(duration_s / fdm.get_delta_t())
    step = fdm.run
    t0 = time.perf_counter()
    for _ in range(n):
        step()
    return time.perf_counter() - t0


def _timed_run(sc) -> tuple[float, dict]:
    t0 = time.perf_counter()
    res = run(sc, "jsbsim")
    return time.perf_counter() - t0, res.summary


def main() -> None:
    base = load_scenario(SCENARIO)
    period = base.resolved["sim"]["controller_period_s"]
    high = dict(base.resolved["initial"], h_ft=600.0, x_ft=-600.0 / math.tan(math.radians(2.75)))
    long_sc = base.with_overrides(initial=high,
                                  sim=dict(base.resolved["sim"], t_max_s=DURATION_S))
    short_sc = base.with_overrides(initial=high, sim=dict(base.resolved["sim"], t_max_s=period))
    cold, summ = _timed_run(base)
    bares, longs, shorts, warm = [], [], [], []
    for _ in range(REPEATS):
        bares.append(bare_loop(DURATION_S - period))
        longs.append(_timed_run(long_sc)[0])
        shorts.append(_timed_run(short_sc)[0])
        warm.append(_timed_run(base)[0])
    bare = min(bares)
    loop = min(longs) - min(shorts)
    steps = round((DURATION_S - period) * 120)
    ratio = loop / bare
    td = summ["touchdown"] or {}
    rows = [
        ("bare fdm.run() loop, 30 s", f"{bare * 1e3:8.2f} ms", f"{bare / steps * 1e6:6.2f} us/step", ""),
        ("harness.runner.run loop, 30 s", f"{loop * 1e3:8.2f} ms", f"{loop / steps * 1e6:6.2f} us/step",
         f"(run {min(longs) * 1e3:.1f} - setup {min(shorts) * 1e3:.1f} ms)"),
        ("ratio runner / bare", f"{ratio:8.3f}", "", "target <= 1.5 " + ("OK" if ratio <= 1.5 else "MISSED")),
        ("landing (runner.run), cold", f"{cold * 1e3:8.2f} ms",
         f"{summ['outcome']}, t_TD {td.get('t_td_s', float('nan')):.2f} s", ""),
        ("landing (runner.run), warm", f"{min(warm) * 1e3:8.2f} ms", "",
         "target <= 200 ms " + ("OK" if min(warm) <= 0.2 else "MISSED")),
    ]
    w = max(len(r[0]) for r in rows)
    print(f"{'case':<{w}}  {'time':>11}  {'detail':<32}  verdict")
    for r in rows:
        print(f"{r[0]:<{w}}  {r[1]:>11}  {r[2]:<32}  {r[3]}")


if __name__ == "__main__":
    main()
