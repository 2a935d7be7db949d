"""The fused training engine (training.engine: fused, linear_model/dhp/fused.py): its analytic
network derivatives equal autograd's on the module, it trains to the reference engine's errors
on a small problem, and it is deterministic."""

import pytest
import torch
from torch.func import jvp

from aircraft.model import load_aircraft
from linear_model.dhp import fused
from linear_model.dhp import problems as P
from linear_model.dhp.networks import MLP
from linear_model.dhp.trainer import DHPTrainer, Distribution, TrainSettings
from linear_model.dynamics import model_for_aircraft

MODEL = model_for_aircraft(load_aircraft("aircraft/b737_approach.yaml"))


def _net(n_in, hidden, n_out, seed=0, skip=True):
    g = torch.Generator().manual_seed(seed)
    net = MLP(n_in, hidden, n_out, linear_skip=skip, zero_output=False, generator=g)
    return net.double()  # compared in float64: the differences are the method's, not rounding


# n_out 1 (an action) takes the closure's outer-product path; workers 2, the threads
@pytest.mark.parametrize("hidden,skip,n_out,workers", [
    ([2, 2], True, 4, 1), ([3], False, 4, 1), ([], True, 4, 1), ([2, 2], True, 1, 1),
    ([3], False, 1, 1), ([2, 3, 2], True, 4, 2), ([2, 2], True, 1, 2)])
def test_gradients_equal_autograd(hidden, skip, n_out, workers):
    torch.set_default_dtype(torch.float64)
    try:
        net = _net(5, hidden, n_out, skip=skip)
        g = torch.Generator().manual_seed(1)
        X = torch.randn(5, 1000, generator=g)
        T = torch.randn(n_out, 1000, generator=g)
        v = torch.tensor([1.0, 2.0, 0.5, 3.0][:n_out])
        net.zero_grad()
        loss = (((net(X.t()) - T.t()) * v) ** 2).mean() + 1e-3 * net.nonlinear_norm2()
        loss.backward()
        want = [p.grad.clone() for p in net.parameters()]
        ls = fused.LeastSquares(net, X, T, v, 1e-3, chunk=300,  # several chunks, one short
                                workers=workers)
        for _ in range(2):  # the second closure on the kept scratch and sums
            got_loss = float(ls.closure())
            assert got_loss == pytest.approx(float(loss), rel=1e-6)
            for w, p in zip(want, net.parameters()):
                assert torch.allclose(p.grad.double(), w, rtol=1e-5, atol=1e-7)
        if workers > 1:  # each chunk's sums apart, added in chunk order: the one-thread bits
            got = [p.grad.clone() for p in net.parameters()]
            one = fused.LeastSquares(net, X, T, v, 1e-3, chunk=300)
            assert float(one.closure()) == got_loss
            assert all(torch.equal(a, p.grad) for a, p in zip(got, net.parameters()))
        data = float(loss) - 1e-3 * float(net.nonlinear_norm2())
        assert ls.final_loss() == ls.data_loss == pytest.approx(data, rel=1e-6)
        with torch.no_grad():
            net.out.bias.add_(0.5)  # moved since the last closure: evaluated anew
        assert ls.final_loss() != pytest.approx(data, rel=1e-3)
        assert ls.evaluate(grad=False) == ls.final_loss()

        dX = torch.randn(5, 1000, generator=g)
        y, dy = fused.forward_tangent(net, X, dX, chunk=300, workers=workers)
        y_ref, dy_ref = jvp(lambda x: net(x), (X.t(),), (dX.t(),))
        assert torch.allclose(y, y_ref.t().detach(), atol=1e-6)
        assert torch.allclose(dy, dy_ref.t().detach(), atol=1e-6)
        d1 = dX[:, :1]  # one direction for every column
        _, dy1 = fused.forward_tangent(net, X, d1, chunk=300)
        _, dy1_ref = jvp(lambda x: net(x), (X.t(),), (d1.t().expand(1000, 5),))
        assert torch.allclose(dy1, dy1_ref.t().detach(), atol=1e-6)

        xg = X.t().clone().requires_grad_(True)
        ybar = torch.randn(n_out, 1000, generator=g)
        (net(xg) * ybar.t()).sum().backward()
        y2, xbar = fused.input_vjp(net, X, ybar, chunk=300, workers=workers)
        assert torch.allclose(xbar, xg.grad.t(), atol=1e-6)
        assert torch.allclose(fused.forward(net, X, chunk=300), y_ref.t().detach(), atol=1e-6)
        cols = fused.Columns(torch.zeros_like(X), net.hidden, chunk=300)
        cols.refill(X)  # the blocks of a previous training set, reused
        assert torch.allclose(fused.forward(net, cols), y_ref.t().detach(), atol=1e-6)
    finally:
        torch.set_default_dtype(torch.float32)


