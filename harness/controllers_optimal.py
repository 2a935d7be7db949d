"""The ``lqr`` and ``dhp`` controllers, built from a scenario's ``controller.params``.

``lqr`` params (all optional)::

    a1: 0.01, a2: 1.0, a3: 0.009   # eq. 3.7 weights
    a4: null                       # elevator-rate weight per (deg per sample)^2: the
                                   # incremental design (linear_model.lqr.rate_augment)
    dt_s: 1.0                      # design sample time = the controller period
    speed: false                   # flare designed on the 6-state model with the throttle
                                   # retard (linear_model.lqr.speed_flare_problem)
    retard_time_s: 8.0             # the retard the design assumes (the JSBSim plant's)
    horizon_s: 10.0                # discount horizon of the speed flare
    max_rate_dps: null             # elevator command rate limit, deg/s (lqr.limit_rate)

``dhp`` params::

    checkpoint: checkpoints/dhp_single_2p75   # a checkpoint directory; relative paths are
                                              # resolved against the repository root
    allow_model_mismatch: false               # fly a checkpoint trained on another model
    allow_flare_mismatch: false               # fly it under another flare law
    max_rate_dps: null                        # elevator command rate limit, deg/s

A checkpoint is refused (:class:`InputError`) when the scenario's aircraft file has a
different sha256, or different derivatives or airspeed, from the one it was trained on,
unless ``allow_model_mismatch: true``. The flare law a checkpoint was trained with
(``h_f_ft``, ``tau_x_ft``, ``hdot_td_fps``: metadata ``flare``) is part of the design: the
controller carries it as ``flare_law`` and the runner refuses a scenario whose ``flare:``
differs (:func:`harness.runner.check_flare_law`) unless ``allow_flare_mismatch: true``.
"""

from __future__ import annotations

from pathlib import Path

from aircraft import Aircraft
from linear_model.dhp.checkpoint import META, TENSORS, load, sha256_file
from linear_model.commands import FLARE_LAW_KEYS
from linear_model.dhp.config import resolve
from linear_model.dhp.controller import DHPController
from linear_model.dynamics import model_for_aircraft
from linear_model.lqr import A1, A2, A3, LQRController, Retard, retard_for
from linear_model.signals import Controller
from linear_model.validation import InputError, require_mapping, require_number

_LQR_KEYS = {"a1", "a2", "a3", "a4", "dt_s", "speed", "retard_time_s", "horizon_s",
             "max_rate_dps"}


def _max_rate(params: dict, file: str) -> float | None:
    v = params.get("max_rate_dps")
    return None if v is None else require_number(v, file=file,
                                                 key="controller.params.max_rate_dps",
                                                 lo=0.0, lo_open=True)


def build_lqr(params: dict, *, aircraft: Aircraft, scenario_file: str) -> Controller:
    """The section 3.3 LQR (glideslope + flare), see :class:`linear_model.lqr.LQRController`."""
    params = params or {}
    require_mapping(params, file=scenario_file, key="controller.params", allowed=_LQR_KEYS)
    key = lambda k: f"controller.params.{k}"  # noqa: E731
    a1 = require_number(params.get("a1", A1), file=scenario_file, key=key("a1"), lo=0.0)
    a2 = require_number(params.get("a2", A2), file=scenario_file, key=key("a2"), lo=0.0)
    a3 = require_number(params.get("a3", A3), file=scenario_file, key=key("a3"), lo=0.0,
                        lo_open=True)
    dt = require_number(params.get("dt_s", 1.0), file=scenario_file, key=key("dt_s"),
                        lo=0.001, hi=5.0)
    a4 = params.get("a4")
    if a4 is not None:
        a4 = require_number(a4, file=scenario_file, key=key("a4"), lo=0.0, lo_open=True)
    speed = params.get("speed", False)
    if not isinstance(speed, bool):
        raise InputError(scenario_file, key("speed"), "true or false", speed)
    spec = None
    if speed:
        rt = require_number(params.get("retard_time_s", 8.0), file=scenario_file,
                            key=key("retard_time_s"), lo=0.5, hi=60.0)
        hz = require_number(params.get("horizon_s", 10.0), file=scenario_file,
                            key=key("horizon_s"), lo=1.0, hi=1000.0)
        m6 = model_for_aircraft(aircraft, keep_speed=True)
        spec = (m6, retard_for(m6, aircraft.trim.throttle_norm, time_s=rt), hz)
    try:
        ctrl = LQRController(model_for_aircraft(aircraft), dt, (a1, a2, a3), a4, speed=spec)
    except ValueError as exc:
        raise InputError(scenario_file, "controller.params", "a solvable LQR problem",
                         str(exc)) from None
    ctrl.max_rate_dps = _max_rate(params, scenario_file)
    return ctrl


