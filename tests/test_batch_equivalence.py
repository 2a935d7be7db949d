"""The one runner flies a batch of N aircraft; an aircraft's run does not depend on the batch
it flies in. For 20 dispersed draws per controller (PID, LQR, DHP) the batch of 20 gives
what ``run`` (the batch of one) gives: outcome, reason, events, and touchdown metrics and peak
elevator within 1e-9 (measured: bit-identical for PID and LQR, within 1e-13 for the DHP,
whose float64 torch products may round the last bit differently). The draws cover landings
inside and outside the window for every controller (asserted; 9 / 5 / 4 of the 20 land)."""

import pytest

from _campaign_util import write_campaign
from harness.campaign.execute import execute_job, run_linear_batches
from harness.campaign.spec import load_campaign
from harness.runner import run, run_batch
from harness.scenario import load_scenario

from _campaign_util import REPO

RUNS = 20  # each draw is also flown alone, which is most of the time
CONTROLLERS = [{"name": "pid", "type": "pid"},
               {"name": "lqr", "type": "lqr"},
               {"name": "dhp", "type": "dhp",
                "params": {"checkpoint": "dhp_multi_2to7",
                           "allow_flare_mismatch": True}}]


@pytest.fixture(scope="module")
def jobs(tmp_path_factory):
    d = tmp_path_factory.mktemp("batch")
    camp = load_campaign(write_campaign(
        d / "c.yaml", runs=RUNS, controllers=CONTROLLERS, dispersions={
            "w20_fps": {"dist": "uniform", "lo": 0.0, "hi": 60.0},
            "tailwind_fps": {"dist": "normal", "mean": 0.0, "std": 4.0, "lo": -10, "hi": 10},
            "gamma_deg": {"dist": "choice", "values": [2.5, 2.75, 3.0, 4.0]},
            "dh0_ft": {"dist": "normal", "mean": 0.0, "std": 10.0},
            "dx0_ft": {"dist": "uniform", "lo": -200.0, "hi": 200.0},
            "dw0_fps": {"dist": "normal", "mean": 0.0, "std": 2.0}}))
    return [j.to_dict() for j in camp.jobs()]


@pytest.mark.parametrize("controller", [c["name"] for c in CONTROLLERS])
def test_a_batch_equals_batches_of_one(jobs, controller):
    mine = [j for j in jobs if j["controller"] == controller]
    assert len(mine) == RUNS
    batch: list[dict] = []
    run_linear_batches(mine, batch.append)
    assert len(batch) == RUNS
    outcomes = set()
    for b, j in zip(batch, mine):
        r = execute_job(j)  # -> harness.runner.run, a batch of one
        assert b["run_id"] == r["run_id"]
        assert (b["outcome"], b["reason"]) == (r["outcome"], r["reason"])
        outcomes.add(r["outcome"])
        assert [e["event"] for e in b["events"]] == [e["event"] for e in r["events"]]
        for eb, er in zip(b["events"], r["events"]):
            assert eb["t_s"] == er["t_s"]
            assert eb["x_ft"] == pytest.approx(er["x_ft"], abs=1e-9)
        assert b["max_abs_de_deg"] == pytest.approx(r["max_abs_de_deg"], abs=1e-9)
        if r["touchdown"] is None:
            assert b["touchdown"] is None
            continue
        for m, v in r["touchdown"].items():
            assert b["touchdown"][m] == pytest.approx(v, abs=1e-9), (j["run_id"], m)
        assert {c: d["pass"] for c, d in b["criteria"].items()} == \
            {c: d["pass"] for c, d in r["criteria"].items()}
    assert {"landed", "out_of_window"} <= outcomes  # the draws cover both sides of the window


