"""Campaign files: strict schema, dispersions, seed derivation and the job plan.

A campaign YAML::

    name: pid_linear_1000                      # default: the file's stem
    description: ...
    base_scenario: paper_fig4_pid_gust         # a packaged name, or a path relative to the
                                               # campaign file (linear_model.paths)
    runs: 1000                                 # dispersion draws (run indices 0..runs-1)
    seed: 20240601                             # campaign seed, int >= 0
    plants: [linear]                           # any of linear, jsbsim
    controllers:                               # compared on the same draws
      - {name: pid, type: pid, params: {}}
      - {name: dhp, type: dhp, params: {checkpoint: ...}, sim: {controller_period_s: 1.0}}
                                               # checkpoint/schedule paths: relative to the
                                               # campaign file (anchored for each run)
                                               # sim: per-controller overrides of the base's sim
      - {name: best, type: dhp, params: {...}, flare: {h_f_ft: 40}, glideslope: {aim_x_ft: -400},
         jsbsim: {flare_retard: false, flare_speed: ground_effect}}
                                               # flare, glideslope.aim_x_ft, jsbsim: the design's own
                                               # (with on_path: a controller may carry its own
                                               # on_path: {x_td_cmd_ft} instead)
    gust_model: dryden2                        # optional: override the base's gusts.model
    gust_components: u                         # optional: override the base's gusts.components
    jsbsim: {ground_effect: false}             # optional: override keys of the base's jsbsim:
    dispersions:                               # every key optional
      w20_fps:      {dist: uniform, lo: 0, hi: 30}
      tailwind_fps: {dist: normal, mean: 0, std: 4, lo: -10, hi: 10}   # + = tailwind
      gamma_deg:    {dist: choice, values: [2.5, 2.75, 3.0]}
      dh0_ft:       {dist: normal, mean: 0, std: 10}     # offset added to initial.h_ft
      dx0_ft:       {dist: uniform, lo: -200, hi: 200}   # offset added to initial.x_ft
      dw0_fps:      {dist: normal, mean: 0, std: 2}      # offset added to initial.w_fps (alpha)
      weight_delta_lbs: {dist: uniform, lo: -8000, hi: 8000}   # JSBSim only: ballast at the CG
      cg_delta_in:      {dist: normal, mean: 0, std: 5}        # JSBSim only: CG shift aft (in)
    on_path: {x_td_cmd_ft: 700}                # optional: place each run on its own glideslope
    outputs: {plots: true, report: true}

``on_path``: each run starts on its own glideslope at the base's ``initial.h_ft`` (before the
``dh0_ft``/``dx0_ft`` offsets) and its aim point ``glideslope.aim_x_ft`` is placed so that the
commanded touchdown (where the flare law in force reaches h = 0) is at ``x_td_cmd_ft``, for
whatever glideslope angle and flare law the run has (see :func:`place_on_path`). Without it a
dispersed ``gamma_deg`` keeps the base's initial point and aim point.

An envelope (:mod:`.envelope`) is a campaign with *axes*: a grid of cells, each a mapping
``{axis key: value}`` applied on top of the run's draw. An axis key is a dispersion key (the
value replaces the draw) or a dotted scenario key (``flare.tau_x_ft``, ``jsbsim.autothrottle``).
Controllers may be restricted to some axis values (``only: {gamma_deg: [2.75]}``). Run ids are
``c<cell>-<index>-<controller>-<plant>``; the seeds depend on the index only, so every cell
flies the same gust seeds and in-cell draws (common random numbers across cells too).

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
import pickle
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from linear_model.paths import CONTROLLER_PATH_PARAMS as PATH_PARAMS
from linear_model.paths import anchored, resolve_path
from linear_model.validation import InputError, read_yaml
from schemas import validate
from schemas.campaign import DISPERSION_KEYS, CampaignFile
from schemas.controller_types import SECTION_KEYS
from schemas.envelope import EnvelopeCampaign

from harness.controllers.registry import anchored_ref
from harness.scenario import RUN_SECTIONS, Scenario, load_scenario, parse_scenario

JSBSIM_ONLY = ("weight_delta_lbs", "cg_delta_in")
#: The scenario sections a run's draws set (:meth:`Campaign._with_draws`: copied for each
#: run); a job shares every other section with the jobs of its controller, plant and cell.
#: They hold only per-run values of the flight (:data:`harness.runner.PER_RUN`) and
#: sections not flown (``tests/test_campaign_lazy.py`` checks it), and are the sections a
#: run is parsed in from its plan's first (:func:`harness.scenario.parse_run`).
DRAWN_SECTIONS = RUN_SECTIONS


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


# NumPy's SeedSequence (numpy/random/bit_generator.pyx) hashes its entropy words with these
# constants; :func:`_seed_states` is that hash for many entropies at once.
_M32 = 0xFFFFFFFF
_INIT_A, _MULT_A, _INIT_B, _MULT_B = 0x43B0D7E5, 0x931E8875, 0x8B51F9DD, 0x58F38DED
_MIX_L, _MIX_R = 0xCA01F9DD, 0x4973F715
_PCG64_MULT = (2549297995355413924 << 64) + 4865540595714422341
_M128 = (1 << 128) - 1


def _uint32_words(n: int) -> list[int]:
    """The entropy words SeedSequence makes of the integer ``n >= 0`` (least significant
    first; 0 is one word)."""
    words = [n & _M32]
    while n > _M32:
        n >>= 32
        words.append(n & _M32)
    return words


def _seed_states(campaign_seed: int, indices: np.ndarray, tail: tuple[int, ...],
                 n_uint64: int) -> list[np.ndarray]:
    """``SeedSequence([campaign_seed, i, *tail]).generate_state(n_uint64, np.uint64)`` of
    every ``i`` of ``indices`` (each below 2**32, one entropy word), word by word: one array
    per uint64 of the state. The hash's constants are the same for every entropy (they
    advance with the word position only), so each step is one array operation."""
    n = len(indices)
    cols = [np.full(n, w, np.uint32) for w in _uint32_words(campaign_seed)]
    cols.append(indices.astype(np.uint32))
    for t in tail:
        cols += [np.full(n, w, np.uint32) for w in _uint32_words(t)]
    h = _INIT_A
    s16 = np.uint32(16)

    def hashmix(v: np.ndarray) -> np.ndarray:
        nonlocal h
        v = v ^ np.uint32(h)
        h = (h * _MULT_A) & _M32
        v = v * np.uint32(h)
        return v ^ (v >> s16)

    def mix(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        r = np.uint32(_MIX_L) * x - np.uint32(_MIX_R) * y
        return r ^ (r >> s16)

    pool = [hashmix(cols[i] if i < len(cols) else np.zeros(n, np.uint32)) for i in range(4)]
    for src in range(4):
        for dst in range(4):
            if src != dst:
                pool[dst] = mix(pool[dst], hashmix(pool[src]))
    for col in cols[4:]:
        for dst in range(4):
            pool[dst] = mix(pool[dst], hashmix(col))
    h = _INIT_B
    words = []
    for k in range(2 * n_uint64):
        v = pool[k % 4] ^ np.uint32(h)
        h = (h * _MULT_B) & _M32
        v = v * np.uint32(h)
        words.append((v ^ (v >> s16)).astype(np.uint64))
    return [words[2 * k] | (words[2 * k + 1] << np.uint64(32)) for k in range(n_uint64)]


def gust_seeds(campaign_seed: int, n: int) -> np.ndarray:
    """:func:`gust_seed_for` of runs ``0 .. n - 1`` (``n <= 2**32``), as uint64."""
    return _seed_states(campaign_seed, np.arange(n), (), 1)[0] >> np.uint64(1)


def dispersion_draws(campaign_seed: int, n: int, key: str, d: dict) -> np.ndarray:
    """``draw(d, dispersion_rng(campaign_seed, i, key))`` of runs ``i = 0 .. n - 1``
    (``n <= 2**32``), as float64.

    The SeedSequence hash is vectorised (:func:`_seed_states`); each run's PCG64 state is
    put into one generator, as ``PCG64(SeedSequence(...))`` seeds it (PCG's ``srandom``:
    the increment from the last two words, the state stepped in around the first two), and
    drawn from by :func:`draw` itself."""
    w = _seed_states(campaign_seed, np.arange(n), (1 + DISPERSION_KEYS.index(key),), 4)
    state0 = [(int(a) << 64) | int(b) for a, b in zip(w[0], w[1])]
    seq = [(int(a) << 64) | int(b) for a, b in zip(w[2], w[3])]
    bits = np.random.PCG64()
    rng = np.random.Generator(bits)
    out = np.empty(n, dtype=np.float64)
    for i in range(n):
        inc = ((seq[i] << 1) | 1) & _M128
        state = (((inc + state0[i]) & _M128) * _PCG64_MULT + inc) & _M128
        bits.state = {"bit_generator": "PCG64", "state": {"state": state, "inc": inc},
                      "has_uint32": 0, "uinteger": 0}
        out[i] = draw(d, rng)
    return out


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
    cell: int | None = None  # envelope cell number (None: a plain campaign)
    axes: dict = field(default_factory=dict)  # the cell's {axis key: value}

    def to_dict(self) -> dict:
        d = {"run_id": self.run_id, "index": self.index, "controller": self.controller,
             "plant": self.plant, "gust_seed": self.gust_seed,
             "dispersions": self.dispersions, "scenario": self.scenario,
             "scenario_file": self.scenario_file, "base_dir": self.base_dir}
        if self.cell is not None:
            d["cell"], d["axes"] = self.cell, self.axes
        return d


@dataclass
class Campaign:
    file: str
    resolved: dict
    base: Scenario
    controllers: list[dict]
    dispersions: dict[str, dict]
    axes: list[tuple[str, list]] = field(default_factory=list)
    _jobs: list[Job] | None = field(default=None, repr=False)
    #: every index's draws as arrays (gust seeds, one float64 array per dispersed key),
    #: made on the first :meth:`draws` of an index < runs: 8 bytes a value, not a dict a run
    _draws: tuple | None = field(default=None, repr=False, compare=False)
    _base_blob: bytes | None = field(default=None, repr=False, compare=False)

    @property
    def _base_pickle(self) -> bytes:
        if self._base_blob is None:
            self._base_blob = pickle.dumps(self.base.resolved, pickle.HIGHEST_PROTOCOL)
        return self._base_blob

    @property
    def cells(self) -> list[dict]:
        """The grid: every combination of axis values, the first axis varying slowest."""
        cells: list[dict] = [{}]
        for key, values in self.axes:
            cells = [{**c, key: v} for c in cells for v in values]
        return cells

    def flies(self, controller: dict, cell: dict) -> bool:
        """Whether ``controller`` flies ``cell`` (its ``only`` restriction)."""
        return all(cell.get(k) in vs for k, vs in (controller.get("only") or {}).items())

    @property
    def name(self) -> str:
        return self.resolved["name"]

    @property
    def hash(self) -> str:
        blob = json.dumps({"campaign": self.resolved, "base": self.base.resolved,
                           **({"axes": self.axes} if self.axes else {})},
                          sort_keys=True, separators=(",", ":")).encode()
        return hashlib.sha256(blob).hexdigest()

    def _draw(self, index: int) -> tuple[int, dict]:
        seed = self.resolved["seed"]
        return gust_seed_for(seed, index), {
            key: draw(self.dispersions[key], dispersion_rng(seed, index, key))
            for key in DISPERSION_KEYS if key in self.dispersions}

    def draws(self, index: int) -> tuple[int, dict]:
        """Run ``index``'s gust seed and dispersion values (a new dict each call); drawn once
        per index, as every controller, plant and cell of the index shares them.

        The draws of every index below ``runs`` are made together on the first call and
        kept as arrays (a dispersion value is a float: :class:`schemas.campaign.Dist`);
        another index (a Gymnasium environment's seed), or dispersions other than the
        campaign's (:func:`validate_up_front` swaps them), are drawn on each call.
        """
        n = self.resolved["runs"]
        if not 0 <= index < n or self.dispersions is not self.resolved.get("dispersions"):
            return self._draw(index)
        if self._draws is None:
            seed = self.resolved["seed"]
            self._draws = (gust_seeds(seed, n), {
                k: dispersion_draws(seed, n, k, self.dispersions[k])
                for k in DISPERSION_KEYS if k in self.dispersions})
        seeds, vals = self._draws
        return int(seeds[index]), {k: float(a[index]) for k, a in vals.items()}

    def _template(self, controller: dict, plant: str, cell: dict) -> dict:
        """The resolved-scenario mapping of ``controller`` on ``plant`` in ``cell``, before
        the run's draws (:meth:`_with_draws`): the base, the controller and its ``sim``
        overrides, the campaign's and then the controller's ``jsbsim`` keys, the cell's
        dotted scenario keys and the campaign's gust model."""
        raw = pickle.loads(self._base_pickle)  # a deep copy at a fifth of copy.deepcopy's cost
        raw["plant"] = plant
        raw["controller"] = {"type": controller["type"], "params": copy.deepcopy(
            controller["params"]), **{k: controller[k] for k in SECTION_KEYS.values()
                                      if k in controller}}
        raw["sim"].update(copy.deepcopy(controller.get("sim") or {}))
        raw["flare"].update(copy.deepcopy(controller.get("flare") or {}))
        raw["glideslope"].update(copy.deepcopy(controller.get("glideslope") or {}))
        # the campaign's jsbsim keys, then the controller's (its thrust procedure), before a
        # cell's dotted jsbsim keys
        for over in (self.resolved.get("jsbsim"), controller.get("jsbsim")):
            if over:
                raw["jsbsim"] = dict(raw.get("jsbsim") or {}, **over)
        raw["golden"] = None
        raw["checks"] = {}
        raw["outputs"] = {"plots": False}
        # the base scenario's own paths, anchored at its file (linear_model.paths)
        raw["aircraft"] = anchored(raw["aircraft"], kind="aircraft",
                                   base_dir=Path(self.base.file).parent)
        for key, v in cell.items():
            if "." in key:
                section, sub = key.split(".", 1)
                raw[section][sub] = v
        if self.resolved["gust_model"] is not None:
            raw["gusts"]["model"] = self.resolved["gust_model"]
        if self.resolved.get("gust_components") is not None:
            raw["gusts"]["components"] = self.resolved["gust_components"]
        return raw

    def _with_draws(self, tpl: dict, name: str, index: int, controller: dict, plant: str,
                    cell: dict) -> tuple[dict, int, dict]:
        """One run's mapping from its :meth:`_template` (not changed: the sections the draws
        set are copied, the others shared with ``tpl``): the name, the draws (a cell's
        dispersion-key values replace them), ``on_path`` placement (it needs the final angle
        and flare law), then the initial-state offsets."""
        gust_seed, vals = self.draws(index)
        raw = dict(tpl)
        raw["name"] = name
        for key, v in cell.items():
            if "." not in key:
                vals[key] = v
        for sec in DRAWN_SECTIONS[1:]:
            raw[sec] = dict(tpl[sec])
        raw["gusts"]["seed"] = gust_seed
        if "w20_fps" in vals:
            raw["gusts"]["w20_fps"] = vals["w20_fps"]
        if "tailwind_fps" in vals:
            raw["wind"]["tailwind_fps"] = vals["tailwind_fps"]
        if "gamma_deg" in vals:
            raw["glideslope"]["gamma_deg"] = vals["gamma_deg"]
        on_path = controller.get("on_path") or self.resolved.get("on_path")
        if on_path is not None:
            place_on_path(raw, self.base.aircraft.condition.vt_fps, on_path["x_td_cmd_ft"])
        for key, ic in (("dh0_ft", "h_ft"), ("dx0_ft", "x_ft"), ("dw0_fps", "w_fps")):
            if key in vals:
                raw["initial"][ic] = raw["initial"][ic] + vals[key]
        for key in JSBSIM_ONLY:
            if key in vals and plant == "jsbsim":
                raw["jsbsim"][key] = vals[key]
        return raw, gust_seed, vals

    def scenario_for(self, index: int, controller: dict, plant: str,
                     cell: dict | None = None) -> tuple[dict, int, dict]:
        """The resolved-scenario mapping of one run (not yet re-validated), a mapping of its
        own: :meth:`_template`, then :meth:`_with_draws`."""
        cell = cell or {}
        name = (run_id(index, controller["name"], plant) if not self.axes else
                envelope_run_id(self.cells.index(cell), index, controller["name"], plant))
        return self._with_draws(self._template(controller, plant, cell), name, index,
                                controller, plant, cell)

    @property
    def n_jobs(self) -> int:
        """How many jobs :meth:`iter_jobs` yields (without making them)."""
        cells = self.cells
        return self.resolved["runs"] * len(self.resolved["plants"]) * sum(
            self.flies(c, cell) for cell in cells for c in self.controllers)

    def iter_jobs(self, plants: tuple[str, ...] | None = None) -> Iterator[Job]:
        """Every (cell, index, controller, plant) of the campaign, in :meth:`jobs` order,
        made one at a time (``plants``: only those). A job's scenario shares the sections
        its draws do not set with the other jobs of its controller, plant and cell: read it,
        do not change it."""
        base_dir = str(Path(self.base.file).parent)
        flown = [p for p in self.resolved["plants"] if plants is None or p in plants]
        for n, cell in enumerate(self.cells):
            mine = [c for c in self.controllers if self.flies(c, cell)]
            tpls = {(c["name"], p): self._template(c, p, cell) for c in mine for p in flown}
            axes = dict(cell)
            for i in range(self.resolved["runs"]):
                for c in mine:
                    for p in flown:
                        rid = (run_id(i, c["name"], p) if not self.axes else
                               envelope_run_id(n, i, c["name"], p))
                        raw, gs, vals = self._with_draws(tpls[c["name"], p], rid, i, c, p, cell)
                        yield Job(rid, i, c["name"], p, gs, vals, raw, self.base.file,
                                  base_dir, n if self.axes else None, axes)

    def jobs(self) -> list[Job]:
        """Every (cell, index, controller, plant) of the campaign, in run_id order within a
        cell's index (the cell, then the index, then the controllers and plants in file
        order): :meth:`iter_jobs` as a list."""
        if self._jobs is None:
            self._jobs = list(self.iter_jobs())
        return self._jobs


def place_on_path(raw: dict, v_fps: float, x_td_cmd_ft: float) -> None:
    """Put a run's initial point on its glideslope and its commanded touchdown at
    ``x_td_cmd_ft`` (in place, on a raw scenario mapping).

    With ``gamma`` the angle, ``h_f`` the flare engagement height (``flare.h_f_ft``, or the
    tangent height ``tau_x (V tan gamma + hdot_TD) / V`` of a fixed ``tau_x``), the flare starts
    at ``x_f = x_aim - h_f / tan gamma`` and the law reaches h = 0 at
    ``x_TD = x_f + tau_x ln(V tan gamma / -hdot_TD)`` (eq. 2.2's flare solved for h = 0), so
    ``x_aim = x_TD,cmd - (x_TD - x_aim)``; the initial ``x = x_aim - h_0 / tan gamma``.
    The arithmetic is :class:`linear_model.commands.FlareLaw`'s (one place for the flare law).
    """
    from linear_model.commands import CommandGenerator, FlareLaw

    g, f = raw["glideslope"], raw["flare"]
    gamma = float(g["gamma_deg"])
    tan_g = math.tan(math.radians(gamma))
    if v_fps * tan_g <= -f["hdot_td_fps"]:
        return  # parse_scenario names the key (a glideslope too shallow for the flare)
    gen = CommandGenerator(gamma_deg=gamma, v_fps=v_fps, h_f_ft=f["h_f_ft"],
                           hdot_td_fps=f["hdot_td_fps"], tau_x_ft=f["tau_x_ft"])
    h_f = gen.flare_height_ft(gamma)
    law = FlareLaw(gamma_deg=gamma, v_fps=v_fps, h_f_ft=h_f, hdot_td_fps=f["hdot_td_fps"],
                   x_f_ft=-h_f / tan_g, tau_x_ft=f["tau_x_ft"])
    aim = float(x_td_cmd_ft) - law.x_td_ft  # law.x_td_ft is x_TD - x_aim (aim at 0)
    g["aim_x_ft"] = aim
    raw["initial"]["x_ft"] = aim - float(raw["initial"]["h_ft"]) / tan_g


def run_id(index: int, controller: str, plant: str) -> str:
    return f"{index:06d}-{controller}-{plant}"


def envelope_run_id(cell: int, index: int, controller: str, plant: str) -> str:
    return f"c{cell:03d}-{index:06d}-{controller}-{plant}"


def load_campaign(path: str | Path) -> Campaign:
    """Read and validate a campaign file (InputError naming the file and key)."""
    p = resolve_path(path, kind="campaign", file=None, key="<campaign>")
    file = str(p) if p != Path(path) else str(path)
    raw = read_yaml(p, what="campaign")
    return parse_campaign(raw, file=file, base_dir=p.parent, stem=p.stem)


def parse_campaign(raw: Any, *, file: str, base_dir: Path, stem: str = "campaign",
                   axes: Any = None) -> Campaign:
    """Validate a campaign mapping; an envelope (:mod:`.envelope`) passes its raw ``axes``,
    which also allows ``controllers[n].only``."""
    m = validate(CampaignFile if axes is None else EnvelopeCampaign, raw, file=file)
    if getattr(m, "evaluation", None) is not None:  # a claim's sealed evaluation
        from harness.verify.seeds import refuse_shared_seed

        refuse_shared_seed(file, m.seed, m.evaluation.claim, base_dir)
    r: dict[str, Any] = {"name": m.name or stem, "description": m.description}
    bpath = resolve_path(m.base_scenario, kind="scenario", file=file, key="base_scenario",
                         base_dir=base_dir)
    if not bpath.is_file():
        raise InputError(file, "base_scenario", "an existing scenario file", str(bpath))
    r["base_scenario"] = str(bpath.resolve())
    base = load_scenario(bpath)
    r["runs"], r["seed"] = m.runs, m.seed
    r["plants"] = list(m.plants) if "plants" in m.model_fields_set else (
        ["linear", "jsbsim"] if base.resolved["plant"] == "both" else [base.resolved["plant"]])
    given = raw.get("dispersions") or {}
    axis_list = parse_axes(axes, base, file=file, dispersed=set(given)) if axes is not None \
        else []
    controllers = []
    for n, (c, craw) in enumerate(zip(m.controllers, raw["controllers"])):
        # overrides as given (values are checked in the flown scenario; the hash is the file's);
        # paths in the campaign file are relative to it, not to the base scenario each run's
        # scenario is anchored at (linear_model.paths)
        params = {p: anchored(v, kind=PATH_PARAMS.get(p), base_dir=base_dir) if p in PATH_PARAMS
                  else v for p, v in copy.deepcopy(craw.get("params") or {}).items()}
        entry = {"name": c.name or c.type, "type": c.type, "params": params,
                 "sim": copy.deepcopy(craw.get("sim") or {})}
        for k in SECTION_KEYS.values():  # a python factory's file, a policy file
            if getattr(c, k) is not None:
                entry[k] = anchored_ref(getattr(c, k), base_dir=base_dir)
        for k in ("flare", "glideslope", "jsbsim"):  # a design's flare law, aim point and
            if craw.get(k):                            # thrust procedure
                entry[k] = copy.deepcopy(craw[k])
        if getattr(c, "only", None) is not None:  # an envelope's (null: every cell)
            entry["only"] = parse_only(c.only, axis_list, file=file,
                                       key=f"controllers[{n}].only")
        if c.on_path is not None:  # the design's own commanded touchdown point
            entry["on_path"] = c.on_path.model_dump()
        controllers.append(entry)
    r["controllers"] = controllers
    r["gust_model"] = m.gust_model
    if m.gust_components is not None:  # only when given (the hash, as on_path)
        r["gust_components"] = m.gust_components
    if m.jsbsim is not None:  # the keys as given (validated above), only when given
        r["jsbsim"] = copy.deepcopy(raw["jsbsim"])
    disp = {k: getattr(m.dispersions, k).resolved() for k in DISPERSION_KEYS
            if m.dispersions is not None and getattr(m.dispersions, k) is not None}
    for k in JSBSIM_ONLY:
        if k in disp and "jsbsim" not in r["plants"]:
            raise InputError(file, f"dispersions.{k}", "plants to include jsbsim", r["plants"])
    r["dispersions"] = disp
    if m.on_path is not None:
        # only when given, so the hash of a campaign without it is what it was before
        r["on_path"] = m.on_path.model_dump()
    o = m.outputs.model_dump() if m.outputs is not None else {"plots": True, "report": True}
    r["outputs"] = {"plots": o["plots"], "report": o["report"]}
    camp = Campaign(file=file, resolved=r, base=base, controllers=controllers, dispersions=disp,
                    axes=axis_list)
    validate_up_front(camp)
    return camp


def axis_key_exists(key: str, base: Scenario) -> bool:
    """A dispersion key, or ``section.key`` of the base scenario's resolved mapping (any
    JSBSim option for ``jsbsim.<option>``)."""
    if key in DISPERSION_KEYS:
        return True
    if key.count(".") != 1:
        return False
    section, sub = key.split(".")
    if section == "jsbsim":
        from harness.jsbsim.plant import JSBSIM_OPTION_DEFAULTS

        return sub in JSBSIM_OPTION_DEFAULTS
    if section in ("controller", "sim", "outputs", "checks", "agreement", "golden"):
        return False  # per-controller (controllers[n].sim) or not part of the flight
    sec = base.resolved.get(section)
    return isinstance(sec, dict) and sub in sec


def parse_axes(raw: Any, base: Scenario, *, file: str, dispersed: set) -> list[tuple[str, list]]:
    """Validate an envelope's ``axes`` mapping (a non-empty mapping of non-empty lists,
    :class:`schemas.envelope.EnvelopeFile`): keys of the scenario, values it takes, in file
    order."""
    out = []
    for key, values in raw.items():
        k = f"axes.{key}"
        if not isinstance(key, str) or not axis_key_exists(key, base):
            raise InputError(file, k, f"a dispersion key ({', '.join(DISPERSION_KEYS)}) or "
                             "section.key of the scenario (e.g. flare.tau_x_ft, "
                             "jsbsim.autothrottle)", "no such key")
        if key in dispersed:
            raise InputError(file, k, "a key that is not also under dispersions", key)
        for n, v in enumerate(values):
            if key in DISPERSION_KEYS:
                if isinstance(v, bool) or not isinstance(v, (int, float)) \
                        or not math.isfinite(v):
                    raise InputError(file, f"{k}[{n}]", "a finite number", v)
            elif not (v is None or isinstance(v, (bool, int, float, str))):
                raise InputError(file, f"{k}[{n}]", "a number, true/false, a string or null", v)
        if len({json.dumps(v) for v in values}) != len(values):
            raise InputError(file, k, "distinct values", values)
        out.append((key, [float(v) if key in DISPERSION_KEYS else v for v in values]))
    return out


def parse_only(raw: Any, axes: list[tuple[str, list]], *, file: str, key: str) -> dict:
    """A controller's ``only: {axis key: [values]}``: the cells it flies."""
    names = dict(axes)
    out = {}
    for a, vs in raw.items():  # a mapping of non-empty lists (schemas.envelope)
        if a not in names:
            raise InputError(file, f"{key}.{a}", f"one of {sorted(names)}", "unknown key")
        for v in vs:
            if v not in names[a]:
                raise InputError(file, f"{key}.{a}", f"values of axes.{a} {names[a]}", v)
        out[a] = list(vs)
    return out


def validate_up_front(camp: Campaign) -> None:
    """Refuse invalid input before anything flies.

    Parsing every run's scenario costs ~7 ms each, so instead: every controller and plant are
    checked on index 0 of the first cell it flies, every axis value with the other axes at
    their first value, and each dispersed key at the smallest and the largest value the
    campaign actually draws (the scenario's checks on these keys are bounds, monotone in the
    value), with an error naming the campaign file and ``controllers[n]``, ``axes.<key>`` or
    ``dispersions.<key>``.
    """
    from harness.controllers import build_controller
    from harness.runner import check_compatible, hold_steps

    file = camp.file
    base_dir = Path(camp.base.file).parent
    cells = camp.cells
    plant0 = camp.resolved["plants"][0]
    for n, c in enumerate(camp.controllers):
        mine = [cell for cell in cells if camp.flies(c, cell)]
        if not mine:
            raise InputError(file, f"controllers[{n}].only", "values that leave at least one "
                             "cell to fly", c.get("only"))
        raw, _, _ = camp.scenario_for(0, c, plant0, mine[0])
        try:
            sc = parse_scenario(raw, file=file, base_dir=base_dir)
            ctrl = build_controller(sc.resolved["controller"], aircraft=sc.aircraft,
                                    scenario_file=file,
                                    period_s=sc.resolved["sim"]["controller_period_s"])
            hold_steps(ctrl, sc.resolved["sim"]["controller_period_s"], file)
            check_compatible(ctrl, sc, file=file)
            if "jsbsim" in camp.resolved["plants"]:
                # each mapping's keys were checked alone; the one JSBSim flies is the merge
                # (base, campaign, controller), which must also be consistent
                from harness.jsbsim.plant import resolve_jsbsim_options

                resolve_jsbsim_options(camp.scenario_for(0, c, "jsbsim", mine[0])[0]["jsbsim"],
                                       scenario_file=file)
        except InputError as exc:
            raise InputError(file, f"controllers[{n}]: {exc.key}", exc.expected,
                             exc.found) from None
    c0 = camp.controllers[0]

    def check(raw: dict, plant: str, key: str, value: Any) -> None:
        try:
            parse_scenario(raw, file=file, base_dir=base_dir)
            if plant == "jsbsim":
                from harness.jsbsim.plant import resolve_jsbsim_options

                resolve_jsbsim_options(raw["jsbsim"], scenario_file=file)
        except InputError as exc:
            raise InputError(file, key, f"values giving a valid scenario ({exc.key}: "
                             f"{exc.expected})", value) from None

    first = {k: vs[0] for k, vs in camp.axes}
    for k, vs in camp.axes:
        for v in vs:
            for plant in camp.resolved["plants"]:
                raw, _, _ = camp.scenario_for(0, c0, plant, {**first, k: v})
                check(raw, plant, f"axes.{k}", v)
    if "jsbsim" in camp.resolved["plants"] and not camp.axes:
        from harness.jsbsim.plant import resolve_jsbsim_options

        resolve_jsbsim_options(camp.base.resolved["jsbsim"], scenario_file=camp.base.file)
    if not camp.dispersions:
        return
    lo: dict[str, float] = {}  # the smallest and largest draw of each key (the first, as
    hi: dict[str, float] = {}  # min() and max() of every draw would give)
    for i in range(camp.resolved["runs"]):
        for k, v in camp.draws(i)[1].items():
            if k not in lo or v < lo[k]:
                lo[k] = v
            if k not in hi or v > hi[k]:
                hi[k] = v
    for k in lo:
        plant = "jsbsim" if k in JSBSIM_ONLY else plant0
        for v in (lo[k], hi[k]):
            saved = camp.dispersions
            camp.dispersions = {k: {"dist": "constant", "value": v}}
            try:
                raw, _, _ = camp.scenario_for(0, c0, plant, cells[0])
            finally:
                camp.dispersions = saved
            check(raw, plant, f"dispersions.{k}", v)