def _train(engine, seed=0):
    torch.set_num_threads(1)
    prob = P.make_problem("glideslope", MODEL, 1.0, (0.01, 1.0, 0.009))
    dist = Distribution("random", lo=-P.GS_SCALE, hi=P.GS_SCALE, points=4000,
                        gamma_range=(2.0, 7.0), eval_points=2000)
    s = TrainSettings(cycles=6, critic_sweeps=2, critic_steps=30, action_steps=30,
                      init_steps=50, optimizer="lbfgs", l2=1e-6, full_target=True,
                      engine=engine)
    g = torch.Generator().manual_seed(0)
    action = MLP(5, [2, 2], 1, linear_skip=True, zero_output=False, generator=g)
    critic = MLP(5, [2, 2], 4, linear_skip=True, zero_output=True, generator=g)
    return DHPTrainer(prob, action, critic, dist, s, with_gamma=True, seed=seed).train()


def test_fused_engine_matches_reference_errors_and_is_deterministic():
    ref, a, b = _train("reference"), _train("fused"), _train("fused")
    for k in ("costate_error", "gain_error"):
        assert a.final[k] == pytest.approx(ref.final[k], rel=0.1, abs=2e-3), (a.final, ref.final)
    for p, q in zip(a.action.state_dict().values(), b.action.state_dict().values()):
        assert torch.equal(p, q)
    for p, q in zip(a.critic.state_dict().values(), b.critic.state_dict().values()):
        assert torch.equal(p, q)


def test_unknown_engine_is_refused():
    with pytest.raises(ValueError, match="engine"):
        TrainSettings(engine="gpu")


def test_config_names_the_engine(tmp_path):
    from linear_model.dhp.config import load_config
    from linear_model.dhp.run import settings
    from linear_model.validation import InputError

    base = ("aircraft: b737_approach\noutput: out\nkind: multi\n"
            "training: {points: 1000, engine: %s}\n")
    good = tmp_path / "good.yaml"
    good.write_text(base % "fused")
    assert settings(load_config(str(good))).engine == "fused"
    bad = tmp_path / "bad.yaml"
    bad.write_text(base % "gpu")
    with pytest.raises(InputError, match="engine"):
        load_config(str(bad))


def _family_problem():
    from aircraft import AIRCRAFT_DIR
    from linear_model.dhp.family import make_family_problem
    from linear_model.family import FamilyModel

    fam = FamilyModel.load(AIRCRAFT_DIR / "b737_gs_family.yaml")
    return make_family_problem("glideslope", fam, 1.0, (0.01, 1.0, 0.009), None)


# the fixed-tau flare; the tangent flare, whose r column is per sample; a model family, whose
# A, B, Q are per sample (the problem's own sample-major arithmetic)
@pytest.mark.parametrize("problem", ["flare_tau", "flare_tangent", "family"])
def test_fused_targets_equal_the_reference_targets(problem):
    if problem == "family":
        prob, lo, hi, flare_r = _family_problem(), -P.GS_SCALE, P.GS_SCALE, False
    else:
        tau = {"flare_tau": 1178.0, "flare_tangent": None}[problem]
        prob = P.make_problem("flare", MODEL, 1.0, (0.01, 1.0, 0.009), tau_x_ft=tau)
        lo, hi, flare_r = -P.FLARE_SCALE, P.FLARE_SCALE, True
    n = prob.n
    dist = Distribution("random", lo=lo, hi=hi, points=3000, gamma_range=(2.0, 7.0),
                        flare_r=flare_r)
    g = torch.Generator().manual_seed(3)
    action = MLP(n + 1, [2, 2], 1, linear_skip=True, zero_output=False, generator=g)
    critic = MLP(n + 1, [2, 2], n, linear_skip=True, zero_output=False, generator=g)
    with torch.no_grad():  # a convex critic: the Newton derivative is above its floor 2 Rs
        critic.skip.weight[:, :n] += 20.0 * torch.eye(n)
    out = {}
    for engine in ("reference", "fused"):
        tr = DHPTrainer(prob, action, critic, dist, TrainSettings(
            full_target=True, optimizer="lbfgs", engine=engine, newton_steps=1),
            with_gamma=True, seed=0)  # one Newton step: its derivative shows in the target
        tr.out_scale = torch.tensor([3.0, 1.0, 2.0, 0.5, 4.0][:n])
        zs, gam = tr.data()
        tr._use_data(zs, gam)
        out[engine] = (tr.critic_targets(zs, gam, critic), tr.action_targets(zs, gam))
    for ref, got in zip(out["reference"], out["fused"]):
        assert torch.allclose(got, ref, rtol=1e-4, atol=1e-5 * float(ref.abs().max()))
