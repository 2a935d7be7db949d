"""Action and critic networks: tanh MLPs ``N(n_in, h1, ..., n_out)`` with an optional linear skip.

The paper's architectures are ``MLP(7, [2, 2], 1)`` (action) and ``MLP(7, [2, 2], 7)`` (critic).
A 2-unit last hidden layer confines the critic's output to a 2-D affine subspace, so it
cannot represent the full-rank costate map ``lambda = 2 P z`` (see
:func:`linear_model.dhp.trainer.rank_bound`). The project default adds a linear skip path
``W_s z`` beside the tanh layers: the linear fixed point is then exactly representable and the
tanh part is free to learn what is not linear.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn


class MLP(nn.Module):
    """``y = W_out tanh(... tanh(W_1 x + b_1)) + b_out [+ W_skip x]``.

    Parameters
    ----------
    n_in, n_out : int
    hidden : sequence of int
        Hidden layer widths (the paper: ``[2, 2]``).
    linear_skip : bool
        Add the bias-free linear path ``W_skip x``.
    zero_output : bool
        Start with the output layer and skip at zero (``y = 0``): for the critic this is the
        paper's terminal condition ``lambda_N = 0``, so the first cycle's targets are ``dU/dX``.
    generator : torch.Generator
        Seeds the initial weights.
    """

    def __init__(self, n_in: int, hidden: list[int], n_out: int, *, linear_skip: bool,
                 zero_output: bool, generator: torch.Generator):
        super().__init__()
        self.n_in, self.hidden, self.n_out = n_in, list(hidden), n_out
        self.linear_skip = linear_skip
        dims = [n_in] + list(hidden)
        self.layers = nn.ModuleList(nn.Linear(a, b)
                                    for a, b in zip(dims[:-1], dims[1:]))
        self.out = nn.Linear(dims[-1], n_out)
        self.skip = nn.Linear(n_in, n_out, bias=False) if linear_skip else None
        with torch.no_grad():
            for lin in list(self.layers) + [self.out] + ([self.skip] if self.skip else []):
                bound = 1.0 / lin.in_features ** 0.5
                lin.weight.uniform_(-bound, bound, generator=generator)
                if lin.bias is not None:
                    lin.bias.uniform_(-bound, bound, generator=generator)
            if zero_output:
                self.out.weight.zero_()
                self.out.bias.zero_()
                if self.skip is not None:
                    self.skip.weight.zero_()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        h = x
        for lin in self.layers:
            h = torch.tanh(lin(h))
        y = self.out(h)
        if self.skip is not None:
            y = y + self.skip(x)
        return y

    def nonlinear_norm2(self) -> torch.Tensor:
        """Squared norm of the tanh branch's output weights (zero for a purely linear map)."""
        return self.out.weight.pow(2).sum()

    def spec(self) -> dict:
        return {"n_in": self.n_in, "hidden": self.hidden, "n_out": self.n_out,
                "linear_skip": self.linear_skip}


class Float32Forward:
    """:meth:`MLP.forward` of one input row without a module call: the same ATen operations
    (``F.linear``'s ``addmm`` and ``mm`` with the network's own weight tensors, ``torch.tanh``,
    the skip added last) in the same order, so the same float32 bits, without
    ``nn.Module.__call__``'s hooks and attribute lookups, which cost more than the arithmetic
    of these small networks.

    (A NumPy evaluation cannot give these bits: torch's float32 ``tanh`` is neither NumPy's
    nor the C library's, which differ from it on about 31 % and 20 % of random inputs, and
    its one-row products into one output, or into five or six, do not round as a
    left-to-right sum does; measured.) ``tests/test_dhp_float32_forward.py`` checks the bits
    against the module for every committed checkpoint.
    """

    def __init__(self, net: MLP):
        # The transposed weights as views, not copies: ``F.linear`` multiplies by the view
        # ``weight.t()``, and a contiguous transposed copy is a different BLAS call whose
        # rounding differs (measured: 766 of 20,000 outputs of one action network).
        self.layers = [(lin.weight.detach().t(), lin.bias.detach()) for lin in net.layers]
        self.out = (net.out.weight.detach().t(), net.out.bias.detach())
        self.skip = net.skip.weight.detach().t() if net.skip is not None else None
        # Each operation writes into a tensor of its own kept from call to call (the same
        # kernels, so the same bits): a new tensor per operation cost a fifth of a call.
        f32 = torch.float32  # whatever torch's default dtype is
        self._x = torch.zeros(1, net.n_in, dtype=f32)
        self._x_np = self._x.numpy()  # the input written in place, rounded as NumPy rounds
        self._h = [torch.zeros(1, b.shape[0], dtype=f32) for _, b in self.layers]
        self._y = torch.zeros(1, net.n_out, dtype=f32)
        self._y_skip = torch.zeros(1, net.n_out, dtype=f32)

    def __call__(self, z) -> torch.Tensor:
        """The network's output row (float32, shape ``(n_out,)``) at ``z``, rounded to
        float32 as ``torch.tensor(z, dtype=torch.float32)`` rounds it (NumPy's cast rounds
        a float64 to the nearest float32 as torch's does)."""
        return self._row(z)[0].clone()

    def scalar(self, z) -> float:
        """The one output of a one-output network (an action) at ``z``, as a float."""
        return self._row(z).item()

    def _row(self, z) -> torch.Tensor:
        # F.linear(x, w, b) is addmm(b, x, w.t()) and F.linear(x, w) is mm(x, w.t()) for a
        # two-dimensional x: called directly, without F.linear's own transpose per call.
        addmm, tanh = torch.addmm, torch.tanh
        self._x_np[0] = z
        h = x = self._x
        for (wt, b), out in zip(self.layers, self._h):
            h = tanh(addmm(b, h, wt, out=out), out=out)
        y = addmm(self.out[1], h, self.out[0], out=self._y)
        if self.skip is not None:
            y = torch.add(y, torch.mm(x, self.skip, out=self._y_skip), out=y)
        return y


def build(spec: dict, *, zero_output: bool = False, seed: int = 0) -> MLP:
    """An :class:`MLP` from :meth:`MLP.spec` output (used when loading a checkpoint)."""
    g = torch.Generator().manual_seed(seed)
    return MLP(spec["n_in"], spec["hidden"], spec["n_out"], linear_skip=spec["linear_skip"],
               zero_output=zero_output, generator=g)
