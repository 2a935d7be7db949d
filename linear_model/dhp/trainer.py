r"""DHP training (paper section 3, Fig. 3): alternating critic and action cycles, full batch.

One adaptive-critic cycle
-------------------------
1. *Critic cycle* (action fixed). The eq. 3.9 target is

   .. math:: \lambda^*(t) = A^T \lambda(t+1) + \partial U/\partial X(t),
             \quad X(t+1) = A X(t) + B\,a(X(t)),

   with :math:`\lambda(t+1)` from the critic itself. The target is refreshed from the current
   critic ``critic_sweeps`` times per cycle and fitted ``critic_steps`` Adam steps after each
   refresh ("converged for the whole trajectory"): each refresh is one Riccati/Lyapunov sweep,
   so a cycle is a modified policy-evaluation step. The critic starts at zero output (the
   paper's :math:`\lambda_N = 0`), so no stabilising initial critic is needed.
2. *Action cycle* (critic fixed). The eq. 3.9 action target
   :math:`\delta_E^* = -\frac{1}{2a_3} B^T \lambda(t+1)` is implicit, because
   :math:`\lambda(t+1) = \lambda(AX + B\delta_E^*)`. Plain substitution diverges when
   :math:`|B^T P B| > a_3` (here about 38 a_3 at 1 s), so the scalar stationarity condition
   eq. 3.5, :math:`g(u) = 2 a_3 u + B^T \lambda(AX + Bu) = 0`, is solved by batched Newton steps
   (derivative by forward-mode autodiff of the critic along B). The action is then fitted to
   it for ``action_steps`` Adam steps.

The initial action is eq. 3.8, :math:`\delta_E = -2\cdot10^{-4} \sum_i z_i` on the error state
(the action network is first fitted to it). Cycles stop after ``cycles`` or earlier when both
target sets change by less than ``tol`` (relative RMS) between cycles.

Error metrics (measured against the Riccati solution, never used for training)
------------------------------------------------------------------------------
On an evaluation set ``Z`` from the training distribution (single trajectory: the current
trajectory; multiple: a held-out random set), in the scaled coordinates of
:mod:`.problems`::

    costate_error = ||lambda_net(Z) - 2 Ps Z||_F / ||2 Ps Z||_F
    gain_error    = ||u_net(Z) - u_opt(Z)||_2 / ||u_opt(Z)||_2,   u_opt = -K z
    gain_fit_error = ||(K_fit - K) S||_2 / ||K S||_2,  K_fit the least-squares linear fit of u_net
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass, field

import numpy as np
import torch
from torch.func import jvp

from . import fused
from .networks import MLP
from .problems import ScaledProblem, U_SCALE, fixed_point, gamma_feature


ENGINES = ("reference", "fused")


@dataclass
class TrainSettings:
    """Numbers of one DHP training run (see :mod:`.config` for their YAML keys)."""

    cycles: int = 12
    critic_sweeps: int = 1
    full_target: bool = False  # add the action-Jacobian term to the critic target (see train)
    critic_steps: int = 100
    action_steps: int = 300
    lr: float = 3e-3
    batch: int = 0  # 0: full batch
    newton_steps: int = 3
    tol: float = 1e-4
    init_steps: int = 300
    optimizer: str = "adam"  # or "lbfgs" (full batch)
    l2: float = 0.0  # penalty on the tanh branch's output weights
    target_steps: int = 1  # n-step critic target (full target only; see critic_targets)
    #: ``reference``: autograd on the whole batch; ``fused``: analytic gradients chunk by
    #: chunk (:mod:`.fused`; same algorithm, other float32 rounding, several times faster)
    engine: str = "reference"

    def __post_init__(self):
        if self.engine not in ENGINES:
            raise ValueError(f"engine {self.engine!r}: expected one of {ENGINES}")
        if self.engine == "fused" and (self.optimizer != "lbfgs" or self.target_steps > 1):
            raise ValueError("the fused engine fits by L-BFGS with the one-step target")


@dataclass
class Distribution:
    """Where the training states come from.

    ``kind = "trajectory"``: the ``horizon`` states of the closed loop from ``z0`` (physical
    units) under the current action, recomputed each cycle (paper 3.1). ``kind = "random"``:
    ``points`` states uniform in ``lo..hi`` (physical), gamma uniform in ``gamma_range``,
    redrawn each cycle from the seeded generator (paper 3.2). ``flare_r`` draws the flare's
    ``r = -V tan(gamma) * U(0, 1)`` instead of a fixed range.
    """

    kind: str
    gamma_deg: float = 2.75
    z0: np.ndarray | None = None
    horizon: int = 40
    lo: np.ndarray | None = None
    hi: np.ndarray | None = None
    gamma_range: tuple[float, float] = (2.0, 7.0)
    points: int = 1_000_000
    flare_r: bool = False
    r_index: int = 4  # where r sits in the flare state (5 in the speed flare)
    eval_points: int = 20000
    tube: int = 20
    tube_sigma: float = 0.3
    #: ``trajectory``: stop where a scaled state exceeds this (None: the whole horizon). An
    #: action that destabilises the model makes the trajectory, and the critic's targets on
    #: it, grow without bound over the horizon (the L-BFGS fits then overflow).
    bound: float | None = None


@dataclass
class TrainResult:
    action: MLP
    critic: MLP
    critic_out_scale: np.ndarray
    history: list = field(default_factory=list)
    seconds: float = 0.0

    @property
    def final(self) -> dict:
        return self.history[-1] if self.history else {}


class DHPTrainer:
    """Train one mode's action and critic networks by DHP (see module docstring).

    Parameters
    ----------
    prob : ScaledProblem
    action, critic : MLP
        Inputs ``zs`` (single trajectory) or ``[zs, gamma_feature]`` (``with_gamma``).
    dist : Distribution
    settings : TrainSettings
    seed : int
        Seeds the data generator (networks are seeded by their builder).
    """

    def __init__(self, prob: ScaledProblem, action: MLP, critic: MLP, dist: Distribution,
                 settings: TrainSettings, *, with_gamma: bool, seed: int):
        self.p, self.action, self.critic = prob, action, critic
        self.dist, self.s, self.with_gamma = dist, settings, with_gamma
        self.gen = torch.Generator().manual_seed(seed)
        self.tube_gen = torch.Generator().manual_seed(seed + 1)
        self.out_scale = torch.ones(prob.n)
        self.sc = torch.tensor(prob.scale, dtype=torch.float32)
        self._eq38 = False
        self._fused = settings.engine == "fused"
        self._workers = 1  # fused: Python threads over the chunks (see train)
        self._data_inp = None  # (zs, g, network input) of the current training set
        self._col_sets = {}  # fused: the training set's fused.Columns per network shape

    def _use_data(self, zs, g):
        """Build the network input of the training set once (every fit and target of a cycle
        evaluates the networks on it; the same tensor, so the same bits, as building it anew)."""
        self._data_inp = (zs, g, self._inp(zs, g) if not self._fused else
                          self._fm_inp(zs, g))

    # -- network evaluation in problem units ------------------------------------------
    def _inp(self, zs, g):
        if not self.with_gamma:
            return zs
        return torch.cat([zs, gamma_feature(g)[:, None]], 1)

    def _net_inp(self, zs, g):
        """``_inp``, taken from the training set's when ``zs, g`` are that set."""
        d = self._data_inp
        if d is not None and d[0] is zs and d[1] is g and not self._fused:
            return d[2]
        return self._inp(zs, g)

    def _cols(self, zs, g):
        """The network input feature-major, ``(n_in, N)`` (fused engine)."""
        d = self._data_inp
        if d is not None and d[0] is zs and d[1] is g:
            return d[2]
        return self._fm_inp(zs, g)

    def _fm_inp(self, zs, g):
        """:meth:`_inp` feature-major, ``(n_in, N)``, the same values written in place."""
        n = zs.shape[1]
        X = torch.empty(n + int(self.with_gamma), len(zs))
        X[:n] = zs.t()
        if self.with_gamma:
            X[n] = gamma_feature(g)
        return X

    def _columns(self, net, zs, g):
        """``net``'s input for :mod:`.fused`: the training set's :class:`.fused.Columns`, laid
        out once per data set and hidden widths (every closure of every fit reads them), or the
        columns of other states."""
        d = self._data_inp
        if d is None or d[0] is not zs or d[1] is not g:
            return self._cols(zs, g)
        key = (tuple(net.hidden), net.n_out)  # the fits write targets of n_out rows into it
        cols = self._col_sets.get(key)
        if cols is None or cols.N != len(zs):
            cols = self._col_sets[key] = fused.Columns(d[2], net.hidden, targets=net.n_out)
        elif cols.source is not d[2]:  # a new training set of the same size: the same memory
            cols.refill(d[2])
        return cols

    def lam(self, net, zs, g):
        if self._fused:
            return fused.forward(net, self._columns(net, zs, g),
                                 workers=self._workers).t() * self.out_scale
        return net(self._net_inp(zs, g)) * self.out_scale

    def act(self, zs, g):
        if self._eq38:
            return self.eq38(zs)
        if self._fused:
            return fused.forward(self.action, self._columns(self.action, zs, g),
                                 workers=self._workers).t()
        return self.action(self._net_inp(zs, g))

    def eq38(self, zs):
        """Eq. 3.8, ``dE = -2e-4 sum_i z_i`` (physical units), as a scaled action."""
        return (-2e-4 * (zs * self.sc).sum(1, keepdim=True)) / U_SCALE

    # -- data ------------------------------------------------------------------------
    def _trajectory(self) -> tuple[torch.Tensor, torch.Tensor]:
        d = self.dist
        z = torch.tensor(d.z0 / self.p.scale, dtype=torch.float32)[None]
        g = torch.full((1,), d.gamma_deg)
        out = []
        with torch.no_grad():
            for _ in range(d.horizon):  # a few dozen steps; the batch dimension is 1
                if d.bound is not None and out and float(z.abs().max()) > d.bound:
                    break
                out.append(z)
                z = self.p.step(z, self.act(z, g), g)
        zs = torch.cat(out)
        if d.tube:  # states around the trajectory: the critic must be right off it too (Newton)
            noise = d.tube_sigma * torch.randn(d.tube * len(zs), zs.shape[1], generator=self.tube_gen)
            zs = torch.cat([zs, zs.repeat(d.tube, 1) + noise])
        return zs, torch.full((len(zs),), d.gamma_deg)

    def _random(self, n: int) -> tuple[torch.Tensor, torch.Tensor]:
        d = self.dist
        lo = torch.tensor(d.lo / self.p.scale, dtype=torch.float32)
        hi = torch.tensor(d.hi / self.p.scale, dtype=torch.float32)
        zs = lo + (hi - lo) * torch.rand(n, len(lo), generator=self.gen)
        g = d.gamma_range[0] + (d.gamma_range[1] - d.gamma_range[0]) * torch.rand(
            n, generator=self.gen)
        if d.flare_r:
            sink = self.p.model.v_fps * torch.tan(g * math.pi / 180.0)
            ri = d.r_index
            zs[:, ri] = -sink * torch.rand(n, generator=self.gen) / self.p.scale[ri]
        return zs, g

    def data(self):
        return self._trajectory() if self.dist.kind == "trajectory" else self._random(
            self.dist.points)

    # -- targets ---------------------------------------------------------------------
    def critic_targets(self, zs, g, critic_frozen):
        """Eq. 3.9 ``lambda* = A^T lambda(t+1) + dU/dz``; with ``full_target`` also
        ``(du/dz)^T (dU/du + B^T lambda(t+1))``, the total derivative for the *current* action.

        Eq. 3.9 drops that term, which is exact only for an action greedy with respect to the
        critic. Refitting the critic several times per cycle (``critic_sweeps``) evaluates a
        fixed, not yet greedy action; without the term those sweeps converge to a biased
        costate and the next action update diverges (measured on 10^6 points).
        """
        if self.s.target_steps > 1:
            return self._n_step_targets(zs, g, critic_frozen)
        if self._fused and self.s.full_target and not self._eq38:
            return self._fused_critic_targets(zs, g, critic_frozen)
        if not self.s.full_target:
            with torch.no_grad():
                z1 = self.p.step(zs, self.act(zs, g), g)
                return (self.p.transpose_step(self.lam(critic_frozen, z1, g), g)
                        + self.p.dU_dz(zs, g))
        with torch.enable_grad():
            zg = zs.detach().clone().requires_grad_(True)
            us = self.act(zg, g)
        with torch.no_grad():
            z1 = self.p.step(zs, us.detach(), g)
            lam1 = self.lam(critic_frozen, z1, g)
            resid = 2.0 * self.p.Rs * us[:, 0].detach() + (lam1 * self.p.b_col(g)).sum(1)
        with torch.enable_grad():
            (du_term,) = torch.autograd.grad((us[:, 0] * resid).sum(), zg)
        with torch.no_grad():
            return self.p.transpose_step(lam1, g) + self.p.dU_dz(zs, g) + du_term

    @torch.no_grad()
    def _fused_critic_targets(self, zs, g, critic_frozen):
        """The full target of :meth:`critic_targets` by :mod:`.fused`: chunk by chunk, the
        action, the successor states, the frozen critic there, the residual and its product
        with the action's input Jacobian, and the target, one chunk's columns in cache at a
        time. Returned as the ``(N, n)`` view of an ``(n, N)`` tensor."""
        n, p = self.p.n, self.p
        XA = self._columns(self.action, zs, g)
        wa, wc = fused.Weights(self.action), fused.Weights(critic_frozen)
        la, lc = XA.layout, fused.Layout(critic_frozen.n_in, critic_frozen.hidden)
        T = torch.empty(n, len(zs))
        scale = self.out_scale[:, None]

        def share(idx, _):
            buf = fused.scratch(lc, XA.spans[0][1] - XA.spans[0][0])
            for k in idx:
                (s, e), BA = XA.spans[k], XA.blocks[k]
                gk, z = g[s:e], BA[la.x][:n]
                fused.hidden(wa, la, BA)
                u = fused.outputs(wa, la, BA)
                BC = fused.block(buf, lc, e - s)
                BC[lc.x][n:] = BA[la.x][n:]  # the angle
                self._fm_step(z, u, gk, out=BC[lc.x][:n])
                fused.hidden(wc, lc, BC)
                lam1 = fused.outputs(wc, lc, BC).mul_(scale)
                resid = self._fm_bdot(lam1, gk).add_(u, alpha=2.0 * p.Rs)
                xbar = fused.vjp(wa, la, BA, resid)
                out = self._fm_transpose_step(lam1, gk, out=T[:, s:e])
                out.add_(self._fm_dU_dz(z, gk)).add_(xbar[:n])
        fused.run(share, len(XA.spans), self._workers)
        return T.t()

    def _n_step_targets(self, zs, g, critic_frozen):
        """``d/dz [sum_{k<n} U(z_k, a(z_k)) + lambda(z_n) . z_n]`` along the model's rollout
        under the current action (``lambda`` from the frozen critic, held constant).

        For ``n = 1`` this is the full target. At short sample times one sweep of the
        one-step target is one sample of value iteration (contraction ``rho(A_cl)^2`` per
        sweep, about 0.97 at 0.05 s); ``n`` steps make a sweep cover ``n`` samples.
        """
        with torch.enable_grad():
            z0 = zs.detach().clone().requires_grad_(True)
            z, total = z0, 0.0
            for _ in range(self.s.target_steps):  # n model steps of the whole batch
                u = self.act(z, g)
                total = total + self.p.utility(z, u).sum()
                z = self.p.step(z, u, g)
            with torch.no_grad():
                lam_n = self.lam(critic_frozen, z, g)
            total = total + (lam_n * z).sum()
            (grad,) = torch.autograd.grad(total, z0)
        return grad.detach()

    def action_targets(self, zs, g):
        """Solve ``2 Rs u + Bs^T lambda(As zs + Bs u) = 0`` by Newton (scaled units)."""
        B = self.p.b_col(g)  # (N, n): per sample, the family's B depends on gamma
        with torch.no_grad():
            u = self.act(zs, g)[:, 0]
        if self._fused:
            return self._fused_newton(zs, g, B, u)
        for _ in range(self.s.newton_steps):
            z1 = self.p.step(zs, u[:, None], g)
            f = lambda z: (self.lam(self.critic, z, g) * B).sum(1)  # noqa: E731
            val, dval = jvp(f, (z1,), (B,))
            with torch.no_grad():
                gval = 2.0 * self.p.Rs * u + val
                dg = (2.0 * self.p.Rs + dval).clamp_min(2.0 * self.p.Rs)  # J convex in u
                u = (u - gval / dg).detach()
        return u[:, None]

    @torch.no_grad()
    def _fused_newton(self, zs, g, B, u):
        """:meth:`action_targets`' Newton steps by :mod:`.fused`, chunk by chunk (all steps of
        one chunk's columns in cache), the critic's derivative along ``B`` by
        :func:`.fused.tangent`."""
        n, p, X = self.p.n, self.p, self._cols(zs, g)
        wc, lc = fused.Weights(self.critic), fused.Layout(self.critic.n_in, self.critic.hidden)
        spans = fused.chunk_spans(len(zs))
        b = self._fm_b(g)
        dX = torch.zeros(self.critic.n_in, b.shape[1])  # one column: the same B everywhere
        dX[:n] = b
        U = u[None].clone()
        scale = self.out_scale[:, None]

        def share(idx, _):
            buf = fused.scratch(lc, spans[0][1] - spans[0][0])
            for k in idx:
                s, e = spans[k]
                gk, z, uk = g[s:e], X[:n, s:e], U[:, s:e]
                BC = fused.block(buf, lc, e - s)
                BC[lc.x][n:] = X[n:, s:e]  # the angle
                dx = dX if dX.shape[1] == 1 else dX[:, s:e]
                for _ in range(self.s.newton_steps):
                    self._fm_step(z, uk, gk, out=BC[lc.x][:n])
                    fused.hidden(wc, lc, BC)
                    val = self._fm_bdot(fused.outputs(wc, lc, BC).mul_(scale), gk)
                    dval = self._fm_bdot(fused.tangent(wc, lc, BC, dx).mul_(scale), gk)
                    gval = val.add_(uk, alpha=2.0 * p.Rs)
                    dg = dval.add_(2.0 * p.Rs).clamp_min_(2.0 * p.Rs)  # J convex in u
                    uk.sub_(gval.div_(dg))
        fused.run(share, len(spans), self._workers)
        return U.t()

    # -- the fused engine's problem arithmetic on columns ((n, c), one state per column) ---
    def _fm_step(self, Z, U, g, out):
        """:meth:`.ScaledProblem.step` of the columns ``Z`` under actions ``U`` ``(1, c)``,
        into ``out``."""
        p = self.p
        if not isinstance(p, ScaledProblem):
            return out.copy_(p.step(Z.t(), U.t(), g).t())
        torch.mm(p.As, Z, out=out).addcmul_(p.Bs, U)
        if p.per_sample_r:
            a34, a44 = p._r_column(g)
            out[3].addcmul_(a34, Z[4])
            out[4].addcmul_(a44, Z[4])
        return out

    def _fm_transpose_step(self, lam1, g, out):
        """:meth:`.ScaledProblem.transpose_step` of columns, into ``out``."""
        p = self.p
        if not isinstance(p, ScaledProblem):
            return out.copy_(p.transpose_step(lam1.t(), g).t())
        torch.mm(p.As.t(), lam1, out=out)
        if p.per_sample_r:
            a34, a44 = p._r_column(g)
            out[4].addcmul_(a34, lam1[3]).addcmul_(a44, lam1[4])
        return out

    def _fm_dU_dz(self, Z, g):
        p = self.p
        if not isinstance(p, ScaledProblem):
            return p.dU_dz(Z.t(), g).t()
        return torch.mm(p.Qs.t(), Z).mul_(2.0)

    def _fm_b(self, g):
        """``B`` per column: ``(n, 1)`` when it does not depend on the sample, else ``(n, c)``."""
        if isinstance(self.p, ScaledProblem):
            return self.p.Bs[:, :1]
        return self.p.b_col(g).t()

    def _fm_bdot(self, lam, g):
        """``B . lam`` per column, ``(1, c)``."""
        b = self._fm_b(g)
        return torch.mm(b.t(), lam) if b.shape[1] == 1 else (lam * b).sum(0, keepdim=True)

    # -- fitting ---------------------------------------------------------------------
    def _fit(self, net, x_fn, zs, g, target, steps, weight):
        if self._fused:
            return self._fused_fit(net, x_fn, zs, g, target, steps, weight)
        inp = self._net_inp(zs, g)  # built once: every closure call evaluates net on it
        if self.s.optimizer == "lbfgs":  # full batch, for the small single-trajectory sets
            opt = torch.optim.LBFGS(net.parameters(), lr=1.0, max_iter=steps, history_size=50,
                                    line_search_fn="strong_wolfe", tolerance_grad=1e-12,
                                    tolerance_change=1e-16)

            def closure():
                opt.zero_grad(set_to_none=True)
                loss = (((x_fn(net, inp) - target) * weight) ** 2).mean()
                loss = loss + self.s.l2 * net.nonlinear_norm2()
                loss.backward()
                return loss

            opt.step(closure)
            with torch.no_grad():
                    return float((((x_fn(net, inp) - target) * weight) ** 2).mean())
        opt = torch.optim.Adam(net.parameters(), lr=self.s.lr)
        n, b = len(zs), self.s.batch
        for _ in range(steps):
            if b and b < n:
                idx = torch.randint(0, n, (b,), generator=self.gen)
                xb, tb = inp[idx], target[idx]
            else:
                xb, tb = inp, target
            opt.zero_grad(set_to_none=True)
            loss = (((x_fn(net, xb) - tb) * weight) ** 2).mean()
            loss.backward()
            opt.step()
        return float(loss.detach())

    def _fused_fit(self, net, x_fn, zs, g, target, steps, weight):
        """:meth:`_fit` (L-BFGS, the same settings) on :class:`.fused.LeastSquares`."""
        scale = self.out_scale if x_fn == self._lam_net else torch.ones(target.shape[1])
        v = (scale * torch.as_tensor(weight, dtype=torch.float32)).expand(target.shape[1])
        ls = fused.LeastSquares(net, self._columns(net, zs, g),
                                (target / scale).t().contiguous(), v, self.s.l2,
                                workers=self._workers)
        opt = torch.optim.LBFGS(net.parameters(), lr=1.0, max_iter=steps, history_size=50,
                                line_search_fn="strong_wolfe", tolerance_grad=1e-12,
                                tolerance_change=1e-16)
        opt.step(ls.closure)
        return ls.final_loss()

    def _lam_net(self, net, inp):
        return net(inp) * self.out_scale

    def _act_net(self, net, inp):
        return net(inp)

    @torch.no_grad()
    def contracting(self, zs, g, steps: int = 40, factor: float = 0.1) -> bool:
        """Do model rollouts under the current action shrink by ``factor`` in ``steps``?"""
        if len(zs) > 4096:
            zs, g = zs[:4096], g[:4096]
        n0 = zs.norm(dim=1)
        z = zs
        for _ in range(steps):  # batched over all states; steps is the only loop
            z = self.p.step(z, self.act(z, g), g)
        return bool(torch.isfinite(z).all() and (z.norm(dim=1) <= factor * n0 + 1e-6).all())

    # -- metrics ---------------------------------------------------------------------
    @torch.no_grad()
    def errors(self, zs, g) -> dict:
        lam_opt, u_opt = fixed_point(self.p, zs.double().numpy(), g.double().numpy())
        # the modules themselves (what is flown), whichever engine trained them
        inp = self._inp(zs, g)
        lam_net = (self.critic(inp) * self.out_scale).double().numpy()
        u_net = self.action(inp).double().numpy()
        ce = np.linalg.norm(lam_net - lam_opt) / np.linalg.norm(lam_opt)
        ge = np.linalg.norm(u_net - u_opt) / np.linalg.norm(u_opt)
        Z = zs.double().numpy()
        Kfit = -np.linalg.lstsq(Z, u_net, rcond=None)[0].T  # scaled units
        Kopt = -np.linalg.lstsq(Z, u_opt, rcond=None)[0].T
        gfe = np.linalg.norm(Kfit - Kopt) / np.linalg.norm(Kopt)
        return {"costate_error": float(ce), "gain_error": float(ge),
                "gain_fit_error": float(gfe)}

    def eval_set(self):
        if self.dist.kind == "trajectory":
            state = self.tube_gen.get_state()
            self.tube_gen.manual_seed(10_007)  # a fixed tube around the current trajectory
            out = self._trajectory()
            self.tube_gen.set_state(state)
            return out
        rng_state = self.gen.get_state()
        self.gen.manual_seed(10_007)  # fixed held-out set, independent of the training draws
        zs, g = self._random(self.dist.eval_points)
        nodes = getattr(self.p, "eval_gammas", None)
        if nodes is not None:  # a model family: evaluate at its members, where P is known
            nodes = torch.tensor(nodes, dtype=torch.float32)
            g = nodes[(g[:, None] - nodes[None]).abs().argmin(1)]
        elif self.p.mode == "flare":  # P depends on gamma: evaluate on an 11-point gamma grid
            lo, hi = self.dist.gamma_range
            g = torch.tensor(np.round(lo + (hi - lo) * np.round(
                (g.numpy() - lo) / (hi - lo) * 10) / 10, 6), dtype=torch.float32)
        self.gen.set_state(rng_state)
        return zs, g

    # -- the loop --------------------------------------------------------------------
    def train(self, *, log=None) -> TrainResult:
        if not self._fused:
            return self._train(log)
        # The fused engine's operations are a chunk's size, too small to split across
        # threads: it runs the chunks on torch's thread count of Python threads instead
        # (torch releases the GIL inside each operation), each operation on one thread.
        self._workers = torch.get_num_threads()
        torch.set_num_threads(1)
        try:
            return self._train(log)
        finally:
            torch.set_num_threads(self._workers)

    def _train(self, log) -> TrainResult:
        t0 = time.perf_counter()
        s = self.s
        self._eq38 = True  # the first trajectory is flown with eq. 3.8 itself
        zs, g = self.data()
        self._eq38 = False
        self._use_data(zs, g)
        self._fit(self.action, self._act_net, zs, g, self.eq38(zs), s.init_steps, 1.0)
        # output scale of the critic: RMS of the first targets dU/dz (critic starts at zero)
        with torch.no_grad():
            t_first = self.critic_targets(zs, g, self.critic)
            rms = t_first.pow(2).mean(0).sqrt()
            # components with no direct utility (q) get a floor so the loss weight stays finite
            self.out_scale = rms.clamp_min(1e-2 * float(rms.max()))
        result = TrainResult(self.action, self.critic, self.out_scale.numpy())
        prev_c = prev_a = None
        for cycle in range(1, s.cycles + 1):
            if cycle > 1:
                zs, g = self.data()
                self._use_data(zs, g)
            w = 1.0 / self.out_scale
            # One sweep (value iteration) until the action is seen to stabilise the model;
            # then critic_sweeps sweeps (modified policy iteration). Evaluating a destabilising
            # greedy policy over several sweeps blows the targets up, so it is never done.
            zc, gc = self._last_eval if cycle > 1 else (zs, g)
            sweeps = s.critic_sweeps if self.contracting(zc, gc) else 1
            for _ in range(sweeps):
                frozen = copy.deepcopy(self.critic)
                tc = self.critic_targets(zs, g, frozen)
                lc = self._fit(self.critic, self._lam_net, zs, g, tc, s.critic_steps, w)
            ta = self.action_targets(zs, g)
            la = self._fit(self.action, self._act_net, zs, g, ta, s.action_steps, 1.0)
            ze, ge = self.eval_set()
            self._last_eval = (ze, ge)
            with torch.no_grad():
                lc_e, ua_e = self.lam(self.critic, ze, ge), self.act(ze, ge)
            dc = _rel_change(lc_e, prev_c)
            da = _rel_change(ua_e, prev_a)
            prev_c, prev_a = lc_e, ua_e
            row = {"cycle": cycle, "sweeps": sweeps, "critic_loss": lc, "action_loss": la,
                   "critic_target_change": dc, "action_target_change": da,
                   **self.errors(ze, ge),
                   "elapsed_s": time.perf_counter() - t0}
            result.history.append(row)
            if log:
                log(row)
            if dc < s.tol and da < s.tol:
                break
        result.seconds = time.perf_counter() - t0
        return result


def _rel_change(new, old) -> float:
    if old is None or old.shape != new.shape:
        return float("inf")
    return float((new - old).norm() / new.norm().clamp_min(1e-12))


def rank_bound(prob: ScaledProblem, zs: np.ndarray, gamma_deg: np.ndarray, rank: int = 2
               ) -> float:
    """Lowest relative costate error any critic with a ``rank``-unit last hidden layer can reach.

    Its output ``W h + b`` lies in a ``rank``-dimensional affine subspace whatever the tanh
    layers do, so (Eckart-Young) the error is at least the relative norm of the singular values
    of the centred target matrix ``2 Ps Z`` beyond the first ``rank``.
    """
    lam, _ = fixed_point(prob, zs, gamma_deg)
    Y = lam - lam.mean(0)
    sv = np.linalg.svd(Y, compute_uv=False)
    return float(math.sqrt((sv[rank:] ** 2).sum()) / np.linalg.norm(lam))
