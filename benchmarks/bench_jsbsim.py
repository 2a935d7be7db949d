"""JSBSim plant speed: ``autoland run``'s own loop against its floors, side by side.

    .venv/bin/python benchmarks/bench_jsbsim.py            # the table (``make bench``)
    .venv/bin/python benchmarks/bench_jsbsim.py --profile  # where the loop's time goes

Times are CPU seconds of this process (``time.process_time``), so that the other processes of
a shared machine change them less than wall-clock time; each is the best of ``REPEATS``,
the cases interleaved. Every ratio is of two figures measured in the same run.

* **Loop ratio** (target <= 1.5): 30 s of flight at the JSBSim step of 1/120 s. *bare*:
  ``fdm.run()`` in a Python loop on the same trimmed aircraft, nothing else. *runner*:
  :func:`harness.runner.run`, the one simulation loop ``autoland run`` uses (PID controller,
  command generator, gust series, log rows, autothrottle, rate limiter, gear checks), on
  ``scenarios/pid_calm.yaml`` on the JSBSim plant, started on the same glideslope at 600 ft
  (x = -12491 ft) with ``t_max_s = 30``, so all 30 s are approach. Its setup
  (model load, trim, gust series, controller) is measured by the same call with
  ``t_max_s`` of one controller period and subtracted, so both columns are 30 s of loop.
* **Plant alone**: ``JSBSimPlant.advance`` every controller period at the trim elevator in
  calm air for the same 30 s, without the runner (no commands, controller, log or checks):
  the plant's own per-step work (elevator rate limit, autothrottle, gear checks, state) over
  the bare loop.
* **Where the loop's excess goes**: the runner loop without its log rows
  (``run_batch(..., log=False)``), and the plant alone replaying the runner's own elevator,
  gust and mode sequence (:func:`replay_loop`: the flight the runner flies, without the
  runner), each against the same bare loop.
* **Landing ratios** (targets: PID <= 1.5, DHP <= 2): :func:`harness.runner.run` of
  ``scenarios/pid_calm.yaml`` and of ``scenarios/dhp_best_calm.yaml`` (``dhp_best``) on the
  JSBSim plant, i.e. ``autoland run`` without its file writing (fresh ``FGFDMExec``, load,
  trim, approach, flare, touchdown and the 5 s rollout, the log kept), against
  :func:`bare_landing`: the same fresh ``FGFDMExec``, trim and initial state, then a
  closed-loop landing in plain Python (a pitch-attitude PD law on the glideslope and the
  flare, a proportional throttle, the same 5 s rollout), nothing logged.
* **dhp_best, network in NumPy float64**: the same landing with the action network evaluated
  in NumPy instead of torch (not the product's numbers, see :class:`_NumPyNetworks`): the
  share of the torch calls.
* **Campaign landing** (``--campaign``): one PID JSBSim landing inside a campaign in this
  process (``workers=0``): the difference of a ``CAMPAIGN_N[1]``- and a
  ``CAMPAIGN_N[0]``-run ``campaigns/pid_jsbsim_small.yaml`` divided by the difference in runs,
  so the campaign's fixed costs cancel.

``--profile`` runs :mod:`cProfile` over the 30 s runner loop and prints the functions by their
own time, with the share of ``fdm.run`` itself.
"""

from __future__ import annotations

import argparse
import cProfile
import math
import os
import pstats
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
os.environ.setdefault("JSBSIM_DEBUG", "0")

from aircraft import B737, load_aircraft  # noqa: E402
from harness.jsbsim.fdm import make_fdm, trim  # noqa: E402
from harness.jsbsim.initial import initial_conditions, place  # noqa: E402
from harness.runner import run, run_batch  # noqa: E402
from harness.scenario import load_scenario  # noqa: E402

REPEATS = 5
DURATION_S = 30.0
SCENARIO = REPO / "scenarios" / "pid_calm.yaml"
DHP_SCENARIO = REPO / "scenarios" / "dhp_best_calm.yaml"
CAMPAIGN_N = (10, 40)
AC = load_aircraft(B737)
clock = time.process_time


