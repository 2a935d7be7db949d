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
