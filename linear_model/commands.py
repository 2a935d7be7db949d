"""Altitude commands of paper eq. 2.2: glideslope, exponential flare, glideslope schedule.

Glideslope: ``h_cmd = h_a - (x - x_a) tan(gamma)``; the first path is anchored at the aim
point ``(aim_x_ft, 0)``, by default the runway frame origin (the paper's
``h_cmd = -x tan gamma``).

Glideslope change (paper Fig. 8): when the aircraft's height first falls to ``h_ft`` of a
schedule entry, the new angle takes over from the *commanded* point at that instant,
``(x_s, h_cmd_old(x_s))``: the command stays continuous, only its slope changes, and the aim
point moves to ``x_s + h_cmd_old(x_s) / tan(gamma_new)``. This is the paper's "simulation
continued with the initial conditions that prevail at that altitude".

Flare: engaged when ``h <= h_f`` (latched), at ``x_f`` = the aircraft's x at engagement::

    h_cmd = h_f / (V tan g + hdot_TD) * [V tan g * exp(-(x - x_f)/tau_x) + hdot_TD]

with ``hdot_TD < 0`` the touchdown sink rate aimed at. By default
``tau_x = h_f V / (V tan g + hdot_TD)``, which makes the flare tangent to the glideslope at
``x_f`` (FACTS section 2). ``hdot_cmd = (dh_cmd/dx) * xdot`` with the actual ground speed.

Steep glideslopes: the airframe's flight path follows pitch with a lag of about ``1/Z_w``
(2.3 s for the 737), so a flare whose time constant ``tau_x/V`` is much shorter cannot be
followed (at 7 deg from 50 ft it is 1.9 s). Giving ``tau_x_ft`` and ``h_f_ft = None`` keeps the
flare's time constant fixed and engages it at the tangent height
``h_f = tau_x (V tan g + hdot_TD) / V`` of the glideslope in force.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .signals import FLARE, GLIDESLOPE, Command

#: The parameters that define a flare law (scenario ``flare:``, checkpoint metadata ``flare``).
FLARE_LAW_KEYS = ("h_f_ft", "tau_x_ft", "hdot_td_fps")


def flare_law_difference(design: dict, flown: dict, *, rtol: float = 1e-9) -> str | None:
    """The first key of :data:`FLARE_LAW_KEYS` on which two flare laws differ, or None.

    ``None`` values (``h_f_ft`` with a fixed ``tau_x_ft``; ``tau_x_ft`` for the tangent flare)
    must match ``None``.
    """
    for k in FLARE_LAW_KEYS:
        a, b = design.get(k), flown.get(k)
        if (a is None) != (b is None):
            return k
        if a is not None and abs(float(a) - float(b)) > rtol * max(1.0, abs(float(a))):
            return k
    return None


@dataclass(frozen=True)
class FlareLaw:
    """The exponential flare of eq. 2.2 for one glideslope angle.

    Parameters
    ----------
    h_f_ft : float
        Flare engagement height (ft).
    hdot_td_fps : float
        Touchdown sink rate aimed at (ft/s, negative).
    gamma_deg : float
        Glideslope angle in force when the flare engages (deg, positive descending).
    v_fps : float
        Reference airspeed V (ft/s).
    x_f_ft : float
        Along-track position where the flare engaged (ft).
    tau_x_ft : float or None
        Distance constant; ``None`` gives the tangent-to-glideslope value.
    """

    h_f_ft: float
    hdot_td_fps: float
    gamma_deg: float
    v_fps: float
    x_f_ft: float = 0.0
    tau_x_ft: float | None = None

    def __post_init__(self):
        if not self.hdot_td_fps < 0:
            raise ValueError(f"hdot_td_fps must be < 0 (a sink rate), got {self.hdot_td_fps}")
        if self.sink_fps + self.hdot_td_fps <= 0:
            raise ValueError("the glideslope sink rate V tan(gamma) must exceed -hdot_td_fps")

    @property
    def sink_fps(self) -> float:
        """Glideslope sink rate ``V tan(gamma)`` (ft/s, positive)."""
        return self.v_fps * math.tan(math.radians(self.gamma_deg))

    @property
    def tau_ft(self) -> float:
        if self.tau_x_ft is not None:
            return self.tau_x_ft
        return self.h_f_ft * self.v_fps / (self.sink_fps + self.hdot_td_fps)

    @property
    def x_td_ft(self) -> float:
        """Where the commanded path reaches h = 0."""
        return self.x_f_ft + self.tau_ft * math.log(self.sink_fps / -self.hdot_td_fps)

    def h_cmd(self, x_ft: float) -> float:
        k = self.h_f_ft / (self.sink_fps + self.hdot_td_fps)
        return k * (self.sink_fps * math.exp(-(x_ft - self.x_f_ft) / self.tau_ft)
                    + self.hdot_td_fps)

    def dh_dx(self, x_ft: float) -> float:
        k = self.h_f_ft / (self.sink_fps + self.hdot_td_fps)
        return -k * self.sink_fps / self.tau_ft * math.exp(-(x_ft - self.x_f_ft) / self.tau_ft)


@dataclass(frozen=True)
class GlideslopeChange:
    """Switch to ``gamma_deg`` when the aircraft's height first falls to ``h_ft``."""

    h_ft: float
    gamma_deg: float