def bare_loop(duration_s: float) -> float:
    """CPU seconds of ``fdm.run()`` for ``duration_s`` of flight on the trimmed aircraft."""
    fdm = make_fdm(AC.jsbsim["model"])
    trim(fdm, AC.condition)
    n = round(duration_s / fdm.get_delta_t())
    step = fdm.run
    t0 = clock()
    for _ in range(n):
        step()
    return clock() - t0


def plant_loop(sc, duration_s: float) -> float:
    """CPU seconds of the JSBSim plant alone (``JSBSimPlant.advance`` every controller period
    at the trim elevator, calm air: its rate limiter, autothrottle, gear checks and state)
    for ``duration_s`` of flight from the scenario's start, the plant's setup excluded."""
    from harness.runner import make_plant

    plant = make_plant("jsbsim", sc)
    plant.reset(sc.initial_state())
    period = sc.resolved["sim"]["controller_period_s"]
    advance = plant.advance
    t0 = clock()
    for _ in range(round(duration_s / period)):
        advance(0.0, 0.0, 0.0, period)
    return clock() - t0


def replay_loop(sc, result, duration_s: float) -> float:
    """CPU seconds of the JSBSim plant alone flying, for ``duration_s``, the elevator
    commands, gusts and modes the runner logged in ``result`` (a run of ``sc``), period by
    period: the maneuvering aircraft's own cost, which the trimmed :func:`plant_loop` does
    not see."""
    from harness.runner import make_plant

    c = result.columns
    i_de, i_ug, i_wg, i_mode = (c.index(k) for k in ("de_cmd_deg", "ug_fps", "wg_fps", "mode"))
    period = sc.resolved["sim"]["controller_period_s"]
    inputs = [(r[i_de], r[i_ug], r[i_wg], r[i_mode])
              for r in result.rows[:round(duration_s / period)]]
    plant = make_plant("jsbsim", sc)
    plant.reset(sc.initial_state())
    advance, set_mode, mode = plant.advance, plant.set_mode, None
    t0 = clock()
    for de, ug, wg, m in inputs:
        if m != mode:
            set_mode(m)
            mode = m
        advance(de, ug, wg, period)
    return clock() - t0


def bare_landing(rollout_s: float = 5.0) -> tuple[float, float]:
    """A closed-loop landing in plain Python: ``(CPU seconds, touchdown time s)``.

    A fresh ``FGFDMExec``, the trim and the initial state of ``scenarios/pid_calm.yaml`` (the
    plant's own setup functions), then every 0.05 s a pitch-attitude PD law on the 2.75 deg
    glideslope and an exponential flare from 50 ft, and a proportional throttle on airspeed,
    until the main gear touches and ``rollout_s`` after. The floor of a landing's cost: the
    FDM, its setup and the least Python a closed loop needs.
    """
    ini = load_scenario(SCENARIO).initial_state()
    t0 = clock()
    fdm = make_fdm(AC.jsbsim["model"])
    cond = AC.condition
    trim(fdm, cond)
    d2r = math.pi / 180.0
    alpha0 = math.atan2(fdm["velocities/w-fps"], fdm["velocities/u-fps"]) / d2r
    theta0 = fdm["attitude/theta-rad"] / d2r
    v_ref, thr0 = fdm["velocities/vt-fps"], fdm["fcs/throttle-cmd-norm[0]"]
    cg = AC.cg_height_on_gear_ft
    place(fdm, initial_conditions(ini, alpha0_deg=alpha0, theta0_deg=theta0, v_fps=v_ref,
                                  wind_fps=0.0, h_cg_ft=ini.h_ft + cg))
    pm = fdm.get_property_manager()
    get = {k: pm.get_node(p).get_double_value for k, p in (
        ("theta", "attitude/theta-rad"), ("q", "velocities/q-rad_sec"),
        ("h", "position/h-agl-ft"), ("hdot", "velocities/h-dot-fps"),
        ("north", "position/from-start-neu-n-ft"), ("vt", "velocities/vt-fps"),
        ("wow", "gear/wow"))}
    elev = pm.get_node("fcs/elevator-cmd-norm").set_double_value
    thr = [pm.get_node(f"fcs/throttle-cmd-norm[{i}]").set_double_value for i in range(2)]
    tan_g = math.tan(2.75 * d2r)
    sink = v_ref * tan_g
    tau = 50.0 * v_ref / (sink - 2.5)
    x_f = None
    steps = round(0.05 / fdm.get_delta_t())
    t_td = None
    n_after = round(rollout_s / fdm.get_delta_t())
    for _ in range(round(90.0 / 0.05)):
        x = ini.x_ft + get["north"]()
        h = get["h"]() - cg
        if x_f is None and h <= 50.0:
            x_f = x
        if x_f is None:
            h_cmd, hdot_cmd = -x * tan_g, -sink
        else:
            e = math.exp(-(x - x_f) / tau)
            h_cmd = 50.0 / (sink - 2.5) * (sink * e - 2.5)
            hdot_cmd = -50.0 / (sink - 2.5) * sink / tau * e * v_ref
        theta_cmd = (0.1 * (h_cmd - h) + 0.3 * (hdot_cmd - get["hdot"]())
                     + hdot_cmd / v_ref / d2r)
        de = 3.0 * (get["theta"]() / d2r - theta0 - theta_cmd) + 1.5 * get["q"]() / d2r
        elev(max(-1.0, min(1.0, de / 20.0)))
        c = thr0 + 0.03 * (v_ref - get["vt"]()) if x_f is None else 0.0
        for f in thr:
            f(max(0.0, min(1.0, c)))
        for _ in range(steps):
            fdm.run()
            if t_td is None and get["wow"]():
                t_td = fdm.get_sim_time()
        if t_td is not None:
            for _ in range(n_after):
                fdm.run()
            break
    return clock() - t0, t_td if t_td is not None else math.nan


