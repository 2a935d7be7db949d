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

with ``dL/dW_k = sum_i abar_k h_{k-1}^T``.

Each hidden layer is carried as ``s_k = sigmoid(2 a_k)``, so ``h_k = 2 s_k - 1`` and
``1 - h_k^2 = 4 s_k (1 - s_k)``: torch's float32 ``tanh`` kernel takes about three times as
long as its ``sigmoid`` (benchmarks/bench_dhp.py --profile), and the affine map from ``s`` to
``h`` folds into the next layer's weights (``W h + b = 2 W s + (b - W 1)``), so a layer is one
product and one ``sigmoid``. A chunk's inputs are one block ``[s_1; 1; ...; s_L; 1; x; t]``
(:class:`Columns`, ``t`` a fit's targets): every product, bias included, is one matrix times a
run of its rows, and every gradient sum one product with such a run. The blocks are laid out
once per training set and reused by every closure, target and Newton step on it. Only the
order and grouping of the float32 operations differ from the module's, so the trained weights
are not bit-identical to the reference engine's (``tests/test_dhp_fused.py`` checks the values
against autograd on the module). The networks flown are the :class:`.networks.MLP` modules
themselves; nothing here is used in flight.
"""

from __future__ import annotations

import itertools
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

import torch

from .networks import MLP

#: Columns per chunk: long enough that an operation's cost per call (a few us) is small beside
#: its cost per column, short enough that a chunk's block stays in the shared cache. A critic
#: closure at 10^6 samples on one thread took 30, 26, 23 and 23 ms at 8192, 16384, 32768 and
#: 65536 columns.
CHUNK = 32768


@lru_cache(maxsize=None)
def _pool(workers: int) -> ThreadPoolExecutor:
    return ThreadPoolExecutor(workers, thread_name_prefix="dhp-fused")


def chunk_spans(N: int, chunk: int = CHUNK) -> list[tuple[int, int]]:
    """The column ranges ``(start, stop)`` of the chunks of ``N`` columns."""
    return [(s, min(s + chunk, N)) for s in range(0, N, chunk)]


def run(fn, n_items: int, workers: int) -> list:
    """``fn(indices, worker)`` on ``workers`` threads that take the items of
    ``range(n_items)`` one at a time as they come free (torch releases the GIL inside each
    operation, so they run on the cores side by side). Taken as they come, not dealt out in
    advance: on a shared machine one core is often slower, and its thread then takes fewer
    items. Which thread takes an item varies from run to run, so ``fn`` keeps each item's
    results apart for the caller to combine in item order."""
    if workers <= 1 or n_items <= 1:
        return [fn(range(n_items), 0)]
    items = itertools.count()  # next() of a count is one C call: atomic under the GIL

    def taken():
        while (k := next(items)) < n_items:
            yield k
    return list(_pool(workers).map(lambda w: fn(taken(), w), range(workers)))


class Layout:
    """Row ranges of the block ``[s_1; 1; ...; s_L; 1; x; t]`` of a network with inputs
    ``n_in``, hidden widths ``hidden`` and ``targets`` rows of fit targets ``t`` (a lone ``1``
    row before ``x`` without hidden layers)."""

    def __init__(self, n_in: int, hidden, targets: int = 0):
        hidden = list(hidden)
        self.s, self.one, r = [], [], 0
        for w in hidden:
            self.s.append(slice(r, r + w))
            self.one.append(r + w)
            r += w + 1
        if not hidden:
            self.one.append(0)
            r = 1
        self.x = slice(r, r + n_in)
        self.t = slice(r + n_in, r + n_in + targets)
        self.rows = self.t.stop
        #: the input run of each hidden layer: [1; x], then [s_{k-1}; 1]
        self.inp = ([slice(r - 1, self.x.stop)] + [slice(s.start, s.stop + 1)
                                                    for s in self.s[:-1]] if hidden else [])
        #: the output layer's input run, with x whether or not the network has the skip (its
        #: weights are zero there without it: a product's cost hardly depends on its depth)
        self.out = slice(self.s[-1].start if hidden else 0, self.x.stop)


class Columns:
    """``X`` ``(n_in, N)`` chunk by chunk in the block layout of one network shape
    (:class:`Layout`): the ``1`` and ``x`` rows are written once, the ``s`` rows are scratch
    that each evaluation overwrites, the ``targets`` rows are the current fit's
    (:class:`LeastSquares`). One instance serves every fit and target on the same data with
    networks of those hidden widths, one evaluation at a time."""

    def __init__(self, X: torch.Tensor, hidden, *, targets: int = 0, chunk: int = CHUNK):
        self.layout = Layout(X.shape[0], hidden, targets)
        self.N, self.targets = X.shape[1], targets
        self.spans = chunk_spans(self.N, chunk)
        self.blocks = []
        lay = self.layout
        for s, e in self.spans:
            b = torch.empty(lay.rows, e - s, dtype=X.dtype)
            b[lay.one] = 1.0
            self.blocks.append(b)
        self.refill(X)

    def refill(self, X: torch.Tensor) -> None:
        """Take the ``x`` rows from ``X`` of the same shape (the blocks are reused, not made
        anew: fresh memory costs a page fault per 4 kB on its first write); ``source`` is
        ``X``."""
        for b, (s, e) in zip(self.blocks, self.spans):
            b[self.layout.x] = X[:, s:e]
        self.source = X


class Weights:
    """A network's weights in the ``s`` form of the module docstring, made once per evaluation.

    ``fwd[k]`` maps the input run of hidden layer ``k`` to ``2 a_k``, ``out`` the output run
    (:attr:`Layout.out`) to ``y``; ``W4[k]`` is ``4 W_k``, so that ``s (1 - s)``, a quarter of
    ``1 - h^2``, needs no extra pass (the factors 2 and 4 are exact in floating point).
    """

    def __init__(self, net: MLP):
        W = [lin.weight.detach() for lin in net.layers]
        b = [lin.bias.detach() for lin in net.layers]
        wo, bo = net.out.weight.detach(), net.out.bias.detach()
        ws = net.skip.weight.detach() if net.skip is not None else None
        self.W, self.skip, self.L = W, ws, len(W)
        self.W4 = [4.0 * w for w in W]
        self.Wo = wo
        if W:
            self.fwd = [torch.cat([2.0 * b[0][:, None], 2.0 * W[0]], 1)]
            self.fwd += [torch.cat([w4, (2.0 * (bb - w.sum(1)))[:, None]], 1)
                         for w, w4, bb in zip(W[1:], self.W4[1:], b[1:])]
            self.out = torch.cat([2.0 * wo, (bo - wo.sum(1))[:, None],
                                  ws if ws is not None else wo.new_zeros(wo.shape[0], net.n_in)],
                                 1)
        else:
            self.fwd = []
            self.out = torch.cat([bo[:, None], wo + ws if ws is not None else wo], 1)


def _view(buf: torch.Tensor, rows: int, c: int) -> torch.Tensor:
    return buf[:rows * c].view(rows, c)


def _q(s: torch.Tensor) -> torch.Tensor:
    """``s (1 - s)``, a quarter of ``1 - h^2``."""
    return torch.addcmul(s, s, s, value=-1.0)


def hidden(w: Weights, lay: Layout, B: torch.Tensor) -> None:
    """The ``s`` rows of block ``B`` from its ``x`` rows."""
    for A, s, inp in zip(w.fwd, lay.s, lay.inp):
        h = B[s]
        torch.mm(A, B[inp], out=h)
        h.sigmoid_()


def outputs(w: Weights, lay: Layout, B: torch.Tensor, out=None) -> torch.Tensor:
    """The network's outputs ``(n_out, c)`` at block ``B`` (after :func:`hidden`)."""
    return torch.mm(w.out, B[lay.out], out=out)


