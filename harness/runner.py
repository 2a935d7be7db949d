"""The one simulation loop: scenario -> (plant, controller, gusts, commands) -> log.

The loop runs at ``sim.controller_period_s`` (commands, log, plant advance); a controller with
its own design sample time (``period_s``: LQR and DHP at 1 s) is called every k-th period and
its output held. Each row of the log is the state at ``t_k`` together with the command, the
elevator and the gust applied over ``[t_k, t_k + period)``; the last row is the state at the
end (touchdown, failure or time limit). The plant sub-steps internally.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from linear_model.commands import FLARE_LAW_KEYS, flare_law_difference
from linear_model.gusts import dryden_series
from linear_model.signals import Observation
from linear_model.validation import InputError

from .controllers import build_controller
from .criteria import judge, touchdown_metrics
from .diagnostics import nonlinear_findings
from .linear_plant import LinearPlant
from .log import CORE_COLUMNS
from .plants import Plant
from .scenario import Scenario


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
    """Instantiate the plant ``name`` for ``scenario``."""
    wind = scenario.resolved["wind"]["tailwind_fps"]
    if name == "linear":
        return LinearPlant(scenario.aircraft, dt_s=scenario.resolved["sim"]["dt_s"],
                           wind_fps=wind)
    from .jsbsim_plant import build_jsbsim_plant  # JSBSim is only loaded when asked for

    return build_jsbsim_plant(scenario.aircraft, scenario.resolved["jsbsim"], wind_fps=wind,
                              scenario_file=scenario.file)


def gust_series(scenario: Scenario, period_s: float, n: int):
    """The run's gust series, a function of the scenario alone (not of the plant)."""
    r = scenario.resolved
    v = scenario.aircraft.condition.vt_fps
    wind = r["wind"]["tailwind_fps"]
    h_nom = scenario.command_generator().nominal_heights(
        r["initial"]["x_ft"], r["initial"]["h_ft"], v + wind, period_s, n)
    g = r["gusts"]
    return dryden_series(seed=g["seed"], w20_fps=g["w20_fps"], v_fps=v, dt_s=period_s,
                         h_ft=np.asarray(h_nom), model=g["model"], wind_fps=wind)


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


def _diverged(s, stop: dict) -> str:
    vals = (s.dalpha_deg, s.dtheta_deg, s.h_ft, s.x_ft, s.q_dps)
    if not all(math.isfinite(v) for v in vals):
        return "state became NaN/inf"
    if abs(s.dalpha_deg) > stop["max_abs_dalpha_deg"]:
        return f"|dalpha| {abs(s.dalpha_deg):.1f} deg > {stop['max_abs_dalpha_deg']} deg"
    if abs(s.dtheta_deg) > stop["max_abs_dtheta_deg"]:
        return f"|dtheta| {abs(s.dtheta_deg):.1f} deg > {stop['max_abs_dtheta_deg']} deg"
    if s.h_ft > stop["max_h_ft"]:
        return f"h {s.h_ft:.0f} ft > {stop['max_h_ft']} ft"
    return ""


