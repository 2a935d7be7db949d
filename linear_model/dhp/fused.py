r"""The ``fused`` training engine's network arithmetic: analytic gradients of the tanh MLPs,
evaluated chunk by chunk on feature-major data (``training.engine: fused``).

The reference engine evaluates the networks on the whole batch, sample-major (``(N, n_in)``),
and differentiates them by autograd. At ``N = 10^6`` every operation then streams tens of
megabytes through memory, and the products of the ``(N, 5) x (5, 2)`` shapes of these tiny
networks run far below the machine's arithmetic speed. Here the samples are columns
(``X`` of shape ``(n_in, N)``, so a layer is ``W X`` with ``W`` of the module's own shape) and
are taken ``chunk`` columns at a time, so a chunk's activations stay in cache while its
forward pass, its backward pass and its share of every gradient sum are formed. The
mathematics is :meth:`.networks.MLP.forward` and its derivatives,

.. math:: h_0 = x,\quad h_k = \tanh(W_k h_{k-1} + b_k),\quad
          y = W_o h_L + b_o + W_s x,

.. math:: \delta_L = W_o^T \bar y,\quad
          \bar a_k = \delta_k \odot (1 - h_k^2),\quad \delta_{k-1} = W_k^T \bar a_k,

with ``dL/dW_k = sum_i abar_k h_{k-1}^T``; only the order of the float32 operations differs
from the module's, so the trained weights are not bit-identical to the reference engine's
(``tests/test_dhp_fused.py`` checks the values against autograd on the module). The networks
flown are the :class:`.networks.MLP` modules themselves; nothing here is used in flight.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

import torch

from .networks import MLP

#: Columns per chunk: a 5-input, 2-unit network's chunk (inputs, activations, gradients) is a
#: few hundred kilobytes, inside the core's cache (measured by benchmarks/bench_dhp.py
#: --profile; 16k..64k differ by a few per cent).
CHUNK = 32768


@lru_cache(maxsize=None)
def _pool(workers: int) -> ThreadPoolExecutor:
    return ThreadPoolExecutor(workers, thread_name_prefix="dhp-fused")


def _weights(net: MLP):
    layers = [(lin.weight.detach(), lin.bias.detach()[:, None]) for lin in net.layers]
    out = (net.out.weight.detach(), net.out.bias.detach()[:, None])
    skip = net.skip.weight.detach() if net.skip is not None else None
    return layers, out, skip


def _tanh_(a: torch.Tensor) -> torch.Tensor:
    """``tanh`` of ``a`` in place, as ``2 sigmoid(2 a) - 1``: torch's float32 ``tanh`` kernel
    takes about five times as long as its ``sigmoid`` here (benchmarks/bench_dhp.py --profile).
    The absolute error stays within a few float32 steps of 1 (about 1e-7)."""
    return a.mul_(2.0).sigmoid_().mul_(2.0).sub_(1.0)


def _hidden(layers, x):
    hs = [x]
    for w, b in layers:
        hs.append(_tanh_(torch.addmm(b, w, hs[-1])))
    return hs


def forward(net: MLP, X: torch.Tensor, *, chunk: int = CHUNK) -> torch.Tensor:
    """The network's outputs ``(n_out, N)`` at the columns of ``X`` ``(n_in, N)``."""
    layers, (wo, bo), ws = _weights(net)
    out = torch.empty(wo.shape[0], X.shape[1])
    for s in range(0, X.shape[1], chunk):
        x = X[:, s:s + chunk]
        y = torch.addmm(bo, wo, _hidden(layers, x)[-1], out=out[:, s:s + chunk])
        if ws is not None:
            y.addmm_(ws, x)
    return out


def forward_tangent(net: MLP, X: torch.Tensor, dX: torch.Tensor, *, chunk: int = CHUNK
                    ) -> tuple[torch.Tensor, torch.Tensor]:
    """Outputs ``y`` and their directional derivatives ``(dy/dx) dX`` (forward mode), both
    ``(n_out, N)``."""
    layers, (wo, bo), ws = _weights(net)
    n_out, N = wo.shape[0], X.shape[1]
    Y, dY = torch.empty(n_out, N), torch.empty(n_out, N)
    for s in range(0, N, chunk):
        x, dx = X[:, s:s + chunk], dX[:, s:s + chunk]
        h, dh = x, dx
        for w, b in layers:
            h = _tanh_(torch.addmm(b, w, h))
            dh = (w @ dh).mul_(1.0 - h * h)
        y = torch.addmm(bo, wo, h, out=Y[:, s:s + chunk])
        dy = torch.mm(wo, dh, out=dY[:, s:s + chunk])
        if ws is not None:
            y.addmm_(ws, x)
            dy.addmm_(ws, dx)
    return Y, dY


