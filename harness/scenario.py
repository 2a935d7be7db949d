"""Scenario files: strict schema, defaults, resolution of paths, one-line errors.

A scenario is YAML (``yaml.safe_load`` only). Every key is listed in :data:`DEFAULTS`;
an unknown key, a wrong type or an unphysical value is an :class:`InputError` naming the file,
the dotted key, the expected and the found value. ``resolved`` holds the scenario with every
default filled in, which goes into the log sidecar together with its hash.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from aircraft import Aircraft, load_aircraft
from linear_model.commands import CommandGenerator, GlideslopeChange
from linear_model.validation import (
    InputError,
    read_yaml,
    require_choice,
    require_int,
    require_mapping,
    require_number,
)
from linear_model.paths import resolve_path

from harness.verify.checks import parse_checks
from harness.verify.criteria import resolve_criteria
from harness.plants import InitialState

PLANTS = ("linear", "jsbsim")
CONTROLLERS = ("pid", "lqr", "dhp", "dhp_adaptive")
GUST_MODELS = ("none", "dryden1", "dryden2")

#: Every key a scenario may have, with its default. ``None`` means "no default / optional".
DEFAULTS: dict[str, Any] = {
    "name": None,  # default: the file's stem
    "description": "",
    "aircraft": "b737_approach",
    "plant": "linear",
    "controller": {"type": "pid", "params": {}},
    "initial": {"w_fps": 1.0, "q_dps": 0.1, "dtheta_deg": 0.01, "x_ft": -6245.0, "h_ft": 300.0},
    "glideslope": {"gamma_deg": 2.75, "aim_x_ft": 0.0, "schedule": []},
    "flare": {"enabled": True, "h_f_ft": 50.0, "hdot_td_fps": -2.5, "tau_x_ft": None},
    "gusts": {"model": "none", "seed": 0, "w20_fps": 25.0},
    "wind": {"tailwind_fps": 0.0},
    "sim": {"dt_s": 0.01, "controller_period_s": 0.05, "t_max_s": 90.0},
    "stop": {"max_abs_dalpha_deg": 20.0, "max_abs_dtheta_deg": 30.0, "max_h_ft": 3000.0},
    "criteria": "benchmark",
    "outputs": {"plots": True},
    "jsbsim": {},
    "compare": {},
    "checks": {},
    "golden": None,
}


@dataclass(frozen=True)
class Scenario:
    """A validated scenario with every default resolved."""

    file: str
    resolved: dict[str, Any]
    aircraft: Aircraft

    @property
    def name(self) -> str:
        return self.resolved["name"]

    @property
    def hash(self) -> str:
        return scenario_hash(self.resolved)

    @property
    def criteria(self) -> dict[str, tuple[float, float]]:
        return resolve_criteria(self.resolved["criteria"], file=self.file)

    def initial_state(self) -> InitialState:
        i = self.resolved["initial"]
        v = self.aircraft.condition.vt_fps
        return InitialState(dalpha_deg=math.degrees(i["w_fps"] / v), q_dps=i["q_dps"],
                            dtheta_deg=i["dtheta_deg"], x_ft=i["x_ft"], h_ft=i["h_ft"])

    def command_generator(self) -> CommandGenerator:
        g, f = self.resolved["glideslope"], self.resolved["flare"]
        return CommandGenerator(
            gamma_deg=g["gamma_deg"], v_fps=self.aircraft.condition.vt_fps,
            h_f_ft=f["h_f_ft"], hdot_td_fps=f["hdot_td_fps"], tau_x_ft=f["tau_x_ft"],
            schedule=tuple(GlideslopeChange(c["h_ft"], c["gamma_deg"]) for c in g["schedule"]),
            flare_enabled=f["enabled"], aim_x_ft=g["aim_x_ft"])

    def with_overrides(self, **sections: Any) -> "Scenario":
        """A copy with top-level sections replaced (re-validated)."""
        raw = copy.deepcopy(self.resolved)
        raw.update(copy.deepcopy(sections))
        return parse_scenario(raw, file=self.file, base_dir=Path(self.file).parent)


def scenario_hash(resolved: dict) -> str:
    """sha256 of the canonical JSON of a resolved scenario."""
    blob = json.dumps(resolved, sort_keys=True, separators=(",", ":")).encode()
    return hashlib.sha256(blob).hexdigest()


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file: a path, or the name of a packaged scenario
    (:mod:`linear_model.paths`)."""
    p = resolve_path(path, kind="scenario", file=None, key="<scenario>")
    file = str(p) if p != Path(path) else str(path)
    raw = read_yaml(p, what="scenario")
    raw = require_mapping(raw, file=file, key="", allowed=set(DEFAULTS))
    raw.setdefault("name", p.stem)
    return parse_scenario(raw, file=file, base_dir=p.parent)


