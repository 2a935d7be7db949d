"""Campaign files: strict schema, dispersions, seed derivation and the job plan.

A campaign YAML::

    name: pid_linear_1000                      # default: the file's stem
    description: ...
    base_scenario: ../scenarios/paper_fig4_pid_gust.yaml   # relative to the campaign file
    runs: 1000                                 # dispersion draws (run indices 0..runs-1)
    seed: 20240601                             # campaign seed, int >= 0
    plants: [linear]                           # any of linear, jsbsim
    controllers:                               # compared on the same draws
      - {name: pid, type: pid, params: {}}
      - {name: dhp, type: dhp, params: {checkpoint: ...}, sim: {controller_period_s: 1.0}}
                                               # sim: per-controller overrides of the base's sim
      - {name: best, type: dhp, params: {...}, flare: {h_f_ft: 40}, glideslope: {aim_x_ft: -400}}
                                               # flare, glideslope.aim_x_ft: the design's own
    gust_model: dryden2                        # optional: override the base's gusts.model
    dispersions:                               # every key optional
      w20_fps:      {dist: uniform, lo: 0, hi: 30}
      tailwind_fps: {dist: normal, mean: 0, std: 4, lo: -10, hi: 10}   # + = tailwind
      gamma_deg:    {dist: choice, values: [2.5, 2.75, 3.0]}
      dh0_ft:       {dist: normal, mean: 0, std: 10}     # offset added to initial.h_ft
      dx0_ft:       {dist: uniform, lo: -200, hi: 200}   # offset added to initial.x_ft
      dw0_fps:      {dist: normal, mean: 0, std: 2}      # offset added to initial.w_fps (alpha)
      weight_delta_lbs: {dist: uniform, lo: -8000, hi: 8000}   # JSBSim only: ballast at the CG
      cg_delta_in:      {dist: normal, mean: 0, std: 5}        # JSBSim only: CG shift aft (in)
    outputs: {plots: true, report: true}

Distributions: ``{dist: constant, value}``, ``{dist: uniform, lo, hi}``,
``{dist: normal, mean, std[, lo, hi]}`` (``lo``/``hi`` truncate by resampling-free clipping),
``{dist: choice, values[, weights]}``.

Seeds. Run ``i`` has the gust seed
``np.random.SeedSequence([campaign_seed, i]).generate_state(1, uint64)[0] >> 1`` (fits the
scenario's ``0 <= seed < 2**63``); dispersion ``key`` is drawn from its own stream
``np.random.default_rng(np.random.SeedSequence([campaign_seed, i, 1 + j]))`` with ``j`` the
key's position in :data:`DISPERSION_KEYS`, so adding or removing one dispersion leaves the
others' draws unchanged. A run's draw therefore depends on the campaign seed and its index only:
not on the number of runs, workers, executor or on what else the campaign contains. Every
controller and plant flies the same draw of index ``i`` (common random numbers), so controller
differences are not masked by sampling noise.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from linear_model.validation import InputError, read_yaml, require_int, require_mapping

from ..scenario import CONTROLLERS, PLANTS, Scenario, load_scenario, parse_scenario

TOP_KEYS = {"name", "description", "base_scenario", "runs", "seed", "plants", "controllers",
            "gust_model", "dispersions", "outputs"}
#: Dispersion keys in draw order (do not reorder: it changes every campaign's draws).
DISPERSION_KEYS = ("w20_fps", "tailwind_fps", "gamma_deg", "dh0_ft", "dx0_ft", "dw0_fps",
                   "weight_delta_lbs", "cg_delta_in")
JSBSIM_ONLY = ("weight_delta_lbs", "cg_delta_in")
DISTS = {"constant": ({"value"}, set()), "uniform": ({"lo", "hi"}, set()),
         "normal": ({"mean", "std"}, {"lo", "hi"}), "choice": ({"values"}, {"weights"})}
MAX_RUNS = 1_000_000


def _num(v: Any, file: str, key: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(float(v)):
        raise InputError(file, key, "a finite number", v)
    return float(v)


def parse_dist(raw: Any, *, file: str, key: str) -> dict:
    """Validate one distribution mapping; a bare number means ``constant``."""
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        raw = {"dist": "constant", "value": raw}
    if not isinstance(raw, dict) or "dist" not in raw:
        raise InputError(file, key, f"a mapping with dist: one of {sorted(DISTS)}", raw)
    kind = raw["dist"]
    if kind not in DISTS:
        raise InputError(file, f"{key}.dist", f"one of {sorted(DISTS)}", kind)
    req, opt = DISTS[kind]
    require_mapping(raw, file=file, key=key, allowed=req | opt | {"dist"}, required=req)
    d: dict[str, Any] = {"dist": kind}
    if kind == "choice":
        vals = raw["values"]
        if not isinstance(vals, list) or not vals:
            raise InputError(file, f"{key}.values", "a non-empty list of numbers", vals)
        d["values"] = [_num(v, file, f"{key}.values[{n}]") for n, v in enumerate(vals)]
        if "weights" in raw:
            w = raw["weights"]
            if (not isinstance(w, list) or len(w) != len(vals)
                    or any(_num(x, file, f"{key}.weights") < 0 for x in w) or sum(w) <= 0):
                raise InputError(file, f"{key}.weights",
                                 f"{len(vals)} non-negative numbers with a positive sum", w)
            d["weights"] = [float(x) / sum(w) for x in w]
        return d
    for k in sorted(req | opt):
        if k in raw:
            d[k] = _num(raw[k], file, f"{key}.{k}")
    if kind == "uniform" and not d["lo"] <= d["hi"]:
        raise InputError(file, f"{key}.hi", f"a number >= lo ({d['lo']})", d["hi"])
    if kind == "normal":
        if d["std"] < 0:
            raise InputError(file, f"{key}.std", "a number >= 0", d["std"])
        if "lo" in d and "hi" in d and not d["lo"] <= d["hi"]:
            raise InputError(file, f"{key}.hi", f"a number >= lo ({d['lo']})", d["hi"])
    return d


def draw(d: dict, rng: np.random.Generator) -> float:
    """One value of distribution ``d``."""
    kind = d["dist"]
    if kind == "constant":
        return d["value"]
    if kind == "uniform":
        return float(rng.uniform(d["lo"], d["hi"]))
    if kind == "normal":
        v = float(rng.normal(d["mean"], d["std"]))
        return min(max(v, d.get("lo", -math.inf)), d.get("hi", math.inf))
    idx = int(rng.choice(len(d["values"]), p=d.get("weights")))
    return d["values"][idx]


def gust_seed_for(campaign_seed: int, index: int) -> int:
    """Gust seed of run ``index`` (see the module docstring)."""
    ss = np.random.SeedSequence([campaign_seed, index])
    return int(ss.generate_state(1, np.uint64)[0] >> np.uint64(1))


def dispersion_rng(campaign_seed: int, index: int, key: str) -> np.random.Generator:
    """The generator dispersion ``key`` of run ``index`` is drawn from."""
    j = DISPERSION_KEYS.index(key)
    return np.random.default_rng(np.random.SeedSequence([campaign_seed, index, 1 + j]))


@dataclass(frozen=True)
class Job:
    """One landing: a run index, a controller, a plant and its resolved scenario."""

    run_id: str
    index: int
    controller: str
    plant: str
    gust_seed: int
    dispersions: dict
    scenario: dict  # resolved scenario (what `autoland run` of its YAML flies)
    scenario_file: str
    base_dir: str

    def to_dict(self) -> dict:
        return {"run_id": self.run_id, "index": self.index, "controller": self.controller,
                "plant": self.plant, "gust_seed": self.gust_seed,
                "dispersions": self.dispersions, "scenario": self.scenario,
                "scenario_file": self.scenario_file, "base_dir": self.base_dir}


@dataclass
class Campaign:
    file: str
    resolved: dict
    base: Scenario
    controllers: list[dict]
    dispersions: dict[str, dict]
    _jobs: list[Job] | None = field(default=None, repr=False)

    @property
    def name(self) -> str:
        return self.resolved["name"]

    @property
    def hash(self) -> str:
        blob = json.dumps({"campaign": self.resolved, "base": self.base.resolved},
                          sort_keys=True, separators=(",", ":")).encode()
        return hashlib.sha256(blob).hexdigest()

    def draws(self, index: int) -> tuple[int, dict]:
        seed = self.resolved["seed"]
        vals = {key: draw(self.dispersions[key], dispersion_rng(seed, index, key))
                for key in DISPERSION_KEYS if key in self.dispersions}
        return gust_seed_for(seed, index), vals

    def scenario_for(self, index: int, controller: dict, plant: str) -> tuple[dict, int, dict]:
        """The resolved-scenario mapping of one run (not yet re-validated)."""
        gust_seed, vals = self.draws(index)
        raw = copy.deepcopy(self.base.resolved)
        raw["name"] = run_id(index, controller["name"], plant)
        raw["plant"] = plant
        raw["controller"] = {"type": controller["type"], "params": copy.deepcopy(
            controller["params"])}
        raw["sim"].update(copy.deepcopy(controller.get("sim") or {}))
        raw["flare"].update(copy.deepcopy(controller.get("flare") or {}))
        raw["glideslope"].update(copy.deepcopy(controller.get("glideslope") or {}))
        raw["golden"] = None
        raw["checks"] = {}
        raw["outputs"] = {"plots": False}
        if "/" in raw["aircraft"] or raw["aircraft"].endswith((".yaml", ".yml")):
            p = Path(raw["aircraft"])
            raw["aircraft"] = str(p if p.is_absolute() else
                                  (Path(self.base.file).parent / p).resolve())
        raw["gusts"]["seed"] = gust_seed
        if self.resolved["gust_model"] is not None:
            raw["gusts"]["model"] = self.resolved["gust_model"]
        if "w20_fps" in vals:
            raw["gusts"]["w20_fps"] = vals["w20_fps"]
        if "tailwind_fps" in vals:
            raw["wind"]["tailwind_fps"] = vals["tailwind_fps"]
        if "gamma_deg" in vals:
            raw["glideslope"]["gamma_deg"] = vals["gamma_deg"]
        for key, ic in (("dh0_ft", "h_ft"), ("dx0_ft", "x_ft"), ("dw0_fps", "w_fps")):
            if key in vals:
                raw["initial"][ic] = raw["initial"][ic] + vals[key]
        for key in JSBSIM_ONLY:
            if key in vals and plant == "jsbsim":
                raw["jsbsim"][key] = vals[key]
        return raw, gust_seed, vals

    def jobs(self) -> list[Job]:
        """Every (index, controller, plant) of the campaign, in run_id order."""
        if self._jobs is None:
            out = []
            base_dir = str(Path(self.base.file).parent)
            for i in range(self.resolved["runs"]):
                for c in self.controllers:
                    for p in self.resolved["plants"]:
                        raw, gs, vals = self.scenario_for(i, c, p)
                        out.append(Job(run_id(i, c["name"], p), i, c["name"], p, gs, vals, raw,
                                       self.base.file, base_dir))
            self._jobs = out
        return self._jobs


def run_id(index: int, controller: str, plant: str) -> str:
    return f"{index:06d}-{controller}-{plant}"


def load_campaign(path: str | Path) -> Campaign:
    """Read and validate a campaign file (InputError naming the file and key)."""
    file = str(path)
    p = Path(path)
    raw = read_yaml(p, what="campaign")
    return parse_campaign(raw, file=file, base_dir=p.parent, stem=p.stem)


def parse_campaign(raw: Any, *, file: str, base_dir: Path, stem: str = "campaign") -> Campaign:
    raw = require_mapping(raw if raw is not None else {}, file=file, key="", allowed=TOP_KEYS,
                          required={"base_scenario", "runs", "seed", "controllers"})
    r: dict[str, Any] = {}
    r["name"] = raw.get("name", stem)
    if not isinstance(r["name"], str) or not r["name"] or "/" in r["name"]:
        raise InputError(file, "name", "a non-empty string without '/'", r["name"])
    r["description"] = raw.get("description", "")
    if not isinstance(r["description"], str):
        raise InputError(file, "description", "a string", r["description"])
    bs = raw["base_scenario"]
    if not isinstance(bs, str) or not bs:
        raise InputError(file, "base_scenario", "a path to a scenario YAML file", bs)
    bpath = Path(bs) if Path(bs).is_absolute() else base_dir / bs
    if not bpath.is_file():
        raise InputError(file, "base_scenario", "an existing scenario file", str(bpath))
    r["base_scenario"] = str(bpath.resolve())
    base = load_scenario(bpath)
    r["runs"] = require_int(raw["runs"], file=file, key="runs", lo=1, hi=MAX_RUNS)
    r["seed"] = require_int(raw["seed"], file=file, key="seed", lo=0, hi=2**63 - 1)
    plants = raw.get("plants", [base.resolved["plant"]])
    if plants == ["both"] or plants == "both":
        plants = ["linear", "jsbsim"]
    if (not isinstance(plants, list) or not plants or len(set(map(str, plants))) != len(plants)
            or any(pl not in PLANTS for pl in plants)):
        raise InputError(file, "plants", f"a non-empty list of distinct plants from {PLANTS}",
                         plants)
    r["plants"] = list(plants)
    ctrls = raw["controllers"]
    if not isinstance(ctrls, list) or not ctrls:
        raise InputError(file, "controllers", "a non-empty list of {name, type, params}", ctrls)
    controllers, names = [], set()
    for n, c in enumerate(ctrls):
        k = f"controllers[{n}]"
        require_mapping(c, file=file, key=k,
                        allowed={"name", "type", "params", "sim", "flare", "glideslope"},
                        required={"type"})
        if c["type"] not in CONTROLLERS:
            raise InputError(file, f"{k}.type", f"one of {list(CONTROLLERS)}", c["type"])
        name = c.get("name", c["type"])
        if not isinstance(name, str) or not name or not name.replace("_", "").isalnum():
            raise InputError(file, f"{k}.name", "a name of letters, digits and _", name)
        if name in names:
            raise InputError(file, f"{k}.name", "a name not used by another controller", name)
        names.add(name)
        params = c.get("params", {}) or {}
        if not isinstance(params, dict):
            raise InputError(file, f"{k}.params", "a mapping", params)
        sim = c.get("sim", {}) or {}
        require_mapping(sim, file=file, key=f"{k}.sim", allowed=set(base.resolved["sim"]))
        # The flare law (and the aim point) belong to a design: per-controller overrides.
        flare = c.get("flare", {}) or {}
        require_mapping(flare, file=file, key=f"{k}.flare", allowed=set(base.resolved["flare"]))
        gs = c.get("glideslope", {}) or {}
        require_mapping(gs, file=file, key=f"{k}.glideslope", allowed={"aim_x_ft"})
        entry = {"name": name, "type": c["type"], "params": params, "sim": sim}
        entry.update({k: v for k, v in (("flare", flare), ("glideslope", gs)) if v})
        controllers.append(entry)
    r["controllers"] = controllers
    gm = raw.get("gust_model")
    if gm is not None and gm not in ("none", "dryden1", "dryden2"):
        raise InputError(file, "gust_model", "one of none, dryden1, dryden2", gm)
    r["gust_model"] = gm
    disp_raw = raw.get("dispersions", {}) or {}
    require_mapping(disp_raw, file=file, key="dispersions", allowed=set(DISPERSION_KEYS))
    disp = {k: parse_dist(disp_raw[k], file=file, key=f"dispersions.{k}")
            for k in DISPERSION_KEYS if k in disp_raw}
    for k in JSBSIM_ONLY:
        if k in disp:
            if "jsbsim" not in r["plants"]:
                raise InputError(file, f"dispersions.{k}", "plants to include jsbsim",
                                 r["plants"])
    r["dispersions"] = disp
    o = raw.get("outputs", {}) or {}
    require_mapping(o, file=file, key="outputs", allowed={"plots", "report"})
    for k in ("plots", "report"):
        if not isinstance(o.get(k, True), bool):
            raise InputError(file, f"outputs.{k}", "true or false", o[k])
    r["outputs"] = {"plots": o.get("plots", True), "report": o.get("report", True)}
    camp = Campaign(file=file, resolved=r, base=base, controllers=controllers, dispersions=disp)
    validate_up_front(camp)
    return camp


def validate_up_front(camp: Campaign) -> None:
    """Refuse invalid input before anything flies.

    Parsing every run's scenario costs ~7 ms each, so instead: every controller and plant are
    checked on index 0, and each dispersed key at the smallest and the largest value the
    campaign actually draws (the scenario's checks on these keys are bounds, monotone in the
    value), with an error naming the campaign file and ``dispersions.<key>``.
    """
    from ..controllers import build_controller
    from ..runner import check_flare_law, hold_steps

    file = camp.file
    base_dir = Path(camp.base.file).parent
    for n, c in enumerate(camp.controllers):
        raw, _, _ = camp.scenario_for(0, c, camp.resolved["plants"][0])
        try:
            sc = parse_scenario(raw, file=file, base_dir=base_dir)
            ctrl = build_controller(sc.resolved["controller"], aircraft=sc.aircraft,
                                    scenario_file=file)
            hold_steps(ctrl, sc.resolved["sim"]["controller_period_s"], file)
            check_flare_law(ctrl, sc.resolved["flare"], file)
        except InputError as exc:
            raise InputError(file, f"controllers[{n}]: {exc.key}", exc.expected,
                             exc.found) from None
    if "jsbsim" in camp.resolved["plants"]:
        from ..jsbsim_plant import resolve_jsbsim_options

        resolve_jsbsim_options(camp.base.resolved["jsbsim"], scenario_file=camp.base.file)
    if not camp.dispersions:
        return
    values = {k: [] for k in camp.dispersions}
    for i in range(camp.resolved["runs"]):
        for k, v in camp.draws(i)[1].items():
            values[k].append(v)
    c0 = camp.controllers[0]
    for k, vs in values.items():
        plant = "jsbsim" if k in JSBSIM_ONLY else camp.resolved["plants"][0]
        for v in (min(vs), max(vs)):
            saved = camp.dispersions
            camp.dispersions = {k: {"dist": "constant", "value": v}}
            try:
                raw, _, _ = camp.scenario_for(0, c0, plant)
            finally:
                camp.dispersions = saved
            try:
                parse_scenario(raw, file=file, base_dir=base_dir)
                if plant == "jsbsim":
                    from ..jsbsim_plant import resolve_jsbsim_options

                    resolve_jsbsim_options(raw["jsbsim"], scenario_file=file)
            except InputError as exc:
                raise InputError(file, f"dispersions.{k}",
                                 f"values giving a valid scenario ({exc.key}: {exc.expected})",
                                 v) from None
