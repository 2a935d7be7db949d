"""Determinism and independence of the gust series (linear_model.gusts)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from linear_model.gusts import dryden_series

ARGS = dict(w20_fps=50.0, v_fps=235.6, dt_s=1 / 120)
PROFILES = {"constant": np.full(3000, 200.0), "descent": np.linspace(300.0, 0.0, 3000)}


@pytest.mark.parametrize("model", ["dryden1", "dryden2"])
@pytest.mark.parametrize("profile", list(PROFILES))
def test_same_seed_bit_identical(model, profile):
    a = dryden_series(seed=42, h_ft=PROFILES[profile], model=model, **ARGS)
    b = dryden_series(seed=42, h_ft=PROFILES[profile].copy(), model=model, **ARGS)
    for f in ("t_s", "ug_fps", "wg_fps", "sigma_u_fps", "sigma_w_fps", "L_u_ft", "L_w_ft"):
        assert getattr(a, f).tobytes() == getattr(b, f).tobytes(), f


@pytest.mark.parametrize("model", ["dryden1", "dryden2"])
def test_different_seeds_differ(model):
    h = PROFILES["descent"]
    a = dryden_series(seed=42, h_ft=h, model=model, **ARGS)
    b = dryden_series(seed=43, h_ft=h, model=model, **ARGS)
    assert not np.any(a.ug_fps == b.ug_fps) and not np.any(a.wg_fps == b.wg_fps)


def test_global_rng_untouched_and_irrelevant():
    h = PROFILES["descent"]
    np.random.seed(0)
    state = np.random.get_state()[1].copy()
    a = dryden_series(seed=7, h_ft=h, model="dryden2", **ARGS)
    assert np.array_equal(np.random.get_state()[1], state)
    np.random.seed(12345)
    b = dryden_series(seed=7, h_ft=h, model="dryden2", **ARGS)
    assert np.array_equal(a.wg_fps, b.wg_fps)


@pytest.mark.parametrize("model", ["dryden1", "dryden2"])
def test_shorter_series_is_a_prefix(model):
    h = PROFILES["descent"]
    long = dryden_series(seed=11, h_ft=h, model=model, **ARGS)
    short = dryden_series(seed=11, h_ft=h[:1000], model=model, **ARGS)
    assert np.array_equal(short.ug_fps, long.ug_fps[:1000])
    assert np.array_equal(short.wg_fps, long.wg_fps[:1000])


def test_u_and_w_streams_independent():
    """Zero-lag cross-correlation of u and w is 0 within 4 SE (SE ~ sqrt(sum rho_u rho_w / N))."""
    n = 400_000
    g = dryden_series(seed=5, w20_fps=50.0, v_fps=235.6, dt_s=0.05, h_ft=np.full(n, 100.0),
                      model="dryden2")
    r = np.corrcoef(g.ug_fps, g.wg_fps)[0, 1]
    tu, tw = g.L_u_ft[0] / 235.6, g.L_w_ft[0] / 235.6
    # sum_k rho_u rho_w over all lags <= 2 * sum_{k>=0} exp(-k dt (1/tu + 1/tw)) (|rho_w| <= e^{-s/tw})
    s = 2.0 / (1.0 - math.exp(-0.05 * (1 / tu + 1 / tw)))
    assert abs(r) < 4.0 * math.sqrt(s / n)


def test_series_is_frozen_and_read_only():
    g = dryden_series(seed=1, h_ft=PROFILES["constant"], model="dryden2", **ARGS)
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.wind_fps = 3.0  # type: ignore[misc]
    with pytest.raises(ValueError):
        g.ug_fps[0] = 1.0