def _merge(defaults: dict, given: Any, *, file: str, key: str, open_keys: bool = False) -> dict:
    if given is None:
        given = {}
    allowed = set(given) if open_keys else set(defaults)
    require_mapping(given, file=file, key=key, allowed=allowed)
    out = copy.deepcopy(defaults)
    out.update(copy.deepcopy(given))
    return out


def resolve_aircraft_path(value: Any, *, file: str, base_dir: Path) -> Path:
    """A bare name means a packaged aircraft; anything else is relative to the scenario file
    (``base_dir``), by the one rule of :func:`linear_model.paths.resolve_path`."""
    return resolve_path(value, kind="aircraft", file=file, key="aircraft", base_dir=base_dir)


_AIRCRAFT_CACHE: dict[tuple, Aircraft] = {}


def _load_aircraft_cached(path: Path) -> Aircraft:
    """:func:`aircraft.load_aircraft`, once per file version (a campaign parses thousands of
    scenarios on the same aircraft; reading and validating its YAML takes ~60 ms)."""
    st = path.stat()
    key = (str(path.resolve()), st.st_mtime_ns, st.st_size)
    if key not in _AIRCRAFT_CACHE:
        _AIRCRAFT_CACHE[key] = load_aircraft(path)
    return _AIRCRAFT_CACHE[key]


