"""The paper's linear model (eq. 2.1) as a plant: RK4 at the scenario's integration step.

:class:`LinearBatchPlant` flies N aircraft at once (the runner's batch, also for one
aircraft); :class:`LinearPlant` is the one-aircraft :class:`harness.plants.Plant` view of it.
"""

from __future__ import annotations

import numpy as np

from aircraft import Aircraft
from linear_model.dynamics import model_for_aircraft

from harness.plants import BatchEvents, BatchState, Contact, InitialState, PlantEvent, PlantState


class _MatVec:
    """``M @ X`` for X of shape (n, N), summed column by column in a fixed order.

    Elementwise on purpose: BLAS may sum in an order that depends on N, and the batch must
    give each aircraft the bits it gets alone. Zero columns are skipped, unit columns added.
    Which columns are which is worked out once per matrix (it was a third of each product's
    time, every period).
    """

    def __init__(self, M: np.ndarray):
        self.rows = M.shape[0]
        self.terms: list[tuple[int, np.ndarray | None]] = []  # (column, its (n, 1) or None)
        for j in range(M.shape[1]):
            col = M[:, j]
            if not col.any():
                continue
            unit = (self.terms and M.shape[0] == M.shape[1] and col[j] == 1.0
                    and np.count_nonzero(col) == 1)
            self.terms.append((j, None if unit else col[:, None]))

    def __call__(self, X: np.ndarray) -> np.ndarray:
        if not self.terms:
            return np.zeros((self.rows, X.shape[1]))
        (j0, c0), *rest = self.terms
        out = c0 * X[j0]
        for j, col in rest:
            if col is None:
                out[j] = out[j] + X[j]
            else:
                out = out + col * X[j]
        return out


def _matvec(M: np.ndarray, X: np.ndarray) -> np.ndarray:
    """``M @ X`` of :class:`_MatVec`, for a matrix used once."""
    return _MatVec(M)(X)


#: Below this height (ft) every RK4 step is taken (touchdown search); above it a period whose
#: end is still above ground is one composed step. 20 ft is > 100 periods of the glideslope
#: sink rate, so no aircraft can cross zero and come back within a period above it.
NEAR_GROUND_FT = 20.0


