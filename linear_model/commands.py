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
``x_f`` (Saini and Balakrishnan 1997, eq. 2.2). ``hdot_cmd = (dh_cmd/dx) * xdot`` with the actual ground speed.

Steep glideslopes: the airframe's flight path follows pitch with a lag of about ``1/Z_w``
(2.3 s for the 737), so a flare whose time constant ``tau_x/V`` is much shorter cannot be
followed (at 7 deg from 50 ft it is 1.9 s). Giving ``tau_x_ft`` and ``h_f_ft = None`` keeps the
flare's time constant fixed and engages it at the tangent height
``h_f = tau_x (V tan g + hdot_TD) / V`` of the glideslope in force.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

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


def _of_n(v, n: int) -> np.ndarray:
    """``v`` as a float array of ``n``, for reading only: a scalar is broadcast (a read-only
    view), an array that already is one is returned as it is (the runner's per-period
    states: neither copy nor view)."""
    if type(v) is np.ndarray and v.dtype == np.float64 and v.shape == (n,):
        return v
    return np.broadcast_to(np.asarray(v, dtype=float), (n,))


def _first(v) -> float:
    """The one value of a one-aircraft argument (a float or an array of one), as a float."""
    return float(v[0]) if type(v) is np.ndarray else float(v)


def flare_command(k, sink_fps, tau_ft, x_f_ft, hdot_td_fps, x_ft):
    """``(h_cmd, dh_cmd/dx)`` of the eq. 2.2 flare, elementwise over arrays.

    ``h_cmd = k (sink exp(-(x - x_f)/tau) + hdot_TD)`` with ``k = h_f / (sink + hdot_TD)``;
    the one formula behind :class:`FlareLaw` and the batched :class:`CommandGenerator`.
    """
    e = np.exp(-(x_ft - x_f_ft) / tau_ft)
    return k * (sink_fps * e + hdot_td_fps), -k * sink_fps / tau_ft * e


