"""The one simulation loop: scenario -> (plant, controller, gusts, commands) -> log.

The loop runs at ``sim.controller_period_s`` (commands, log, plant advance); a controller with
its own design sample time (``period_s``: LQR and DHP at 1 s) is called every k-th period and
its output held. Each row of the log is the state at ``t_k`` together with the command, the
elevator and the gust applied over ``[t_k, t_k + period)``, and a plant's
``interval_columns`` of that interval (JSBSim's total wind over it); the last row is the
state at the end (touchdown, failure or time limit). The plant sub-steps internally.

The loop flies a *batch*: N scenarios that differ only in their per-run values
(:data:`PER_RUN`: initial state, glideslope angle and aim point, wind, gust seed and W20) go
through it together as arrays, each aircraft with its own done mask, in :func:`run_batch`.
:func:`run` is the batch of one. The linear plant flies as a
:class:`harness.plants.BatchPlant`; a one-aircraft plant (JSBSim) flies the same steps in
floats (:func:`_fly_one`: the same operations, so the same bits, without NumPy's per-call
cost on arrays of one). Controllers with ``batched = True`` take the N observations as
arrays (and one aircraft's in floats through ``call_one(obs, dt_s)`` if they have it: the
PID), others are called once per aircraft with scalars. Every per-aircraft operation is
elementwise, so an aircraft gets the same bits in a batch of N as alone.
A plant and a controller may each add log columns (``extra_columns`` with ``extras()``,
the plant's first) and a controller its own summary entries (``info()``).

:class:`Flight` is that loop as an object: :func:`run_batch` drives it to the end with the
scenario's controller (or a controller object given to it); a Gymnasium environment
(:mod:`autoland.envs`) steps it, the elevator coming from outside (:data:`EXTERNAL`). A
controller that raises or returns NaN/inf fails that aircraft's landing with the reason (and
the traceback in the summary's ``controller_traceback``); the other aircraft fly on.
"""

from __future__ import annotations

import gc
import json
import math
import traceback
from dataclasses import dataclass, field, replace
from types import SimpleNamespace
from typing import Any

import numpy as np

from linear_model.commands import FLARE_LAW_KEYS, flare_law_difference
from linear_model.gusts import dryden_batch
from linear_model.signals import Command, Observation
from linear_model.validation import InputError

from harness.controllers import build_controller
from harness.verify.criteria import judge, touchdown_metrics
from harness.verify.diagnostics import nonlinear_findings
from harness.outputs.log import CORE_COLUMNS
from harness.plants import BatchEvents, BatchState, InitialState, Plant
from harness.scenario import Scenario

#: Scenario values that may differ between the runs of one batch (dotted paths).
PER_RUN = ("initial", "glideslope.gamma_deg", "glideslope.aim_x_ft", "wind", "gusts.seed",
           "gusts.w20_fps")
#: Sections that do not change the flight (names, outputs, verification, the other plant's
#: options, the criteria the touchdown is judged by: each run keeps its own).
_NOT_FLOWN = ("name", "description", "outputs", "checks", "agreement", "golden", "plant",
              "jsbsim", "criteria")


def _flown(resolved: dict) -> dict:
    """The resolved scenario without :data:`PER_RUN` and the sections not flown."""
    d = {k: v for k, v in resolved.items() if k not in _NOT_FLOWN}
    for path in PER_RUN:
        *head, last = path.split(".")
        if head:
            d[head[0]] = {k: v for k, v in d.get(head[0], {}).items() if k != last}
        else:
            d.pop(last, None)
    return d


def batch_key(resolved: dict) -> str:
    """Runs with equal keys can fly one linear batch (everything but :data:`PER_RUN`)."""
    return json.dumps(_flown(resolved), sort_keys=True, default=str)


@dataclass
class RunResult:
    """One plant's run of one scenario."""

    scenario: Scenario
    plant: str
    columns: tuple[str, ...]
    rows: list[tuple]
    summary: dict[str, Any]
    plant_info: dict[str, Any] = field(default_factory=dict)

    def column(self, name: str) -> np.ndarray:
        i = self.columns.index(name)
        return np.array([r[i] for r in self.rows], dtype=object if name == "mode" else float)


def make_plant(name: str, scenario: Scenario) -> Plant:
    """Instantiate the one-aircraft plant ``name`` for ``scenario``."""
    wind = scenario.resolved["wind"]["tailwind_fps"]
    if name == "linear":
        from harness.linear_plant import LinearPlant

        return LinearPlant(scenario.aircraft, dt_s=scenario.resolved["sim"]["dt_s"],
                           wind_fps=wind)
    from harness.jsbsim.plant import build_jsbsim_plant  # JSBSim is only loaded when asked for

    return build_jsbsim_plant(scenario.aircraft, scenario.resolved["jsbsim"], wind_fps=wind,
                              scenario_file=scenario.file,
                              faults=scenario.resolved.get("faults"))


def make_batch_plant(name: str, scenarios: list[Scenario]):
    """The :class:`harness.plants.BatchPlant` flying ``scenarios`` (the linear plant's; a
    one-aircraft plant such as JSBSim flies in :func:`_fly_one`)."""
    if name != "linear":
        raise ValueError(f"the {name} plant flies one aircraft per run, not a batch")
    from harness.linear_plant import LinearBatchPlant

    return LinearBatchPlant(scenarios[0].aircraft, dt_s=scenarios[0].resolved["sim"]["dt_s"],
                            wind_fps=[s.resolved["wind"]["tailwind_fps"] for s in scenarios])