class _NumPyNetworks:
    """For the ``dhp_best`` row "network in NumPy": :meth:`Float32Forward.scalar` replaced,
    for the duration, by the same network in float64 NumPy, to show what the torch calls
    cost. Not the product's numbers (float32 torch bits differ from it; see
    docs/benchmarks.md), so that run's log is thrown away."""

    def __enter__(self):
        import numpy as np

        from linear_model.dhp.networks import Float32Forward

        def scalar(fwd, z):
            if not hasattr(fwd, "_np"):
                fwd._np = ([(w.double().numpy(), b.double().numpy()) for w, b in fwd.layers],
                           fwd.out[0].double().numpy(), fwd.out[1].double().numpy(),
                           None if fwd.skip is None else fwd.skip.double().numpy())
            layers, wo, bo, sk = fwd._np
            x = np.asarray(z, dtype=float)
            h = x
            for w, b in layers:
                h = np.tanh(h @ w + b)
            y = h @ wo + bo
            return float((y + x @ sk)[0] if sk is not None else y[0])

        self._cls, self._saved = Float32Forward, Float32Forward.scalar
        Float32Forward.scalar = scalar
        return self

    def __exit__(self, *exc):
        self._cls.scalar = self._saved


def _timed_run(sc) -> tuple[float, dict]:
    t0 = clock()
    res = run(sc, "jsbsim")
    return clock() - t0, res.summary


def _timed_unlogged(sc) -> float:
    t0 = clock()
    run_batch([sc], "jsbsim", log=False)
    return clock() - t0


def _loop_scenarios():
    base = load_scenario(SCENARIO)
    period = base.resolved["sim"]["controller_period_s"]
    high = dict(base.resolved["initial"], h_ft=600.0,
                x_ft=-600.0 / math.tan(math.radians(2.75)))
    long_sc = base.with_overrides(initial=high,
                                  sim=dict(base.resolved["sim"], t_max_s=DURATION_S))
    short_sc = base.with_overrides(initial=high, sim=dict(base.resolved["sim"], t_max_s=period))
    return base, long_sc, short_sc, period


def campaign_landing() -> float:
    """CPU seconds of one PID JSBSim landing inside an in-process campaign (see module doc)."""
    import yaml

    from harness.campaign.execute import run_campaign
    from harness.campaign.spec import load_campaign

    times = []
    with tempfile.TemporaryDirectory() as d:
        src = REPO / "campaigns" / "pid_jsbsim_small.yaml"
        for n in CAMPAIGN_N:
            spec = yaml.safe_load(src.read_text())
            spec.update(runs=n, outputs={"plots": False, "report": False},
                        base_scenario=str(REPO / "scenarios" / "paper_fig4_pid_gust.yaml"))
            f = Path(d) / f"c{n}.yaml"
            f.write_text(yaml.safe_dump(spec))
            t0 = clock()
            run_campaign(load_campaign(f), Path(d) / f"out{n}", workers=0, quiet=True)
            times.append(clock() - t0)
    return (times[1] - times[0]) / (CAMPAIGN_N[1] - CAMPAIGN_N[0])


