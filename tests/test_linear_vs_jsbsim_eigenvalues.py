"""The eq. 2.1 model built from the aircraft file has the JSBSim linearization's modes."""

import numpy as np
import pytest

from aircraft import AIRCRAFT_DIR, load_aircraft
from linear_model.dynamics import model_for_aircraft


def _jsbsim_modes(ac):
    A = np.array(ac.provenance["jsbsim_longitudinal"]["A"])
    return np.sort_complex(np.linalg.eigvals(A))


@pytest.mark.parametrize("name", ["b737_approach", "b737_glideslope_2p75"])
def test_short_period_and_phugoid_match_jsbsim(name):
    ac = load_aircraft(AIRCRAFT_DIR / f"{name}.yaml")
    full = model_for_aircraft(ac, keep_speed=True)
    ours = np.sort_complex(full.short_period_and_phugoid())
    theirs = _jsbsim_modes(ac)
    assert np.allclose(ours, theirs, rtol=1e-4, atol=2e-4), (ours, theirs)


def test_reduced_model_keeps_the_short_period():
    """Dropping u (the paper's assumption) leaves the short period nearly unchanged."""
    ac = load_aircraft(AIRCRAFT_DIR / "b737_approach.yaml")
    sp_full = [e for e in _jsbsim_modes(ac) if abs(e.imag) > 0.5]
    reduced = model_for_aircraft(ac).short_period_and_phugoid()
    sp_red = [e for e in reduced if abs(e.imag) > 0.5]
    assert len(sp_red) == 2
    assert abs(sp_red[0].real - sp_full[0].real) < 0.05
    assert abs(abs(sp_red[0].imag) - abs(sp_full[0].imag)) < 0.05
