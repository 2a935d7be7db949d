"""The plant interface the runner drives, and the registry of plants by name.

A plant advances the aircraft by one controller period with the elevator held and the gust
held, and reports the perturbation state in the units of :mod:`linear_model.signals`. Every
plant logs the same core columns; a plant may add its own (``extra_columns``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np


@dataclass(frozen=True, slots=True)
class InitialState:
    """Initial perturbation state (paper section 2.2 defaults)."""

    dalpha_deg: float
    q_dps: float
    dtheta_deg: float
    x_ft: float
    h_ft: float


@dataclass(slots=True)
class PlantState:
    """The plant's state after a step, in the units of :mod:`linear_model.signals`."""

    t_s: float = 0.0
    dalpha_deg: float = 0.0
    q_dps: float = 0.0
    dtheta_deg: float = 0.0
    x_ft: float = 0.0
    h_ft: float = 0.0
    hdot_fps: float = 0.0
    xdot_fps: float = 0.0
    de_deg: float = 0.0  # elevator perturbation actually applied (after limits)
    airspeed_fps: float | None = None  # true airspeed (JSBSim); None: held at V (linear)


@dataclass(frozen=True, slots=True)
class Contact:
    """First main-gear (or h = 0) contact: the raw touchdown values."""

    t_s: float
    x_ft: float
    xdot_fps: float  # ground speed
    hdot_fps: float  # sink rate, negative descending
    dtheta_deg: float  # pitch perturbation from trim (the benchmark's theta)
    theta_deg: float  # absolute pitch attitude
    airspeed_fps: float


@dataclass(frozen=True, slots=True)
class PlantEvent:
    """Something that ends (or changes) the run, reported by ``Plant.advance``.

    ``kind`` is ``"touchdown"`` (with ``contact``) or ``"failure"`` (with ``reason``: stall,
    nose-first ground strike, NaN, ...). The runner decides what to do with it.
    """

    kind: str
    contact: Contact | None = None
    reason: str = ""


@dataclass(slots=True)
class BatchState:
    """The states of N aircraft: the fields of :class:`PlantState` as arrays of N."""

    t_s: np.ndarray
    dalpha_deg: np.ndarray
    q_dps: np.ndarray
    dtheta_deg: np.ndarray
    x_ft: np.ndarray
    h_ft: np.ndarray
    hdot_fps: np.ndarray
    xdot_fps: np.ndarray
    de_deg: np.ndarray
    airspeed_fps: np.ndarray | None = None  # true airspeed (JSBSim); None: held at V (linear)

    def one(self, i: int) -> PlantState:
        """Aircraft ``i``'s state (the runner's divergence test of a single aircraft, each
        period: spelled out rather than a loop over the fields)."""
        v = self.airspeed_fps
        return PlantState(float(self.t_s[i]), float(self.dalpha_deg[i]), float(self.q_dps[i]),
                          float(self.dtheta_deg[i]), float(self.x_ft[i]), float(self.h_ft[i]),
                          float(self.hdot_fps[i]), float(self.xdot_fps[i]),
                          float(self.de_deg[i]), None if v is None else float(v[i]))


@dataclass
class BatchEvents:
    """What one ``advance`` of a batch reported: per aircraft, like :class:`PlantEvent`."""

    contacts: dict[int, Contact] = field(default_factory=dict)  # touchdowns
    failures: dict[int, str] = field(default_factory=dict)  # reasons

    def event(self, i: int) -> PlantEvent | None:
        if i in self.failures:
            return PlantEvent("failure", reason=self.failures[i])
        if i in self.contacts:
            return PlantEvent("touchdown", contact=self.contacts[i])
        return None


class BatchPlant(Protocol):
    """N aircraft advanced together (see :class:`harness.linear_plant.LinearBatchPlant`).

    The runner drives the linear plant's batch through this interface; a one-aircraft
    :class:`Plant` (JSBSim) is flown by the runner's one-aircraft body instead. ``live`` masks the aircraft still
    flying: the others are not advanced and keep their state.
    """

    name: str
    extra_columns: tuple[str, ...]

    def reset(self, initials: list[InitialState]) -> BatchState:
        """Place aircraft i at ``initials[i]``, t = 0."""

    def advance(self, de_deg: np.ndarray, ug_fps: np.ndarray, wg_fps: np.ndarray,
                duration_s: float, live: np.ndarray) -> BatchEvents:
        """Fly ``duration_s`` with each live aircraft's elevator and gust held."""

    @property
    def state(self) -> BatchState:
        """The current states (arrays updated in place or replaced: copy to keep)."""

    def extras(self, i: int) -> tuple[float, ...]:
        """Aircraft i's current ``extra_columns``."""

    def info(self) -> dict:
        """Run metadata for the log sidecar (the same for every aircraft)."""

    def close(self) -> None:
        """Release resources."""


class Plant(Protocol):
    """A longitudinal plant. See :class:`harness.linear_plant.LinearPlant` for the reference."""

    name: str
    extra_columns: tuple[str, ...]

    def reset(self, initial: InitialState) -> PlantState:
        """Place the aircraft at ``initial`` (perturbations from the trim point), t = 0."""

    def advance(self, de_deg: float, ug_fps: float, wg_fps: float,
                duration_s: float) -> PlantEvent | None:
        """Fly ``duration_s`` with elevator perturbation and gust held; return an event or None."""

    @property
    def state(self) -> PlantState:
        """The current state (the same object each call may be reused: copy to keep)."""

    def extras(self) -> tuple[float, ...]:
        """Current values of ``extra_columns``.

        A plant may name some of them ``interval_columns``: values of the interval a row
        starts (as the row's command and gust are), which the runner takes from
        ``interval_extras()`` after :meth:`advance` has flown it (the JSBSim total wind).
        """

    def info(self) -> dict:
        """Run metadata for the log sidecar (trim point, versions, settings)."""

    def close(self) -> None:
        """Release resources."""