def _sections(sc) -> dict[str, float]:
    """CPU seconds of one runner flight of ``sc`` by section: each named part is wrapped in
    a timer for the flight. A CPU-time clock read is a system call of about 1 us, included
    in its section: fdm.run's section reads about 2 us a JSBSim step above its own cost
    (wall-clock timers would be cheaper but count the other processes of a shared machine)."""
    import harness.jsbsim.plant as jp
    import harness.runner as rn
    from linear_model.commands import CommandGenerator
    from linear_model.pid import PIDController

    spent: dict[str, float] = {}

    def timer(name, f):
        def wrapped(*a, **k):
            t0 = clock()
            try:
                return f(*a, **k)
            finally:
                spent[name] = spent.get(name, 0.0) + clock() - t0
        return wrapped

    bind = jp.JSBSimPlant._bind
    patches = [(jp.JSBSimPlant, "advance"), (jp.JSBSimPlant, "extras"),
               (jp.JSBSimPlant, "_update_state"), (jp.JSBSimPlant, "_check"),
               (jp.JSBSimPlant, "_speed_update"), (CommandGenerator, "update"),
               (PIDController, "__call__"), (rn, "_diverged")]
    saved = [(o, n, o.__dict__[n]) for o, n in patches]

    def bind_timed(self):
        bind(self)
        self._run = timer("fdm.run (in JSBSimPlant.advance)", self._run)

    try:
        jp.JSBSimPlant._bind = bind_timed
        for o, n, f in saved:
            if isinstance(f, property):
                setattr(o, n, property(timer(f"{o.__name__}.{n}", f.fget)))
            else:
                setattr(o, n, timer(f"{getattr(o, '__name__', '')}.{n}".lstrip("."), f))
        t0 = clock()
        run(sc, "jsbsim")
        spent["whole runner.run"] = clock() - t0
    finally:
        jp.JSBSimPlant._bind = bind
        for o, n, f in saved:
            setattr(o, n, f)
    return spent