@dataclass
class CommandGenerator:
    """Glideslope with an optional altitude schedule, then the flare, as one stateful object.

    Call :meth:`reset` before a run and :meth:`update` once per controller period.
    ``events`` collects ``(t_s, name, x_ft, h_ft)`` for the log (flare engage, glideslope
    change).
    """

    gamma_deg: float
    v_fps: float
    h_f_ft: float | None = 50.0
    hdot_td_fps: float = -2.5
    tau_x_ft: float | None = None
    schedule: tuple[GlideslopeChange, ...] = ()
    flare_enabled: bool = True
    aim_x_ft: float = 0.0
    events: list = field(default_factory=list, init=False)

    def __post_init__(self):
        self.reset()

    def reset(self) -> None:
        self._gamma = self.gamma_deg
        self._x_a, self._h_a = self.aim_x_ft, 0.0
        self._pending = sorted(self.schedule, key=lambda c: -c.h_ft)
        self._flare: FlareLaw | None = None
        self.events = []

    @property
    def flare(self) -> FlareLaw | None:
        return self._flare

    def _glideslope_h(self, x_ft: float) -> float:
        return self._h_a - (x_ft - self._x_a) * math.tan(math.radians(self._gamma))

    def flare_height_ft(self, gamma_deg: float) -> float:
        """Engagement height: ``h_f_ft``, or the tangent height for ``tau_x_ft`` if it is None."""
        if self.h_f_ft is not None:
            return self.h_f_ft
        sink = self.v_fps * math.tan(math.radians(gamma_deg))
        return self.tau_x_ft * (sink + self.hdot_td_fps) / self.v_fps

    def update(self, t_s: float, x_ft: float, h_ft: float, xdot_fps: float) -> Command:
        """Advance mode logic with the aircraft at ``(x_ft, h_ft)`` and return the command."""
        if self._flare is None:
            while self._pending and h_ft <= self._pending[0].h_ft:
                change = self._pending.pop(0)
                self._h_a, self._x_a = self._glideslope_h(x_ft), x_ft
                self._gamma = change.gamma_deg
                self.events.append((t_s, "glideslope_change", x_ft, h_ft))
            h_f = self.flare_height_ft(self._gamma)
            if self.flare_enabled and h_ft <= h_f:
                self._flare = FlareLaw(h_f, self.hdot_td_fps, self._gamma, self.v_fps,
                                       x_f_ft=x_ft, tau_x_ft=self.tau_x_ft)
                self.events.append((t_s, "flare", x_ft, h_ft))
        if self._flare is not None:
            f = self._flare
            return Command(f.h_cmd(x_ft), f.dh_dx(x_ft) * xdot_fps, FLARE, self._gamma, f.tau_ft)
        tan_g = math.tan(math.radians(self._gamma))
        return Command(self._glideslope_h(x_ft), -tan_g * xdot_fps, GLIDESLOPE, self._gamma)

    def nominal_heights(self, x0_ft: float, h0_ft: float, xdot_fps: float, dt_s: float,
                        n: int) -> list[float]:
        """Commanded heights along ``x = x0 + xdot t`` with perfect tracking (n samples).

        Plant-independent: used to parameterise the altitude-dependent gust model so that
        both plants see the same gust series. Leaves this generator reset.
        """
        self.reset()
        out, h = [], h0_ft
        for k in range(n):
            x = x0_ft + xdot_fps * dt_s * k
            h = max(self.update(k * dt_s, x, h, xdot_fps).h_cmd_ft, 0.0)
            out.append(h)
        self.reset()
        return out
