"""The full critic target (critic_target: full) keeps the LQ fixed point and, with several
critic sweeps per cycle, converges on random multi-trajectory data where eq. 3.9 alone
diverges (see linear_model/dhp/trainer.py: DHPTrainer.critic_targets)."""

import numpy as np
import torch

from aircraft.model import load_aircraft
from linear_model.dhp import problems as P
from linear_model.dhp.networks import MLP
from linear_model.dhp.trainer import DHPTrainer, Distribution, TrainSettings
from linear_model.dynamics import model_for_aircraft

MODEL = model_for_aircraft(load_aircraft("aircraft/b737_approach.yaml"))


def _nets(n_in, n):
    g = torch.Generator().manual_seed(0)
    return (MLP(n_in, [2, 2], 1, linear_skip=True, zero_output=False, generator=g),
            MLP(n_in, [2, 2], n, linear_skip=True, zero_output=True, generator=g))


def test_fixed_point_is_a_fixed_point_of_the_full_target():
    prob = P.make_problem("glideslope", MODEL, 1.0, (0.01, 1.0, 0.009))
    action, critic = _nets(4, 4)
    lq = prob.lq(3.0)
    S = np.diag(prob.scale)
    Ps, Ks = S @ lq.P @ S, lq.K @ S / P.U_SCALE
    with torch.no_grad():  # exact linear networks: lambda_s = 2 Ps zs, us = -Ks zs
        for net, W in ((critic, 2.0 * Ps), (action, -Ks)):
            net.out.weight.zero_()
            net.out.bias.zero_()
            net.skip.weight.copy_(torch.tensor(W, dtype=torch.float32))
    s = TrainSettings(full_target=True)
    tr = DHPTrainer(prob, action, critic, Distribution("random", lo=-P.GS_SCALE,
                                                       hi=P.GS_SCALE, points=2000),
                    s, with_gamma=False, seed=0)
    zs, g = tr.data()
    target = tr.critic_targets(zs, g, critic)
    lam = tr.lam(critic, zs, g)
    assert torch.allclose(target, lam, rtol=1e-3, atol=1e-4 * float(lam.abs().max()))


def test_several_sweeps_converge_with_the_full_target():
    torch.set_num_threads(1)
    prob = P.make_problem("glideslope", MODEL, 1.0, (0.01, 1.0, 0.009))
    # 2000 points train to the errors of 20000 (0.0011 / 0.0008, in a third of the time);
    # with full_target off the same run diverges (costate error 320, measured)
    dist = Distribution("random", lo=-P.GS_SCALE, hi=P.GS_SCALE, points=2000,
                        gamma_range=(2.0, 7.0))
    s = TrainSettings(cycles=17, critic_sweeps=3, critic_steps=50, action_steps=50,
                      init_steps=100, optimizer="lbfgs", l2=1e-6, full_target=True)
    action, critic = _nets(5, 4)
    res = DHPTrainer(prob, action, critic, dist, s, with_gamma=True, seed=0).train()
    assert res.final["costate_error"] <= 0.02, res.final
    assert res.final["gain_error"] <= 0.02, res.final
