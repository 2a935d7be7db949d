"""Train both modes (glideslope, then flare) from a :class:`.config.TrainConfig`.

Distributions (physical units, see :mod:`.problems` for the state definitions):

* single (paper 3.1): glideslope states along the closed-loop trajectory from the paper's
  ICs at ``gamma_deg`` (``horizon_steps`` samples) plus a tube of ``tube`` Gaussian copies
  (``tube_sigma`` in scaled units) around it; flare states along the trajectory from the
  nominal flare entry (:func:`.problems.flare_entry_state`) plus the same tube.
* multi (paper 3.2): glideslope ``z`` uniform in ``+-GS_SCALE`` = ``dalpha +-2 deg, q +-2 deg/s,
  theta_e +-3 deg, e +-30 ft``, ``gamma`` uniform in ``gamma_range_deg`` (a constant extra
  network input); flare ``dalpha +-2, q +-2, dtheta in [-10, 4] deg, e +-10 ft,
  r = -V tan(gamma) U(0,1)``. ``points`` fresh states per cycle.
"""

from __future__ import annotations

import numpy as np
import torch

from ..dynamics import LongitudinalModel
from . import problems as P
from .config import TrainConfig
from .networks import MLP
from .trainer import DHPTrainer, Distribution, TrainResult, TrainSettings, rank_bound

MODES = ("glideslope", "flare")


def settings(cfg: TrainConfig) -> TrainSettings:
    it = cfg.t("fit_iters")
    return TrainSettings(cycles=cfg.t("cycles"), critic_sweeps=cfg.t("critic_sweeps"),
                         critic_steps=it, action_steps=it, init_steps=cfg.t("init_iters"),
                         optimizer="lbfgs", batch=0, l2=cfg.t("l2"),
                         full_target=cfg.t("critic_target") == "full",
                         target_steps=cfg.t("target_steps"), engine=cfg.t("engine"))


def design(cfg: TrainConfig, model6: LongitudinalModel | None, throttle_trim: float
           ) -> P.Design | None:
    """The additions of a config to the paper's problem (None for the paper's problem)."""
    d = cfg.design
    if cfg.a4 is None and not d.get("speed"):
        return None
    if not d.get("speed"):
        return P.Design(rate_weight=cfg.a4)
    from ..lqr import retard_for

    return P.Design(rate_weight=cfg.a4, speed=True, model6=model6,
                    retard=retard_for(model6, throttle_trim, time_s=d["retard_time_s"]),
                    horizon_s=d["horizon_s"])


#: Random-box ranges of the extra states of the designs beyond the paper (physical units)
U_RANGE, DE_PREV_RANGE = (-15.0, 5.0), (-10.0, 10.0)


def distribution(cfg: TrainConfig, mode: str, model: LongitudinalModel,
                 dsn: P.Design | None = None) -> Distribution:
    if cfg.kind == "single":
        z0 = (P.paper_initial_state(model, cfg.gamma_deg) if mode == "glideslope"
              else P.flare_entry_state(model, cfg.gamma_deg, cfg.dt_s))
        z0 = P.design_initial_state(mode, z0, dsn)
        hor = cfg.t("horizon_steps") if mode == "glideslope" else cfg.t("flare_horizon_steps")
        return Distribution("trajectory", gamma_deg=cfg.gamma_deg, z0=z0, horizon=hor,
                            tube=cfg.t("tube"), tube_sigma=cfg.t("tube_sigma"),
                            bound=cfg.t("trajectory_bound"))
    if mode == "glideslope":
        lo, hi = -P.GS_SCALE, P.GS_SCALE
    else:
        lo, hi = np.array([-2.0, -2.0, -10.0, -10.0, 0.0]), np.array([2.0, 2.0, 4.0, 10.0, 0.0])
    r_index = 4
    if mode == "flare" and dsn and dsn.speed:  # [u, ..., r, s in 0..1, c in 0..1]
        lo = np.concatenate([[U_RANGE[0]], lo, [0.0, 0.0]])
        hi = np.concatenate([[U_RANGE[1]], hi, [1.0, 1.0]])
        r_index = 5
    if dsn and dsn.rate_weight is not None:
        lo, hi = np.append(lo, DE_PREV_RANGE[0]), np.append(hi, DE_PREV_RANGE[1])
    return Distribution("random", lo=lo, hi=hi, gamma_range=cfg.gamma_range_deg,
                        points=cfg.t("points"), flare_r=(mode == "flare"), r_index=r_index)


def networks(cfg: TrainConfig, n: int, seed: int) -> tuple[MLP, MLP]:
    """Action ``N(n_in, hidden, 1)`` and critic ``N(n_in, hidden, n)`` (``n_in = n + 1`` multi)."""
    g = torch.Generator().manual_seed(seed)
    n_in = n + (0 if cfg.kind == "single" else 1)  # multi, family: + the angle
    action = MLP(n_in, cfg.action_hidden, 1, linear_skip=cfg.linear_skip, zero_output=False,
                 generator=g)
    critic = MLP(n_in, cfg.critic_hidden, n, linear_skip=cfg.linear_skip, zero_output=True,
                 generator=g)
    return action, critic


def train_mode(cfg: TrainConfig, model: LongitudinalModel, mode: str, *, log=None,
               dsn: P.Design | None = None) -> tuple[DHPTrainer, TrainResult, float]:
    """Train one mode; returns the trainer, its result and the rank-2 bound on its data."""
    prob = P.make_problem(mode, model, cfg.dt_s, cfg.mode_weights(mode), cfg.h_f_ft,
                          cfg.hdot_td_fps, cfg.tau_x_ft, dsn)
    seed = cfg.seed + (0 if mode == "glideslope" else 1000)
    action, critic = networks(cfg, prob.n, seed)
    tr = DHPTrainer(prob, action, critic, distribution(cfg, mode, model, dsn), settings(cfg),
                    with_gamma=(cfg.kind == "multi"), seed=seed)
    res = tr.train(log=log)
    ze, ge = tr.eval_set()
    bound = rank_bound(prob, ze.double().numpy(), ge.double().numpy(), rank=2)
    return tr, res, bound
