"""Controllers by name, built from a scenario's ``controller:`` section."""

from __future__ import annotations

from aircraft import Aircraft
from linear_model.pid import PID_DEFAULTS, PIDController
from linear_model.signals import Controller
from schemas import validate
from schemas.controllers import PIDParams


def build_pid(params: dict, *, aircraft: Aircraft, scenario_file: str) -> Controller:
    """The paper's PID baseline; every gain in :data:`linear_model.pid.PID_DEFAULTS` settable."""
    gains = validate(PIDParams, params, file=scenario_file, key="controller.params").model_dump()
    return PIDController(v_fps=aircraft.condition.vt_fps, gamma0_deg=aircraft.trim.gamma_deg,
                         **gains)


def build_controller(spec: dict, *, aircraft: Aircraft, scenario_file: str) -> Controller:
    """Build the controller named by ``spec["type"]`` with ``spec["params"]``."""
    kind = spec["type"]
    if kind == "pid":
        return build_pid(spec["params"], aircraft=aircraft, scenario_file=scenario_file)
    from harness.controllers import optimal  # torch is only imported when a learnt controller is asked

    builder = {"lqr": optimal.build_lqr, "dhp": optimal.build_dhp,
               "dhp_adaptive": optimal.build_dhp_adaptive}[kind]
    return builder(spec["params"], aircraft=aircraft, scenario_file=scenario_file)
