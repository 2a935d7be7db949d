"""Issue 11: on the linear plant the adaptation leaves the LQ optimum where it is.

A checkpoint holding the exact fixed point (``lambda = 2 P z``, ``u = -K z``) is flown as
``dhp_adaptive`` in calm air: the identified model stays at the design (A, B), the action's
gain does not move, the supervisor stays ``on`` and the touchdown is the frozen design's.
The linear plant is not exactly the LQ problem (its height kinematics use ``sin``, the
elevator limits clip the push-over), so "does not move" is 0.2 % of the gains, 0.1 % of the
touchdown metrics; a wrong critic or action target moves them by several per cent.
"""

import numpy as np
from _adaptive_util import REPO, optimal_checkpoint

from harness.runner import run
from harness.scenario import parse_scenario


def _scenario(kind, ckpt, **params):
    raw = {"name": "adaptive_optimum", "controller": {"type": kind, "params": {
        "checkpoint": str(ckpt), **params}}, "outputs": {"plots": False}}
    return parse_scenario(raw, file="<test>", base_dir=REPO / "scenarios")


def test_optimum_stays_put_on_linear_plant(tmp_path):
    ck = optimal_checkpoint(tmp_path / "opt")
    ad = run(_scenario("dhp_adaptive", ck), "linear")
    fr = run(_scenario("dhp", ck), "linear")
    assert ad.summary["adapt_state"] == "on", ad.summary["adapt_events"]
    assert ad.summary["adapt_updates"] > 20
    assert np.ptp(ad.column("adapt_g_q_dps_per_deg")) <= 1e-6  # the design model throughout
    mode = ad.column("mode")
    for col in ("adapt_k_theta_deg_per_deg", "adapt_k_e_deg_per_ft", "adapt_k_q_deg_per_dps",
                "adapt_k_dalpha_deg_per_deg"):
        v = ad.column(col)
        for m in ("glideslope", "flare"):
            seg = v[mode == m]
            assert np.ptp(seg) <= 2e-3 * np.max(np.abs(seg)), (col, m, seg.min(), seg.max())
    for k in ("x_td_ft", "hdot_td_fps", "theta_td_deg"):
        a, b = ad.summary["touchdown"][k], fr.summary["touchdown"][k]
        assert abs(a - b) <= 1e-3 * max(1.0, abs(b)), (k, a, b)


def _gust_scenario(kind, ckpt, seed, **params):
    raw = {"name": "adaptive_optimum_gust", "controller": {"type": kind, "params": {
        "checkpoint": str(ckpt), **params}}, "outputs": {"plots": False},
        "gusts": {"model": "dryden2", "seed": seed, "w20_fps": 25.0}}
    return parse_scenario(raw, file="<test>", base_dir=REPO / "scenarios")


def _rel(a, b):
    return {k: abs(a[k] - b[k]) / max(1.0, abs(b[k]))
            for k in ("x_td_ft", "hdot_td_fps", "theta_td_deg")}


def test_model_targets_keep_the_optimum_in_gusts(tmp_path):
    """Gusts, not the DHP step, move the optimum: with the targets at the identified model's
    next state and a stiff RLS prior (``next_state: model``, ``rls_p0: 0.01``) the touchdown
    stays within 1 % of the frozen design's in light turbulence; the default (measured next
    state, which carries the gust into the targets) moves it by several per cent on the same
    seeds (README "Online adaptation": the gust seeds 1, 2, 3, 6 move 7-65 % in hdot_TD)."""
    ck = optimal_checkpoint(tmp_path / "opt")
    for seed in (1, 6):
        fr = run(_gust_scenario("dhp", ck, seed), "linear").summary["touchdown"]
        mod = run(_gust_scenario("dhp_adaptive", ck, seed, next_state="model", rls_p0=0.01),
                  "linear").summary
        assert mod["adapt_state"] == "on", mod["adapt_events"]
        assert max(_rel(mod["touchdown"], fr).values()) <= 0.01, (seed, _rel(mod["touchdown"], fr))
        mea = run(_gust_scenario("dhp_adaptive", ck, seed), "linear").summary["touchdown"]
        assert _rel(mea, fr)["hdot_td_fps"] > 0.05, (seed, _rel(mea, fr))
