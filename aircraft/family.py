"""A family of aircraft files: one airframe linearized at several glideslope trims.

The index file (``aircraft/b737_gs_family.yaml``) is plain YAML::

    name: ...
    jsbsim: {model: '737'}                   # shared by every member
    condition: {vt_fps, h_agl_ft, flaps_norm, gear_down}   # shared part of the condition
    speedbrake_condition: {speedbrake_norm: 1.0, alpha_max_deg: 12.0}  # for speedbrake members
    members:
      - {gamma_deg: 2.0, file: b737_gs_2p0.yaml}           # trimmed at gamma = -2.0 deg
      - {gamma_deg: 7.0, file: b737_gs_7p0.yaml, speedbrake: true}

Each member is an ordinary aircraft file (it flies alone in any scenario); its user part
(``name``, ``description``, ``jsbsim``, ``condition``) is what :func:`member_header` makes
from the index, the rest is written by ``autoland linearize``
(:mod:`harness.jsbsim.linearize_family` regenerates and checks them all). ``gamma_deg`` is the
glideslope angle (positive descending); the member's trim flight-path angle is ``-gamma_deg``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from linear_model.validation import InputError, read_yaml
from schemas import validate
from schemas.aircraft import FamilyFile
from linear_model.paths import resolve_path

from .model import Aircraft, load_aircraft

@dataclass(frozen=True)
class Member:
    gamma_deg: float
    path: Path
    speedbrake: bool


@dataclass(frozen=True)
class Family:
    """A loaded index: members sorted by ``gamma_deg`` (strictly increasing)."""

    name: str
    path: Path
    raw: dict
    members: tuple[Member, ...]

    @property
    def gammas_deg(self) -> list[float]:
        return [m.gamma_deg for m in self.members]

    def aircraft(self) -> list[Aircraft]:
        """Every member's aircraft file, loaded and validated, in ``gamma_deg`` order."""
        out = []
        for m in self.members:
            ac = load_aircraft(m.path)
            if abs(ac.trim.gamma_deg + m.gamma_deg) > 1e-6:
                raise InputError(str(m.path), "trim.gamma_deg",
                                 f"{-m.gamma_deg:g} (the family index {self.path.name} says "
                                 f"gamma_deg {m.gamma_deg:g})", ac.trim.gamma_deg)
            out.append(ac)
        return out


def load_family(path: str | Path) -> Family:
    """Load and validate a family index; raises :class:`InputError` naming the file and key."""
    p = Path(path)
    file = str(p)
    raw = read_yaml(p, what="aircraft family")
    m = validate(FamilyFile, raw, file=file)
    members = tuple(Member(e.gamma_deg, resolve_path(e.file, kind="aircraft", file=file,
                                                     key=f"members[{i}].file"), e.speedbrake)
                    for i, e in enumerate(m.members))
    return Family(m.name, p, raw, members)


def member_header(fam: Family, m: Member) -> dict[str, Any]:
    """The user part of member ``m``'s aircraft file, from the index."""
    cond = dict(fam.raw["condition"])
    cond["gamma_deg"] = -m.gamma_deg
    if m.speedbrake:
        cond.update(fam.raw.get("speedbrake_condition", {}))
    return {
        "name": f"{fam.name}: {m.gamma_deg:g} deg glideslope",
        "description": (f"Member of {fam.path.name}: trimmed descending on a {m.gamma_deg:g} deg "
                        f"glideslope at {cond['h_agl_ft']:g} ft AGL, {cond['vt_fps']:g} ft/s"
                        + (", speedbrake out" if m.speedbrake else "") + "."),
        "jsbsim": dict(fam.raw["jsbsim"]),
        "condition": cond,
    }