def batch_commands(scenarios: list[Scenario]):
    """One command generator for the batch (per-run glideslope angle and aim point)."""
    gen = scenarios[0].command_generator()
    g = [s.resolved["glideslope"] for s in scenarios]
    return replace(gen, gamma_deg=np.array([x["gamma_deg"] for x in g], dtype=float),
                   aim_x_ft=np.array([x["aim_x_ft"] for x in g], dtype=float))


def gust_arrays(scenarios: list[Scenario], period_s: float, n: int):
    """Each run's gust series (a :class:`linear_model.gusts.DrydenBatch`: ``row(k)``), a
    function of its scenario alone (not of the plant nor of the batch): Dryden on the nominal
    heights of the commanded path."""
    r0 = scenarios[0].resolved
    v = scenarios[0].aircraft.condition.vt_fps
    wind = np.array([s.resolved["wind"]["tailwind_fps"] for s in scenarios], dtype=float)
    init = [s.resolved["initial"] for s in scenarios]
    if r0["gusts"]["model"] == "none":  # no series to shape: the commanded path is not needed
        h_nom = np.zeros((n, len(scenarios)))
    else:
        h_nom = batch_commands(scenarios).nominal_heights(
            np.array([i["x_ft"] for i in init]), np.array([i["h_ft"] for i in init],
                                                          dtype=float), v + wind, period_s, n)
    g = [s.resolved["gusts"] for s in scenarios]
    return dryden_batch(seeds=[x["seed"] for x in g], w20_fps=[x["w20_fps"] for x in g],
                        v_fps=v, dt_s=period_s, h_ft=h_nom, model=r0["gusts"]["model"],
                        wind_fps=wind, components=[x.get("components", "uw") for x in g])


def gust_series(scenario: Scenario, period_s: float, n: int) -> SimpleNamespace:
    """One run's gust series (``ug_fps``, ``wg_fps``)."""
    ug, wg = gust_arrays([scenario], period_s, n).all()
    return SimpleNamespace(ug_fps=ug[:, 0], wg_fps=wg[:, 0])


def hold_steps(controller, period: float, file: str) -> int:
    """Loop periods per controller sample: a controller designed for a sample time (LQR and
    DHP at 1 s) runs at it, its output held, while commands and the log run every period."""
    ctrl_period = getattr(controller, "period_s", None)
    if ctrl_period is None:
        return 1
    m = ctrl_period / period
    if abs(m - round(m)) > 1e-9 or round(m) < 1:
        raise InputError(file, "sim.controller_period_s",
                         f"a whole fraction of {ctrl_period} s, the sample time this "
                         f"{controller.name} controller was designed for", period)
    return int(round(m))


def check_flare_law(controller, flare: dict, file: str) -> None:
    """Refuse to fly a controller under a flare law other than the one it was designed for.

    A controller that carries ``flare_law`` (a trained DHP checkpoint) was trained for that
    flare; unless its ``allow_flare_mismatch`` is set, a scenario with an enabled flare whose
    ``h_f_ft``, ``tau_x_ft`` or ``hdot_td_fps`` differ is an :class:`InputError`.
    """
    design = getattr(controller, "flare_law", None)
    if design is None or not flare["enabled"] or getattr(controller, "allow_flare_mismatch",
                                                         False):
        return
    key = flare_law_difference(design, flare)
    if key is not None:
        law = ", ".join(f"{k} {design[k]}" for k in FLARE_LAW_KEYS)
        raise InputError(file, f"flare.{key}",
                         f"the flare law {getattr(controller, 'flare_law_source', 'the design')}"
                         f" was trained with ({law}), or controller.params.allow_flare_mismatch:"
                         " true", flare[key])


def check_compatible(controller, scenario: Scenario, *, file: str | None = None) -> None:
    """Refuse, before anything flies, a scenario the controller was not designed for: the
    flare law of a trained design (:func:`check_flare_law`) and the controller's own optional
    ``check_scenario(scenario)`` hook, which raises (any exception; its message is the found
    value of the one-line :class:`InputError`) to refuse it."""
    file = file or scenario.file
    check_flare_law(controller, scenario.resolved["flare"], file)
    hook = getattr(controller, "check_scenario", None)
    if callable(hook):
        try:
            hook(scenario)
        except InputError:
            raise
        except Exception as exc:  # noqa: BLE001 - the controller's refusal is the input's
            raise InputError(file, "controller", f"a scenario the {controller.name} controller "
                             "accepts (its check_scenario)", f"{type(exc).__name__}: {exc}"
                             ) from None


def _diverged(s, stop: dict) -> str:
    finite = math.isfinite  # called every period: no generator
    if not (finite(s.dalpha_deg) and finite(s.dtheta_deg) and finite(s.h_ft)
            and finite(s.x_ft) and finite(s.q_dps)):
        return "state became NaN/inf"
    if abs(s.dalpha_deg) > stop["max_abs_dalpha_deg"]:
        return f"|dalpha| {abs(s.dalpha_deg):.1f} deg > {stop['max_abs_dalpha_deg']} deg"
    if abs(s.dtheta_deg) > stop["max_abs_dtheta_deg"]:
        return f"|dtheta| {abs(s.dtheta_deg):.1f} deg > {stop['max_abs_dtheta_deg']} deg"
    if s.h_ft > stop["max_h_ft"]:
        return f"h {s.h_ft:.0f} ft > {stop['max_h_ft']} ft"
    return ""