def profile() -> None:
    """Where the 30 s runner loop's time goes: timed sections, then cProfile by own time."""
    _, long_sc, short_sc, _ = _loop_scenarios()
    run(long_sc, "jsbsim")  # warm: the sanitized model copy, imports
    setup = min(_timed_run(short_sc)[0] for _ in range(3))
    sec = _sections(long_sc)
    steps = round(DURATION_S * 120)
    print(f"runner.run of 30 s of approach (setup {setup * 1e3:.1f} ms), CPU time by section "
          "(nested sections are inside their callers):")
    for name, t in sorted(sec.items(), key=lambda x: -x[1]):
        print(f"  {name:<40} {t * 1e3:8.2f} ms  {t / steps * 1e6:6.2f} us/JSBSim step")
    print(f"  bare fdm.run() loop, same steps         {bare_loop(DURATION_S) * 1e3:8.2f} ms")
    prof = cProfile.Profile()
    prof.enable()
    run(long_sc, "jsbsim")
    prof.disable()
    print("cProfile (fdm.run and the property nodes are C calls, inside their callers):")
    pstats.Stats(prof).sort_stats("tottime").print_stats(20)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", action="store_true", help="cProfile the runner loop")
    ap.add_argument("--campaign", action="store_true",
                    help="also time one landing inside an in-process campaign")
    ap.add_argument("--repeats", type=int, default=REPEATS)
    a = ap.parse_args(argv)
    if a.profile:
        profile()
        return 0
    base, long_sc, short_sc, period = _loop_scenarios()
    dhp = load_scenario(DHP_SCENARIO)
    cold, summ = _timed_run(base)
    _timed_run(dhp)  # its checkpoint and torch loaded
    flown = run(long_sc, "jsbsim")
    bares, longs, shorts, warm, dhps, bare_ld, dhp_np, plants = ([] for _ in range(8))
    quiet_longs, quiet_shorts, replays = [], [], []
    for _ in range(a.repeats):
        bares.append(bare_loop(DURATION_S - period))
        plants.append(plant_loop(long_sc, DURATION_S - period))
        replays.append(replay_loop(long_sc, flown, DURATION_S - period))
        longs.append(_timed_run(long_sc)[0])
        shorts.append(_timed_run(short_sc)[0])
        quiet_longs.append(_timed_unlogged(long_sc))
        quiet_shorts.append(_timed_unlogged(short_sc))
        warm.append(_timed_run(base)[0])
        dhps.append(_timed_run(dhp)[0])
        with _NumPyNetworks():
            dhp_np.append(_timed_run(dhp)[0])
        bare_ld.append(bare_landing())
    bare = min(bares)
    loop = min(longs) - min(shorts)
    unlogged = min(quiet_longs) - min(quiet_shorts)
    steps = round((DURATION_S - period) * 120)
    floor, t_td_bare = min(bare_ld, key=lambda x: x[0])
    td = summ["touchdown"] or {}
    rows = [
        ("bare fdm.run() loop, 30 s", f"{bare * 1e3:8.2f} ms",
         f"{bare / steps * 1e6:6.2f} us/step", ""),
        ("JSBSim plant alone, 30 s", f"{min(plants) * 1e3:8.2f} ms",
         f"{min(plants) / steps * 1e6:6.2f} us/step", f"{min(plants) / bare:.3f} x bare"),
        ("harness.runner.run loop, 30 s", f"{loop * 1e3:8.2f} ms",
         f"{loop / steps * 1e6:6.2f} us/step",
         f"(run {min(longs) * 1e3:.1f} - setup {min(shorts) * 1e3:.1f} ms)"),
        ("ratio runner loop / bare loop", f"{loop / bare:8.3f}", "",
         "target <= 1.5 " + ("OK" if loop / bare <= 1.5 else "MISSED")),
        ("  the runner loop without log rows", f"{unlogged * 1e3:8.2f} ms",
         f"{unlogged / steps * 1e6:6.2f} us/step", f"{unlogged / bare:.3f} x bare"),
        ("  the plant replaying the runner's inputs", f"{min(replays) * 1e3:8.2f} ms",
         f"{min(replays) / steps * 1e6:6.2f} us/step", f"{min(replays) / bare:.3f} x bare"),
        ("bare closed-loop landing", f"{floor * 1e3:8.2f} ms", f"t_TD {t_td_bare:.2f} s", ""),
        ("PID landing (runner.run), cold", f"{cold * 1e3:8.2f} ms",
         f"{summ['outcome']}, t_TD {td.get('t_td_s', float('nan')):.2f} s", ""),
        ("PID landing (runner.run), warm", f"{min(warm) * 1e3:8.2f} ms", "", ""),
        ("ratio PID landing / bare landing", f"{min(warm) / floor:8.3f}", "",
         "target <= 1.5 " + ("OK" if min(warm) / floor <= 1.5 else "MISSED")),
        ("dhp_best landing (runner.run), warm", f"{min(dhps) * 1e3:8.2f} ms", "", ""),
        ("ratio dhp_best landing / bare landing", f"{min(dhps) / floor:8.3f}", "",
         "target <= 2 " + ("OK" if min(dhps) / floor <= 2.0 else "MISSED")),
        ("  the same, network in NumPy float64", f"{min(dhp_np) * 1e3:8.2f} ms",
         f"{min(dhp_np) / floor:.3f} x bare", "(not the product's bits: shows torch's share)"),
    ]
    if a.campaign:
        c = campaign_landing()
        rows.append((f"PID landing in a campaign ({CAMPAIGN_N[1]}-{CAMPAIGN_N[0]} runs)",
                     f"{c * 1e3:8.2f} ms", f"{c / floor:.2f} x the bare landing", ""))
    w = max(len(r[0]) for r in rows)
    print(f"CPU time of this process, best of {a.repeats}; load average "
          f"{os.getloadavg()[0]:.2f}")
    print(f"{'case':<{w}}  {'time':>11}  {'detail':<32}  verdict")
    for r in rows:
        print(f"{r[0]:<{w}}  {r[1]:>11}  {r[2]:<32}  {r[3]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
