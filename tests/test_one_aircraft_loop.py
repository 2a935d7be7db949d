"""The runner has one loop with two bodies: arrays for the linear plant's batch, floats for a
one-aircraft plant (JSBSim). Flown on the same plant, the linear batch of one presented as a
one-aircraft plant, the float body gives the array body's log and summary bit for bit: for
every packaged scenario that flies on the linear plant, and for the ends a landing can
have (a controller that raises, one that returns NaN, one that returns too many values, the
time limit, divergence). Watched failing: with the float body's gust read one period late
(11 of 23 tests) and with its last elevator for ``max_de_step_deg`` never updated (22)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import harness.runner as runner
from harness.linear_plant import LinearBatchPlant
from harness.scenario import load_scenario

REPO = Path(__file__).resolve().parents[1]
SCENARIOS = sorted(p for p in (REPO / "scenarios").glob("*.yaml"))
ONE = "linear-as-one-aircraft"


class BatchOfOneAsPlant:
    """The linear plant's batch of one behind the one-aircraft :class:`Plant` interface."""

    def __init__(self, batch: LinearBatchPlant):
        self.batch, self.name = batch, batch.name
        self.extra_columns = tuple(batch.extra_columns)

    def reset(self, initial):
        self.batch.reset([initial])
        return self.state

    def advance(self, de_deg, ug_fps, wg_fps, duration_s):
        ev = self.batch.advance(np.array([de_deg]), np.array([ug_fps]), np.array([wg_fps]),
                                duration_s, np.ones(1, dtype=bool))
        return ev.event(0)

    @property
    def state(self):
        return self.batch.state.one(0)

    def extras(self):
        return self.batch.extras(0)

    def info(self):
        return self.batch.info()

    def close(self):
        self.batch.close()


@pytest.fixture
def one_body(monkeypatch):
    make = runner.make_plant

    def make_plant(name, scenario):
        if name == ONE:
            return BatchOfOneAsPlant(runner.make_batch_plant("linear", [scenario]))
        return make(name, scenario)

    monkeypatch.setattr(runner, "make_plant", make_plant)


def _same(scenario, controller=None):
    a = runner.run(scenario, "linear", controller=controller)
    b = runner.run(scenario, ONE, controller=controller)
    assert a.columns == b.columns
    assert len(a.rows) == len(b.rows)
    for ra, rb in zip(a.rows, b.rows):
        assert [repr(v) for v in ra] == [repr(v) for v in rb]
    sa, sb = dict(a.summary, plant=None), dict(b.summary, plant=None)
    sa.pop("controller_traceback", None), sb.pop("controller_traceback", None)
    assert repr(sa) == repr(sb)
    return a


def _flies_linear(path: Path) -> bool:
    sc = load_scenario(path)
    return sc.resolved.get("faults") is None


@pytest.mark.parametrize("path", [p for p in SCENARIOS if _flies_linear(p)],
                         ids=lambda p: p.stem)
def test_float_body_is_the_array_body(one_body, path):
    _same(load_scenario(path))


class Raises:
    name = "raises"

    def __init__(self, after_s: float, value=None):
        self.after_s, self.value = after_s, value

    def reset(self):
        pass

    def __call__(self, obs, dt_s):
        if obs.t_s >= self.after_s:
            if self.value is None:
                raise RuntimeError("boom")
            return self.value
        return 0.01 * (obs.h_ft - obs.cmd.h_cmd_ft)


@pytest.mark.parametrize("ctl, why", [
    (Raises(3.0), "controller raised RuntimeError: boom"),
    (Raises(2.0, math.nan), "controller output NaN/inf"),
])
def test_float_body_ends_as_the_array_body(one_body, ctl, why):
    r = _same(load_scenario(REPO / "scenarios" / "pid_calm.yaml"), ctl)
    assert r.summary["reason"] == why


class TwoValues(Raises):
    """A batched law that answers one aircraft with two elevators."""

    def batch(self, obs, dt_s):
        return np.zeros(2)


def test_too_many_values_fail_the_landing(one_body):
    r = runner.run(load_scenario(REPO / "scenarios" / "pid_calm.yaml"), ONE,
                   controller=TwoValues(0.0))
    assert r.summary["outcome"] == "failed"
    assert r.summary["reason"] == "controller returned 2 elevator values for one aircraft"


def test_time_limit_and_divergence_end_both_bodies_alike(one_body):
    sc = load_scenario(REPO / "scenarios" / "pid_calm.yaml")
    short = sc.with_overrides(sim={**sc.resolved["sim"], "t_max_s": 4.0})
    assert "no touchdown" in _same(short).summary["reason"]
    r = _same(sc, Raises(1.0, 25.0))  # a full nose-down elevator from 1 s
    assert r.summary["outcome"] == "failed" and r.summary["reason"]


@pytest.mark.parametrize("field", ["dalpha_deg", "dtheta_deg", "h_ft", "x_ft", "q_dps"])
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, 1e6])
def test_a_diverged_aircraft_is_stopped_by_both_bodies(field, value):
    """The float body's divergence test (:func:`runner._diverged`) stops the states the
    array body's mask (:func:`runner._diverging`) stops, and no others."""
    from types import SimpleNamespace

    stop = {"max_abs_dalpha_deg": 30.0, "max_abs_dtheta_deg": 45.0, "max_h_ft": 5000.0}
    calm = dict(dalpha_deg=1.0, dtheta_deg=-2.0, h_ft=300.0, x_ft=-5000.0, q_dps=0.5)
    for state in (calm, {**calm, field: value}):
        one = runner._diverged(SimpleNamespace(**state), stop)
        mask = runner._diverging(SimpleNamespace(**{k: np.array([v]) for k, v in state.items()}),
                                 stop)
        assert bool(one) == bool(mask[0]), (state, one)
        if not math.isfinite(value) and state is not calm:
            assert one == "state became NaN/inf"