def _diverging(s: BatchState, stop: dict) -> np.ndarray:
    """Mask of the aircraft :func:`_diverged` would stop (it then gives the reason)."""
    bad = ~(np.isfinite(s.dalpha_deg) & np.isfinite(s.dtheta_deg) & np.isfinite(s.h_ft)
            & np.isfinite(s.x_ft) & np.isfinite(s.q_dps))
    return (bad | (np.abs(s.dalpha_deg) > stop["max_abs_dalpha_deg"])
            | (np.abs(s.dtheta_deg) > stop["max_abs_dtheta_deg"])
            | (s.h_ft > stop["max_h_ft"]))


class _PerAircraft:
    """A controller without a batched law, one instance per aircraft, called with scalars."""

    def __init__(self, controllers: list):
        self.controllers = controllers
        self._by_run = list(controllers)  # scenario order, kept when done aircraft are dropped
        self.name = controllers[0].name
        self.period_s = getattr(controllers[0], "period_s", None)
        self.extra_columns = tuple(getattr(controllers[0], "extra_columns", ()))

    def extras(self, i: int) -> tuple:
        return tuple(self.controllers[i].extras())

    def info_of(self, run: int) -> dict:
        """The summary entries of scenario ``run``'s controller (``info()``, if it has one)."""
        ctl = self._by_run[run]
        return ctl.info() if hasattr(ctl, "info") else {}

    def reset(self) -> None:
        for c in self.controllers:
            c.reset()

    def select(self, idx) -> None:
        self.controllers = [self.controllers[i] for i in idx]

    def __call__(self, obs: Observation, dt_s: float) -> np.ndarray:
        c = obs.cmd
        self.raised = {}
        cols = [a.tolist() for a in (obs.dalpha_deg, obs.q_dps, obs.dtheta_deg, obs.x_ft,
                                     obs.h_ft, obs.hdot_fps, obs.xdot_fps, c.h_cmd_ft,
                                     c.hdot_cmd_fps, c.gamma_gs_deg, c.tau_x_ft)]
        v = None if obs.airspeed_fps is None else obs.airspeed_fps.tolist()
        return np.array([self.one(i, Observation(
            obs.t_s, cols[0][i], cols[1][i], cols[2][i], cols[3][i], cols[4][i], cols[5][i],
            cols[6][i], Command(cols[7][i], cols[8][i], str(c.mode[i]), cols[9][i],
                                cols[10][i]), None if v is None else v[i]), dt_s)
            for i in range(len(self.controllers))])

    def one(self, i: int, obs: Observation, dt_s: float) -> float:
        """Aircraft ``i``'s elevator from its scalar observation (NaN, with the reason in
        :attr:`raised`, if its controller raises)."""
        try:
            return float(self.controllers[i](obs, dt_s))
        except Exception as exc:  # noqa: BLE001 - this aircraft's failed landing
            self.raised[i] = raised(exc)
            return math.nan


def raised(exc: BaseException) -> tuple[str, str]:
    """A controller's exception as the failed landing's reason and its traceback text."""
    return (f"controller raised {type(exc).__name__}: {exc}",
            "".join(traceback.format_exception(exc)))


def _batch_controller(spec: dict, scenario: Scenario, n: int):
    """The controller law of the batch: ``(callable(obs, dt) -> array of n, controller)``."""
    period = scenario.resolved["sim"]["controller_period_s"]
    ctl = build_controller(spec, aircraft=scenario.aircraft, scenario_file=scenario.file,
                           period_s=period)
    check_compatible(ctl, scenario)  # what it checks is not per run
    if getattr(ctl, "batched", False):
        return getattr(ctl, "batch", ctl), ctl
    per = _PerAircraft([ctl] + [build_controller(spec, aircraft=scenario.aircraft,
                                                 scenario_file=scenario.file, period_s=period)
                                for _ in range(n - 1)])
    return per, per


def run(scenario: Scenario, plant_name: str, *, controller: Any = None) -> RunResult:
    """Fly ``scenario`` on ``plant_name`` ("linear" or "jsbsim") and return the log and summary.

    The batch of one (:func:`run_batch`). A diverging or crashing simulation is a result:
    ``summary["outcome"]`` is ``"failed"`` with its ``reason``. Only invalid input raises
    (:class:`InputError`). ``controller``: an object with the controller protocol
    (:mod:`harness.controllers.plugin`) flown instead of the scenario's ``controller:``.
    """
    return run_batch([scenario], plant_name, controller=controller)[0]


#: ``max_de_step_deg`` counts elevator-command steps from this time on (s).
STEP_AFTER_S = 1.0


def run_batch(scenarios: list[Scenario], plant_name: str, *, log: bool = True,
              controller: Any = None) -> list[RunResult]:
    """Fly N scenarios together (one :func:`batch_key`) and return one result per scenario.

    ``log=False`` keeps no log rows (campaigns need only the summaries); the summaries are
    the same either way. JSBSim flies one aircraft per batch. ``controller``: as in
    :func:`run`. A :class:`Flight` driven to its end.

    Python's cyclic garbage collector is paused while the batch flies (and switched back on
    as it was): its garbage goes by reference counting (``gc.collect()`` after linear
    batches of 500 PID, LQR and DHP runs found no cycle; a JSBSim run leaves 37 objects in
    cycles, collected once the collector is back on), but the summaries it keeps trigger
    full collections, and each of those walks every object the caller holds: two of them
    took 0.45 s of the 4 s of 10,000 PID landings beside a campaign's 10,000 parsed
    scenarios (``benchmarks/bench_batch.py``, measured).
    """
    paused = gc.isenabled()
    gc.disable()
    try:
        return Flight(scenarios, plant_name, log=log, controller=controller).run()
    finally:
        if paused:
            gc.enable()


