"""What the paper's N(n,2,2,n) critic can do with its 2-unit bottleneck.

A critic whose last hidden layer has 2 units has its output in a 2-D affine subspace, so
it cannot represent the full-rank (rank 4) map lambda = 2Pz exactly: its relative costate
error is at least the Eckart-Young bound of the fixed point on the training distribution.
Measured in the scaled coordinates of the metric, P is dominated by one direction, so the
bound is small (about 1e-4 on the single trajectory, 0.6 % on the multi-trajectory box):
the rank is not what limits the paper architecture; the tanh units (which must stay in their
linear range) are. The test trains the paper architecture (no skip path) briefly and checks
the trained critic is above the bound and the bound is what the docstring says.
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
    dist = Distribution("trajectory", z0=P.paper_initial_state(model), horizon=40, tube=20)
    s = TrainSettings(cycles=8, critic_steps=50, action_steps=50, init_steps=100,
                      optimizer="lbfgs")
    tr = DHPTrainer(prob, action, critic, dist, s, with_gamma=False, seed=0)
    res = tr.train()
    ze, ge = tr.eval_set()
    bound = rank_bound(prob, ze.double().numpy(), ge.double().numpy(), rank=2)
    assert 0 < bound < 0.01
    assert bound - 1e-6 <= res.final["costate_error"]
    z = torch.rand(20000, 4, generator=g).double().numpy() * 2 - 1  # the multi-trajectory box
    box = rank_bound(prob, z, z[:, 0] * 0 + 4.0, rank=2)
    assert 0.001 < box < 0.02
    assert rank_bound(prob, z, z[:, 0] * 0 + 4.0, rank=1) > 0.1