def input_vjp(net: MLP, X: torch.Tensor, ybar: torch.Tensor, *, chunk: int = CHUNK
              ) -> tuple[torch.Tensor, torch.Tensor]:
    """Outputs ``y`` ``(n_out, N)`` and ``(dy/dx)^T ybar`` per column, ``(n_in, N)``."""
    layers, (wo, bo), ws = _weights(net)
    N = X.shape[1]
    Y, Xbar = torch.empty(wo.shape[0], N), torch.empty(X.shape[0], N)
    for s in range(0, N, chunk):
        x, yb = X[:, s:s + chunk], ybar[:, s:s + chunk]
        hs = _hidden(layers, x)
        y = torch.addmm(bo, wo, hs[-1], out=Y[:, s:s + chunk])
        d = wo.t() @ yb
        for k in range(len(layers), 0, -1):
            h = hs[k]
            d.mul_(1.0 - h * h)
            d = layers[k - 1][0].t() @ d
        xb = Xbar[:, s:s + chunk]
        xb.copy_(d)
        if ws is not None:
            y.addmm_(ws, x)
            xb.addmm_(ws.t(), yb)
    return Y, Xbar


class LeastSquares:
    """``L = mean over the N x n_out entries of ((net(X) - T) * v)^2 + l2 ||W_o||^2`` and its
    gradient with respect to ``net.parameters()``, for the fits (``T`` ``(n_out, N)``, ``v``
    per output).

    :meth:`closure` writes the gradient into each parameter's ``.grad`` and returns ``L``, the
    form :class:`torch.optim.LBFGS` calls.
    """

    def __init__(self, net: MLP, X: torch.Tensor, T: torch.Tensor, v: torch.Tensor,
                 l2: float, *, chunk: int = CHUNK, workers: int = 1):
        self.net, self.X, self.T, self.l2, self.chunk = net, X, T, float(l2), chunk
        self.workers = workers
        self.v = v.reshape(-1, 1).to(X.dtype)
        self.params = list(net.parameters())
        self.data_loss = float("nan")

    def _chunks(self, starts, grad):
        """The loss sum and gradient sums over the chunks starting at ``starts``."""
        layers, (wo, bo), ws = self._w
        L = len(layers)
        # per-chunk products accumulate in place (float32, as the reference engine sums)
        grads = [torch.zeros_like(p) for p in self.params]
        g_layers = [(grads[2 * k], grads[2 * k + 1]) for k in range(L)]
        g_wo, g_bo = grads[2 * L], grads[2 * L + 1]
        g_ws = grads[2 * L + 2] if ws is not None else None
        total = 0.0
        for s in starts:
            x, t = self.X[:, s:s + self.chunk], self.T[:, s:s + self.chunk]
            hs = _hidden(layers, x)
            r = torch.addmm(bo, wo, hs[-1])
            if ws is not None:
                r.addmm_(ws, x)
            r.sub_(t).mul_(self.v)
            flat = r.view(-1)
            total += float(flat.dot(flat))
            if not grad:
                continue
            r.mul_(self.v)  # dL/dy up to the factor 2 / (N n_out)
            g_bo.add_(r.sum(1))
            g_wo.addmm_(r, hs[-1].t())
            if ws is not None:
                g_ws.addmm_(r, x.t())
            d = wo.t() @ r
            for k in range(L, 0, -1):
                h = hs[k]
                d.mul_(1.0 - h * h)
                gw, gb = g_layers[k - 1]
                gw.addmm_(d, hs[k - 1].t())
                gb.add_(d.sum(1))
                if k > 1:
                    d = layers[k - 1][0].t() @ d
        return total, grads

    def evaluate(self, *, grad: bool = True) -> float:
        """The data term of ``L`` (also kept in ``data_loss``); with ``grad``, set ``.grad``."""
        self._w = _weights(self.net)
        n_out, N = self._w[1][0].shape[0], self.X.shape[1]
        starts = range(0, N, self.chunk)
        if self.workers > 1 and len(starts) > 1:
            parts = list(_pool(self.workers).map(
                lambda k: self._chunks(starts[k::self.workers], grad), range(self.workers)))
        else:
            parts = [self._chunks(starts, grad)]
        total, grads = parts[0]
        for t, gs in parts[1:]:
            total += t
            for a, b in zip(grads, gs):
                a.add_(b)
        scale = 1.0 / (N * n_out)
        self.data_loss = total * scale
        if grad:
            wo = self._w[1][0]
            grads[2 * len(self._w[0])].add_(wo, alpha=self.l2 / scale)  # d(l2 |W_o|^2)
            for p, g in zip(self.params, grads):
                p.grad = g.mul_(2.0 * scale)
        return self.data_loss

    def closure(self) -> torch.Tensor:
        loss = self.evaluate() + self.l2 * float(self.net.nonlinear_norm2().detach())
        return torch.tensor(loss, dtype=self.X.dtype)
