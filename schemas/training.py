"""The DHP training configuration (``configs/*.yaml``, :mod:`linear_model.dhp.config`)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, ValidationInfo, model_validator

from ._base import Schema, fail
from .scenario import RETARD_TIME_S

Gamma = Annotated[float, Field(ge=0.5, le=10.0)]
Width = Annotated[int, Field(ge=1, le=1024)]


class Weights(Schema):
    a1: float = Field(0.01, ge=0.0, description="eq. 3.7 weight on the tracking error")
    a2: float = Field(1.0, ge=0.0, description="eq. 3.7 weight on the rate error")
    a3: float = Field(0.009, gt=0.0, description="eq. 3.7 weight on the elevator")
    a4: float | None = Field(None, gt=0.0, description="elevator-rate weight per (deg per "
                             "sample)^2: the incremental design; null: none")


class FlareWeights(Schema):
    a1: float | None = Field(None, ge=0.0,
                             description="the flare mode's a1; null: the glideslope's a1")
    a2: float | None = Field(None, ge=0.0,
                             description="the flare mode's a2; null: the glideslope's a2")


class Design(Schema):
    speed: bool = Field(False, description="the flare on the 6-state model with the throttle "
                        "retard (linear_model.lqr.speed_flare_problem)")
    retard_time_s: float = Field(RETARD_TIME_S, ge=0.5, le=60.0, description="the throttle "
                                 "retard the speed design assumes")
    horizon_s: float = Field(10.0, ge=1.0, le=1000.0, description="discount horizon of the "
                             "speed flare")


class Flare(Schema):
    h_f_ft: float | None = Field(50.0, ge=5.0, le=200.0, description="flare height trained on "
                                 "(tangent tau_x); null with tau_x_ft")
    hdot_td_fps: float = Field(-2.5, ge=-10.0, lt=0.0, description="touchdown sink rate aimed at")
    tau_x_ft: float | None = Field(None, ge=100.0, le=10000.0, description="a fixed distance "
                                   "constant instead of h_f_ft (h_f follows gamma)")

    @model_validator(mode="before")
    @classmethod
    def _one_of(cls, raw):
        if isinstance(raw, dict) and "tau_x_ft" in raw:
            if "h_f_ft" in raw:
                raise fail("either flare.h_f_ft or flare.tau_x_ft", key="tau_x_ft", found="both")
            raw = dict(raw, h_f_ft=None)
        return raw


class Network(Schema):
    action_hidden: list[Width] = Field([2, 2], json_schema_extra={
        "expected": "a list of layer widths (integers 1..1024), [] for none"},
        description="hidden layer widths of the action network")
    critic_hidden: list[Width] = Field([2, 2], json_schema_extra={
        "expected": "a list of layer widths (integers 1..1024), [] for none"},
        description="hidden layer widths of the critic network")
    linear_skip: bool = Field(True, description="a linear path beside the tanh branch")


class Training(Schema):
    cycles: int = Field(30, ge=1, le=1000, description="action/critic training cycles")
    points: int = Field(1_000_000, ge=100, le=10_000_000, description="training points (multi)")
    horizon_steps: int = Field(40, ge=5, le=10000, description="glideslope trajectory length")
    flare_horizon_steps: int = Field(30, ge=5, le=10000, description="flare trajectory length")
    tube: int = Field(20, ge=0, le=1000, description="trajectories in the tube around the "
                      "nominal one")
    tube_sigma: float = Field(0.3, ge=0.0, le=10.0, description="spread of the tube")
    critic_sweeps: int = Field(1, ge=1, le=100, description="critic updates per cycle")
    fit_iters: int = Field(50, ge=1, le=100000, description="L-BFGS iterations per fit")
    init_iters: int = Field(100, ge=1, le=100000, description="L-BFGS iterations of the "
                            "initial fit")
    threads: int = Field(2, ge=1, le=64, description="torch threads")
    l2: float = Field(1e-6, ge=0.0, le=1.0, description="penalty on the tanh branch's output "
                      "weights")
    critic_target: Literal["eq39", "full"] = Field("eq39", description="eq. 3.9, or + "
                                                   "(du/dz)^T (dU/du + B^T lambda')")
    target_steps: int = Field(1, ge=1, le=1000, description="n-step full target")
    engine: Literal["reference", "fused"] = Field("reference", description="reference: "
                                                  "autograd on the whole batch; fused: "
                                                  "analytic gradients chunk by chunk (the "
                                                  "same algorithm, other float32 rounding, "
                                                  "faster)")
    trajectory_bound: float | None = Field(None, gt=0.0, le=1000.0, description="single "
                                           "trajectory: end it where a scaled state exceeds "
                                           "this (a closed loop the action destabilises)")

    @model_validator(mode="after")
    def _target(self):
        if self.target_steps > 1 and self.critic_target != "full":
            raise fail("1 unless critic_target: full", key="target_steps",
                       found=self.target_steps)
        if self.engine == "fused" and self.target_steps > 1:
            raise fail("reference (the fused engine has the one-step target)", key="engine",
                       found=self.engine)
        return self


class TrainingConfig(Schema):
    """A DHP training configuration (paths by the one rule of :mod:`linear_model.paths`)."""

    aircraft: str = Field(min_length=1, json_schema_extra={"expected": "a path string"},
                          description="the aircraft file (or family index) trained on")
    output: str = Field(min_length=1, json_schema_extra={"expected": "a path string"},
                        description="default checkpoint directory")
    kind: Literal["single", "multi", "family"] = Field(description="paper 3.1 (one "
                                                       "trajectory), 3.2 (random states), or "
                                                       "3.2 across a model family")
    seed: int = Field(0, ge=0, description="training seed")
    dt_s: float = Field(1.0, ge=0.01, le=5.0, description="DHP sample time (paper: 1 s)")
    weights: Weights = Field(default_factory=Weights, description="eq. 3.7 weights")
    flare_weights: FlareWeights | None = Field(None, description="the flare mode's own height "
                                               "and sink weights (a3 shared); null: weights")
    design: Design = Field(default_factory=Design, description="the speed-aware flare design")
    gamma_deg: Gamma = Field(2.75, description="single: the glideslope trained on")
    gamma_range_deg: list[Gamma] = Field([2.0, 7.0], min_length=2, max_length=2,
                                         description="multi, family: the glideslope range")
    flare: Flare = Field(default_factory=Flare, description="the flare law trained on")
    network: Network = Field(default_factory=Network, description="network shapes")
    training: Training = Field(default_factory=Training, description="trainer settings")

    @model_validator(mode="after")
    def _consistent(self, info: ValidationInfo):
        given = self.model_fields_set
        if "gamma_deg" in given and self.kind != "single":
            raise fail("only with kind: single", key="gamma_deg", found=self.gamma_deg)
        if "gamma_range_deg" in given:
            lo, hi = self.gamma_range_deg
            if self.kind == "single":
                raise fail("[lo, hi] with kind: multi or family", key="gamma_range_deg",
                           found=self.gamma_range_deg)
            if lo > hi:
                raise fail(f"a finite number >= {lo:g} (lo <= hi)", key="gamma_range_deg[1]",
                           found=hi)
        if self.flare_weights is not None and self.kind == "family":
            raise fail("only with kind: single or multi", key="flare_weights", found="given")
        if self.design.speed and self.flare.tau_x_ft is None:
            raise fail("a fixed flare distance constant with design.speed: true",
                       key="flare.tau_x_ft", found=None)
        return self