@dataclass(frozen=True)
class FlareLaw:
    """The exponential flare of eq. 2.2 for one glideslope angle.

    Parameters
    ----------
    h_f_ft : float or ndarray
        Flare engagement height (ft).
    hdot_td_fps : float
        Touchdown sink rate aimed at (ft/s, negative).
    gamma_deg : float or ndarray
        Glideslope angle in force when the flare engages (deg, positive descending).
    v_fps : float
        Reference airspeed V (ft/s).
    x_f_ft : float or ndarray
        Along-track position where the flare engaged (ft).
    tau_x_ft : float or None
        Distance constant; ``None`` gives the tangent-to-glideslope value.

    With arrays (one value per aircraft, as the batched :class:`CommandGenerator` engages a
    period's flares) ``sink_fps``, ``tau_ft`` and ``k`` are arrays, elementwise the floats of
    one aircraft.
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
        if np.any(self.sink_fps + self.hdot_td_fps <= 0):
            raise ValueError("the glideslope sink rate V tan(gamma) must exceed -hdot_td_fps")

    @property
    def sink_fps(self):
        """Glideslope sink rate ``V tan(gamma)`` (ft/s, positive)."""
        s = self.v_fps * np.tan(np.radians(self.gamma_deg))
        return float(s) if np.ndim(s) == 0 else s

    @property
    def tau_ft(self) -> float:
        if self.tau_x_ft is not None:
            return self.tau_x_ft
        return self.h_f_ft * self.v_fps / (self.sink_fps + self.hdot_td_fps)

    @property
    def k(self) -> float:
        """``h_f / (V tan g + hdot_TD)``."""
        return self.h_f_ft / (self.sink_fps + self.hdot_td_fps)

    @property
    def x_td_ft(self) -> float:
        """Where the commanded path reaches h = 0."""
        return self.x_f_ft + self.tau_ft * float(np.log(self.sink_fps / -self.hdot_td_fps))

    def h_cmd(self, x_ft):
        return flare_command(self.k, self.sink_fps, self.tau_ft, self.x_f_ft,
                             self.hdot_td_fps, x_ft)[0]

    def dh_dx(self, x_ft):
        return flare_command(self.k, self.sink_fps, self.tau_ft, self.x_f_ft,
                             self.hdot_td_fps, x_ft)[1]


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
    change). With ``gamma_deg`` or ``aim_x_ft`` an array of N values the generator holds N
    aircraft (see module docstring): ``update`` takes and returns arrays and ``events`` is a
    list of N lists.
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
        self._scalar = np.ndim(self.gamma_deg) == 0 and np.ndim(self.aim_x_ft) == 0
        self.n = int(np.broadcast(np.asarray(self.gamma_deg), np.asarray(self.aim_x_ft)).size)
        self.reset()

    def reset(self) -> None:
        n = self.n
        self._gamma = np.broadcast_to(np.asarray(self.gamma_deg, dtype=float), (n,)).copy()
        self._tan = np.tan(np.radians(self._gamma))
        self._x_a = np.broadcast_to(np.asarray(self.aim_x_ft, dtype=float), (n,)).copy()
        self._h_a = np.zeros(n)
        self._pending = sorted(self.schedule, key=lambda c: -c.h_ft)
        self._next = np.zeros(n, dtype=int)  # index of each aircraft's next schedule entry
        self._in_flare = np.zeros(n, dtype=bool)
        # each aircraft's mode as the Command carries it, changed where a flare engages (a
        # string np.where per period cost as much as the rest of the command)
        self._mode = np.full(n, GLIDESLOPE, dtype=f"<U{max(len(FLARE), len(GLIDESLOPE))}")
        # the flare laws in force as arrays (placeholders where not in the flare)
        self._k, self._sink, self._x_f = np.zeros(n), np.zeros(n), np.zeros(n)
        self._tau = np.full(n, np.inf)
        self._events = [[] for _ in range(n)]
        self.events = self._events[0] if self._scalar else self._events
        self._h_f_one = None  # the one aircraft's flare height at its angle (_update_one)
        self._flare_one = None  # its flare law (k, sink, tau, x_f) as floats, once engaged

    def flare_height_ft(self, gamma_deg):
        """Engagement height: ``h_f_ft``, or the tangent height for ``tau_x_ft`` if it is None."""
        if self.h_f_ft is not None:
            return self.h_f_ft + 0.0 * np.asarray(gamma_deg, dtype=float)
        sink = self.v_fps * np.tan(np.radians(gamma_deg))
        return self.tau_x_ft * (sink + self.hdot_td_fps) / self.v_fps

    def update(self, t_s: float, x_ft, h_ft, xdot_fps, active=None) -> Command:
        """Advance mode logic with the aircraft at ``(x_ft, h_ft)`` and return the command.

        ``active`` (batch): a boolean mask of the aircraft whose mode logic may advance (the
        others, landed or failed, keep their mode); default all.
        """
        n = self.n
        if n == 1:  # one aircraft (JSBSim, a run of its own): floats, no masks
            h_cmd, hdot_cmd, tau = self._update_one(t_s, _first(x_ft), _first(h_ft),
                                                    _first(xdot_fps),
                                                    active is None or bool(_first(active)))
            if self._scalar:
                return Command(h_cmd, hdot_cmd, FLARE if self._in_flare[0] else GLIDESLOPE,
                               float(self._gamma[0]), tau)
            return self.arrays_of_one(h_cmd, hdot_cmd, tau)
        x, h, xdot = _of_n(x_ft, n), _of_n(h_ft, n), _of_n(xdot_fps, n)
        free = ~self._in_flare if active is None else ~self._in_flare & active
        # No aircraft free to change mode (all in the flare or done): no mode logic at all.
        any_free = np.count_nonzero(free) > 0
        for j, change in enumerate(self._pending if any_free else ()):
            switch = free & (self._next == j) & (h <= change.h_ft)
            if not np.count_nonzero(switch):  # cheaper than ndarray.any on a few aircraft
                continue
            for i in np.flatnonzero(switch):
                self._h_a[i] = self._h_a[i] - (x[i] - self._x_a[i]) * self._tan[i]
                self._x_a[i] = x[i]
                self._gamma[i] = change.gamma_deg
                self._tan[i] = np.tan(np.radians(self._gamma[i]))
                self._next[i] = j + 1
                self._events[i].append((t_s, "glideslope_change", float(x[i]), float(h[i])))
        if self.flare_enabled and any_free:
            h_f = self.flare_height_ft(self._gamma)
            engage = free & (h <= h_f)
            if np.count_nonzero(engage):  # the period's flares, one law of arrays
                self._engage(t_s, np.flatnonzero(engage), h_f, x, h)
        fl = self._in_flare
        n_fl = np.count_nonzero(fl)
        if n_fl < n:
            h_gs = self._h_a - (x - self._x_a) * self._tan
            hd_gs = -self._tan * xdot
        if n_fl == n:  # every aircraft in the flare (a single one, once it flares): no masks
            h_cmd, dh_dx = flare_command(self._k, self._sink, self._tau, self._x_f,
                                         self.hdot_td_fps, x)
            hdot_cmd, tau = dh_dx * xdot, self._tau.copy()
        elif n_fl:
            h_fl, dh_dx = flare_command(self._k, self._sink, self._tau, self._x_f,
                                        self.hdot_td_fps, x)
            h_cmd = np.where(fl, h_fl, h_gs)
            hdot_cmd = np.where(fl, dh_dx * xdot, hd_gs)
            tau = np.where(fl, self._tau, 0.0)
        else:
            h_cmd, hdot_cmd, tau = h_gs, hd_gs, np.zeros(n)
        if self._scalar:
            return Command(float(h_cmd[0]), float(hdot_cmd[0]), FLARE if fl[0] else GLIDESLOPE,
                           float(self._gamma[0]), float(tau[0]))
        return Command(h_cmd, hdot_cmd, self._mode.copy(), self._gamma.copy(), tau)

    def _engage(self, t_s: float, idx: np.ndarray, h_f: np.ndarray, x: np.ndarray,
                h: np.ndarray) -> None:
        """Engage the flare of aircraft ``idx`` (``h_f``, ``x``, ``h``: arrays over the batch)."""
        law = FlareLaw(h_f[idx], self.hdot_td_fps, self._gamma[idx], self.v_fps,
                       x_f_ft=x[idx], tau_x_ft=self.tau_x_ft)
        self._k[idx], self._sink[idx], self._tau[idx] = law.k, law.sink_fps, law.tau_ft
        self._x_f[idx] = law.x_f_ft
        self._in_flare[idx] = True
        self._mode[idx] = FLARE
        self._flare_one = None
        for i in idx:
            self._events[i].append((t_s, "flare", float(x[i]), float(h[i])))

    def update_one(self, t_s: float, x_ft: float, h_ft: float, xdot_fps: float
                   ) -> tuple[float, float, str, float, float]:
        """:meth:`update` of a generator of one aircraft, in floats: ``(h_cmd_ft,
        hdot_cmd_fps, mode, gamma_gs_deg, tau_x_ft)``, the fields of its :class:`Command`
        (the runner's one-aircraft loop; the same values, without the arrays)."""
        if self.n != 1:
            raise ValueError(f"update_one takes a generator of one aircraft, this one holds "
                             f"{self.n}: use update()")
        h_cmd, hdot_cmd, tau = self._update_one(t_s, x_ft, h_ft, xdot_fps, True)
        return (h_cmd, hdot_cmd, FLARE if self._in_flare[0] else GLIDESLOPE,
                float(self._gamma[0]), tau)

    def arrays_of_one(self, h_cmd_ft: float, hdot_cmd_fps: float, tau_x_ft: float) -> Command:
        """The :class:`Command` :meth:`update` returns for a generator of one aircraft (arrays
        of one), from the floats of its last :meth:`update_one`."""
        return Command(np.array((h_cmd_ft,)), np.array((hdot_cmd_fps,)), self._mode.copy(),
                       self._gamma.copy(), np.array((tau_x_ft,)))

    def _update_one(self, t_s: float, x: float, h: float, xdot: float, active: bool
                    ) -> tuple[float, float, float]:
        """:meth:`update` of a generator of one aircraft: ``(h_cmd, hdot_cmd, tau_x)``.

        The same operations in the same order as the batch (the glideslope in floats, whose
        products and sums round as float64 arrays do; the schedule and the engagement on the
        one-element arrays themselves; the flare's exponential by NumPy's ``exp`` on a float,
        the loop a one-element array runs), hence the same bits, at a fifth of the batch's
        cost for one aircraft.
        """
        free = active and not self._in_flare[0]
        if free:
            for j, change in enumerate(self._pending):
                if self._next[0] == j and h <= change.h_ft:
                    self._h_a[0] = self._h_a[0] - (x - self._x_a[0]) * self._tan[0]
                    self._x_a[0] = x
                    self._gamma[0] = change.gamma_deg
                    self._h_f_one = None
                    self._tan[0] = np.tan(np.radians(self._gamma[0]))
                    self._next[0] = j + 1
                    self._events[0].append((t_s, "glideslope_change", float(x), float(h)))
            if self.flare_enabled:
                h_f = self._h_f_one  # a function of the glideslope angle alone
                if h_f is None:
                    h_f = (self.h_f_ft + 0.0 * float(self._gamma[0]) if self.h_f_ft is not None
                           else float(self.flare_height_ft(self._gamma)[0]))
                    self._h_f_one = h_f
                if h <= h_f:
                    self._engage(t_s, np.zeros(1, dtype=np.intp), np.array((h_f,)),
                                 np.array((x,)), np.array((h,)))
        if self._in_flare[0]:
            law = self._flare_one
            if law is None:
                law = self._flare_one = (float(self._k[0]), float(self._sink[0]),
                                         float(self._tau[0]), float(self._x_f[0]))
            k, sink, tau, x_f = law
            h_fl, dh_dx = flare_command(k, sink, tau, x_f, self.hdot_td_fps, x)
            return float(h_fl), float(dh_dx) * xdot, tau
        tan = float(self._tan[0])
        return float(self._h_a[0]) - (x - float(self._x_a[0])) * tan, -tan * xdot, 0.0

    def select(self, idx: np.ndarray) -> None:
        """Keep only aircraft ``idx`` of a batch (the runner drops the ones that are done)."""
        for name in ("_gamma", "_tan", "_x_a", "_h_a", "_next", "_in_flare", "_mode", "_k",
                     "_sink", "_x_f", "_tau"):
            setattr(self, name, getattr(self, name)[idx])
        self._events = [self._events[i] for i in idx]
        self.events = self._events
        self.n = len(idx)
        self._h_f_one = self._flare_one = None

    def nominal_heights(self, x0_ft, h0_ft, xdot_fps, dt_s: float, n: int) -> np.ndarray:
        """Commanded heights along ``x = x0 + xdot t`` with perfect tracking, shape (n,) or
        (n, N) for a batch.

        Plant-independent: used to parameterise the altitude-dependent gust model so that
        both plants see the same gust series. Leaves this generator reset. Once every
        aircraft is on the ground in its last mode the remaining heights are 0.
        """
        self.reset()
        out = np.zeros((n, self.n))
        if self.n == 1:  # one aircraft: the generator's float path, the same bits
            x0, xd, h = _first(x0_ft), _first(xdot_fps), _first(h0_ft)
            step = xd * dt_s
            for k in range(n):
                x = x0 + step * k
                h = max(self._update_one(k * dt_s, x, h, xd, True)[0], 0.0)
                out[k, 0] = h
                if not h and self._settled():
                    break
            self.reset()
            return out[:, 0] if self._scalar else out
        x0 = np.broadcast_to(np.asarray(x0_ft, dtype=float), (self.n,))
        xdot = np.broadcast_to(np.asarray(xdot_fps, dtype=float), (self.n,))
        h = np.broadcast_to(np.asarray(h0_ft, dtype=float), (self.n,)).copy()
        for k in range(n):
            x = x0 + xdot * dt_s * k
            h = np.maximum(self._update_quiet(k * dt_s, x, h, xdot), 0.0)
            out[k] = h
            if not h.any() and self._settled():
                break
        self.reset()
        return out[:, 0] if self._scalar else out

    def _update_quiet(self, t, x, h, xdot) -> np.ndarray:
        scalar, self._scalar = self._scalar, False
        try:
            return self.update(t, x, h, xdot).h_cmd_ft
        finally:
            self._scalar = scalar

    def _settled(self) -> bool:
        """No mode change can happen any more (all in the flare, or no flare and no schedule)."""
        done_sched = bool(np.all(self._next >= len(self._pending)))
        return done_sched and (bool(self._in_flare.all()) or not self.flare_enabled)
