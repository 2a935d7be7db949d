"""Gear bookkeeping for the JSBSim plant: which units are main gear, and the touchdown record.

The 737's ``<ground_reactions>`` lists ``Nose Gear``, ``Left Main Gear``, ``Right Main Gear``
(all ``BOGEY``), in that order, so ``gear/unit[0]`` is the nose and units 1 and 2 the mains.
:func:`classify_gear` does not hard-code this: it reads the contact types from the loaded
model's XML and calls a ``BOGEY`` unit *main* when it is aft of the CG (JSBSim's structural x
grows aft) and *nose* otherwise; ``STRUCTURE`` contacts (tail, wing tips) are neither.
"""

from __future__ import annotations

import warnings
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass, field
from pathlib import Path


@dataclass(frozen=True)
class GearLayout:
    """Indices of the gear units (``gear/unit[i]``) by role."""

    main: tuple[int, ...]
    nose: tuple[int, ...]
    structure: tuple[int, ...]
    names: tuple[str, ...]


def classify_gear(fdm, model_name: str) -> GearLayout:
    """Classify the loaded model's contact units into main gear, nose gear and structure.

    Raises
    ------
    RuntimeError
        The XML and the loaded model disagree on the number of units, or no main gear found.
    """
    xml = Path(fdm.get_full_aircraft_path()) / f"{model_name}.xml"
    gr = ET.parse(xml).getroot().find("ground_reactions")
    contacts = [] if gr is None else gr.findall("contact")
    ground = fdm.get_ground_reactions()
    n = ground.get_num_gear_units()
    if len(contacts) != n:
        raise RuntimeError(f"{xml}: {len(contacts)} <contact> elements but JSBSim has {n} units")
    with warnings.catch_warnings():  # jsbsim returns numpy.matrix (PendingDeprecationWarning)
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        x_cg = float(fdm.get_mass_balance().get_xyz_cg()[0, 0])  # structural frame, inches
        x_units = [float(ground.get_gear_unit(i).get_location()[0, 0]) for i in range(n)]
    main, nose, struct, names = [], [], [], []
    for i, c in enumerate(contacts):
        names.append(c.get("name", f"unit{i}"))
        if c.get("type", "BOGEY").upper() != "BOGEY":
            struct.append(i)
        elif x_units[i] >= x_cg:
            main.append(i)
        else:
            nose.append(i)
    if not main:
        raise RuntimeError(f"{xml}: no BOGEY contact aft of the CG (x = {x_cg:g} in)")
    return GearLayout(tuple(main), tuple(nose), tuple(struct), tuple(names))


@dataclass
class TouchdownRecord:
    """What the gear saw: first contact, bounces, loads. Units in the names.

    A *lift-off* is every main gear unit leaving the ground after the first main contact;
    it is a *bounce* (``bounced``, ``bounce_count``) when the mains stay off for at least the
    plant's ``bounce_min_s`` (strut rebound hops of a few steps are only lift-offs);
    ``nose_gear_first`` is true when a nose unit touched while no main unit was on the ground
    (a failure). Heights are ``h_ft`` (CG height above the resting-on-gear height).
    """

    touched_down: bool = False
    t_first_contact_s: float | None = None
    h_ft_at_contact: float | None = None
    main_gear_agl_ft_at_contact: float | None = None
    alpha_aero_deg_at_contact: float | None = None
    ground_speed_fps_at_contact: float | None = None
    airspeed_fps_at_contact: float | None = None
    sink_rate_fps_at_contact: float | None = None
    nose_gear_first: bool = False
    t_nose_contact_s: float | None = None
    bounced: bool = False
    bounce_count: int = 0
    liftoff_count: int = 0
    max_airborne_after_contact_s: float = 0.0
    max_bounce_h_ft: float = 0.0
    max_gear_force_lbs: float = 0.0
    max_normal_load_factor: float = 0.0
    rollout_s: float = 0.0
    rollout_time_flown_s: float = 0.0
    extra: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        d = asdict(self)
        d.update(d.pop("extra"))
        return d