#: ``Flight(..., controller=EXTERNAL)``: the elevator comes from :meth:`Flight.step`.
EXTERNAL = "external"


class Flight:
    """The one loop as an object: a batch of N scenarios flown by :func:`run_batch`, or
    stepped from outside (a Gymnasium environment) with the same code.

    ``reset()`` starts the flight (a fresh plant) and runs it to the first period whose
    elevator is asked for; ``step(de_deg)`` applies that command and runs on to the next one.
    Both return that period's :class:`linear_model.signals.Observation` (fields arrays of the
    N aircraft, :attr:`asking` the mask of those asked), or ``None`` once every aircraft is
    done (:attr:`done`); :meth:`results` then gives one :class:`RunResult` per scenario.
    With the scenario's own controller (``controller=None``) or a given controller object,
    no period is asked for: :meth:`run` flies to the end.

    Parameters
    ----------
    scenarios : list of Scenario
        One :func:`batch_key` (a single scenario for JSBSim).
    plant_name : {"linear", "jsbsim"}
        The plant.
    log : bool
        Keep the log rows (``False``: summaries only).
    controller : None, object or EXTERNAL
        ``None``: the scenario's ``controller:``; an object with the controller protocol;
        :data:`EXTERNAL`: ``de_deg`` (deg, positive nose down) from :meth:`step`, asked for
        every ``sim.controller_period_s``.
    """

    def __init__(self, scenarios: list[Scenario], plant_name: str, *, log: bool = True,
                 controller: Any = None):
        self.scenarios, self.plant_name, self.log = list(scenarios), plant_name, log
        self.controller = controller
        self.obs: Observation | None = None
        self.asking = self.ids = self.live = None
        self.reason: list[str] = []
        self.contact: list = []
        self._gen = None
        self._results: list[RunResult] | None = None

    def reset(self) -> Observation | None:
        """Start the flight anew; the first observation asked about (``None``: done)."""
        self.close()
        self._results = None
        self._gen = _fly(self, self.scenarios, self.plant_name, self.log, self.controller)
        return self._send(None)

    def step(self, de_deg) -> Observation | None:
        """Fly the commanded elevator ``de_deg`` (deg, one per aircraft asked, or one for
        all) until the next observation asked about (``None``: done)."""
        if self._gen is None:
            raise RuntimeError("the flight is not started or is over: reset() first")
        return self._send(de_deg)

    def run(self) -> list[RunResult]:
        """Fly to the end with the flight's own controller and return the results."""
        if self.reset() is not None:
            self.close()
            raise RuntimeError("this flight's elevator comes from step() (controller=EXTERNAL)")
        return self.results()

    @property
    def done(self) -> bool:
        return self._results is not None

    def results(self) -> list[RunResult]:
        """One :class:`RunResult` per scenario, once :attr:`done`."""
        if self._results is None:
            raise RuntimeError("the flight is not over")
        return self._results

    def close(self) -> None:
        """Stop a flight still going (its plant closed)."""
        if self._gen is not None:
            self._gen.close()
            self._gen = None

    def _send(self, value) -> Observation | None:
        try:
            self.obs = self._gen.send(value)
        except StopIteration as stop:
            self._gen, self.obs, self._results = None, None, stop.value
        except BaseException:
            self._gen = None
            raise
        return self.obs


class _External:
    """The controller of a flight stepped from outside (:data:`EXTERNAL`)."""

    name = EXTERNAL
    period_s = None

    def reset(self) -> None:
        pass


def _given_controller(ctl: Any, scenario: Scenario, n: int):
    """``(law, controller)`` of a controller object given to the runner (the Python API)."""
    import copy

    from harness.controllers.plugin import UserController
    from harness.controllers.registry import check_protocol

    check_protocol(ctl, origin="the controller given", file=scenario.file, key="controller")
    v = scenario.aircraft.condition.vt_fps
    wrap = [UserController(c, name=getattr(c, "name", None) or type(c).__name__, v_fps=v)
            for c in [ctl] + [copy.deepcopy(ctl) for _ in range(n - 1 if not callable(
                getattr(ctl, "batch", None)) else 0)]]
    check_compatible(wrap[0], scenario)
    if wrap[0].batched:
        return wrap[0].batch, wrap[0]
    per = _PerAircraft(wrap)
    return per, per


def _fly(flight: Flight, scenarios: list[Scenario], plant_name: str, log: bool,
         given: Any):
    """The loop (a generator: it yields the observation where :data:`EXTERNAL` asks for the
    elevator, and returns the results): :func:`_fly_batch` for the linear plant's batch,
    :func:`_fly_one` for a one-aircraft plant (JSBSim)."""
    setup = _prepare(scenarios, given)
    if plant_name == "linear":
        return (yield from _fly_batch(flight, scenarios, plant_name, log, setup))
    return (yield from _fly_one(flight, scenarios[0], plant_name, log, setup))


def _prepare(scenarios: list[Scenario], given: Any) -> SimpleNamespace:
    """What both loop bodies start from: the controller law, its hold, the commands and the
    gust series of the batch (the plant is each body's own)."""
    sc0 = scenarios[0]
    flown = _flown(sc0.resolved)
    for s in scenarios[1:]:
        if _flown(s.resolved) != flown or s.aircraft.path != sc0.aircraft.path:
            raise ValueError(f"{s.file}: cannot share a batch with {sc0.file} (they differ "
                             f"in more than {', '.join(PER_RUN)})")
    N = len(scenarios)
    r = sc0.resolved
    period = r["sim"]["controller_period_s"]
    stop = r["stop"]
    n_max = int(math.ceil(r["sim"]["t_max_s"] / period - 1e-9))
    if isinstance(given, str) and given == EXTERNAL:
        law, controller = None, _External()
    elif given is not None:
        law, controller = _given_controller(given, sc0, N)
    else:
        law, controller = _batch_controller(r["controller"], sc0, N)
    hold = hold_steps(controller, period, sc0.file)
    commands = batch_commands(scenarios)
    gusts = gust_arrays(scenarios, period, n_max + 1)
    return SimpleNamespace(r=r, N=N, period=period, stop=stop, n_max=n_max, law=law,
                           controller=controller, hold=hold, commands=commands, gusts=gusts)


