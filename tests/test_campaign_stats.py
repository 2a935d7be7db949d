"""Clopper-Pearson bounds against known values; failure fractions from the summary rows."""

import pytest

from harness.campaign.stats import clopper_pearson, statistics


@pytest.mark.parametrize("k,n,lo,hi", [
    (0, 1000, 0.0, 0.0036820),   # 1 - 0.025**(1/1000)
    (0, 10, 0.0, 0.3084971),
    (1, 10, 0.0025286, 0.4450161),
    (5, 10, 0.1870860, 0.8129140),
    (10, 10, 0.6915029, 1.0),
    (3, 100, 0.0062300, 0.0851761),
])
def test_clopper_pearson_known_values(k, n, lo, hi):
    a, b = clopper_pearson(k, n)
    assert a == pytest.approx(lo, abs=2e-7)
    assert b == pytest.approx(hi, abs=2e-7)


def test_zero_failures_closed_form():
    # k = 0: the upper bound solves (1 - p)**n = alpha/2 exactly.
    for n in (50, 1000, 10000):
        assert clopper_pearson(0, n)[1] == pytest.approx(1 - 0.025 ** (1 / n), rel=1e-9)


def _row(ctrl, x, hdot, outcome):
    crit = {"x_td_ft": (-300.0, 1000.0), "hdot_td_fps": (-3.0, 0.0)}
    r = {"controller": ctrl, "plant": "linear", "x_td_ft": x, "hdot_td_fps": hdot,
         "theta_td_deg": 0.0 if x is not None else None, "xdot_td_fps": None,
         "airspeed_td_fps": None, "t_td_s": None, "outcome": outcome}
    for c, (lo, hi) in crit.items():
        v = r[c]
        r[f"pass_{c}"] = v is not None and lo <= v <= hi
    return r, crit


def test_failure_fraction_and_no_touchdown_counts_as_failure():
    data = [("a", 500.0, -2.0, "landed"), ("a", 1200.0, -2.0, "out_of_window"),
            ("a", 500.0, -4.0, "out_of_window"), ("a", None, None, "crashed"),
            ("b", 100.0, -1.0, "landed")]
    rows = []
    for d in data:
        r, crit = _row(*d)
        rows.append(r)
    st = statistics(rows, crit)
    a = st["a/linear"]
    assert a["n"] == 4 and a["outcomes"]["crashed"] == 1
    assert a["criteria"]["x_td_ft"]["failures"] == 2  # 1200 ft and the crash
    assert a["criteria"]["x_td_ft"]["fraction"] == 0.5
    assert a["criteria"]["hdot_td_fps"]["failures"] == 2
    assert a["criteria"]["any"]["failures"] == 3
    assert a["criteria"]["any"]["cp95_upper"] == pytest.approx(clopper_pearson(3, 4)[1])
    assert a["metrics"]["x_td_ft"]["n"] == 3
    assert a["metrics"]["x_td_ft"]["mean"] == pytest.approx(2200 / 3)
    assert a["metrics"]["x_td_ft"]["p50"] == pytest.approx(500.0)
    assert st["b/linear"]["criteria"]["any"]["failures"] == 0