def tangent(w: Weights, lay: Layout, B: torch.Tensor, dx: torch.Tensor, out=None
            ) -> torch.Tensor:
    """``(dy/dx) dx`` per column of block ``B`` (after :func:`hidden`); ``dx`` ``(n_in, c)``,
    or ``(n_in, 1)`` for one direction at every column."""
    if not w.L:
        dy = torch.mm(w.out[:, 1:], dx)
        return dy if out is None else out.copy_(dy)
    d = dx
    for k in range(w.L):  # dh_k = (1 - h_k^2) W_k dh_{k-1}
        d = _q(B[lay.s[k]]).mul_(torch.mm(w.W4[k], d))
    dy = torch.mm(w.Wo, d, out=out)
    return dy.add_(torch.mm(w.skip, dx)) if w.skip is not None else dy


def vjp(w: Weights, lay: Layout, B: torch.Tensor, ybar: torch.Tensor, out=None
        ) -> torch.Tensor:
    """``(dy/dx)^T ybar`` per column of block ``B`` (after :func:`hidden`), ``(n_in, c)``."""
    if not w.L:
        return torch.mm(w.out[:, 1:].t(), ybar, out=out)
    d = torch.mm(4.0 * w.Wo.t(), ybar)  # 4 delta_L
    for k in range(w.L - 1, -1, -1):
        d.mul_(_q(B[lay.s[k]]))  # abar_k
        d = torch.mm(w.W4[k].t() if k else w.W[0].t(), d, out=None if k else out)
    return d.addmm_(w.skip.t(), ybar) if w.skip is not None else d