def _fly_batch(flight: Flight, scenarios: list[Scenario], plant_name: str, log: bool,
               setup: SimpleNamespace):
    """The loop over N aircraft as arrays (the linear plant's batch)."""
    r, N, period, stop, n_max = setup.r, setup.N, setup.period, setup.stop, setup.n_max
    law, controller, hold = setup.law, setup.controller, setup.hold
    commands, gusts = setup.commands, setup.gusts
    plant = make_batch_plant(plant_name, scenarios)
    ctrl_columns = tuple(getattr(controller, "extra_columns", ()))
    columns = CORE_COLUMNS + tuple(plant.extra_columns) + ctrl_columns
    rows: list[list[tuple]] = [[] for _ in range(N)]
    # The plant's columns of the interval a row starts (Plant.extras), filled in once flown.
    interval_at = [columns.index(c) for c in getattr(plant, "interval_columns", ())]
    reason = [""] * N
    trace: list = [None] * N  # the traceback of a controller that raised
    why_nan: dict = {}
    set_mode = getattr(plant, "set_mode", None)
    has_rollout = getattr(plant, "has_rollout", False)
    contact: list = [None] * N
    flight.reason, flight.contact = reason, contact
    live = np.ones(N, dtype=bool)
    rolling = np.zeros(N, dtype=bool)  # touched down, rollout continues (JSBSim)
    de_cmd = np.zeros(N)
    max_de = np.zeros(N)
    max_step, last_de = np.zeros(N), np.zeros(N)  # max_de_step_deg
    mode = np.full(N, None, dtype=object)
    # Without a log, aircraft that are done are dropped from the arrays once they are half of
    # them (a batch runs until its last aircraft is down); ids maps positions to scenarios.
    ids = np.arange(N)
    compact = (not log and hasattr(plant, "select") and hasattr(controller, "select")
               and hasattr(gusts, "select"))
    final_max_de, final_max_step = np.zeros(N), np.zeros(N)
    events_of: list = [None] * N
    quiet = _Quiet()  # a diverging aircraft's inf/NaN is a result, not a warning
    try:
        s = plant.reset([sc.initial_state() for sc in scenarios])
        try:
            controller.reset()
        except Exception as exc:  # noqa: BLE001 - no aircraft can fly it
            for i in range(N):
                reason[i], trace[i] = raised(exc)
            live[:] = False
        commands.reset()
        cmd = commands.update(0.0, s.x_ft, s.h_ft, s.xdot_fps)
        cmd_h, cmd_hd, cmd_mode = cmd.h_cmd_ft.copy(), cmd.hdot_cmd_fps.copy(), cmd.mode.copy()
        cmd_g = cmd.gamma_gs_deg.copy()
        k = 0
        # np.count_nonzero: the truth of a small mask without the cost of ndarray.any/all.
        while np.count_nonzero(live):
            t = k * period
            air = live & ~rolling
            if k >= n_max:
                for i in np.flatnonzero(air):
                    reason[ids[i]] = f"no touchdown within t_max_s = {r['sim']['t_max_s']} s"
                live &= ~air
                air[:] = False
            # Every aircraft airborne (a single one until touchdown; a batch early on): the
            # masked updates below are the new values themselves, so the masks are skipped.
            all_air = np.count_nonzero(air) == air.size
            if all_air or np.count_nonzero(air):
                cmd = commands.update(t, s.x_ft, s.h_ft, s.xdot_fps, active=air)
                if log and all_air:  # the command logged (held after touchdown)
                    cmd_h, cmd_hd, cmd_mode, cmd_g = (cmd.h_cmd_ft, cmd.hdot_cmd_fps, cmd.mode,
                                                      cmd.gamma_gs_deg)
                elif log:
                    cmd_h = np.where(air, cmd.h_cmd_ft, cmd_h)
                    cmd_hd = np.where(air, cmd.hdot_cmd_fps, cmd_hd)
                    cmd_mode = np.where(air, cmd.mode, cmd_mode)
                    cmd_g = np.where(air, cmd.gamma_gs_deg, cmd_g)
                if set_mode is not None:
                    switch = air & (cmd.mode != mode)
                    if np.count_nonzero(switch):
                        for i in np.flatnonzero(switch):
                            set_mode(str(cmd.mode[i]))
                    mode = cmd.mode if all_air else np.where(air, cmd.mode, mode)
                if k % hold == 0:
                    obs = Observation(t, s.dalpha_deg, s.q_dps, s.dtheta_deg, s.x_ft, s.h_ft,
                                      s.hdot_fps, s.xdot_fps, cmd, s.airspeed_fps)
                    if law is None:  # asked from outside
                        flight.asking, flight.ids, flight.live = air, ids, live
                        de_new, why_nan = (yield from quiet.ask(obs)), {}
                    else:
                        try:
                            de_new = np.array(law(obs, hold * period), dtype=float)  # a copy
                            why_nan = getattr(law, "raised", None) or {}
                        except Exception as exc:  # noqa: BLE001 - every airborne one fails
                            de_new = np.full(air.shape, math.nan)
                            why_nan = dict.fromkeys(range(air.size), raised(exc))
                    de_cmd = (de_new if all_air and de_new.shape == air.shape
                              else np.where(air, de_new, de_cmd))
                bad = air & ~np.isfinite(de_cmd)
                if np.count_nonzero(bad):
                    for i in np.flatnonzero(bad):
                        reason[ids[i]], trace[ids[i]] = why_nan.get(
                            i, ("controller output NaN/inf", None))
                    live &= ~bad
                    all_air = False
                # max_de_step_deg: the largest command change between two airborne periods
                # after the first STEP_AFTER_S (the push-over onto the path is left out).
                if k >= 1 and (k - 1) * period >= STEP_AFTER_S - 1e-9:
                    step = np.maximum(max_step, np.abs(de_cmd - last_de))
                    max_step = step if all_air else np.where(air & live, step, max_step)
                last_de = de_cmd if all_air else np.where(air & live, de_cmd, last_de)
            # After touchdown (rollout) the elevator is held and the air is calm.
            ug_k, wg_k = gusts.row(min(k, n_max))
            if np.count_nonzero(rolling):
                ug_k = np.where(rolling, 0.0, ug_k)
                wg_k = np.where(rolling, 0.0, wg_k)
            peak = np.maximum(max_de, np.abs(s.de_deg))
            max_de = peak if all_air else np.where(live, peak, max_de)
            if log:
                logged = np.flatnonzero(live)
                for i in logged:
                    rows[i].append(_row(s, i, de_cmd, cmd_h, cmd_hd, cmd_mode, cmd_g,
                                        ug_k[i], wg_k[i], plant, controller))
            ev = plant.advance(de_cmd, ug_k, wg_k, period, live)
            if log and interval_at:
                for i in logged:
                    row = list(rows[i][-1])
                    for j, v in zip(interval_at, plant.interval_extras(i)):
                        row[j] = float(v)
                    rows[i][-1] = tuple(row)
            s = plant.state
            k += 1
            for i, why in ev.failures.items():
                reason[ids[i]] = f"after touchdown: {why}" if rolling[i] else why
                live[i] = False
            for i, c in ev.contacts.items():
                if not rolling[i]:
                    contact[ids[i]] = c
                    rolling[i] = True
            if np.count_nonzero(rolling):
                for i in np.flatnonzero(live & rolling):
                    if not has_rollout or plant.rollout_complete(i):
                        live[i] = False
            if live.size == 1:  # one aircraft: its reason is the test (no masks)
                why = _diverged(s.one(0), stop) if live[0] and not rolling[0] else ""
                if why:
                    reason[ids[0]] = why
                    live[0] = False
            else:
                div = live & ~rolling & _diverging(s, stop)
                for i in np.flatnonzero(div):
                    reason[ids[i]] = _diverged(s.one(i), stop)
                    live[i] = False
            if compact and live.size >= 64 and 2 * np.count_nonzero(live) <= live.size:
                _keep_done(~live, ids, max_de, max_step, s, commands, final_max_de,
                           final_max_step, events_of)
                keep = np.flatnonzero(live)
                for part in (plant, commands, gusts, controller):
                    part.select(keep)
                ids, live, rolling, de_cmd, max_de, max_step, last_de, mode = (
                    a[keep] for a in (ids, live, rolling, de_cmd, max_de, max_step, last_de,
                                      mode))
                cmd_h, cmd_hd, cmd_mode, cmd_g = (a[keep] for a in (cmd_h, cmd_hd, cmd_mode,
                                                                    cmd_g))
                s = plant.state
        _keep_done(np.ones(ids.size, dtype=bool), ids, max_de, max_step, s, commands,
                   final_max_de, final_max_step, events_of)
        if log:
            for i in range(N):
                rows[i].append(_row(s, i, de_cmd, cmd_h, cmd_hd, cmd_mode, cmd_g, 0.0, 0.0,
                                    plant, controller))
        info = plant.info()
        details = [{} for _ in range(N)]
        if hasattr(plant, "touchdown_details"):
            for j, i in enumerate(ids):
                details[i] = plant.touchdown_details(j)
    finally:
        quiet.close()
        plant.close()

    return _results(flight, scenarios, plant_name, log, controller, columns, rows, contact,
                    reason, trace, details, events_of, final_max_de, final_max_step, info)