def check_model(meta: dict, aircraft: Aircraft, *, file: str, allow: bool) -> None:
    """Refuse a checkpoint trained on another aircraft file or linear model."""
    if allow:
        return
    sha = sha256_file(aircraft.path)
    if sha != meta.get("aircraft_sha256"):
        raise InputError(file, "controller.params.checkpoint",
                         f"a checkpoint trained on this aircraft file (sha256 {sha[:12]}...; "
                         "set allow_model_mismatch: true to fly it anyway)",
                         f"trained on {meta.get('aircraft_file')} "
                         f"(sha256 {str(meta.get('aircraft_sha256'))[:12]}...)")
    der = meta.get("derivatives", {})
    if any(abs(float(der.get(k, float("nan"))) - v) > 1e-12 * max(1.0, abs(v))
           or k not in der for k, v in aircraft.derivatives.items()) or \
            abs(meta["trim"]["vt_fps"] - aircraft.condition.vt_fps) > 1e-9:
        raise InputError(file, "controller.params.checkpoint",
                         "a checkpoint trained on this linear model (same derivatives and "
                         "airspeed; set allow_model_mismatch: true to fly it anyway)",
                         "different derivatives or airspeed")


def build_dhp(params: dict, *, aircraft: Aircraft, scenario_file: str) -> Controller:
    """A trained DHP controller from ``params['checkpoint']`` (see module docstring)."""
    require_mapping(params, file=scenario_file, key="controller.params",
                    allowed={"checkpoint", "allow_model_mismatch", "allow_flare_mismatch",
                             "max_rate_dps"},
                    required={"checkpoint"})
    ck = params["checkpoint"]
    if not isinstance(ck, str) or not ck:
        raise InputError(scenario_file, "controller.params.checkpoint",
                         "a checkpoint directory path", ck)
    allow, allow_flare = (params.get(k, False) for k in ("allow_model_mismatch",
                                                         "allow_flare_mismatch"))
    for k, v in (("allow_model_mismatch", allow), ("allow_flare_mismatch", allow_flare)):
        if not isinstance(v, bool):
            raise InputError(scenario_file, f"controller.params.{k}", "true or false", v)
    d = resolve(ck)
    if not ((d / TENSORS).is_file() and (d / META).is_file()):
        raise InputError(scenario_file, "controller.params.checkpoint",
                         f"a directory with {TENSORS} and {META}", str(Path(ck)))
    try:
        meta, nets = load(d)
    except Exception as exc:  # corrupt or foreign file: report, do not trace back
        raise InputError(scenario_file, "controller.params.checkpoint",
                         "a readable autoland DHP checkpoint", f"{type(exc).__name__}: {exc}"
                         ) from None
    check_model(meta, aircraft, file=scenario_file, allow=allow)
    flare = meta.get("flare") or {}
    if not all(k in flare for k in FLARE_LAW_KEYS):
        raise InputError(scenario_file, "controller.params.checkpoint",
                         f"a checkpoint whose metadata states its flare law {FLARE_LAW_KEYS}",
                         f"{ck}: flare {flare}")
    dsn = meta.get("design") or {}
    retard = Retard(**dsn["retard"]) if dsn.get("retard") else None
    ctrl = DHPController(model_for_aircraft(aircraft),
                         {m: e["action"] for m, e in nets.items()}, period_s=meta["dt_s"],
                         with_gamma=(meta["kind"] == "multi"),
                         scales={m: meta["state_scaling"][m] for m in ("glideslope", "flare")},
                         incremental=bool(dsn.get("incremental")), retard=retard)
    ctrl.flare_law = {k: flare[k] for k in FLARE_LAW_KEYS}
    ctrl.flare_law_source = ck
    ctrl.allow_flare_mismatch = allow_flare
    ctrl.max_rate_dps = _max_rate(params, scenario_file)
    return ctrl