class LinearBatchPlant:
    """Fixed-step RK4 on the 5-state model for N aircraft, elevator and gusts held over a
    controller period.

    Each RK4 step is ``X+ = M X + N F`` (:meth:`LongitudinalModel.rk4_maps`, inputs held).
    Touchdown is ``h_ft`` crossing zero, interpolated linearly inside the integration step.
    The elevator is limited to the aircraft file's surface range around the trim deflection,
    as on JSBSim, so that saturation shows on both plants alike. ``wind_fps``: one constant
    along-track wind per aircraft (or one for all).
    """

    name = "linear"
    extra_columns: tuple[str, ...] = ()

    def __init__(self, aircraft: Aircraft, *, dt_s: float, wind_fps=0.0):
        self.aircraft = aircraft
        self.model = model_for_aircraft(aircraft)
        self.dt_s = dt_s
        self.wind_fps = np.atleast_1d(np.asarray(wind_fps, dtype=float))
        e = aircraft.elevator
        self._de_lo = e.min_deg - aircraft.trim.elevator_deg
        self._de_hi = e.max_deg - aircraft.trim.elevator_deg
        self._maps: dict[tuple, tuple[np.ndarray, ...]] = {}
        m = self.model
        self._ix, self._ih = m.n - 2, m.n - 1
        self._A_xh = _MatVec(m.A[self._ix:self._ih + 1])  # the x and h rows

    def reset(self, initials: list[InitialState]) -> BatchState:
        self._X = np.array([[i.dalpha_deg, i.q_dps, i.dtheta_deg, i.x_ft, i.h_ft]
                            for i in initials], dtype=float).T.copy()
        n = self._X.shape[1]
        self._wind = np.broadcast_to(self.wind_fps, (n,)).copy()
        # the drift c with the along-track wind, per aircraft
        self._cw = np.repeat(self.model.c[:, None], n, axis=1)
        self._cw[self._ix] = self._cw[self._ix] + self._wind
        self._t = np.zeros(n)
        self._de = np.zeros(n)
        self._maps = {}  # the drift term depends on the aircraft's winds
        self._state = self._make_state()
        return self._state

    def _rates(self, X: np.ndarray, de: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Ground speed and sink rate: the x and h rows of the derivative (no gust terms)."""
        m, ix, ih = self.model, self._ix, self._ih
        d = self._A_xh(X) + m.B[ix:ih + 1, :1] * de + self._cw[ix:ih + 1]
        return d[0], d[1]

    def _make_state(self) -> BatchState:
        X = self._X
        xdot, hdot = self._rates(X, self._de)
        return BatchState(self._t.copy(), X[0].copy(), X[1].copy(), X[2].copy(), X[3].copy(),
                          X[4].copy(), hdot, xdot, self._de.copy())

    def _rk4(self, h: float, n_sub: int):
        """RK4 step maps at h and their composition over n_sub steps (inputs held), the
        matrices as :class:`_MatVec` products."""
        key = (h, n_sub)
        if key not in self._maps:
            M, N = self.model.rk4_maps(h)
            Mp, Np = np.eye(self.model.n), np.zeros_like(N)
            for _ in range(n_sub):
                Mp, Np = M @ Mp, M @ Np + N
            m = self.model
            self._maps[key] = (_MatVec(M), _MatVec(N), _MatVec(Mp), Np @ m.B[:, :1], Np @ m.G,
                               _matvec(Np, self._cw))
        return self._maps[key]

    def advance(self, de_deg, ug_fps, wg_fps, duration_s: float, live) -> BatchEvents:
        """Fly ``duration_s`` in RK4 steps of about ``dt_s``, inputs held.

        An aircraft at least :data:`NEAR_GROUND_FT` above the ground whose height stays
        positive over the period goes in one step of the composed map ``M^n`` (the same
        RK4 steps, rounded once); near the ground every RK4 step is taken, to find the
        step in which ``h`` crosses zero and interpolate the touchdown inside it.
        """
        m = self.model
        live = np.asarray(live, dtype=bool)
        de = np.where(live, np.minimum(np.maximum(de_deg, self._de_lo), self._de_hi), self._de)
        n_sub = max(1, round(duration_s / self.dt_s))
        h = duration_s / n_sub
        M, N, Mp, NpB, NpG, Npc = self._rk4(h, n_sub)
        X, t = self._X, self._t
        ih = self._ih
        ev = BatchEvents()
        with np.errstate(all="ignore"):
            Xp = Mp(X) + NpB * de + NpG[:, :1] * ug_fps + NpG[:, 1:2] * wg_fps + Npc
            near = live & ((Xp[ih] <= 0.0) | (X[ih] < NEAR_GROUND_FT))
            t_end = t
            for _ in range(n_sub):
                t_end = t_end + h
            X = np.where(live & ~near, Xp, X)
            t = np.where(live, t_end, t)
            idx = np.flatnonzero(near)
            if idx.size:
                Xs, ts = self._X[:, idx], self._t[idx]
                F = (m.B[:, :1] * de[idx] + m.G[:, :1] * ug_fps[idx] + m.G[:, 1:2] * wg_fps[idx]
                     + self._cw[:, idx])
                NF = N(F)
                act = np.ones(idx.size, dtype=bool)
                for _ in range(n_sub):
                    X1 = M(Xs) + NF
                    td = act & (X1[ih] <= 0.0) & (Xs[ih] > 0.0)
                    X1 = np.where(act, X1, Xs)
                    t0, ts = ts, np.where(act, ts + h, ts)
                    for j in np.flatnonzero(td):
                        f = Xs[ih, j] / (Xs[ih, j] - X1[ih, j])
                        X1[:, j] = Xs[:, j] + f * (X1[:, j] - Xs[:, j])
                        ts[j] = t0[j] + f * h
                        act[j] = False
                    Xs = X1
                X[:, idx], t[idx] = Xs, ts
                landed = idx[~act]
            else:
                landed = idx
            self._X, self._t = X, t
            self._de = de
            self._state = s = self._make_state()
            for i in landed:
                ev.contacts[int(i)] = Contact(
                    t_s=float(s.t_s[i]), x_ft=float(s.x_ft[i]), xdot_fps=float(s.xdot_fps[i]),
                    hdot_fps=float(s.hdot_fps[i]), dtheta_deg=float(s.dtheta_deg[i]),
                    theta_deg=float(s.dtheta_deg[i]) + self.aircraft.trim.theta_deg,
                    airspeed_fps=m.v_fps)
            bad = live & ~np.all(np.isfinite(X), axis=0)
            bad[landed] = False
        for i in np.flatnonzero(bad):
            ev.failures[int(i)] = "state became NaN/inf"
        return ev

    def select(self, idx: np.ndarray) -> None:
        """Keep only aircraft ``idx`` (the runner drops the ones that are done)."""
        self._X, self._t, self._de = self._X[:, idx], self._t[idx], self._de[idx]
        self._wind, self._cw = self._wind[idx], self._cw[:, idx]
        self._maps = {}
        self._state = self._make_state()

    @property
    def state(self) -> BatchState:
        return self._state

    def extras(self, i: int) -> tuple[float, ...]:
        return ()

    def info(self) -> dict:
        ev = self.model.short_period_and_phugoid()
        return {"plant": "linear", "integrator": "rk4", "dt_s": self.dt_s,
                "v_fps": self.model.v_fps,
                "eigenvalues": [[float(e.real), float(e.imag)] for e in ev]}

    def close(self) -> None:
        pass


class LinearPlant:
    """One aircraft on the linear model: the :class:`harness.plants.Plant` view of
    :class:`LinearBatchPlant` (a batch of one)."""

    name = "linear"
    extra_columns: tuple[str, ...] = ()

    def __init__(self, aircraft: Aircraft, *, dt_s: float, wind_fps: float = 0.0):
        self._batch = LinearBatchPlant(aircraft, dt_s=dt_s, wind_fps=wind_fps)
        self.aircraft, self.model, self.dt_s = aircraft, self._batch.model, dt_s
        self._state = PlantState()

    def reset(self, initial: InitialState) -> PlantState:
        self._state = self._batch.reset([initial]).one(0)
        return self._state

    def advance(self, de_deg: float, ug_fps: float, wg_fps: float,
                duration_s: float) -> PlantEvent | None:
        ev = self._batch.advance(np.array([de_deg]), np.array([ug_fps]), np.array([wg_fps]),
                                 duration_s, np.ones(1, dtype=bool))
        self._state = self._batch.state.one(0)
        return ev.event(0)

    @property
    def state(self) -> PlantState:
        return self._state

    def extras(self) -> tuple[float, ...]:
        return ()

    def info(self) -> dict:
        return self._batch.info()

    def close(self) -> None:
        pass
