"""What flows between plant, command generator and controller, in the paper's units.

Conventions (written here once; everything else refers to this module):

* Perturbation states are deviations from the trim point of the aircraft file:
  ``dalpha_deg = alpha - alpha0``, ``dtheta_deg = theta - theta0``, ``q_dps`` pitch rate.
  ``alpha`` is the *inertial* angle of attack (body w over u relative to the ground), so that
  ``hdot = V sin(theta - alpha)`` holds on both plants; gusts enter the forces, not the state.
* Position is in the runway frame: ``x_ft`` along track, positive towards and past the
  runway frame origin at ``x_ft = 0`` (the glideslope aim point unless a scenario moves it);
  ``h_ft`` is the height of the **centre of gravity** above the runway minus the CG height
  with the main wheels just touching (aircraft level, struts uncompressed), so ``h_ft = 0``
  means "wheels on the ground" on both plants (aircraft file
  ``geometry.cg_height_on_gear_ft``).
* ``de_deg`` is the elevator perturbation from trim, **positive trailing edge down = nose
  down** (JSBSim's sign). ``ELEVATOR_POSITIVE`` below states it for code and tests.
* Gusts: ``ug_fps`` positive along +x (a tailwind component), ``wg_fps`` positive downwards
  (a downdraft), both in the runway frame. A downdraft lowers the aerodynamic angle of attack.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

ELEVATOR_POSITIVE = "trailing edge down (nose-down pitching moment)"

GLIDESLOPE = "glideslope"
FLARE = "flare"


@dataclass(frozen=True, slots=True)
class Command:
    """The command generator's output at one instant (paper eq. 2.2)."""

    h_cmd_ft: float
    hdot_cmd_fps: float
    mode: str  # GLIDESLOPE or FLARE
    gamma_gs_deg: float  # glideslope angle in force, positive descending
    tau_x_ft: float = 0.0  # flare distance constant in force (0 on the glideslope)


@dataclass(frozen=True, slots=True)
class Observation:
    """What a controller sees: the perturbation state of the plant plus the command."""

    t_s: float
    dalpha_deg: float
    q_dps: float
    dtheta_deg: float
    x_ft: float
    h_ft: float
    hdot_fps: float
    xdot_fps: float
    cmd: Command
    airspeed_fps: float | None = None  # true airspeed where the plant has it (JSBSim); None:
    #                                    the plant holds it at V (the paper's linear model)


class Controller(Protocol):
    """A longitudinal controller: elevator perturbation from an observation.

    The same object flies the linear plant and JSBSim unchanged. Optional: ``period_s`` (a
    design sample time, the runner holds the output between calls), ``extra_columns`` with
    ``extras()`` (floats the runner logs after the plant's columns, each period) and ``info()``
    (a dict merged into the run's summary).
    """

    name: str

    def reset(self) -> None:
        """Clear internal state (integrators, filters) before a run."""

    def __call__(self, obs: Observation, dt_s: float) -> float:
        """Return ``de_deg`` (see module docstring for the sign), ``dt_s`` since the last call."""
