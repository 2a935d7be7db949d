"""Linear-plant PID campaigns as one vectorised numpy batch.

All runs of a group (same aircraft, controller, sim, stop, flare, schedule and criteria; the
dispersed values, i.e. initial state, glideslope angle, wind, W20 and gust seed, may differ
per run) advance together: the command generator (glideslope, altitude schedule and flare
switching per run), the PID law and the 5-state RK4 with the elevator limits, touchdown
interpolation inside the integration step and the runner's divergence checks, each as array
operations over the runs. Gusts are precomputed per run with
:func:`linear_model.gusts.dryden_series` on the same nominal heights as
:func:`harness.runner.gust_series` (the heights themselves are computed vectorised).

The arithmetic is the per-run path's, operation for operation, except that numpy's array
``exp``/``tan``/matrix products may round differently in the last bit from ``math`` and the
5x5 ``A @ X``; over a landing these differences stay below 1e-9 in the touchdown metrics
(tests/test_campaign_batch.py checks 1e-9 ft, ft/s, deg, s).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from linear_model.dynamics import model_for_aircraft
from linear_model.gusts import dryden_series
from linear_model.pid import PID_DEFAULTS

from ..criteria import judge, resolve_criteria
from ..runner import _diverged
from ..scenario import parse_scenario
from .execute import record_head

CHUNK = 2500  # runs per batch (gust arrays: n_steps x CHUNK x 2 floats)
_GROUP_KEYS = ("aircraft", "controller", "sim", "stop", "flare", "criteria")


def batchable(job: dict) -> bool:
    return job["plant"] == "linear" and job["scenario"]["controller"]["type"] == "pid"


class VecCommands:
    """:class:`linear_model.commands.CommandGenerator` over N runs (arrays in, arrays out)."""

    def __init__(self, gamma0: np.ndarray, v: float, flare: dict, schedule: list[dict],
                 aim_x: np.ndarray | None = None):
        self.v, self.h_f, self.hdot_td = v, flare["h_f_ft"], flare["hdot_td_fps"]
        self.tau_x, self.enabled = flare["tau_x_ft"], flare["enabled"]
        self.sched = sorted(schedule, key=lambda c: -c["h_ft"])
        n = len(gamma0)
        self.gamma = np.array(gamma0, dtype=float)
        self.tan_g = np.array([math.tan(math.radians(g)) for g in gamma0])
        self.x_a = np.zeros(n) if aim_x is None else np.array(aim_x, dtype=float)
        self.h_a = np.zeros(n)
        self.pend = np.zeros(n, dtype=int)
        self.flare = np.zeros(n, dtype=bool)
        self.x_f, self.sink, self.tau, self.k = (np.zeros(n) for _ in range(4))
        self.events: list[list] = [[] for _ in range(n)]

    def update(self, t: float, x, h, xdot, live, log_events: bool = True):
        nf = ~self.flare & live
        for j, ch in enumerate(self.sched):
            m = nf & (self.pend == j) & (h <= ch["h_ft"])
            for i in np.flatnonzero(m):
                self.h_a[i] = self.h_a[i] - (x[i] - self.x_a[i]) * self.tan_g[i]
                self.x_a[i] = x[i]
                self.gamma[i] = ch["gamma_deg"]
                self.tan_g[i] = math.tan(math.radians(ch["gamma_deg"]))
                self.pend[i] = j + 1
                if log_events:
                    self.events[i].append((t, "glideslope_change", float(x[i]), float(h[i])))
        if self.enabled:
            # h_f None: the tangent engagement height of the fixed tau_x (CommandGenerator).
            h_f = (np.full(len(x), self.h_f) if self.h_f is not None else
                   self.tau_x * (self.v * self.tan_g + self.hdot_td) / self.v)
            m = nf & (h <= h_f)
            for i in np.flatnonzero(m):
                sink = self.v * self.tan_g[i]
                tau = (self.tau_x if self.tau_x is not None
                       else h_f[i] * self.v / (sink + self.hdot_td))
                self.x_f[i], self.sink[i], self.tau[i] = x[i], sink, tau
                self.k[i] = h_f[i] / (sink + self.hdot_td)
                self.flare[i] = True
                if log_events:
                    self.events[i].append((t, "flare", float(x[i]), float(h[i])))
        e = np.exp(-np.where(self.flare, x - self.x_f, 0.0) / np.where(self.flare, self.tau, 1.0))
        h_fl = self.k * (self.sink * e + self.hdot_td)
        hd_fl = (-self.k * self.sink / np.where(self.flare, self.tau, 1.0) * e) * xdot
        h_gs = self.h_a - (x - self.x_a) * self.tan_g
        hd_gs = -self.tan_g * xdot
        return np.where(self.flare, h_fl, h_gs), np.where(self.flare, hd_fl, hd_gs)


def _nominal_heights(scs: list[dict], v: float, period: float, n: int) -> np.ndarray:
    """:meth:`CommandGenerator.nominal_heights` for every run, shape (n, N)."""
    s0 = scs[0]
    cmd = VecCommands([s["glideslope"]["gamma_deg"] for s in scs], v, s0["flare"],
                      s0["glideslope"]["schedule"],
                      [s["glideslope"]["aim_x_ft"] for s in scs])
    x0 = np.array([s["initial"]["x_ft"] for s in scs])
    h = np.array([s["initial"]["h_ft"] for s in scs], dtype=float)
    xdot = v + np.array([s["wind"]["tailwind_fps"] for s in scs])
    live = np.ones(len(scs), dtype=bool)
    out = np.empty((n, len(scs)))
    for k in range(n):
        x = x0 + xdot * period * k
        h = np.maximum(cmd.update(k * period, x, h, xdot, live, False)[0], 0.0)
        out[k] = h
    return out


def simulate(jobs: list[dict]) -> list[dict]:
    """Fly a group of batchable jobs together; return their records."""
    scs = [j["scenario"] for j in jobs]
    s0 = scs[0]
    sc0 = parse_scenario(s0, file=jobs[0]["scenario_file"], base_dir=Path(jobs[0]["base_dir"]))
    ac = sc0.aircraft
    model = model_for_aircraft(ac)
    A, B, G, c = model.A, model.B[:, 0], model.G, model.c
    v = ac.condition.vt_fps
    de_lo = ac.elevator.min_deg - ac.trim.elevator_deg
    de_hi = ac.elevator.max_deg - ac.trim.elevator_deg
    N = len(jobs)
    period, dt = s0["sim"]["controller_period_s"], s0["sim"]["dt_s"]
    n_max = int(math.ceil(s0["sim"]["t_max_s"] / period - 1e-9))
    stop = s0["stop"]
    criteria = resolve_criteria(s0["criteria"], file=jobs[0]["scenario_file"])
    g = dict(PID_DEFAULTS)
    g.update({k: float(val) for k, val in s0["controller"]["params"].items()})

    # gusts: per run, on the nominal heights (as harness.runner.gust_series)
    wind = np.array([s["wind"]["tailwind_fps"] for s in scs], dtype=float)
    H = _nominal_heights(scs, v, period, n_max + 1)
    UG, WG = gust_arrays(scs, v, period, H, wind)

    X = np.array([[math.degrees(s["initial"]["w_fps"] / v), s["initial"]["q_dps"],
                   s["initial"]["dtheta_deg"], s["initial"]["x_ft"], s["initial"]["h_ft"]]
                  for s in scs], dtype=float)
    cmd = VecCommands([s["glideslope"]["gamma_deg"] for s in scs], v, s0["flare"],
                      s0["glideslope"]["schedule"],
                      [s["glideslope"]["aim_x_ft"] for s in scs])
    AT, GT = A.T.copy(), G.T.copy()
    wind_col = np.zeros((N, 5))
    wind_col[:, 3] = wind
    cw = c + wind_col

    live = np.ones(N, dtype=bool)
    integ = np.zeros(N)
    de_app = np.zeros(N)
    max_de = np.zeros(N)
    reason = [""] * N
    contact: list = [None] * N
    t_state = np.zeros(N)
    lim = g["i_limit_deg"] / g["k_i"] if g["k_i"] > 0 else 0.0
    # the PID's flight-path feed-forward relative to the trim's (linear_model.pid)
    sin_g0 = math.sin(math.radians(ac.trim.gamma_deg))
    cos_g0 = math.cos(math.radians(ac.trim.gamma_deg))
    n_sub = max(1, round(period / dt))
    hsub = period / n_sub
    zeros_g = np.zeros((N, 2))
    for k in range(n_max):
        idx = np.flatnonzero(live)
        if idx.size == 0:
            break
        t = k * period
        Xl = X[idx]
        cw_cur = cw[idx]
        dX0 = Xl @ AT + de_app[idx][:, None] * B + zeros_g[idx] @ GT + cw_cur
        xdot, hdot = dX0[:, 3], dX0[:, 4]
        sub_live = np.zeros(N, dtype=bool)
        sub_live[idx] = True
        hc_all, hdc_all = cmd.update(t, X[:, 3], X[:, 4], _scatter(N, idx, xdot), sub_live)
        h_cmd, hdot_cmd = hc_all[idx], hdc_all[idx]
        e_h = h_cmd - Xl[:, 4]
        e_hd = hdot_cmd - hdot
        integ[idx] = np.minimum(np.maximum(integ[idx] + e_h * period, -lim), lim)
        gamma_ff = (hdot_cmd - v * sin_g0) / (v * cos_g0)
        theta_cmd = (g["k_h"] * e_h + g["k_i"] * integ[idx] + g["k_hdot"] * e_hd
                     + np.degrees(gamma_ff))
        de_cmd = g["k_theta"] * (Xl[:, 2] - theta_cmd) + g["k_q"] * Xl[:, 1]
        bad = ~np.isfinite(de_cmd)
        for i in idx[bad]:
            reason[i] = "controller output NaN/inf"
            live[i] = False
        ok = ~bad
        idx, Xl, de_cmd, cw_cur = idx[ok], Xl[ok], de_cmd[ok], cw_cur[ok]
        de = np.minimum(np.maximum(de_cmd, de_lo), de_hi)
        de_app[idx] = de
        max_de[idx] = np.maximum(max_de[idx], np.abs(de))
        gust = np.stack([UG[k, idx], WG[k, idx]], axis=1)
        tt = t_state[idx[0]] if idx.size else 0.0
        cur = np.arange(idx.size)
        for _ in range(n_sub):
            if cur.size == 0:
                break
            X0 = Xl[cur]
            # elevator, gust and drift are held over the step: their sum once, not per stage
            F = de[cur][:, None] * B + gust[cur] @ GT + cw[idx[cur]]
            k1 = X0 @ AT + F
            k2 = (X0 + 0.5 * hsub * k1) @ AT + F
            k3 = (X0 + 0.5 * hsub * k2) @ AT + F
            k4 = (X0 + hsub * k3) @ AT + F
            X1 = X0 + (hsub / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            nan = ~np.all(np.isfinite(X1), axis=1)
            td = ~nan & (X1[:, 4] <= 0.0) & (0.0 < X0[:, 4])
            for j in np.flatnonzero(nan):
                i = idx[cur[j]]
                reason[i] = "state became NaN/inf"
                live[i] = False
            for j in np.flatnonzero(td):
                i = idx[cur[j]]
                f = X0[j, 4] / (X0[j, 4] - X1[j, 4])
                Xt = X0[j] + f * (X1[j] - X0[j])
                dXt = A @ Xt + B * de[cur[j]] + cw[i]
                contact[i] = {"x_td_ft": float(Xt[3]), "xdot_td_fps": float(dXt[3]),
                              "hdot_td_fps": float(dXt[4]), "theta_td_deg": float(Xt[2]),
                              "t_td_s": tt + f * hsub,
                              "theta_abs_td_deg": float(Xt[2]) + ac.trim.theta_deg,
                              "airspeed_td_fps": model.v_fps}
                live[i] = False
            go = ~(nan | td)
            Xl[cur[go]] = X1[go]
            cur = cur[go]
            tt += hsub
        X[idx] = Xl
        t_state[idx] = tt
        # the runner's divergence checks after a period without an event
        Xi = X[idx]
        div = live[idx] & ((np.abs(Xi[:, 0]) > stop["max_abs_dalpha_deg"])
                           | (np.abs(Xi[:, 2]) > stop["max_abs_dtheta_deg"])
                           | (Xi[:, 4] > stop["max_h_ft"]) | ~np.all(np.isfinite(Xi), axis=1))
        for i in idx[div]:
            s = SimpleNamespace(dalpha_deg=X[i, 0], q_dps=X[i, 1], dtheta_deg=X[i, 2],
                                x_ft=X[i, 3], h_ft=X[i, 4])
            reason[i] = _diverged(s, stop)
            live[i] = False
    for i in np.flatnonzero(live):
        reason[i] = f"no touchdown within t_max_s = {s0['sim']['t_max_s']} s"

    recs = []
    for i, j in enumerate(jobs):
        m = contact[i]
        verdicts = judge(m, criteria)
        outcome = ("failed" if m is None else
                   "landed" if all(x["pass"] for x in verdicts.values()) else "out_of_window")
        rec = record_head(j)
        rec.update(outcome=outcome, reason=reason[i] if m is None else "", touchdown=m,
                   criteria=verdicts,
                   events=[{"t_s": t, "event": n, "x_ft": x, "h_ft": h}
                           for (t, n, x, h) in cmd.events[i]],
                   max_abs_de_deg=float(max_de[i]), touchdown_details={},
                   nonlinear_findings={}, error=None)
        recs.append(json.loads(json.dumps(rec, default=float)))
    return recs


def gust_arrays(scs, v, period, H, wind):
    """(ug, wg), shape (n, N): dryden2 vectorised over the runs with the same recursions,
    coefficients and random streams as :func:`dryden_series` (which is used per run for the
    other models and for a run whose heights are all equal, where it switches to lfilter)."""
    from linear_model import gusts as gm

    n, N = H.shape
    UG, WG = np.zeros((n, N)), np.zeros((n, N))
    hc = np.clip(H, gm.H_MIN_FT, gm.H_MAX_FT)
    vec = np.array([s["gusts"]["model"] == "dryden2" and not np.all(hc[:, i] == hc[0, i])
                    for i, s in enumerate(scs)], dtype=bool)
    for i in np.flatnonzero(~vec):
        s = scs[i]
        gs = dryden_series(seed=s["gusts"]["seed"], w20_fps=s["gusts"]["w20_fps"], v_fps=v,
                           dt_s=period, h_ft=H[:, i], model=s["gusts"]["model"],
                           wind_fps=float(wind[i]))
        UG[:, i], WG[:, i] = gs.ug_fps, gs.wg_fps
    cols = np.flatnonzero(vec)
    if cols.size == 0:
        return UG, WG
    h_all = hc[:, cols]
    M = cols.size
    # After the nominal touchdown every height is clipped to the same value: the coefficients
    # are constant there, so they are computed up to row kc only and row kc is reused.
    varying = np.flatnonzero(np.any(h_all != h_all[-1], axis=1))
    kc = int(varying[-1]) + 1 if varying.size else 0
    h = np.ascontiguousarray(h_all[:kc + 1])
    w20 = np.array([float(scs[i]["gusts"]["w20_fps"]) for i in cols])
    base = 0.177 + 0.000823 * h
    sigma_w = np.empty_like(h)
    sigma_w[:] = 0.1 * w20
    sigma_u = sigma_w / base**0.4
    L_u, L_w = h / base**1.2, h.copy()
    T, V = float(period), float(v)
    Uu, Uw = T * V / L_u, T * V / L_w
    nu, xa, xb = np.empty((M, n)), np.empty((M, n)), np.empty((M, n))
    for j, i in enumerate(cols):
        ru, rw = (np.random.default_rng(q) for q in
                  np.random.SeedSequence(int(scs[i]["gusts"]["seed"])).spawn(2))
        nu[j] = ru.standard_normal(n)
        w = rw.standard_normal((n, 2))
        xa[j], xb[j] = w[:, 0], w[:, 1]
    nu, xa, xb = (np.ascontiguousarray(a.T) for a in (nu, xa, xb))
    au, cu = np.exp(-Uu), np.sqrt(-np.expm1(-2.0 * Uu))
    e = np.exp(-Uw)
    l11, l21, l22 = gm.w_noise_cholesky(Uw)
    (p11, _), (p21, p22) = gm._P_CHOL
    u = nu[0].copy()
    a1 = p11 * xa[0]
    a2 = p21 * xa[0] + p22 * xb[0]
    xu, x1, x2 = np.empty((n, M)), np.empty((n, M)), np.empty((n, M))
    xu[0], x1[0], x2[0] = u, a1, a2
    for k in range(1, n):
        c = min(k, kc)
        u = au[c] * u + cu[c] * nu[k]
        a1, a2 = (e[c] * a1 + l11[c] * xa[k],
                  e[c] * (Uw[c] * a1 + a2) + l21[c] * xa[k] + l22[c] * xb[k])
        xu[k], x1[k], x2[k] = u, a1, a2
    rows = np.minimum(np.arange(n), kc)
    sigma_u, sigma_w = sigma_u[rows], sigma_w[rows]
    UG[:, cols] = sigma_u * xu
    WG[:, cols] = sigma_w * (gm._C_W[0] * x1 + gm._C_W[1] * x2)
    return UG, WG


def _scatter(n: int, idx: np.ndarray, vals: np.ndarray) -> np.ndarray:
    out = np.zeros(n)
    out[idx] = vals
    return out


def run_batch(jobs: list[dict], on_record) -> None:
    """Group batchable jobs, simulate each group in chunks, report every record."""
    groups: dict[str, list[dict]] = {}
    for j in jobs:
        s = j["scenario"]
        key = json.dumps([{k: s[k] for k in _GROUP_KEYS}, s["glideslope"]["schedule"]],
                         sort_keys=True)
        groups.setdefault(key, []).append(j)
    for grp in groups.values():
        for a in range(0, len(grp), CHUNK):
            for rec in simulate(grp[a:a + CHUNK]):
                on_record(rec)