def scratch(lay: Layout, c: int, dtype=None) -> torch.Tensor:
    """Storage for one block of up to ``c`` columns (:func:`block`)."""
    return torch.empty(lay.rows * c, dtype=dtype)


def block(buf: torch.Tensor, lay: Layout, c: int) -> torch.Tensor:
    """A block of ``c`` columns on ``buf`` (:func:`scratch`), its ``1`` rows written."""
    B = _view(buf, lay.rows, c)
    B[lay.one] = 1.0
    return B


def _each_chunk(net: MLP, X, workers: int, chunk: int, body) -> None:
    """``body(w, lay, B, s, e)`` on every chunk of columns ``s:e`` after its forward pass,
    ``B`` the chunk's block (threads over chunks). ``X`` is :class:`Columns`, or
    ``(n_in, N)``, whose chunks are copied into a block per worker."""
    w = Weights(net)
    if isinstance(X, Columns):
        lay, spans = X.layout, X.spans
    else:
        lay, spans = Layout(X.shape[0], net.hidden), chunk_spans(X.shape[1], chunk)

    def share(idx, _):
        buf = None
        for k in idx:
            s, e = spans[k]
            if isinstance(X, Columns):
                B = X.blocks[k]
            else:
                buf = scratch(lay, spans[0][1] - spans[0][0], X.dtype) if buf is None else buf
                B = block(buf, lay, e - s)
                B[lay.x] = X[:, s:e]
            hidden(w, lay, B)
            body(w, lay, B, s, e)
    run(share, len(spans), workers)


def _n(X) -> int:
    return X.N if isinstance(X, Columns) else X.shape[1]


def forward(net: MLP, X, *, chunk: int = CHUNK, workers: int = 1) -> torch.Tensor:
    """The network's outputs ``(n_out, N)`` at the columns of ``X`` (``(n_in, N)`` or
    :class:`Columns`)."""
    out = torch.empty(net.n_out, _n(X))
    _each_chunk(net, X, workers, chunk,
                lambda w, lay, B, s, e: outputs(w, lay, B, out=out[:, s:e]))
    return out


def forward_tangent(net: MLP, X, dX: torch.Tensor, *, chunk: int = CHUNK, workers: int = 1
                    ) -> tuple[torch.Tensor, torch.Tensor]:
    """Outputs ``y`` and their directional derivatives ``(dy/dx) dX`` (forward mode), both
    ``(n_out, N)``; ``X`` ``(n_in, N)`` or :class:`Columns`, ``dX`` ``(n_in, N)``, or
    ``(n_in, 1)`` for one direction at every column."""
    N = _n(X)
    Y, dY = torch.empty(net.n_out, N), torch.empty(net.n_out, N)

    def body(w, lay, B, s, e):
        outputs(w, lay, B, out=Y[:, s:e])
        tangent(w, lay, B, dX if dX.shape[1] == 1 else dX[:, s:e], out=dY[:, s:e])
    _each_chunk(net, X, workers, chunk, body)
    return Y, dY


