"""The paper's linear model (eq. 2.1) as a plant: RK4 at the scenario's integration step."""

from __future__ import annotations

import numpy as np

from aircraft import Aircraft
from linear_model.dynamics import model_for_aircraft

from .plants import Contact, InitialState, PlantEvent, PlantState

class LinearPlant:
    """Fixed-step RK4 on the 5-state model, elevator and gusts held over a controller period.

    Touchdown is ``h_ft`` crossing zero, interpolated linearly inside the integration step.
    The elevator is limited to the aircraft file's surface range around the trim deflection,
    as on JSBSim, so that saturation shows on both plants alike.
    """

    name = "linear"
    extra_columns: tuple[str, ...] = ()

    def __init__(self, aircraft: Aircraft, *, dt_s: float, wind_fps: float = 0.0):
        self.aircraft = aircraft
        self.model = model_for_aircraft(aircraft)
        self.dt_s = dt_s
        self.wind_fps = wind_fps
        e = aircraft.elevator
        self._de_lo = e.min_deg - aircraft.trim.elevator_deg
        self._de_hi = e.max_deg - aircraft.trim.elevator_deg
        self._state = PlantState()
        self._X = np.zeros(self.model.n)
        self._t = 0.0

    def reset(self, initial: InitialState) -> PlantState:
        self._X = np.array([initial.dalpha_deg, initial.q_dps, initial.dtheta_deg,
                            initial.x_ft, initial.h_ft], dtype=float)
        self._t = 0.0
        self._update_state(0.0)
        return self._state

    def _update_state(self, de_deg: float) -> None:
        s, X, m = self._state, self._X, self.model
        s.t_s = self._t
        s.dalpha_deg, s.q_dps, s.dtheta_deg, s.x_ft, s.h_ft = (float(v) for v in X)
        dX = m.derivative(X, np.array([de_deg]), np.zeros(2), self.wind_fps)
        s.xdot_fps, s.hdot_fps = float(dX[3]), float(dX[4])
        s.de_deg = de_deg

    def advance(self, de_deg: float, ug_fps: float, wg_fps: float,
                duration_s: float) -> PlantEvent | None:
        de = min(max(de_deg, self._de_lo), self._de_hi)
        u = np.array([de])
        gust = np.array([ug_fps, wg_fps])
        n = max(1, round(duration_s / self.dt_s))
        h = duration_s / n
        for _ in range(n):
            X0 = self._X
            X1 = self.model.rk4_step(X0, u, gust, h, self.wind_fps)
            if not np.all(np.isfinite(X1)):
                self._update_state(de)
                return PlantEvent("failure", reason="state became NaN/inf")
            if X1[4] <= 0.0 < X0[4]:
                f = X0[4] / (X0[4] - X1[4])
                self._X = X0 + f * (X1 - X0)
                self._t += float(f) * h
                self._update_state(de)
                return PlantEvent("touchdown", contact=self._contact())
            self._X = X1
            self._t += h
        self._update_state(de)
        return None

    def _contact(self) -> Contact:
        s = self._state
        return Contact(t_s=s.t_s, x_ft=s.x_ft, xdot_fps=s.xdot_fps, hdot_fps=s.hdot_fps,
                       dtheta_deg=s.dtheta_deg,
                       theta_deg=s.dtheta_deg + self.aircraft.trim.theta_deg,
                       airspeed_fps=self.model.v_fps)

    @property
    def state(self) -> PlantState:
        return self._state

    def extras(self) -> tuple[float, ...]:
        return ()

    def info(self) -> dict:
        ev = self.model.short_period_and_phugoid()
        return {"plant": "linear", "integrator": "rk4", "dt_s": self.dt_s,
                "v_fps": self.model.v_fps,
                "eigenvalues": [[float(e.real), float(e.imag)] for e in ev]}

    def close(self) -> None:
        pass

