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
    flare_weights: {a1: 0.5, a2: 1.0}  # the flare mode's own a1, a2 (default a1, a2)
    schedule: aircraft/b737_gs_family.yaml  # optional: gains scheduled over a model family
                                   # (harness.controllers_family), allow_model_mismatch beside it;
                                   # not with a4, speed or max_rate_dps

``dhp`` params::

    checkpoint: checkpoints/dhp_single_2p75   # a checkpoint directory; relative paths are
                                              # resolved against the repository root
    allow_model_mismatch: false               # fly a checkpoint trained on another model
    allow_flare_mismatch: false               # fly it under another flare law
    design_trim: false                        # fly it on another trim, states converted to its
                                              # design trim (harness.controllers_family)
    max_rate_dps: null                        # elevator command rate limit, deg/s

A checkpoint is refused (:class:`InputError`) when the scenario's aircraft file has a
different sha256, or different derivatives or airspeed, from the one it was trained on,
unless ``allow_model_mismatch: true``. The flare law a checkpoint was trained with
(``h_f_ft``, ``tau_x_ft``, ``hdot_td_fps``: metadata ``flare``) is part of the design: the
controller carries it as ``flare_law`` and the runner refuses a scenario whose ``flare:``
differs (:func:`harness.runner.check_flare_law`) unless ``allow_flare_mismatch: true``.

``dhp_adaptive`` params: those of ``dhp`` plus the online-adaptation options of
:func:`build_dhp_adaptive` (README "Online adaptation").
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

from .autothrottle import RETARD_TIME_S

_LQR_KEYS = {"a1", "a2", "a3", "a4", "dt_s", "speed", "retard_time_s", "horizon_s",
             "max_rate_dps", "schedule", "allow_model_mismatch", "flare_weights"}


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
    allow = params.get("allow_model_mismatch", False)
    if not isinstance(allow, bool) or ("allow_model_mismatch" in params
                                       and "schedule" not in params):
        raise InputError(scenario_file, key("allow_model_mismatch"),
                         "true or false, with schedule:", allow)
    if "schedule" in params:  # gains scheduled over a model family (issue 10)
        extra = sorted({"a4", "speed", "retard_time_s", "horizon_s", "max_rate_dps",
                        "flare_weights"} & set(params))
        if extra:
            raise InputError(scenario_file, key(extra[0]), "no incremental, speed or rate "
                             "option beside schedule: (the schedule is the plain LQR)",
                             params[extra[0]])
        from .controllers_family import build_lqr_schedule

        try:
            return build_lqr_schedule(params["schedule"], dt, (a1, a2, a3), aircraft=aircraft,
                                      scenario_file=scenario_file, allow=allow)
        except ValueError as exc:
            raise InputError(scenario_file, "controller.params", "a solvable LQR problem",
                             str(exc)) from None
    a4 = params.get("a4")
    if a4 is not None:
        a4 = require_number(a4, file=scenario_file, key=key("a4"), lo=0.0, lo_open=True)
    speed = params.get("speed", False)
    if not isinstance(speed, bool):
        raise InputError(scenario_file, key("speed"), "true or false", speed)
    spec = None
    if speed:
        rt = require_number(params.get("retard_time_s", RETARD_TIME_S), file=scenario_file,
                            key=key("retard_time_s"), lo=0.5, hi=60.0)
        hz = require_number(params.get("horizon_s", 10.0), file=scenario_file,
                            key=key("horizon_s"), lo=1.0, hi=1000.0)
        m6 = model_for_aircraft(aircraft, keep_speed=True)
        spec = (m6, retard_for(m6, aircraft.trim.throttle_norm, time_s=rt), hz)
    fw = require_mapping(params.get("flare_weights", {}), file=scenario_file,
                         key=key("flare_weights"), allowed={"a1", "a2"})
    fa = tuple(require_number(fw.get(k, d), file=scenario_file, key=key(f"flare_weights.{k}"),
                              lo=0.0) for k, d in (("a1", a1), ("a2", a2)))
    try:
        ctrl = LQRController(model_for_aircraft(aircraft), dt, (a1, a2, a3), a4, speed=spec,
                             flare_weights=fa + (a3,))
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
                             "design_trim", "max_rate_dps"},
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
    design_trim = params.get("design_trim", False)
    if not isinstance(design_trim, bool):
        raise InputError(scenario_file, "controller.params.design_trim", "true or false",
                         design_trim)
    if meta.get("kind") != "family" and not design_trim:
        check_model(meta, aircraft, file=scenario_file, allow=allow)
    flare = meta.get("flare") or {}
    if not all(k in flare for k in FLARE_LAW_KEYS):
        raise InputError(scenario_file, "controller.params.checkpoint",
                         f"a checkpoint whose metadata states its flare law {FLARE_LAW_KEYS}",
                         f"{ck}: flare {flare}")
    if (meta.get("kind") == "family" or design_trim) and "max_rate_dps" in params:
        raise InputError(scenario_file, "controller.params.max_rate_dps",
                         "no rate limit on a family or design_trim DHP (not implemented there)",
                         params["max_rate_dps"])
    if meta.get("kind") == "family":  # one network across the glideslope family
        from .controllers_family import build_family_dhp

        ctrl = build_family_dhp(meta, nets, aircraft=aircraft, scenario_file=scenario_file,
                                allow=allow)
    elif design_trim:  # a single-model design flown away from its trim (issue 10)
        from .controllers_family import build_design_trim_dhp

        ctrl = build_design_trim_dhp(meta, nets, aircraft=aircraft, scenario_file=scenario_file)
    else:
        dsn = meta.get("design") or {}
        retard = Retard(**dsn["retard"]) if dsn.get("retard") else None
        ctrl = DHPController(model_for_aircraft(aircraft),
                             {m: e["action"] for m, e in nets.items()}, period_s=meta["dt_s"],
                             with_gamma=(meta["kind"] == "multi"),
                             scales={m: meta["state_scaling"][m] for m in ("glideslope", "flare")},
                             incremental=bool(dsn.get("incremental")), retard=retard)
        ctrl.max_rate_dps = _max_rate(params, scenario_file)
    ctrl.flare_law = {k: flare[k] for k in FLARE_LAW_KEYS}
    ctrl.flare_law_source = ck
    ctrl.allow_flare_mismatch = allow_flare
    return ctrl