class _Quiet:
    """NumPy's floating-point warnings off while a loop body runs (an aircraft's inf/NaN is a
    result, its failed landing), and back to the caller's own while the caller holds the
    flight (:meth:`ask`)."""

    def __init__(self):
        self._state = np.errstate(all="ignore")
        self._state.__enter__()

    def ask(self, obs: Observation):
        """Yield ``obs`` to the caller; the elevator it sends, as a float array (a copy)."""
        self._state.__exit__(None, None, None)
        try:
            de_in = yield obs
        finally:
            self._state = np.errstate(all="ignore")
            self._state.__enter__()
        return np.array(de_in, dtype=float)

    def close(self) -> None:
        self._state.__exit__(None, None, None)


def _npmax(a: float, b: float) -> float:
    """``np.maximum`` of two floats (NaN wins, as there)."""
    return b if (b > a or b != b) else a


def _fly_one(flight: Flight, sc: Scenario, plant_name: str, log: bool,
             setup: SimpleNamespace):
    """The loop of :func:`_fly_batch` for one aircraft on a one-aircraft plant, in floats.

    The same steps in the same order with the same operations, so the same bits (every
    JSBSim log and campaign record is checked against the batch body's by
    ``benchmarks/bit_identity.py``, and ``tests/test_one_aircraft_loop.py`` flies both bodies
    on one plant): the state, command, elevator, gust and peaks are floats instead of arrays
    of one, which is most of a JSBSim period's Python (NumPy's per-call cost on one element
    is ten times a float operation's). The controller sees what the batch body gives it: an
    observation whose fields are arrays of one, built only in the periods it is called.
    """
    if setup.N != 1:
        raise ValueError(f"the {plant_name} plant flies one aircraft per run, got a batch of "
                         f"{setup.N}")
    r, period, stop, n_max = setup.r, setup.period, setup.stop, setup.n_max
    law, controller, hold = setup.law, setup.controller, setup.hold
    commands, gusts = setup.commands, setup.gusts
    plant = make_plant(plant_name, sc)
    ctrl_columns = tuple(getattr(controller, "extra_columns", ()))
    columns = CORE_COLUMNS + tuple(plant.extra_columns) + ctrl_columns
    rows: list[tuple] = []
    # The plant's columns of the interval a row starts, as positions among its extras.
    n_core = len(CORE_COLUMNS)
    interval_at = [columns.index(c) - n_core for c in getattr(plant, "interval_columns", ())]
    reason, trace, contact = [""], [None], [None]
    why_nan: dict = {}
    set_mode = getattr(plant, "set_mode", None)
    has_rollout = hasattr(plant, "rollout_complete")
    flight.reason, flight.contact = reason, contact
    live, rolling = True, False
    de = max_de = max_step = last_de = 0.0
    mode = None
    t_max = r["sim"]["t_max_s"]
    ctl_extras = controller.extras if ctrl_columns else None
    plant_extras, interval_extras = plant.extras, getattr(plant, "interval_extras", None)
    scalar_law = isinstance(law, _PerAircraft)
    # A batched built-in law's own one-aircraft form (PIDController.call_one): floats in.
    call_one = None if scalar_law or law is None else getattr(law, "call_one", None)
    floats_in = scalar_law or call_one is not None
    quiet = _Quiet()
    try:
        s = plant.reset(sc.initial_state())
        try:
            controller.reset()
        except Exception as exc:  # noqa: BLE001 - it cannot fly
            reason[0], trace[0] = raised(exc)
            live = False
        commands.reset()
        cmd_h, cmd_hd, cmd_mode, cmd_g, cmd_tau = commands.update_one(0.0, s.x_ft, s.h_ft,
                                                                      s.xdot_fps)
        k = 0
        while live:
            t = k * period
            air = not rolling
            if k >= n_max and air:
                reason[0] = f"no touchdown within t_max_s = {t_max} s"
                live = air = False
            if air:
                cmd_h, cmd_hd, cmd_mode, cmd_g, cmd_tau = commands.update_one(
                    t, s.x_ft, s.h_ft, s.xdot_fps)
                if set_mode is not None and cmd_mode != mode:
                    set_mode(cmd_mode)
                    mode = cmd_mode
                if k % hold == 0:
                    if floats_in:  # a scalar observation
                        obs = Observation(
                            t, s.dalpha_deg, s.q_dps, s.dtheta_deg, s.x_ft, s.h_ft, s.hdot_fps,
                            s.xdot_fps, Command(cmd_h, cmd_hd, cmd_mode, cmd_g, cmd_tau),
                            s.airspeed_fps)
                        if scalar_law:  # as _PerAircraft builds it
                            law.raised = {}
                            de = law.one(0, obs, hold * period)
                            why_nan = law.raised
                        else:
                            try:
                                de, why_nan = float(call_one(obs, hold * period)), {}
                            except Exception as exc:  # noqa: BLE001 - this aircraft fails
                                de, why_nan = math.nan, {0: raised(exc)}
                    else:
                        v = np.array((s.dalpha_deg, s.q_dps, s.dtheta_deg, s.x_ft, s.h_ft,
                                      s.hdot_fps, s.xdot_fps,
                                      math.nan if s.airspeed_fps is None else s.airspeed_fps))
                        obs = Observation(t, v[0:1], v[1:2], v[2:3], v[3:4], v[4:5], v[5:6],
                                          v[6:7], commands.arrays_of_one(cmd_h, cmd_hd, cmd_tau),
                                          None if s.airspeed_fps is None else v[7:8])
                        if law is None:  # asked from outside
                            flight.asking = np.ones(1, dtype=bool)
                            flight.ids, flight.live = np.zeros(1, int), np.ones(1, dtype=bool)
                            de_new, why_nan = (yield from quiet.ask(obs)), {}
                        else:
                            try:
                                de_new = np.array(law(obs, hold * period), dtype=float)
                                why_nan = getattr(law, "raised", None) or {}
                            except Exception as exc:  # noqa: BLE001 - this aircraft fails
                                de_new, why_nan = np.full(1, math.nan), {0: raised(exc)}
                        if de_new.size != 1:
                            de_new, why_nan = np.full(1, math.nan), {0: (
                                f"controller returned {de_new.size} elevator values for one "
                                "aircraft", None)}
                        de = float(de_new.reshape(-1)[0])
                if not math.isfinite(de):
                    reason[0], trace[0] = why_nan.get(0, ("controller output NaN/inf", None))
                    live = False
                # max_de_step_deg (see _fly_batch)
                elif k >= 1 and (k - 1) * period >= STEP_AFTER_S - 1e-9:
                    max_step = _npmax(max_step, abs(de - last_de))
                if live:
                    last_de = de
            if rolling:  # after touchdown the elevator is held and the air calm
                ug = wg = 0.0
            else:
                ug_k, wg_k = gusts.row(min(k, n_max))
                ug, wg = float(ug_k[0]), float(wg_k[0])
            if not live:
                break
            max_de = _npmax(max_de, abs(s.de_deg))
            if log:
                head = (float(s.t_s), float(s.x_ft), float(s.h_ft), float(s.hdot_fps),
                        float(s.xdot_fps), float(s.dalpha_deg), float(s.q_dps),
                        float(s.dtheta_deg), de, float(s.de_deg), cmd_h, cmd_hd, cmd_mode,
                        cmd_g, ug, wg)
                px = list(plant_extras())
                cx = tuple(ctl_extras(0)) if ctl_extras is not None else ()
            ev = plant.advance(de, ug, wg, period)
            if log:
                if interval_at:
                    for j, val in zip(interval_at, interval_extras()):
                        px[j] = float(val)
                rows.append(head + tuple(px) + cx)
            s = plant.state
            k += 1
            if ev is not None:
                if ev.kind == "failure":
                    reason[0] = f"after touchdown: {ev.reason}" if rolling else ev.reason
                    live = False
                elif ev.kind == "touchdown" and not rolling:
                    contact[0] = ev.contact
                    rolling = True
            if rolling:
                if live and (not has_rollout or plant.rollout_complete()):
                    live = False
            elif live:
                why = _diverged(s, stop)
                if why:
                    reason[0] = why
                    live = False
        final_max_de, final_max_step = [_npmax(max_de, abs(s.de_deg))], [max_step]
        events_of = [commands.events[0]]
        if log:
            rows.append((float(s.t_s), float(s.x_ft), float(s.h_ft), float(s.hdot_fps),
                         float(s.xdot_fps), float(s.dalpha_deg), float(s.q_dps),
                         float(s.dtheta_deg), de, float(s.de_deg), cmd_h, cmd_hd, cmd_mode,
                         cmd_g, 0.0, 0.0) + tuple(plant_extras())
                        + (tuple(ctl_extras(0)) if ctl_extras is not None else ()))
        info = plant.info()
        details = [getattr(plant, "touchdown_details", dict)()]
    finally:
        quiet.close()
        plant.close()
    return _results(flight, [sc], plant_name, log, controller, columns, [rows], contact,
                    reason, trace, details, events_of, final_max_de, final_max_step, info)