def input_vjp(net: MLP, X, ybar: torch.Tensor, *, chunk: int = CHUNK, workers: int = 1
              ) -> tuple[torch.Tensor, torch.Tensor]:
    """Outputs ``y`` ``(n_out, N)`` and ``(dy/dx)^T ybar`` per column, ``(n_in, N)``; ``X``
    ``(n_in, N)`` or :class:`Columns`."""
    N = _n(X)
    Y, Xbar = torch.empty(net.n_out, N), torch.empty(net.n_in, N)

    def body(w, lay, B, s, e):
        outputs(w, lay, B, out=Y[:, s:e])
        vjp(w, lay, B, ybar[:, s:e], out=Xbar[:, s:e])
    _each_chunk(net, X, workers, chunk, body)
    return Y, Xbar


class LeastSquares:
    """``L = mean over the N x n_out entries of ((net(X) - T) * v)^2 + l2 ||W_o||^2`` and its
    gradient with respect to ``net.parameters()``, for the fits (``T`` ``(n_out, N)``, ``v``
    per output, ``X`` ``(n_in, N)`` or :class:`Columns` with ``n_out`` target rows).

    :meth:`closure` writes the gradient into each parameter's ``.grad`` and returns ``L``, the
    form :class:`torch.optim.LBFGS` calls. ``v T`` is written into the blocks' target rows
    once, so the weighted residual ``v (y - T)`` of a chunk is one product from them; the
    chunks' views, each worker's scratch and the per-chunk gradient sums are made once and kept
    across the closures. Each chunk's sums are its own and are added in chunk order, so the
    result does not depend on which thread took which chunk.
    """

    def __init__(self, net: MLP, X, T: torch.Tensor, v: torch.Tensor, l2: float, *,
                 chunk: int = CHUNK, workers: int = 1):
        n_out = T.shape[0]
        self.net, self.l2, self.workers = net, float(l2), max(1, workers)
        self.cols = X if isinstance(X, Columns) else Columns(X, net.hidden, targets=n_out,
                                                             chunk=chunk)
        if self.cols.targets != n_out:
            raise ValueError(f"Columns with {self.cols.targets} target rows for {n_out} outputs")
        self.N, self.n_out = self.cols.N, n_out
        self.v = v.reshape(-1, 1).to(T.dtype)
        self.params = list(net.parameters())
        self.data_loss = float("nan")
        self._at = None  # the parameters data_loss was evaluated at
        lay, cols = self.cols.layout, self.cols
        self._dtype = T.dtype
        widths = [s.stop - s.start for s in lay.s]
        ins = [r.stop - r.start for r in lay.inp]
        n = len(cols.blocks)
        self._loss = [0.0] * n
        self._g_out = torch.empty(n, n_out, lay.out.stop - lay.out.start)
        self._g_hid = [torch.empty(n, wd, k) for wd, k in zip(widths, ins)]
        self._plans = []
        for k, B in enumerate(cols.blocks):
            torch.mul(T[:, slice(*cols.spans[k])], self.v, out=B[lay.t])
            self._plans.append((B[lay.t], B[lay.out], B[lay.out].t(),
                                [(B[s], B[inp], B[inp].t()) for s, inp in zip(lay.s, lay.inp)]))
        # per worker and chunk width (the last chunk is shorter): residual and deltas
        self._scratch = []
        for _ in range(self.workers):
            bufs = [torch.empty(n_out * cols.blocks[0].shape[1])]
            bufs += [torch.empty(wd * cols.blocks[0].shape[1]) for wd in widths]
            self._scratch.append({c: [_view(bufs[0], n_out, c)]
                                  + [_view(b, wd, c) for b, wd in zip(bufs[1:], widths)]
                                  for c in {B.shape[1] for B in cols.blocks}})

    def _share(self, idx, worker, grad):
        """The loss sum of each chunk in ``idx``; with ``grad``, its gradient sums."""
        w, A_res, back = self._w, self._A_res, self._back
        one_out = self.n_out == 1
        for k in idx:
            vt, run, run_T, layers = self._plans[k]
            r, *ds = self._scratch[worker][run.shape[1]]
            for A, (s, inp, _) in zip(w.fwd, layers):
                torch.mm(A, inp, out=s)
                s.sigmoid_()
            torch.addmm(vt, A_res, run, beta=-1.0, out=r)  # v (y - t)
            flat = r.view(-1)
            self._loss[k] = float(flat.dot(flat))
            if not grad:
                continue
            torch.mm(r, run_T, out=self._g_out[k])
            if not w.L:
                continue
            s, d = layers[-1][0], ds[-1]
            if one_out:  # W_o^T r is an outer product: its row factor waits in back[-1]
                torch.mul(s, r, out=d)
                d.addcmul_(d, s, value=-1.0)
            else:
                torch.mm(back[-1], r, out=d)
                d.mul_(_q(s))
            for j in range(w.L - 1, -1, -1):
                torch.mm(ds[j], layers[j][2], out=self._g_hid[j][k])
                if j:
                    torch.mm(back[j - 1], ds[j], out=ds[j - 1])
                    ds[j - 1].mul_(_q(layers[j - 1][0]))

    def evaluate(self, *, grad: bool = True) -> float:
        """The data term of ``L`` (also kept in ``data_loss``); with ``grad``, set ``.grad``."""
        w = self._w = Weights(self.net)
        self._at = [p.detach().clone() for p in self.params]
        v = self.v
        self._A_res = v * w.out
        if w.L:
            # abar_L = 4 W_o^T (v r') * s (1 - s) with r' = v (y - t); one output: row factor
            wo4v = 4.0 * (v * w.Wo)
            rho = wo4v[0] if self.n_out == 1 else None
            back = [w.W4[j + 1].t() for j in range(w.L - 1)]
            if rho is not None and w.L > 1:
                back[-1] = back[-1] * rho  # diag(rho) folded into the next product
            back.append(wo4v.t())
            self._back, self._rho = back, rho
        else:
            self._back, self._rho = [], None
        run(lambda idx, worker: self._share(idx, worker, grad), len(self._plans), self.workers)
        scale = 1.0 / (self.N * self.n_out)
        self.data_loss = sum(self._loss) * scale
        if grad:
            grads = self._grads()
            grads[2 * w.L].add_(w.Wo, alpha=self.l2 / scale)  # d(l2 |W_o|^2)
            for p, g in zip(self.params, grads):
                p.grad = g.mul_(2.0 * scale).contiguous()
        return self.data_loss

    def _grads(self):
        """Per-parameter gradient sums (before the factor ``2 / (N n_out)``)."""
        w, lay = self._w, self.cols.layout
        g_out = self._g_out.sum(0)
        g_hid = [g.sum(0) for g in self._g_hid]
        g_out.mul_(self.v)  # d/d(out) of sum (v r)^2 / 2 is v (v r) run^T
        if self._rho is not None:
            g_hid[-1].mul_(self._rho[:, None])
        grads = []
        for j, M in enumerate(g_hid):
            if j == 0:
                grads += [M[:, 1:], M[:, 0]]
            else:
                wd = M.shape[1] - 1
                grads += [2.0 * M[:, :wd] - M[:, wd:], M[:, wd]]
        if w.L:
            wd = lay.s[-1].stop - lay.s[-1].start
            grads += [2.0 * g_out[:, :wd] - g_out[:, wd:wd + 1], g_out[:, wd]]
            if w.skip is not None:
                grads.append(g_out[:, wd + 1:])
        else:
            grads += [g_out[:, 1:], g_out[:, 0]]
            if w.skip is not None:
                grads.append(g_out[:, 1:])
        return [g.clone() for g in grads]

    def final_loss(self) -> float:
        """The data term at the current parameters: ``data_loss`` when they are those of the
        last evaluation (L-BFGS usually stops at its last evaluated point), else evaluated."""
        if self._at is not None and all(torch.equal(a, p) for a, p in zip(self._at, self.params)):
            return self.data_loss
        return self.evaluate(grad=False)

    def closure(self) -> torch.Tensor:
        loss = self.evaluate() + self.l2 * float(self.net.nonlinear_norm2().detach())
        return torch.tensor(loss, dtype=self._dtype)