def test_done_masks_keep_each_aircraft_its_own_end():
    """A batch where one aircraft diverges at once, one lands and one lands late: each ends
    as it does alone, and the others fly on unaffected (full logs compared row by row)."""
    base = load_scenario(REPO / "scenarios" / "paper_fig4_pid_gust.yaml")
    base = base.with_overrides(stop={**base.resolved["stop"], "max_abs_dalpha_deg": 10.0})
    ini = base.resolved["initial"]
    scs = [base.with_overrides(initial={**ini, "w_fps": 50.0}),  # |dalpha| 12 deg > 10
           base,
           base.with_overrides(initial={**ini, "h_ft": 340.0, "x_ft": -7500.0},
                               gusts={**base.resolved["gusts"], "seed": 9})]
    together = run_batch(scs, "linear")
    assert together[0].summary["outcome"] == "failed"
    assert "dalpha" in together[0].summary["reason"]
    assert together[1].summary["outcome"] != "failed"
    assert together[2].summary["touchdown"]["t_td_s"] > together[1].summary["touchdown"]["t_td_s"]
    for sc, b in zip(scs, together):
        a = run(sc, "linear")
        assert a.summary["reason"] == b.summary["reason"]
        assert len(a.rows) == len(b.rows)
        for ra, rb in zip(a.rows, b.rows):
            assert ra[12] == rb[12]  # mode
            assert [x for i, x in enumerate(ra) if i != 12] == pytest.approx(
                [x for i, x in enumerate(rb) if i != 12], abs=1e-9)


def test_batch_refuses_scenarios_that_differ_beyond_the_per_run_values():
    base = load_scenario(REPO / "scenarios" / "paper_fig4_pid_gust.yaml")
    other = base.with_overrides(sim={**base.resolved["sim"], "t_max_s": 60.0})
    with pytest.raises(ValueError, match="cannot share a batch"):
        run_batch([base, other], "linear")


def test_a_controller_without_a_batched_law_flies_one_instance_per_aircraft(monkeypatch):
    """A controller that only takes scalars (no ``batched``) still flies in a batch: the
    runner builds one per aircraft and calls each with its own floats."""
    import harness.runner as runner
    from linear_model.pid import PIDController

    class ScalarPID:
        name = "scalar_pid"

        def __init__(self, **kw):
            self.pid = PIDController(**kw)

        def reset(self):
            self.pid.reset()

        def __call__(self, obs, dt_s):
            assert isinstance(obs.h_ft, float) and isinstance(obs.cmd.mode, str)
            return float(self.pid(obs, dt_s))

    real = runner.build_controller
    base = load_scenario(REPO / "scenarios" / "paper_fig4_pid_gust.yaml")
    # an integrator, so that instances shared between aircraft would show
    base = base.with_overrides(controller={"type": "pid", "params": {"k_i": 0.05}})
    scs = [base.with_overrides(gusts={**base.resolved["gusts"], "seed": s}) for s in (1, 2, 3)]
    want = run_batch(scs, "linear", log=False)
    monkeypatch.setattr(runner, "build_controller", lambda spec, aircraft, scenario_file, **_:
                        ScalarPID(v_fps=aircraft.condition.vt_fps,
                                  gamma0_deg=aircraft.trim.gamma_deg, k_i=0.05))
    got = run_batch(scs, "linear", log=False)
    assert real is not runner.build_controller
    for a, b in zip(want, got):
        assert b.summary["controller"] == "scalar_pid"
        assert a.summary["touchdown"] == pytest.approx(b.summary["touchdown"], abs=1e-9)


def test_dropping_finished_aircraft_keeps_each_ones_state():
    """Without a log the batch drops aircraft that are done once they are half of it; the
    others keep their own integrator, gust stream and command state (a PID with an
    integrator, 80 aircraft landing at different times; every fourth compared with its run
    alone, so that aircraft on both sides of each drop are)."""
    base = load_scenario(REPO / "scenarios" / "paper_fig4_pid_gust.yaml")
    base = base.with_overrides(controller={"type": "pid", "params": {"k_i": 0.05}})
    ini = base.resolved["initial"]
    scs = [base.with_overrides(gusts={**base.resolved["gusts"], "seed": s},
                               initial={**ini, "x_ft": -6245.0 - 30 * s, "h_ft": 300 + 1.5 * s})
           for s in range(80)]
    for sc, b in list(zip(scs, run_batch(scs, "linear", log=False)))[::4]:
        a = run(sc, "linear").summary
        assert a["touchdown"] == pytest.approx(b.summary["touchdown"], abs=1e-9)
        assert a["events"] == b.summary["events"]
        assert a["max_abs_de_deg"] == b.summary["max_abs_de_deg"]
