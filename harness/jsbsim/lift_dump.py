"""Gust lift alleviation with the flight spoilers (``jsbsim: {lift_dump: flare}``).

In strong horizontal turbulence the touchdown sink rate is set less by the elevator loop than
by the airspeed gust's lift: a headwind gust adds ``2 du/V`` of lift in a few tenths of a
second, the aircraft balloons, the design pitches down to regain its path, and the tailwind
half of the gust then drops it onto the runway (issue 10: 61 of the 66 JSBSim misses of
``dhp_best`` were ``hdot_TD < -3 ft/s``, most at W20 > 20 ft/s). The elevator cannot follow a
gust that fast; a spoiler can (the 737 model's flight spoilers move their whole lift span in
0.06 s).

The function is one-sided and needs no bias: it only ever *removes* lift, when the lift at
the current angle of attack, ``L ~ k_ge V^2`` (``k_ge`` the ground-effect lift factor, ``V``
the true airspeed, gust included), rises above its low-passed value ``L_lp``
(first order, time constant ``tau_s``)::

    p = clip((1 - L_lp / L) / k_sb, 0, p_span)

so that ``L (1 - k_sb p) = L_lp`` while it acts. ``k_sb`` and ``p_span`` are the model's
spoiler lift map (:data:`SPOILER_LIFT`): the JSBSim 737's ``aero/function/kCLsb`` falls
linearly from 1 at position 0 to 0.85 at 0.1 and stays there, so ``k_sb = 1.5`` per unit
position over a span of 0.1 (beyond it a spoiler adds only drag). Slow changes (the flare's
speed schedule, the autothrottle) pass through the low-pass and are left alone. A spoiler
that starts deflected (the steep trims) is not touched: the plant commands the larger of the
speedbrake logic's command and this one. Off after touchdown.

This is a property of the plant's systems, like the autothrottle, not of the controller: the
linear plant has no spoilers, so on it the option does not exist. The idea is the gust load
alleviation of fly-by-wire airliners (spoilers raised on an up-gust); here it acts on lift,
not wing-root load, and only as far as this model's spoiler table is right.
"""

from __future__ import annotations

#: Spoiler lift map per JSBSim model: (lift fraction lost per unit position, position span
#: over which the loss grows). The 737: ``aero/function/kCLsb`` in ``aircraft/737/737.xml``
#: (1.0 at 0, 0.85 at 0.1); ``tests/test_lift_dump.py`` reads it back through JSBSim.
SPOILER_LIFT: dict[str, tuple[float, float]] = {"737": (1.5, 0.1)}

PHASES = ("off", "flare", "always")


class LiftDump:
    """One-sided spoiler lift hold (see the module docstring for the law).

    Parameters
    ----------
    model : str
        JSBSim model name; must have a :data:`SPOILER_LIFT` entry unless ``phase`` is off.
    phase : {"off", "flare", "always"}
        When the spoilers may act: never, in the flare, or from t = 0 (never after touchdown).
    tau_s : float
        Time constant of the lift reference's low-pass (s).
    lift0_ft2ps2 : float
        The trim's ``k_ge V^2`` (ft^2/s^2), the low-pass's initial value.
    """

    __slots__ = ("phase", "tau_s", "k_sb", "span", "lift_lp_ft2ps2", "cmd")

    def __init__(self, model: str, phase: str, tau_s: float, lift0_ft2ps2: float):
        if phase not in PHASES:
            raise ValueError(f"lift_dump phase {phase!r}: expected one of {PHASES}")
        if phase != "off" and model not in SPOILER_LIFT:
            raise ValueError(f"no spoiler lift map for JSBSim model {model!r} "
                             f"(known: {sorted(SPOILER_LIFT)})")
        self.phase = phase
        self.tau_s = float(tau_s)
        self.k_sb, self.span = SPOILER_LIFT.get(model, (1.0, 0.0))
        self.lift_lp_ft2ps2 = float(lift0_ft2ps2)
        self.cmd = 0.0

    def update(self, lift_ft2ps2: float, dt_s: float, *, flare: bool, touched: bool) -> float:
        """Advance the low-pass by ``dt_s`` (s) and return the spoiler command (0..span).

        ``lift_ft2ps2`` is ``k_ge V^2`` now (ft^2/s^2).
        """
        lp = self.lift_lp_ft2ps2 + min(dt_s / self.tau_s, 1.0) * (lift_ft2ps2
                                                                 - self.lift_lp_ft2ps2)
        self.lift_lp_ft2ps2 = lp
        on = not touched and (self.phase == "always" or (self.phase == "flare" and flare))
        if not on or lift_ft2ps2 <= lp:
            self.cmd = 0.0
        else:
            self.cmd = min((1.0 - lp / lift_ft2ps2) / self.k_sb, self.span)
        return self.cmd