def build_dhp_adaptive(params: dict, *, aircraft: Aircraft, scenario_file: str) -> Controller:
    """Online (incremental-model) DHP from a checkpoint, see :mod:`linear_model.dhp.adaptive`.

    ``params``: ``checkpoint`` and ``allow_model_mismatch`` as for ``dhp``, plus every key of
    :data:`linear_model.dhp.adaptive.ADAPTIVE_DEFAULTS` (optional, validated here).
    """
    from linear_model.dhp.adaptive import ADAPTIVE_DEFAULTS, LAYERS, MODES, AdaptiveDHPController

    params = params or {}
    require_mapping(params, file=scenario_file, key="controller.params",
                    allowed={"checkpoint", "allow_model_mismatch", "allow_flare_mismatch"}
                    | set(ADAPTIVE_DEFAULTS),
                    required={"checkpoint"})
    base = build_dhp({k: params[k] for k in ("checkpoint", "allow_model_mismatch",
                                             "allow_flare_mismatch") if k in params},
                     aircraft=aircraft, scenario_file=scenario_file)
    key = lambda k: f"controller.params.{k}"  # noqa: E731
    num = lambda k, **b: require_number(params.get(k, ADAPTIVE_DEFAULTS[k]),  # noqa: E731
                                        file=scenario_file, key=key(k), **b)
    opts = {"forgetting": num("forgetting", lo=0.5, hi=1.0),
            "rls_p0": num("rls_p0", lo=0.0, lo_open=True, hi=1e6),
            "lr_critic": num("lr_critic", lo=0.0, hi=10.0),
            "lr_action": num("lr_action", lo=0.0, hi=10.0)}
    for k in ("max_step", "max_model_step", "model_bound", "critic_bound", "gain_bound",
              "innovation_bound"):
        opts[k] = num(k, lo=0.0, lo_open=True, hi=100.0)
    for k, names in (("adapt_action", LAYERS), ("adapt_critic", LAYERS), ("adapt_modes", MODES)):
        v = params.get(k, ADAPTIVE_DEFAULTS[k])
        if not isinstance(v, list) or any(not isinstance(x, str) or x not in names for x in v) \
                or len(set(v)) != len(v):
            raise InputError(scenario_file, key(k), f"a list of distinct names from {list(names)}",
                             v)
        opts[k] = list(v)
    meta, nets = load(resolve(params["checkpoint"]))
    w, e = meta["weights"], aircraft.elevator
    ctrl = AdaptiveDHPController(base.model, nets, period_s=base.period_s,
                                 weights=(w["a1"], w["a2"], w["a3"]),
                                 with_gamma=base.with_gamma, options=opts,
                                 de_limits_deg=(e.min_deg - aircraft.trim.elevator_deg,
                                                e.max_deg - aircraft.trim.elevator_deg))
    # The starting design's flare law is the adaptive controller's too.
    for k in ("flare_law", "flare_law_source", "allow_flare_mismatch"):
        setattr(ctrl, k, getattr(base, k))
    return ctrl
