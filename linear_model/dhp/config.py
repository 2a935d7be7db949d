"""DHP training configuration: strict YAML (``yaml.safe_load``), every error an InputError.

Keys (paths relative to the repository root unless absolute)::

    aircraft: aircraft/b737_approach.yaml   # the linear model the networks are trained on
    output: checkpoints/dhp_single_2p75     # default checkpoint directory
    seed: 0
    kind: single | multi                    # paper 3.1 (one trajectory) or 3.2 (random states)
          | family                          # 3.2 across a model family: aircraft names the
                                            # family index (linear_model.dhp.family)
    dt_s: 1.0                               # DHP sample time (paper: 1 s)
    weights: {a1: 0.01, a2: 1.0, a3: 0.009} # eq. 3.7; a4: elevator-rate weight per (deg per
                                            # sample)^2, the incremental design (issue 10)
    flare_weights: {a1: 0.5, a2: 1.0}       # optional: the flare mode's height and sink-rate
                                            # weights (default: those of weights; a3, a4 shared)
    design: {speed: false, retard_time_s: 8.0, horizon_s: 10.0}  # speed: the flare on the
                                            # 6-state model with the throttle retard
                                            # (linear_model.lqr.speed_flare_problem)
    gamma_deg: 2.75                         # single: the glideslope trained on
    gamma_range_deg: [2.0, 7.0]             # multi: the glideslope range (constant extra input)
    flare: {h_f_ft: 50.0, hdot_td_fps: -2.5}  # the flare law trained on (tangent tau_x), or
    flare: {tau_x_ft: 1178.0, hdot_td_fps: -2.0}  # a fixed distance constant (h_f follows
                                            # gamma). The fixed-tau problem does not depend on
                                            # hdot_TD, but the flare law flown does: the whole
                                            # law is the design's and is stored in the checkpoint
    network: {action_hidden: [2, 2], critic_hidden: [2, 2], linear_skip: true}
    training: {cycles: 30, points: 1000000, horizon_steps: 40, flare_horizon_steps: 30,
               tube: 20, tube_sigma: 0.3, critic_sweeps: 1, fit_iters: 50, init_iters: 100,
               threads: 2,
               l2: 1.0e-6,           # penalty on the tanh branch's output weights (L-BFGS)
               critic_target: eq39,  # or "full": + (du/dz)^T (dU/du + B^T lambda'), needed
                                     # for critic_sweeps > 1
               target_steps: 1}      # n-step full target (short sample times)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..validation import (
    InputError,
    read_yaml,
    require_choice,
    require_int,
    require_mapping,
    require_number,
)

REPO_ROOT = Path(__file__).resolve().parents[2]
_TOP = {"aircraft", "output", "seed", "kind", "dt_s", "weights", "gamma_deg", "gamma_range_deg",
        "flare", "network", "training", "design", "flare_weights"}
_TRAIN_INT = {"cycles": (1, 1000), "points": (100, 10_000_000), "horizon_steps": (5, 10000),
              "flare_horizon_steps": (5, 10000), "tube": (0, 1000), "critic_sweeps": (1, 100),
              "fit_iters": (1, 100000), "init_iters": (1, 100000), "threads": (1, 64),
              "target_steps": (1, 1000)}
DESIGN_DEFAULTS = {"speed": False, "retard_time_s": 8.0, "horizon_s": 10.0}


@dataclass
class TrainConfig:
    """A validated training configuration (see module docstring)."""

    file: str
    aircraft: str
    output: str
    seed: int = 0
    kind: str = "single"
    dt_s: float = 1.0
    weights: tuple[float, float, float] = (0.01, 1.0, 0.009)
    gamma_deg: float = 2.75
    gamma_range_deg: tuple[float, float] = (2.0, 7.0)
    h_f_ft: float | None = 50.0
    hdot_td_fps: float = -2.5
    tau_x_ft: float | None = None
    action_hidden: list = field(default_factory=lambda: [2, 2])
    critic_hidden: list = field(default_factory=lambda: [2, 2])
    linear_skip: bool = True
    training: dict = field(default_factory=dict)
    a4: float | None = None  # elevator-rate weight: the incremental design (issue 10)
    design: dict = field(default_factory=lambda: dict(DESIGN_DEFAULTS))
    flare_weights: tuple[float, float, float] | None = None  # (a1, a2, a3) of the flare mode

    def mode_weights(self, mode: str) -> tuple[float, float, float]:
        """The eq. 3.7 weights ``(a1, a2, a3)`` a mode is trained with."""
        return self.flare_weights if mode == "flare" and self.flare_weights else self.weights

    def t(self, key: str):
        defaults = {"cycles": 30, "points": 1_000_000, "horizon_steps": 40,
                    "flare_horizon_steps": 30, "tube": 20, "tube_sigma": 0.3, "critic_sweeps": 1,
                    "fit_iters": 50, "init_iters": 100, "threads": 2, "l2": 1e-6,
                    "critic_target": "eq39", "target_steps": 1}
        return self.training.get(key, defaults[key])


def resolve(path: str) -> Path:
    """A config/scenario path: absolute as given, else relative to the repository root."""
    p = Path(path)
    return p if p.is_absolute() else REPO_ROOT / p


def _hidden(v, file, key):
    if not isinstance(v, list) or not all(isinstance(h, int) and not isinstance(h, bool)
                                          and 1 <= h <= 1024 for h in v):
        raise InputError(file, key, "a list of layer widths (integers 1..1024), [] for none", v)
    return list(v)


def load_config(path: str) -> TrainConfig:
    """Load and validate a training config; raises :class:`InputError` naming file and key."""
    file = str(path)
    p = Path(path)
    raw = read_yaml(p, what="training config")
    require_mapping(raw, file=file, key="", allowed=_TOP, required={"aircraft", "output", "kind"})
    for k in ("aircraft", "output"):
        if not isinstance(raw[k], str) or not raw[k]:
            raise InputError(file, k, "a path string", raw[k])
    cfg = TrainConfig(file=file, aircraft=raw["aircraft"], output=raw["output"])
    cfg.kind = require_choice(raw["kind"], file=file, key="kind",
                              choices=("single", "multi", "family"))
    cfg.seed = require_int(raw.get("seed", 0), file=file, key="seed", lo=0)
    cfg.dt_s = require_number(raw.get("dt_s", 1.0), file=file, key="dt_s", lo=0.01, hi=5.0)
    w = require_mapping(raw.get("weights", {}), file=file, key="weights",
                        allowed={"a1", "a2", "a3", "a4"})
    a = dict(zip(("a1", "a2", "a3"), cfg.weights), a4=None)
    for k, v in w.items():
        a[k] = require_number(v, file=file, key=f"weights.{k}", lo=0.0,
                              lo_open=(k in ("a3", "a4")))
    cfg.weights, cfg.a4 = (a["a1"], a["a2"], a["a3"]), a["a4"]
    if "flare_weights" in raw:
        fw = require_mapping(raw["flare_weights"], file=file, key="flare_weights",
                             allowed={"a1", "a2"})
        f = {k: require_number(fw.get(k, a[k]), file=file, key=f"flare_weights.{k}", lo=0.0)
             for k in ("a1", "a2")}
        if cfg.kind == "family":
            raise InputError(file, "flare_weights", "only with kind: single or multi",
                             raw["flare_weights"])
        cfg.flare_weights = (f["a1"], f["a2"], a["a3"])
    dsn = require_mapping(raw.get("design", {}), file=file, key="design",
                          allowed=set(DESIGN_DEFAULTS))
    if "speed" in dsn and not isinstance(dsn["speed"], bool):
        raise InputError(file, "design.speed", "true or false", dsn["speed"])
    cfg.design = dict(DESIGN_DEFAULTS, speed=dsn.get("speed", False))
    for k, lo, hi in (("retard_time_s", 0.5, 60.0), ("horizon_s", 1.0, 1000.0)):
        if k in dsn:
            cfg.design[k] = require_number(dsn[k], file=file, key=f"design.{k}", lo=lo, hi=hi)
    if "gamma_deg" in raw:
        if cfg.kind != "single":
            raise InputError(file, "gamma_deg", "only with kind: single", raw["gamma_deg"])
        cfg.gamma_deg = require_number(raw["gamma_deg"], file=file, key="gamma_deg",
                                       lo=0.5, hi=10.0)
    if "gamma_range_deg" in raw:
        g = raw["gamma_range_deg"]
        if cfg.kind == "single" or not isinstance(g, list) or len(g) != 2:
            raise InputError(file, "gamma_range_deg", "[lo, hi] with kind: multi or family", g)
        lo = require_number(g[0], file=file, key="gamma_range_deg[0]", lo=0.5, hi=10.0)
        hi = require_number(g[1], file=file, key="gamma_range_deg[1]", lo=lo, hi=10.0)
        cfg.gamma_range_deg = (lo, hi)
    fl = require_mapping(raw.get("flare", {}), file=file, key="flare",
                         allowed={"h_f_ft", "hdot_td_fps", "tau_x_ft"})
    if "tau_x_ft" in fl:
        if "h_f_ft" in fl:
            raise InputError(file, "flare.tau_x_ft", "either flare.h_f_ft or flare.tau_x_ft",
                             "both")
        cfg.tau_x_ft = require_number(fl["tau_x_ft"], file=file, key="flare.tau_x_ft", lo=100,
                                      hi=10000)
        cfg.h_f_ft = None
    if "h_f_ft" in fl:
        cfg.h_f_ft = require_number(fl["h_f_ft"], file=file, key="flare.h_f_ft", lo=5, hi=200)
    if "hdot_td_fps" in fl:
        cfg.hdot_td_fps = require_number(fl["hdot_td_fps"], file=file, key="flare.hdot_td_fps",
                                         lo=-10.0, hi=0.0, hi_open=True)
    net = require_mapping(raw.get("network", {}), file=file, key="network",
                          allowed={"action_hidden", "critic_hidden", "linear_skip"})
    if "action_hidden" in net:
        cfg.action_hidden = _hidden(net["action_hidden"], file, "network.action_hidden")
    if "critic_hidden" in net:
        cfg.critic_hidden = _hidden(net["critic_hidden"], file, "network.critic_hidden")
    if "linear_skip" in net:
        if not isinstance(net["linear_skip"], bool):
            raise InputError(file, "network.linear_skip", "true or false", net["linear_skip"])
        cfg.linear_skip = net["linear_skip"]
    tr = require_mapping(raw.get("training", {}), file=file, key="training",
                         allowed=set(_TRAIN_INT) | {"tube_sigma", "l2", "critic_target"})
    out = {}
    for k, v in tr.items():
        if k == "tube_sigma":
            out[k] = require_number(v, file=file, key="training.tube_sigma", lo=0.0, hi=10.0)
        elif k == "l2":
            out[k] = require_number(v, file=file, key="training.l2", lo=0.0, hi=1.0)
        elif k == "critic_target":
            out[k] = require_choice(v, file=file, key="training.critic_target",
                                    choices=("eq39", "full"))
        else:
            lo, hi = _TRAIN_INT[k]
            out[k] = require_int(v, file=file, key=f"training.{k}", lo=lo, hi=hi)
    cfg.training = out
    if cfg.design["speed"] and cfg.tau_x_ft is None:
        raise InputError(file, "flare.tau_x_ft", "a fixed flare distance constant with "
                         "design.speed: true", None)
    if cfg.t("target_steps") > 1 and cfg.t("critic_target") != "full":
        raise InputError(file, "training.target_steps", "1 unless critic_target: full",
                         cfg.t("target_steps"))
    return cfg