def parse_scenario(raw: dict, *, file: str, base_dir: Path) -> Scenario:
    """Validate a raw mapping and fill defaults."""
    r: dict[str, Any] = {}
    r["name"] = raw.get("name") or Path(file).stem
    if not isinstance(r["name"], str):
        raise InputError(file, "name", "a string", r["name"])
    r["description"] = raw.get("description", "")
    if not isinstance(r["description"], str):
        raise InputError(file, "description", "a string", r["description"])
    r["aircraft"] = raw.get("aircraft", DEFAULTS["aircraft"])
    ac_path = resolve_aircraft_path(r["aircraft"], file=file, base_dir=base_dir)
    if not ac_path.is_file():
        raise InputError(file, "aircraft", "an existing aircraft file", str(ac_path))
    aircraft = _load_aircraft_cached(ac_path)
    r["plant"] = require_choice(raw.get("plant", "linear"), file=file, key="plant",
                                choices=PLANTS + ("both",))

    c = _merge(DEFAULTS["controller"], raw.get("controller"), file=file, key="controller")
    require_choice(c["type"], file=file, key="controller.type", choices=CONTROLLERS)
    if not isinstance(c["params"], dict):
        raise InputError(file, "controller.params", "a mapping", c["params"])
    r["controller"] = c

    i = _merge(DEFAULTS["initial"], raw.get("initial"), file=file, key="initial")
    i["w_fps"] = require_number(i["w_fps"], file=file, key="initial.w_fps", lo=-50, hi=50)
    i["q_dps"] = require_number(i["q_dps"], file=file, key="initial.q_dps", lo=-20, hi=20)
    i["dtheta_deg"] = require_number(i["dtheta_deg"], file=file, key="initial.dtheta_deg",
                                     lo=-20, hi=20)
    i["x_ft"] = require_number(i["x_ft"], file=file, key="initial.x_ft", lo=-100000, hi=0)
    i["h_ft"] = require_number(i["h_ft"], file=file, key="initial.h_ft", lo=0, hi=5000,
                               lo_open=True)
    r["initial"] = i

    g = _merge(DEFAULTS["glideslope"], raw.get("glideslope"), file=file, key="glideslope")
    g["gamma_deg"] = require_number(g["gamma_deg"], file=file, key="glideslope.gamma_deg",
                                    lo=0.5, hi=10.0)
    g["aim_x_ft"] = require_number(g["aim_x_ft"], file=file, key="glideslope.aim_x_ft",
                                   lo=-20000, hi=20000)
    if not isinstance(g["schedule"], list):
        raise InputError(file, "glideslope.schedule", "a list of {h_ft, gamma_deg}",
                         g["schedule"])
    sched = []
    for n, entry in enumerate(g["schedule"]):
        k = f"glideslope.schedule[{n}]"
        require_mapping(entry, file=file, key=k, allowed={"h_ft", "gamma_deg"},
                        required={"h_ft", "gamma_deg"})
        sched.append({"h_ft": require_number(entry["h_ft"], file=file, key=f"{k}.h_ft",
                                             lo=0, hi=5000, lo_open=True),
                      "gamma_deg": require_number(entry["gamma_deg"], file=file,
                                                  key=f"{k}.gamma_deg", lo=0.5, hi=10.0)})
    g["schedule"] = sched
    r["glideslope"] = g

    f = _merge(DEFAULTS["flare"], raw.get("flare"), file=file, key="flare")
    if not isinstance(f["enabled"], bool):
        raise InputError(file, "flare.enabled", "true or false", f["enabled"])
    if f["h_f_ft"] is None:
        if f["tau_x_ft"] is None:
            raise InputError(file, "flare.h_f_ft", "a height, or null together with "
                             "flare.tau_x_ft (tangent engagement)", None)
    else:
        f["h_f_ft"] = require_number(f["h_f_ft"], file=file, key="flare.h_f_ft", lo=5, hi=500)
    f["hdot_td_fps"] = require_number(f["hdot_td_fps"], file=file, key="flare.hdot_td_fps",
                                      lo=-10, hi=0, hi_open=True)
    if f["tau_x_ft"] is not None:
        f["tau_x_ft"] = require_number(f["tau_x_ft"], file=file, key="flare.tau_x_ft", lo=0,
                                       hi=20000, lo_open=True)
    v = aircraft.condition.vt_fps
    for gam_key, gam in [("glideslope.gamma_deg", g["gamma_deg"])] + [
            (f"glideslope.schedule[{n}].gamma_deg", e["gamma_deg"]) for n, e in enumerate(sched)]:
        if v * math.tan(math.radians(gam)) <= -f["hdot_td_fps"]:
            raise InputError(file, gam_key, "a glideslope whose sink rate V tan(gamma) exceeds "
                             "-flare.hdot_td_fps", gam)
    r["flare"] = f

    gu = _merge(DEFAULTS["gusts"], raw.get("gusts"), file=file, key="gusts")
    require_choice(gu["model"], file=file, key="gusts.model", choices=GUST_MODELS)
    gu["seed"] = require_int(gu["seed"], file=file, key="gusts.seed", lo=0, hi=2**63 - 1)
    gu["w20_fps"] = require_number(gu["w20_fps"], file=file, key="gusts.w20_fps", lo=0, hi=150)
    r["gusts"] = gu

    w = _merge(DEFAULTS["wind"], raw.get("wind"), file=file, key="wind")
    w["tailwind_fps"] = require_number(w["tailwind_fps"], file=file, key="wind.tailwind_fps",
                                       lo=-100, hi=100)
    r["wind"] = w

    s = _merge(DEFAULTS["sim"], raw.get("sim"), file=file, key="sim")
    s["dt_s"] = require_number(s["dt_s"], file=file, key="sim.dt_s", lo=0, hi=1, lo_open=True)
    s["controller_period_s"] = require_number(s["controller_period_s"], file=file,
                                              key="sim.controller_period_s", lo=0, hi=5,
                                              lo_open=True)
    s["t_max_s"] = require_number(s["t_max_s"], file=file, key="sim.t_max_s", lo=0, hi=3600,
                                  lo_open=True)
    ratio = s["controller_period_s"] / s["dt_s"]
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise InputError(file, "sim.controller_period_s", "a whole multiple of sim.dt_s",
                         s["controller_period_s"])
    r["sim"] = s

    st = _merge(DEFAULTS["stop"], raw.get("stop"), file=file, key="stop")
    for k, lo, hi in (("max_abs_dalpha_deg", 0, 90), ("max_abs_dtheta_deg", 0, 90),
                      ("max_h_ft", 0, 60000)):
        st[k] = require_number(st[k], file=file, key=f"stop.{k}", lo=lo, hi=hi, lo_open=True)
    r["stop"] = st

    r["criteria"] = raw.get("criteria", "benchmark")
    resolve_criteria(r["criteria"], file=file)

    o = _merge(DEFAULTS["outputs"], raw.get("outputs"), file=file, key="outputs")
    if not isinstance(o["plots"], bool):
        raise InputError(file, "outputs.plots", "true or false", o["plots"])
    r["outputs"] = o

    for key in ("jsbsim", "compare", "checks"):
        val = raw.get(key, {})
        if val is None:
            val = {}
        if not isinstance(val, dict):
            raise InputError(file, key, "a mapping", val)
        r[key] = copy.deepcopy(val)
    r["golden"] = raw.get("golden")
    if r["golden"] is not None and not isinstance(r["golden"], (str, dict)):
        raise InputError(file, "golden", "a path or a mapping", r["golden"])
    parse_checks(r, file=file)  # compare:, checks:, golden: (InputError naming file and key)
    return Scenario(file=file, resolved=r, aircraft=aircraft)