def _results(flight, scenarios, plant_name, log, controller, columns, rows, contact, reason,
             trace, details, events_of, final_max_de, final_max_step, info) -> list[RunResult]:
    """One :class:`RunResult` per scenario from what a loop body kept."""
    results = []
    for i, sc in enumerate(scenarios):
        metrics, verdicts, outcome = landing_verdict(contact[i], sc.criteria)
        summary = {
            "plant": plant_name, "outcome": outcome, "reason": reason[i],
            "touchdown": metrics, "touchdown_details": details[i], "criteria": verdicts,
            "events": [{"t_s": t, "event": name, "x_ft": x, "h_ft": h}
                       for (t, name, x, h) in events_of[i]],
            "controller": controller.name,
            **(controller.info_of(i) if hasattr(controller, "info_of") else
               controller.info() if hasattr(controller, "info") else {}),
            "max_abs_de_deg": float(final_max_de[i]),
            "max_de_step_deg": float(final_max_step[i]),
        }
        if trace[i] is not None:
            summary["controller_traceback"] = trace[i]
        result = RunResult(sc, plant_name, columns, rows[i], summary, info)
        summary["nonlinear_findings"] = nonlinear_findings(result) if log else {}
        results.append(result)
    flight.live = np.zeros(len(scenarios), dtype=bool)
    return results


