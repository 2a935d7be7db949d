"""DHP training configuration: strict YAML (``yaml.safe_load``), every error an InputError.

Keys (a bare name is packaged data, a path is relative to this file: linear_model.paths)::

    aircraft: b737_approach                 # the linear model the networks are trained on
    output: dhp_single_2p75                 # default checkpoint directory (a name: the
                                            # packaged checkpoints, only in a checkout)
    seed: 0
    kind: single | multi                    # paper 3.1 (one trajectory) or 3.2 (random states)
          | family                          # 3.2 across a model family: aircraft names the
                                            # family index (linear_model.dhp.family)
    dt_s: 1.0                               # DHP sample time (paper: 1 s)
    weights: {a1: 0.01, a2: 1.0, a3: 0.009} # eq. 3.7; a4: elevator-rate weight per (deg per
                                            # sample)^2, the incremental design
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
               target_steps: 1,      # n-step full target (short sample times)
               engine: reference}    # or "fused": analytic gradients chunk by chunk, the
                                     # same algorithm in another float32 rounding, faster
                                     # (linear_model.dhp.fused)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from schemas import validate
from schemas.training import Design, Flare, Network, Training, TrainingConfig, Weights

from ..paths import refuse_installed, resolve_path
from ..validation import InputError, read_yaml

#: The speed-design defaults (the schema's, :class:`schemas.training.Design`).
DESIGN_DEFAULTS = Design().model_dump()
_W, _F, _N = Weights(), Flare(), Network()


def _default(key: str):
    return TrainingConfig.model_fields[key].default


@dataclass
class TrainConfig:
    """A validated training configuration (see module docstring)."""

    file: str
    aircraft: str
    output: str
    seed: int = _default("seed")
    kind: str = "single"
    dt_s: float = _default("dt_s")
    weights: tuple[float, float, float] = (_W.a1, _W.a2, _W.a3)
    gamma_deg: float = _default("gamma_deg")
    gamma_range_deg: tuple[float, float] = tuple(_default("gamma_range_deg"))
    h_f_ft: float | None = _F.h_f_ft
    hdot_td_fps: float = _F.hdot_td_fps
    tau_x_ft: float | None = _F.tau_x_ft
    action_hidden: list = field(default_factory=lambda: list(_N.action_hidden))
    critic_hidden: list = field(default_factory=lambda: list(_N.critic_hidden))
    linear_skip: bool = _N.linear_skip
    training: dict = field(default_factory=dict)
    a4: float | None = _W.a4  # elevator-rate weight: the incremental design
    design: dict = field(default_factory=lambda: dict(DESIGN_DEFAULTS))
    flare_weights: tuple[float, float, float] | None = None  # (a1, a2, a3) of the flare mode

    def mode_weights(self, mode: str) -> tuple[float, float, float]:
        """The eq. 3.7 weights ``(a1, a2, a3)`` a mode is trained with."""
        return self.flare_weights if mode == "flare" and self.flare_weights else self.weights

    def t(self, key: str):
        """A ``training:`` setting: the file's, else the schema's default."""
        return self.training[key] if key in self.training else Training.model_fields[key].default

    def aircraft_path(self) -> Path:
        """The aircraft file (or family index) ``aircraft`` names."""
        return resolve_path(self.aircraft, kind="aircraft", file=self.file, key="aircraft")

    def output_path(self, out_dir: str | None = None) -> Path:
        """Where the checkpoint goes: ``out_dir`` (the command line's ``--out``, relative to
        the working directory) or ``output``. Refused when ``output`` is inside an installed
        package (a packaged config trained without ``--out``)."""
        if out_dir:
            return Path(out_dir)
        p = resolve_path(self.output, kind="checkpoint", file=self.file, key="output", new=True)
        refuse_installed(p, file=self.file, key="output", expected="--out DIR (not a "
                         "directory of the installed package)")
        return p


def load_config(path: str) -> TrainConfig:
    """Load and validate a training config; raises :class:`InputError` naming file and key."""
    p = resolve_path(path, kind="config", file=None, key="<config>")
    file = str(p) if p != Path(path) else str(path)
    raw = read_yaml(p, what="training config")
    m = validate(TrainingConfig, raw, file=file)
    return TrainConfig(
        file=file, aircraft=m.aircraft, output=m.output, seed=m.seed, kind=m.kind, dt_s=m.dt_s,
        weights=(m.weights.a1, m.weights.a2, m.weights.a3), a4=m.weights.a4,
        gamma_deg=m.gamma_deg, gamma_range_deg=tuple(m.gamma_range_deg),
        h_f_ft=m.flare.h_f_ft, hdot_td_fps=m.flare.hdot_td_fps, tau_x_ft=m.flare.tau_x_ft,
        action_hidden=list(m.network.action_hidden), critic_hidden=list(m.network.critic_hidden),
        linear_skip=m.network.linear_skip,
        training=m.training.model_dump(exclude_unset=True), design=m.design.model_dump(),
        flare_weights=None if m.flare_weights is None else (
            m.weights.a1 if m.flare_weights.a1 is None else m.flare_weights.a1,
            m.weights.a2 if m.flare_weights.a2 is None else m.flare_weights.a2, m.weights.a3))