def run(scenario: Scenario, plant_name: str) -> RunResult:
    """Fly ``scenario`` on ``plant_name`` ("linear" or "jsbsim") and return the log and summary.

    A diverging or crashing simulation is a result: ``summary["outcome"]`` is ``"failed"``
    with its ``reason``. Only invalid input raises (:class:`InputError`).
    """
    r = scenario.resolved
    period = r["sim"]["controller_period_s"]
    stop = r["stop"]
    n_max = int(math.ceil(r["sim"]["t_max_s"] / period - 1e-9))
    controller = build_controller(r["controller"], aircraft=scenario.aircraft,
                                  scenario_file=scenario.file)
    hold = hold_steps(controller, period, scenario.file)
    check_flare_law(controller, r["flare"], scenario.file)
    commands = scenario.command_generator()
    gusts = gust_series(scenario, period, n_max + 1)
    ug, wg = gusts.ug_fps, gusts.wg_fps

    plant = make_plant(plant_name, scenario)
    columns = CORE_COLUMNS + tuple(plant.extra_columns)
    rows: list[tuple] = []
    reason = ""
    set_mode = getattr(plant, "set_mode", None)
    rollout_complete = getattr(plant, "rollout_complete", None)
    mode = None
    contact = None
    n_air = None
    de_cmd = 0.0
    try:
        s = plant.reset(scenario.initial_state())
        controller.reset()
        commands.reset()
        cmd = commands.update(0.0, s.x_ft, s.h_ft, s.xdot_fps)
        k = 0
        while True:
            t = k * period
            if contact is None:
                if k >= n_max:
                    reason = f"no touchdown within t_max_s = {r['sim']['t_max_s']} s"
                    break
                cmd = commands.update(t, s.x_ft, s.h_ft, s.xdot_fps)
                if cmd.mode != mode:
                    mode = cmd.mode
                    if set_mode is not None:
                        set_mode(mode)
                obs = Observation(t, s.dalpha_deg, s.q_dps, s.dtheta_deg, s.x_ft, s.h_ft,
                                  s.hdot_fps, s.xdot_fps, cmd, s.airspeed_fps)
                if k % hold == 0:
                    de_cmd = float(controller(obs, hold * period))
                if not math.isfinite(de_cmd):
                    reason = "controller output NaN/inf"
                    break
            # After touchdown (rollout) the elevator is held and the air is calm.
            ug_k, wg_k = (float(ug[k]), float(wg[k])) if contact is None else (0.0, 0.0)
            rows.append(_row(s, de_cmd, cmd, ug_k, wg_k, plant))
            event = plant.advance(de_cmd, ug_k, wg_k, period)
            s = plant.state
            k += 1
            if event is not None and event.kind == "failure":
                reason = event.reason if contact is None else f"after touchdown: {event.reason}"
                break
            if event is not None and event.kind == "touchdown" and contact is None:
                contact = event.contact
                n_air = len(rows)
            if contact is not None:
                if rollout_complete is None or rollout_complete():
                    break
                continue
            reason = _diverged(s, stop)
            if reason:
                break
        rows.append(_row(s, de_cmd, cmd, 0.0, 0.0, plant))
        info = plant.info()
        details = getattr(plant, "touchdown_details", dict)()
    finally:
        plant.close()

    metrics = touchdown_metrics(contact) if contact is not None else None
    verdicts = judge(metrics, scenario.criteria)
    if contact is None:
        outcome = "failed"
    else:
        outcome = "landed" if all(v["pass"] for v in verdicts.values()) else "out_of_window"
    summary = {
        "plant": plant_name, "outcome": outcome, "reason": reason,
        "touchdown": metrics, "touchdown_details": details, "criteria": verdicts,
        "events": [{"t_s": t, "event": name, "x_ft": x, "h_ft": h}
                   for (t, name, x, h) in commands.events],
        "controller": controller.name,
        "max_abs_de_deg": max((abs(row[9]) for row in rows), default=0.0),
        "max_de_step_deg": max_de_step_deg(rows[:n_air]),
    }
    result = RunResult(scenario, plant_name, columns, rows, summary, info)
    summary["nonlinear_findings"] = nonlinear_findings(result)
    return result


def max_de_step_deg(rows: list[tuple], after_s: float = 1.0) -> float:
    """Largest elevator-command change between two controller periods, t >= after_s.

    ``rows`` are the airborne log rows (``t_s`` first, ``de_cmd_deg`` ninth); a held output
    changes only at its own samples, so consecutive rows give the change between controller
    samples. The first second (the push-over onto the path from the initial state) is left out.
    """
    steps = [abs(rows[i][8] - rows[i - 1][8]) for i in range(1, len(rows))
             if rows[i - 1][0] >= after_s - 1e-9]
    return float(max(steps, default=0.0))


def _row(s, de_cmd: float, cmd, ug: float, wg: float, plant: Plant) -> tuple:
    return (s.t_s, s.x_ft, s.h_ft, s.hdot_fps, s.xdot_fps, s.dalpha_deg, s.q_dps, s.dtheta_deg,
            de_cmd, s.de_deg, cmd.h_cmd_ft, cmd.hdot_cmd_fps, cmd.mode, cmd.gamma_gs_deg, ug, wg
            ) + tuple(plant.extras())
