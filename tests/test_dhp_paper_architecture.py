"""The paper's N(4,2,2,1)/N(4,2,2,4) on the single trajectory (issue 10, item 4): what it could
reach and why this trainer does not get there (README "Architecture").

* The rank-2 (Eckart-Young) bound of the fixed point on the trajectory is far below 2 %
  (1e-4): a 2-unit bottleneck is not what limits the paper's critic.
* Trained with this trainer it diverges, and where is measured in cycle 1: the Newton
  action targets (value iteration's first greedy step, a3 = 0.009) are elevator commands of
  70-270 deg on the trajectory with either architecture; the paper's 2-unit tanh action
  fitted to them gives a closed loop whose next trajectory leaves the tube by orders of
  magnitude (|z| 1e3 and more), from where the critic targets grow without bound and the
  costate error stays near 100 %. Seeds 0, 1, 2. (With the linear skip path the first
  trajectory also leaves, to |z| of about 130, but later cycles recover.)
* The action is not the root: with the optimal action held fixed, the paper critic's
  policy evaluation alone does not converge where the skip critic does
  (``benchmarks/paper_architecture.py`` has the full measurement, including a supervised
  fit showing the architecture can represent the fixed point to 2.3 % against a 1.6 %
  bound from a linear-range initialisation).
"""

import pytest
import torch

from aircraft.model import load_aircraft
from linear_model.dhp import problems as P
from linear_model.dhp.networks import MLP
from linear_model.dhp.trainer import DHPTrainer, Distribution, TrainSettings, rank_bound
from linear_model.dynamics import model_for_aircraft


def _trainer(seed: int, linear_skip: bool) -> DHPTrainer:
    torch.set_num_threads(1)
    model = model_for_aircraft(load_aircraft("aircraft/b737_approach.yaml"))
    prob = P.make_problem("glideslope", model, 1.0, (0.01, 1.0, 0.009))
    g = torch.Generator().manual_seed(seed)
    action = MLP(4, [2, 2], 1, linear_skip=linear_skip, zero_output=False, generator=g)
    critic = MLP(4, [2, 2], 4, linear_skip=linear_skip, zero_output=True, generator=g)
    dist = Distribution("trajectory", z0=P.paper_initial_state(model), horizon=40, tube=20)
    s = TrainSettings(cycles=3, critic_steps=50, action_steps=50, init_steps=100,
                      optimizer="lbfgs")
    return DHPTrainer(prob, action, critic, dist, s, with_gamma=False, seed=seed)


def _cycle1(tr: DHPTrainer) -> tuple[float, float, float]:
    """(max |dE*| deg of cycle 1 on the trajectory, max |z| of the next trajectory, costate)."""
    out = {}

    def log(row):
        if row["cycle"] == 1:
            with torch.no_grad():
                zs, g = tr._trajectory()
                out["z"] = float(zs[:tr.dist.horizon].abs().max())
            out["costate"] = row["costate_error"]
        raise StopIteration

    tr_targets = tr.action_targets

    def spy(zs, g):
        u = tr_targets(zs, g)
        out.setdefault("u_deg", float(u[: tr.dist.horizon].abs().max()) * P.U_SCALE)
        return u

    tr.action_targets = spy
    with pytest.raises(StopIteration):
        tr.train(log=log)
    return out["u_deg"], out["z"], out["costate"]


def test_rank2_bound_is_far_below_two_percent():
    tr = _trainer(0, False)
    tr._eq38 = True  # the paper's first trajectory (eq. 3.8) and its tube
    zs, g = tr._trajectory()
    assert rank_bound(tr.p, zs.double().numpy(), g.double().numpy(), rank=2) < 1e-3


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_paper_architecture_diverges_in_cycle_one(seed):
    u_deg, z_max, costate = _cycle1(_trainer(seed, False))
    assert u_deg > 50.0  # an elevator command no 737 has
    assert z_max > 300.0  # the paper's trajectory starts at |z| < 1 (e = -0.03 ft ...)
    assert costate > 0.9


class _OptimalAction(DHPTrainer):
    """The LQR action held fixed: the critic cycles are then pure policy evaluation."""

    def act(self, zs, g):
        S = torch.diag(torch.tensor(self.p.scale, dtype=torch.float32))
        K = torch.tensor(self.p.lq(3.0).K, dtype=torch.float32) @ S / P.U_SCALE
        return -(zs @ K.T)


@pytest.mark.parametrize("linear_skip", [False, True])
def test_policy_evaluation_alone_fails_through_the_bottleneck(linear_skip):
    """With the optimal action fixed (no action fit, no step size, no saturating action) the
    paper critic's refits of its own full DHP target still do not converge; the skip critic
    does. The failure is the fitted Bellman iteration through the 2-unit critic."""
    torch.set_num_threads(1)
    model = model_for_aircraft(load_aircraft("aircraft/b737_approach.yaml"))
    prob = P.make_problem("glideslope", model, 1.0, (0.01, 1.0, 0.009))
    g = torch.Generator().manual_seed(0)
    action = MLP(4, [2, 2], 1, linear_skip=linear_skip, zero_output=False, generator=g)
    critic = MLP(4, [2, 2], 4, linear_skip=linear_skip, zero_output=True, generator=g)
    dist = Distribution("trajectory", z0=P.paper_initial_state(model), horizon=40, tube=20)
    s = TrainSettings(cycles=16, critic_steps=100, action_steps=1, init_steps=1,
                      optimizer="lbfgs", full_target=True, tol=0)
    final = _OptimalAction(prob, action, critic, dist, s, with_gamma=False,
                           seed=0).train().final["costate_error"]
    if linear_skip:
        assert final < 0.05
    else:
        assert final > 0.3
