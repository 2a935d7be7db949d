"""Scenario files: strict schema, defaults, resolution of paths, one-line errors.

A scenario is YAML (``yaml.safe_load`` only). Every key, its bounds and its default are in
:class:`schemas.scenario.ScenarioFile`; an unknown key, a wrong type or an unphysical value is
an :class:`InputError` naming the file, the dotted key, the expected and the found value.
``resolved`` holds the scenario with every default filled in, which goes into the log sidecar
together with its hash.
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
from linear_model.gusts import H_MIN_FT, dryden_parameters
from linear_model.validation import InputError, read_yaml
from pydantic import create_model
from schemas import validate
from schemas._base import Schema
from schemas.scenario import GUST_MODELS, PLANTS, JSBSimOptions, ScenarioFile
from linear_model.paths import resolve_path

from harness.verify.checks import parse_checks
from harness.verify.criteria import resolve_criteria
from harness.plants import InitialState

__all__ = ["DEFAULTS", "GUST_MODELS", "PLANTS", "START_OFFSET_WARN_FT", "Scenario",
           "load_scenario", "parse_run", "parse_scenario", "scenario_hash", "start_offset_ft",
           "start_offset_warning"]

#: Every key a scenario may have, with its default (:class:`schemas.scenario.ScenarioFile`'s;
#: ``name: None`` means the file's stem).
DEFAULTS: dict[str, Any] = ScenarioFile().model_dump()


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


#: A start farther than this above or below its commanded glideslope gets a warning.
START_OFFSET_WARN_FT = 5.0


def start_offset_ft(scenario: Scenario) -> float:
    """How far the start is above (+) or below (-) the commanded path there (ft): the command
    generator's ``h_cmd`` at the initial point."""
    i = scenario.resolved["initial"]
    cmd = scenario.command_generator().update(0.0, i["x_ft"], i["h_ft"],
                                              scenario.aircraft.condition.vt_fps)
    return float(i["h_ft"] - cmd.h_cmd_ft)


def start_offset_warning(scenario: Scenario) -> str:
    """One line when the start is more than :data:`START_OFFSET_WARN_FT` off its glideslope,
    else ``""``."""
    off = start_offset_ft(scenario)
    if abs(off) <= START_OFFSET_WARN_FT:
        return ""
    i = scenario.resolved["initial"]
    return (f"{scenario.file}: the start (x = {i['x_ft']:.0f} ft, h = {i['h_ft']:.4g} ft) is "
            f"{abs(off):.0f} ft {'above' if off > 0 else 'below'} its commanded path (the "
            f"{scenario.resolved['glideslope']['gamma_deg']:g} deg glideslope); on_path: true "
            "starts on the glideslope")


#: The canonical JSON of a resolved scenario (sorted keys, no spaces: ``json.dumps`` with
#: those options, one encoder for every call), the text its hash is of.
canonical_json = json.JSONEncoder(sort_keys=True, separators=(",", ":")).encode


