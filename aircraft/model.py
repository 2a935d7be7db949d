"""The aircraft file: plain YAML a user can read and edit, loaded into typed objects.

An aircraft file holds one flight condition and its linear model in the paper's eq. 2.1 form
(dimensional stability and control derivatives in ft, s, rad; elevator in deg; throttle
normalised), the trim point that model was taken at, the elevator mapping to a normalised
command, and provenance. ``jsbsim:`` is optional: an aircraft with published derivatives
typed in, and no JSBSim model, is a valid file for the linear plant.

Derivative units (``u`` speed ft/s, ``w`` = V*alpha ft/s, ``q`` rad/s, ``dE`` deg, ``dT`` 0..1):

==========  =====================  ==========  =====================
Xu, Zu      1/s                    Mu          rad/(s^2 ft/s) = 1/(ft s)
Xw, Zw      1/s                    Mw          1/(ft s)
Xq, Zq      ft/s per rad/s         Mq          1/s
XdE, ZdE    ft/s^2 per deg         MdE         rad/s^2 per deg
XdT, ZdT    ft/s^2 per unit        MdT         rad/s^2 per unit
Ztheta      1/s (alpha_dot per theta; zero at a level trim)
Xtheta      ft/s^2 per rad (u_dot per theta; default -g cos(gamma0), the paper's)
Mtheta      1/s^2 (q_dot per theta; default 0)
==========  =====================  ==========  =====================
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from linear_model.validation import (
    InputError,
    read_yaml,
    require_mapping,
    require_number,
)

DERIVATIVE_KEYS = ("Xu", "Xw", "Xq", "Zu", "Zw", "Zq", "Mu", "Mw", "Mq",
                   "XdE", "ZdE", "MdE", "XdT", "ZdT", "MdT")
OPTIONAL_DERIVATIVE_KEYS = ("Ztheta", "Xtheta", "Mtheta")

_TOP = frozenset({"name", "description", "jsbsim", "condition", "trim", "derivatives",
                  "elevator", "geometry", "provenance", "modes"})


@dataclass(frozen=True)
class Condition:
    """The flight condition the linear model was taken at."""

    vt_fps: float
    h_agl_ft: float
    gamma_deg: float = 0.0  # trim flight-path angle, negative descending
    flaps_norm: float = 1.0
    gear_down: bool = True
    speedbrake_norm: float = 0.0
    alpha_max_deg: float | None = None  # widen the trim's alpha search for steep glides


@dataclass(frozen=True)
class TrimPoint:
    """The reference point: perturbation states are zero here."""

    alpha_deg: float
    theta_deg: float
    gamma_deg: float
    pitch_trim_norm: float = 0.0
    elevator_deg: float = 0.0  # surface position at trim, TE down positive
    throttle_norm: float = 0.0


@dataclass(frozen=True)
class ElevatorMap:
    """From elevator deflection (deg, TE down positive) to ``fcs/elevator-cmd-norm``.

    ``norm = sign * de_deg / deg_per_norm``; the surface is limited to
    ``[min_deg, max_deg]`` and to ``rate_limit_dps``.
    """

    deg_per_norm: float
    sign: int = 1
    min_deg: float = -17.19
    max_deg: float = 17.19
    rate_limit_dps: float = 60.0


@dataclass(frozen=True)
class Aircraft:
    """A loaded aircraft file."""

    name: str
    path: str
    condition: Condition
    trim: TrimPoint
    derivatives: dict[str, float]
    elevator: ElevatorMap
    cg_height_on_gear_ft: float = 0.0
    jsbsim: dict[str, Any] | None = None
    description: str = ""
    provenance: dict[str, Any] = field(default_factory=dict)
    modes: dict[str, Any] = field(default_factory=dict)  # reference eigenvalues, informational

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d.pop("path")
        return d


def _section(raw: dict, key: str, file: str, allowed: set[str], required: set[str]) -> dict:
    return require_mapping(raw.get(key, {}), file=file, key=key, allowed=allowed, required=required)


def _numbers(sec: dict, prefix: str, file: str,
             **bounds: tuple[float | None, float | None]) -> dict:
    out = {}
    for k, v in sec.items():
        if isinstance(v, bool) or k in ("gear_down",):
            out[k] = v
            continue
        lo, hi = bounds.get(k, (None, None))
        out[k] = require_number(v, file=file, key=f"{prefix}.{k}", lo=lo, hi=hi)
    return out


def load_aircraft(path: str | Path) -> Aircraft:
    """Load and validate an aircraft file.

    Raises
    ------
    InputError
        Missing file, YAML syntax error, unknown key, wrong type or unphysical value.
    """
    file = str(path)
    p = Path(path)
    raw = read_yaml(p, what="aircraft")
    require_mapping(raw, file=file, key="", allowed=_TOP,
                    required={"name", "condition", "trim", "derivatives", "elevator"})
    if not isinstance(raw["name"], str):
        raise InputError(file, "name", "a string", raw["name"])

    cond = _section(raw, "condition", file,
                    {"vt_fps", "h_agl_ft", "gamma_deg", "flaps_norm", "gear_down",
                     "speedbrake_norm", "alpha_max_deg"}, {"vt_fps", "h_agl_ft"})
    cond = _numbers(cond, "condition", file, vt_fps=(1.0, 2000.0), h_agl_ft=(0.0, 60000.0),
                    gamma_deg=(-15.0, 15.0), flaps_norm=(0.0, 1.0), speedbrake_norm=(0.0, 1.0),
                    alpha_max_deg=(1.0, 30.0))
    if not isinstance(cond.get("gear_down", True), bool):
        raise InputError(file, "condition.gear_down", "true or false", cond["gear_down"])

    trim = _section(raw, "trim", file, {"alpha_deg", "theta_deg", "gamma_deg", "pitch_trim_norm",
                                        "elevator_deg", "throttle_norm"},
                    {"alpha_deg", "theta_deg", "gamma_deg"})
    trim = _numbers(trim, "trim", file, alpha_deg=(-30.0, 30.0), theta_deg=(-45.0, 45.0),
                    gamma_deg=(-15.0, 15.0), pitch_trim_norm=(-1.0, 1.0), throttle_norm=(0.0, 1.0))

    der = require_mapping(raw["derivatives"], file=file, key="derivatives",
                          allowed=set(DERIVATIVE_KEYS) | set(OPTIONAL_DERIVATIVE_KEYS),
                          required=set(DERIVATIVE_KEYS))
    der = {k: require_number(v, file=file, key=f"derivatives.{k}") for k, v in der.items()}
    der.setdefault("Ztheta", 0.0)
    der.setdefault("Mtheta", 0.0)

    elev = _section(raw, "elevator", file, {"deg_per_norm", "sign", "min_deg", "max_deg",
                                            "rate_limit_dps"}, {"deg_per_norm"})
    elev = _numbers(elev, "elevator", file, deg_per_norm=(0.0, 90.0), min_deg=(-90.0, 0.0),
                    max_deg=(0.0, 90.0), rate_limit_dps=(0.0, 1000.0))
    if elev["deg_per_norm"] <= 0:
        raise InputError(file, "elevator.deg_per_norm", "a number > 0", elev["deg_per_norm"])
    if "sign" in elev and elev["sign"] not in (1, -1, 1.0, -1.0):
        raise InputError(file, "elevator.sign", "1 or -1", elev["sign"])
    if "sign" in elev:
        elev["sign"] = int(elev["sign"])

    geom = _section(raw, "geometry", file, {"cg_height_on_gear_ft"}, set())
    geom = _numbers(geom, "geometry", file, cg_height_on_gear_ft=(0.0, 50.0))

    jsb = raw.get("jsbsim")
    if jsb is not None:
        jsb = require_mapping(jsb, file=file, key="jsbsim", allowed={"model", "dt_s"},
                              required={"model"})
        if not isinstance(jsb["model"], str):
            raise InputError(file, "jsbsim.model", "a JSBSim aircraft name", jsb["model"])
        if "dt_s" in jsb:
            require_number(jsb["dt_s"], file=file, key="jsbsim.dt_s", lo=0.0, hi=0.1, lo_open=True)

    for key in ("provenance", "modes"):
        if not isinstance(raw.get(key, {}), dict):
            raise InputError(file, key, "a mapping", raw[key])
    if not isinstance(raw.get("description", ""), str):
        raise InputError(file, "description", "a string", raw["description"])

    return Aircraft(
        name=raw["name"], path=file, condition=Condition(**cond), trim=TrimPoint(**trim),
        derivatives=der, elevator=ElevatorMap(**elev),
        cg_height_on_gear_ft=geom.get("cg_height_on_gear_ft", 0.0), jsbsim=jsb,
        description=raw.get("description", ""), provenance=raw.get("provenance", {}),
        modes=raw.get("modes", {}),
    )
