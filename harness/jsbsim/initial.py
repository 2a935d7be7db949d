"""Where a JSBSim landing starts: the initial state as JSBSim ``ic/`` properties.

The controllers' state is a perturbation from the trim; JSBSim's initial condition is absolute.
:func:`initial_conditions` maps one onto the other for a runway along true north (``psi = 0``)
and a constant along-track wind ``W`` (ft/s, + tailwind), so that the aircraft starts with the
airspeed of the trim, as on the linear plant.

With the trim's inertial alpha ``alpha0`` and pitch ``theta0`` (deg) and the perturbations
``dalpha``, ``dtheta`` of :class:`harness.plants.InitialState`:

.. math::

    \\theta = \\theta_0 + d\\theta, \\quad \\alpha_i = \\alpha_0 + d\\alpha, \\quad
    \\gamma_i = \\theta - \\alpha_i

The ground-relative velocity ``v_g`` along the inertial flight path ``gamma_i`` is the one whose
air-relative speed is the trim's ``V`` with the horizontal wind ``W``:
``|v_g (cos gamma_i, sin gamma_i) - (W, 0)| = V``, i.e.

.. math::

    v_g = W \\cos\\gamma_i + \\sqrt{V^2 - (W \\sin\\gamma_i)^2}

and the body velocities are ``u = v_g cos(alpha_i)``, ``w = v_g sin(alpha_i)`` (ground-relative,
so the inertial alpha is ``atan2(w, u) = alpha_i``). The wind goes in as JSBSim's IC wind
(``ic/vw-mag-fps``, ``ic/vw-dir-deg`` 0 or 180), so the airspeed is ``V`` at t = 0 and the
ground speed ``V + W`` in level flight. The height is the CG height AGL.
"""

from __future__ import annotations

import math

from harness.plants import InitialState

D2R = math.pi / 180.0


def initial_conditions(initial: InitialState, *, alpha0_deg: float, theta0_deg: float,
                       v_fps: float, wind_fps: float, h_cg_ft: float) -> dict[str, float]:
    """The ``ic/`` properties of ``initial`` on top of the trim, in the order they are set.

    Parameters
    ----------
    initial : InitialState
        Perturbations from the trim (``dalpha_deg``, ``q_dps``, ``dtheta_deg``); its ``h_ft``
        and ``x_ft`` are used by the caller (``h_cg_ft``, the runway frame).
    alpha0_deg, theta0_deg : float
        The trim's inertial angle of attack and pitch attitude (deg).
    v_fps : float
        The trim's true airspeed (ft/s), kept at t = 0.
    wind_fps : float
        Constant along-track wind (ft/s, + tailwind); ``|wind_fps| < v_fps``.
    h_cg_ft : float
        CG height above ground (ft).
    """
    th = (theta0_deg + initial.dtheta_deg) * D2R
    ai = (alpha0_deg + initial.dalpha_deg) * D2R
    gi = th - ai
    V, W = v_fps, wind_fps
    vg = W * math.cos(gi) + math.sqrt(V * V - (W * math.sin(gi)) ** 2)
    return {
        "ic/psi-true-deg": 0.0,
        "ic/phi-deg": 0.0,
        "ic/theta-rad": th,
        "ic/vw-mag-fps": abs(W),
        "ic/vw-dir-deg": 0.0 if W >= 0.0 else 180.0,
        "ic/u-fps": vg * math.cos(ai),
        "ic/v-fps": 0.0,
        "ic/w-fps": vg * math.sin(ai),
        "ic/p-rad_sec": 0.0,
        "ic/q-rad_sec": initial.q_dps * D2R,
        "ic/r-rad_sec": 0.0,
        "ic/h-agl-ft": h_cg_ft,
    }


def place(fdm, ic: dict[str, float]) -> None:
    """Write ``ic`` (:func:`initial_conditions`) and run JSBSim's initial condition.

    ``run_ic`` keeps the controls (pitch trim, throttle) the trim left, and resets the wind:
    the caller sets the flight's wind afterwards.
    """
    for name, value in ic.items():
        fdm[name] = value
    fdm.run_ic()