def scenario_hash(resolved: dict, *, text: str | None = None) -> str:
    """sha256 of the canonical JSON of a resolved scenario (``text``: that JSON, when the
    caller has it)."""
    return hashlib.sha256((canonical_json(resolved) if text is None else text).encode()
                          ).hexdigest()


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file: a path, or the name of a packaged scenario
    (:mod:`linear_model.paths`)."""
    p = resolve_path(path, kind="scenario", file=None, key="<scenario>")
    file = str(p) if p != Path(path) else str(path)
    raw = read_yaml(p, what="scenario")
    return parse_scenario(raw, file=file, base_dir=p.parent)


_AIRCRAFT_PATHS: dict[tuple, Path] = {}


def resolve_aircraft_path(value: Any, *, file: str, base_dir: Path) -> Path:
    """A bare name means a packaged aircraft; anything else is relative to the scenario file
    (``base_dir``), by the one rule of :func:`linear_model.paths.resolve_path` (its answer
    kept per value and anchor: a campaign parses thousands of scenarios naming one aircraft,
    and the rule's path arithmetic took 130 us of each)."""
    key = (value, str(base_dir))
    hit = _AIRCRAFT_PATHS.get(key) if isinstance(value, str) else None
    if hit is None:
        hit = resolve_path(value, kind="aircraft", file=file, key="aircraft",
                           base_dir=base_dir)
        if isinstance(value, str):
            _AIRCRAFT_PATHS[key] = hit
    return hit


_AIRCRAFT_CACHE: dict[tuple, Aircraft] = {}
_AIRCRAFT_BY_PATH: dict[str, tuple] = {}  # path as given -> (mtime, size, aircraft)


def _load_aircraft_cached(path: Path) -> Aircraft:
    """:func:`aircraft.load_aircraft`, once per file version (a campaign parses thousands of
    scenarios on the same aircraft; reading and validating its YAML takes ~60 ms). A path
    seen before costs one ``stat``, not a ``resolve``."""
    st = path.stat()
    hit = _AIRCRAFT_BY_PATH.get(str(path))
    if hit is not None and hit[0] == st.st_mtime_ns and hit[1] == st.st_size:
        return hit[2]
    key = (str(path.resolve()), st.st_mtime_ns, st.st_size)
    if key not in _AIRCRAFT_CACHE:
        _AIRCRAFT_CACHE[key] = load_aircraft(path)
    _AIRCRAFT_BY_PATH[str(path)] = (st.st_mtime_ns, st.st_size, _AIRCRAFT_CACHE[key])
    return _AIRCRAFT_CACHE[key]


def parse_scenario(raw: Any, *, file: str, base_dir: Path) -> Scenario:
    """Validate a raw mapping against :class:`schemas.scenario.ScenarioFile` and fill defaults.

    The ``jsbsim:`` options are checked (:class:`schemas.scenario.JSBSimOptions`) whatever
    the plant, and kept as given. Beyond the schema (which needs no other file): the aircraft
    file exists and loads, every
    glideslope of the scenario sinks faster than the flare's touchdown target on that
    aircraft's airspeed, the criteria name known metrics, and the ``checks:``, ``agreement:``
    and ``golden:`` blocks (:func:`harness.verify.checks.parse_checks`).
    """
    r = validate(ScenarioFile, raw, file=file).model_dump()
    faults = {k: v for k, v in (r.pop("faults") or {}).items() if v is not None}
    if faults:  # only when given (earlier hashes hold)
        if r["plant"] != "jsbsim":
            raise InputError(file, "faults", "plant: jsbsim (the linear plant is the design "
                             "model: it cannot apply a fault)", r["plant"])
        r["faults"] = faults
    _resolve_run_sections(r, raw, r.pop("on_path"), file)
    ac_path = resolve_aircraft_path(r["aircraft"], file=file, base_dir=base_dir)
    if not ac_path.is_file():
        raise InputError(file, "aircraft", "an existing aircraft file", str(ac_path))
    aircraft = _load_aircraft_cached(ac_path)
    _check_run_sections(r, aircraft, file)
    resolve_criteria(r["criteria"], file=file)
    parse_checks(r, file=file)  # agreement:, checks:, golden: (InputError naming file and key)
    return Scenario(file=file, resolved=r, aircraft=aircraft)


#: The sections in which the runs of one campaign plan differ (a run's name and its draws):
#: :func:`parse_run` validates these alone.
RUN_SECTIONS = ("name", "gusts", "wind", "glideslope", "initial", "jsbsim")
_RunSections = create_model("RunSections", __base__=Schema, **{
    k: (ScenarioFile.model_fields[k].annotation, ScenarioFile.model_fields[k])
    for k in RUN_SECTIONS})


def parse_run(template: Scenario, raw: dict) -> Scenario:
    """:func:`parse_scenario` of ``raw`` (its file and anchor ``template``'s), for a ``raw``
    equal to the mapping ``template`` was parsed from but in :data:`RUN_SECTIONS`.

    A campaign parses thousands of such mappings a plan: the other sections, and what is made
    of them alone (the aircraft, the criteria, the checks), are ``template``'s, shared with
    it; the run's sections go through the scenario's own field schemas and every check that
    reads them, in :func:`parse_scenario`'s order, so the same mapping is refused with the
    same error and accepted as the same resolved scenario (a fifth of the time)."""
    file = template.file
    part = ScenarioFile._null_sections({k: v for k, v in raw.items() if k in RUN_SECTIONS})
    r = {**template.resolved, **validate(_RunSections, part, file=file).model_dump()}
    _resolve_run_sections(r, raw, raw.get("on_path", False), file)
    _check_run_sections(r, template.aircraft, file)
    return Scenario(file=file, resolved=r, aircraft=template.aircraft)


def _resolve_run_sections(r: dict, raw: Any, on_path: bool, file: str) -> None:
    """What :func:`parse_scenario` makes of the run sections beyond their schema, without
    the aircraft (in place on the dumped mapping ``r``)."""
    if r["gusts"]["components"] == "uw":  # resolved only when given: earlier hashes hold
        del r["gusts"]["components"]
    if on_path:  # resolved as the start it places (earlier hashes hold)
        if "x_ft" in (raw.get("initial") or {}):
            raise InputError(file, "initial.x_ft", "no initial.x_ft with on_path: true (the "
                             "start is placed on the glideslope)", raw["initial"]["x_ft"])
        g = r["glideslope"]
        r["initial"]["x_ft"] = g["aim_x_ft"] - r["initial"]["h_ft"] / math.tan(
            math.radians(g["gamma_deg"]))
        if not -100000.0 <= r["initial"]["x_ft"] <= 0.0:  # Initial's bounds
            raise InputError(file, "on_path", "a start within 100000 ft before the threshold "
                             "(initial.h_ft / tan(glideslope.gamma_deg) from the aim point)",
                             round(r["initial"]["x_ft"], 1))
    r["name"] = r["name"] or Path(file).stem
    opts = validate(JSBSimOptions, r["jsbsim"], file=file, key="jsbsim")  # kept as given
    if r["gusts"].get("components", "uw") != "uw" and opts.turbulence == "milspec":
        # JSBSim's own turbulence has no components to drop: it would be ignored on that plant
        raise InputError(file, "gusts.components", "uw with jsbsim.turbulence: milspec (the "
                         "components split the harness's Dryden series only)",
                         r["gusts"]["components"])


def _check_run_sections(r: dict, aircraft: Aircraft, file: str) -> None:
    """The checks of :func:`parse_scenario` that read a run section and the aircraft."""
    g, f = r["glideslope"], r["flare"]
    v = aircraft.condition.vt_fps
    for gam_key, gam in [("glideslope.gamma_deg", g["gamma_deg"])] + [
            (f"glideslope.schedule[{n}].gamma_deg", e["gamma_deg"])
            for n, e in enumerate(g["schedule"])]:
        if v * math.tan(math.radians(gam)) <= -f["hdot_td_fps"]:
            raise InputError(file, gam_key, "a glideslope whose sink rate V tan(gamma) exceeds "
                             "-flare.hdot_td_fps", gam)
    _check_gust_period(r, v, file)


def _check_gust_period(r: dict, v_fps: float, file: str) -> None:
    """Refuse at load a ``dryden1`` series its recursion cannot draw.

    The gusts are sampled every ``sim.controller_period_s`` (T); dryden1's vertical recursion
    :math:`w_k = (1 - 2T/\\tau_w) w_{k-1} + ...` with :math:`\\tau_w = L_w / V` needs
    :math:`T \\le L_w / (2V)`, worst at the lowest height every landing reaches (the model's
    10 ft floor, where :math:`L_w = 10` ft). The advice names the largest period that is a
    multiple of ``sim.dt_s`` and meets it.
    """
    if r["gusts"]["model"] != "dryden1":
        return
    sim = r["sim"]
    l_w_ft = float(dryden_parameters([H_MIN_FT], r["gusts"]["w20_fps"])[3][0])
    t_max = l_w_ft / (2.0 * v_fps)
    if sim["controller_period_s"] <= t_max + 1e-12:
        return
    steps = math.floor(t_max / sim["dt_s"] + 1e-9)
    fix = (f"sim.controller_period_s: {steps * sim['dt_s']:.6g} or less, or "
           if steps >= 1 else "")
    raise InputError(file, "sim.controller_period_s", f"<= L_w/(2 V) = {t_max:.4g} s for "
                     f"gusts.model dryden1 (its recursion's limit at {H_MIN_FT:g} ft and "
                     f"V = {v_fps:.1f} ft/s; set {fix}gusts.model: dryden2)",
                     sim["controller_period_s"])