def landing_verdict(contact, criteria: dict) -> tuple[dict | None, dict, str]:
    """``(touchdown metrics, criteria verdicts, outcome)`` of a flight that ended with
    ``contact`` (``None``: no touchdown, ``failed``)."""
    metrics = touchdown_metrics(contact) if contact is not None else None
    verdicts = judge(metrics, criteria)
    if contact is None:
        return metrics, verdicts, "failed"
    return metrics, verdicts, ("landed" if all(v["pass"] for v in verdicts.values())
                               else "out_of_window")


def _keep_done(done, ids, max_de, max_step, s, commands, final_max_de, final_max_step,
               events_of) -> None:
    """Store what the summaries need of the aircraft at positions ``done``."""
    peak = np.maximum(max_de, np.abs(s.de_deg))  # with the state it ended in
    for j in np.flatnonzero(done):
        final_max_de[ids[j]] = peak[j]
        final_max_step[ids[j]] = max_step[j]
        events_of[ids[j]] = commands.events[j]


def _row(s: BatchState, i: int, de_cmd, h_cmd, hdot_cmd, mode, gamma, ug: float, wg: float,
         plant, controller) -> tuple:
    # A controller may log its own columns (``extra_columns`` / ``extras()``), after the plant's.
    extras = controller.extras(i) if getattr(controller, "extra_columns", ()) else ()
    return (float(s.t_s[i]), float(s.x_ft[i]), float(s.h_ft[i]), float(s.hdot_fps[i]),
            float(s.xdot_fps[i]), float(s.dalpha_deg[i]), float(s.q_dps[i]),
            float(s.dtheta_deg[i]), float(de_cmd[i]), float(s.de_deg[i]), float(h_cmd[i]),
            float(hdot_cmd[i]), str(mode[i]), float(gamma[i]), float(ug), float(wg)
            ) + tuple(plant.extras(i)) + tuple(extras)
