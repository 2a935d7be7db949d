"""The scenario's ``jsbsim:`` options: defaults resolved, bad values refused with the key."""

import pytest

from harness.jsbsim.plant import JSBSIM_OPTION_DEFAULTS, resolve_jsbsim_options
from linear_model.validation import InputError


def test_defaults_resolve():
    assert resolve_jsbsim_options(None, scenario_file="s.yaml") == JSBSIM_OPTION_DEFAULTS
    assert resolve_jsbsim_options({"rollout_s": 3}, scenario_file="s.yaml")["rollout_s"] == 3.0


@pytest.mark.parametrize("key, value", [
    ("rollout_s", -1.0), ("dt_s", 0.0), ("dt_s", "fast"), ("speedbrake", "maybe"),
    ("turbulence", "dryden"), ("turbulence_seed", 1.5), ("autothrottle", "yes"),
    ("milspec_severity", 9), ("trim_height", "ground"), ("at_kp_per_fps", float("nan")),
    ("no_such_option", 1),
])
def test_bad_option_names_the_key(key, value):
    with pytest.raises(InputError) as exc:
        resolve_jsbsim_options({key: value}, scenario_file="s.yaml")
    assert exc.value.file == "s.yaml"
    assert exc.value.key == f"jsbsim.{key}"
