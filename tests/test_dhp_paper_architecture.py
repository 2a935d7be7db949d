"""What the paper's N(n,2,2,n) critic can do: its 2-unit bottleneck cannot hold lambda = 2Pz.

The output of a critic whose last hidden layer has 2 units lies in a 2-D affine subspace, so
its relative costate error is at least the Eckart-Young bound of the (rank-4) fixed point on
the training distribution. The test trains the paper architecture (no skip path) briefly
and checks the trained critic indeed stays above that bound, and that the bound exceeds the
2 % target: the reason the default adds a linear skip path.
"""

import torch

from aircraft.model import load_aircraft
from linear_model.dhp import problems as P
from linear_model.dhp.networks import MLP
from linear_model.dhp.trainer import DHPTrainer, Distribution, TrainSettings, rank_bound
from linear_model.dynamics import model_for_aircraft


def test_bottleneck_error_is_bounded_below():
    torch.set_num_threads(1)
    model = model_for_aircraft(load_aircraft("aircraft/b737_approach.yaml"))
    prob = P.make_problem("glideslope", model, 1.0, (0.01, 1.0, 0.009))
    g = torch.Generator().manual_seed(0)
    action = MLP(4, [2, 2], 1, linear_skip=False, zero_output=False, generator=g)
    critic = MLP(4, [2, 2], 4, linear_skip=False, zero_output=True, generator=g)
    dist = Distribution("trajectory", z0=P.paper_initial_state(model), horizon=40, tube=8)
    s = TrainSettings(cycles=8, critic_steps=30, action_steps=30, init_steps=50,
                      optimizer="lbfgs")
    tr = DHPTrainer(prob, action, critic, dist, s, with_gamma=False, seed=0)
    res = tr.train()
    ze, ge = tr.eval_set()
    bound = rank_bound(prob, ze.double().numpy(), ge.double().numpy(), rank=2)
    assert bound > 0.02
    assert res.final["costate_error"] >= bound - 1e-6
