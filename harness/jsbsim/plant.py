"""The nonlinear JSBSim 737 as a :class:`harness.plants.Plant`: trim, perturb, fly, touch down.

Frames, references and signs (the contract is :mod:`linear_model.signals`):

* **Reference point.** Every :meth:`JSBSimPlant.reset` builds a fresh ``FGFDMExec``
  (:func:`harness.jsbsim.fdm.make_fdm`) and trims it (:func:`harness.jsbsim.fdm.trim`) at the aircraft
  file's condition (speed, flight-path angle, flaps, gear, speedbrake, **and height**), so
  the controllers' perturbation model and the airframe share one reference point; the
  trimmed aircraft is then moved to the IC height with its trimmed controls (default
  ``trim_height: condition``). For the paper's IC the CG is 4.08 ft above the trim height
  (h_ft = 300 is above the on-gear CG height) and the trim alpha differs by 0.002 deg.
  ``trim_height: initial`` trims at the IC's CG height instead, so the aircraft starts in
  equilibrium in the air it is in, but then the reference moves with the IC (at 150 ft the
  737's ground-effect factor already shifts alpha0 by -0.08 deg). The perturbation reference
  (``alpha0``, ``theta0``, pitch trim, throttle) is that JSBSim trim; its difference from the
  file's ``trim:`` block is reported in :meth:`JSBSimPlant.info`.
* **Initial state** on top of the trim, by a second ``run_ic`` with the trimmed controls:
  ``theta = theta0 + dtheta``, inertial ``alpha = alpha0 + dalpha``, ``q``, CG height AGL
  ``h + cg_height_on_gear_ft``, airspeed ``V`` (the condition's), heading north, and the
  constant along-track wind as the IC wind (so the airspeed is ``V`` and the ground speed
  ``V + wind`` at t = 0, as on the linear plant).
* **Runway frame.** Runway along true north (``psi = 0``), flat ground at sea level:
  ``x_ft = x(0) + position/from-start-neu-n-ft``, ``xdot_fps = velocities/v-north-fps``,
  ``h_ft = position/h-agl-ft - cg_height_on_gear_ft`` (CG height above its on-gear height: the
  same reference as the linear plant, ``h_ft = 0`` is "resting on the gear"), ``hdot_fps =
  velocities/h-dot-fps``. The main wheels touch at ``h_ft`` slightly above 0 (uncompressed
  struts, pitch attitude): touchdown comes from the gear, not from ``h_ft``.
* **Alpha** is inertial, ``atan2(velocities/w-fps, velocities/u-fps)`` (body velocities
  relative to the ground); ``aero/alpha-deg`` (air-relative) is the extra column
  ``alpha_aero_deg``. They differ by the gust: a downdraft ``wg`` lowers the aero alpha by
  about ``wg / V``.
* **Elevator.** ``fcs/elevator-cmd-norm = sign * de / deg_per_norm`` on top of the trimmed
  ``fcs/pitch-trim-cmd-norm``; ``de`` is first limited so the surface stays in the file's
  ``[min_deg, max_deg]`` and then rate limited to ``rate_limit_dps`` at every JSBSim step.
  Positive ``de`` = trailing edge down = nose down (JSBSim's and the file's MdE < 0).
* **Gusts** ``ug`` (+x = tailwind) and ``wg`` (+down = downdraft), held over the controller
  period, go in as ``atmosphere/wind-north-fps = wind_fps + ug`` and
  ``atmosphere/wind-down-fps = wg``, written after the final ``run_ic`` (which resets wind).
  ``turbulence: milspec`` adds JSBSim's own seeded Milspec Dryden (turb-type 3) on top;
  give the scenario no harness gusts then, or they add.
* **Speed** is held by :class:`harness.jsbsim.autothrottle.Autothrottle` (PI on true airspeed, both
  engines), retarded to idle when the runner calls ``set_mode("flare")`` and at touchdown;
  with ``flare_retard: false`` the speed hold goes on in the flare, at ``V_ref`` or, with
  ``flare_speed: ground_effect``, at ``V_ref / sqrt(k_ge)`` (``k_ge`` the model's
  ground-effect lift factor, read each autothrottle period: the lift at a given alpha,
  ``k_ge V^2``, stays at its trim value, as the linear design model assumes);
  speedbrake per :class:`harness.jsbsim.autothrottle.Speedbrake`; with ``lift_dump`` the same
  surface also takes off the airspeed gust's lift excess (:mod:`harness.jsbsim.lift_dump`),
  the plant commanding the larger of the two. ``V_ref`` is the trim airspeed: the aircraft
  file's ``V`` or, with ``approach_speed: weight`` and a weight dispersion,
  ``V sqrt(W / W_file)`` (the file's lift coefficient at the dispersed weight, as a crew's
  ``V_ref`` scales with landing weight).
* **Touchdown** is the first step with a main-gear unit's ``WOW`` (units classified by
  :func:`harness.jsbsim.touchdown.classify_gear`); the runner keeps calling :meth:`advance`
  for the rollout, during which bounces and gear loads are recorded
  (:meth:`JSBSimPlant.touchdown_details`).
* **Failures** (stall, excessive pitch, nose gear first, NaN, height out of range) are
  returned as ``PlantEvent("failure", reason=...)``, never raised.
"""

from __future__ import annotations

import dataclasses
import math
from operator import call
from typing import Any

import jsbsim

from aircraft import Aircraft
from linear_model.signals import FLARE, GLIDESLOPE
from linear_model.validation import InputError
from schemas import validate
from schemas.scenario import JSBSimOptions

from harness.jsbsim import fdm as fdm_mod
from harness.jsbsim.autothrottle import Autothrottle, Speedbrake
from harness.jsbsim.lift_dump import LiftDump, spoiler_lift
from harness.jsbsim.columns import EXTRA_COLUMNS
from harness.jsbsim.initial import initial_conditions, place
from harness.jsbsim.touchdown import GearLayout, TouchdownRecord, classify_gear
from harness.plants import Contact, InitialState, PlantEvent, PlantState

R2D = 180.0 / math.pi
DEFAULT_DT_S = 1.0 / 120.0

#: The scenario's ``jsbsim:`` keys and their defaults (``dt_s: None`` = the aircraft file's
#: ``jsbsim.dt_s``, else 1/120 s): :class:`schemas.scenario.JSBSimOptions`'s.
JSBSIM_OPTION_DEFAULTS: dict[str, Any] = JSBSimOptions().model_dump()


def resolve_jsbsim_options(options: dict | None, *, scenario_file: str) -> dict[str, Any]:
    """Validate the scenario's ``jsbsim:`` mapping and fill defaults.

    Raises
    ------
    InputError
        Unknown key, wrong type or out-of-range value, as
        ``InputError(scenario_file, "jsbsim.<key>", expected, found)``.
    """
    opts = {} if options is None else options
    return validate(JSBSimOptions, opts, file=scenario_file, key="jsbsim").model_dump()


def build_jsbsim_plant(aircraft: Aircraft, options: dict | None, *, wind_fps: float,
                       scenario_file: str, faults: dict | None = None) -> "JSBSimPlant":
    """Validate ``options`` (the scenario's ``jsbsim:`` mapping) and build the plant.

    Parameters
    ----------
    aircraft : Aircraft
        A loaded aircraft file with a ``jsbsim:`` section.
    options : dict or None
        The scenario's ``jsbsim:`` mapping (keys in :data:`JSBSIM_OPTION_DEFAULTS`).
    wind_fps : float
        Constant along-track wind (ft/s, positive = tailwind).
    scenario_file : str
        For error messages.
    faults : dict or None
        The scenario's ``faults:`` (:mod:`harness.jsbsim.faults`).

    Raises
    ------
    InputError
        Bad option, or an aircraft file without ``jsbsim.model``.
    """
    opts = resolve_jsbsim_options(options, scenario_file=scenario_file)
    if not aircraft.jsbsim or "model" not in aircraft.jsbsim:
        raise InputError(aircraft.path, "jsbsim.model", "a JSBSim aircraft name (plant: jsbsim)",
                         "missing")
    if not fdm_mod.model_exists(str(aircraft.jsbsim["model"])):
        raise InputError(aircraft.path, "jsbsim.model", "an aircraft of JSBSim's stock "
                         "aircraft folder (e.g. 737)", aircraft.jsbsim["model"])
    ge = fdm_mod.ground_effect_functions(str(aircraft.jsbsim["model"]))
    if not opts["ground_effect"] and not ge:
        raise InputError(scenario_file, "jsbsim.ground_effect", "true for an aircraft without "
                         "ground-effect functions (tables of the height over span)",
                         f"false ({aircraft.jsbsim['model']})")
    if opts["flare_speed"] == "ground_effect" and not fdm_mod.ground_effect_lift(
            str(aircraft.jsbsim["model"])):
        raise InputError(scenario_file, "jsbsim.flare_speed", "hold for an aircraft whose lift "
                         "has no ground-effect factor",
                         f"ground_effect ({aircraft.jsbsim['model']})")
    if opts["lift_dump"] != "off" and spoiler_lift(
            str(aircraft.jsbsim["model"]), aircraft.jsbsim.get("spoiler_lift")) is None:
        raise InputError(scenario_file, "jsbsim.lift_dump", "off for a JSBSim model without a "
                         "spoiler lift map (none in the model; state jsbsim.spoiler_lift in the "
                         "aircraft file)",
                         f"{opts['lift_dump']} ({aircraft.jsbsim['model']})")
    wind = float(wind_fps)  # its bounds: the scenario's wind.tailwind_fps
    if abs(wind) >= aircraft.condition.vt_fps:
        raise InputError(scenario_file, "wind", f"|wind| < {aircraft.condition.vt_fps} ft/s", wind)
    return JSBSimPlant(aircraft, opts, wind_fps=wind, faults=faults)


_CG_ON_GEAR: dict[str, float] = {}


class JSBSimPlant:
    """The JSBSim aircraft behind the :class:`harness.plants.Plant` interface.

    Parameters
    ----------
    aircraft : Aircraft
        Aircraft file (condition, elevator map, geometry, ``jsbsim.model``).
    options : dict
        Resolved options (:func:`resolve_jsbsim_options`).
    wind_fps : float
        Constant along-track wind (ft/s, positive tailwind).
    """

    name = "jsbsim"
    extra_columns: tuple[str, ...] = EXTRA_COLUMNS
    #: Columns of the interval that starts at a row (read after it is flown, see
    #: :attr:`harness.plants.Plant.interval_columns`): JSBSim's total wind in its first step,
    #: the steady wind plus the gust of the row (plus JSBSim's turbulence with ``milspec``).
    interval_columns: tuple[str, ...] = ("wind_north_fps", "wind_down_fps")

    def __init__(self, aircraft: Aircraft, options: dict, *, wind_fps: float = 0.0,
                 faults: dict | None = None):
        from harness.jsbsim.faults import FaultSchedule

        self.aircraft = aircraft
        self.options = dict(options)
        self.wind_fps = float(wind_fps)
        self.model_name = str(aircraft.jsbsim["model"])
        dt = options.get("dt_s")
        if dt is None:
            dt = (aircraft.jsbsim or {}).get("dt_s", DEFAULT_DT_S)
        self.dt_s = float(dt)
        cg = float(aircraft.cg_height_on_gear_ft)
        if cg <= 0.0:
            if self.model_name not in _CG_ON_GEAR:
                _CG_ON_GEAR[self.model_name] = fdm_mod.cg_height_on_gear_ft(self.model_name)
            cg = _CG_ON_GEAR[self.model_name]
        self.cg_height_on_gear_ft = cg
        e = aircraft.elevator
        self._k_norm = e.sign / e.deg_per_norm  # elevator-cmd-norm per deg
        self._rate_step = e.rate_limit_dps * self.dt_s if e.rate_limit_dps > 0 else math.inf
        self._state = PlantState()
        self.fdm = None
        self.trim_result = None
        self.gear: GearLayout | None = None
        self.faults = FaultSchedule.build(faults, self.model_name)

    # ------------------------------------------------------------------ setup
    def _node(self, name: str):
        n = self._pm.get_node(name)
        if n is None:
            raise KeyError(f"JSBSim property {name!r} does not exist on {self.model_name}")
        return n

    def reset(self, initial: InitialState) -> PlantState:
        """Fresh FDM, trim, place at ``initial`` (perturbations from the trim), t = 0.

        One job per step, in this order: the model with its mass dispersion
        (:meth:`_load`), the trim and the perturbation reference (:meth:`_trim`), the gear
        layout (:meth:`_classify_gear`), the initial state (:meth:`_place`), the properties
        the loop reads and writes (:meth:`_bind`), the wind and turbulence
        (:meth:`_start_air`), the speed control (:meth:`_start_speed_control`), the elevator
        limits (:meth:`_start_elevator`) and the touchdown bookkeeping (:meth:`_start_record`).

        Raises
        ------
        harness.jsbsim.fdm.TrimError
            JSBSim cannot trim at the condition (a setup error, not a flight outcome).
        """
        self.close()
        # Height reference: h_ft is the CG height AGL minus its resting-on-gear height.
        h_cg_ft = initial.h_ft + self.cg_height_on_gear_ft
        self._load()
        self._trim(h_cg_ft)
        self._classify_gear()
        self._place(initial, h_cg_ft)
        self._bind()
        self._start_air()
        self._start_speed_control()
        self._start_elevator()
        self._start_record()
        if self.faults is not None:
            self.faults.reset()
        self._update_state()
        return self._state

    def _load(self) -> None:
        """A fresh ``FGFDMExec`` of the model, with the dispersed weight and CG if any."""
        o = self.options
        fdm = fdm_mod.make_fdm(self.model_name, dt_s=self.dt_s,
                               ground_effect=o["ground_effect"])
        self.fdm = fdm
        self._pm = fdm.get_property_manager()
        if o["weight_delta_lbs"] or o["cg_delta_in"]:
            # Dispersed mass: the plant trims (and references its perturbations) at the new
            # weight and CG, as a trimmed autopilot would; the controller keeps its model.
            fdm_mod.set_mass_dispersion(
                fdm, self.model_name, weight_delta_lbs=o["weight_delta_lbs"],
                cg_delta_in=o["cg_delta_in"])

    def _trim(self, h_cg_ft: float) -> None:
        """Trim at the condition (at ``h_cg_ft`` with ``trim_height: initial``) and take the
        perturbation reference (``alpha0``, ``theta0``, ``V``, throttle) from the trimmed state."""
        fdm, o = self.fdm, self.options
        h_trim = h_cg_ft if o["trim_height"] == "initial" else None
        cond = self.aircraft.condition
        if o["approach_speed"] == "weight" and o["weight_delta_lbs"]:
            # the file's lift coefficient at the dispersed weight: V_ref ~ sqrt(W), as the
            # stall speed it is a multiple of (the weight is the ballasted one, after run_ic)
            w_lbs = fdm["inertia/weight-lbs"]
            cond = dataclasses.replace(
                cond, vt_fps=cond.vt_fps * math.sqrt(w_lbs / (w_lbs - o["weight_delta_lbs"])))
        self.trim_result = fdm_mod.trim(fdm, cond, h_agl_ft=h_trim)
        self.weight_lbs, self.cg_x_in = fdm["inertia/weight-lbs"], fdm["inertia/cg-x-in"]
        # Reference from the trimmed state itself, so that zero perturbation maps to zero.
        self.alpha0_deg = math.atan2(fdm["velocities/w-fps"], fdm["velocities/u-fps"]) * R2D
        self.theta0_deg = fdm["attitude/theta-rad"] * R2D
        self.v_ref_fps = fdm["velocities/vt-fps"]
        n_eng = fdm.get_propulsion().get_num_engines()
        self._thr_nodes = [self._node(f"fcs/throttle-cmd-norm[{i}]") for i in range(n_eng)]
        self._thrust = [self._node(f"propulsion/engine[{i}]/thrust-lbs").get_double_value
                        for i in range(n_eng)]
        self.throttle0 = sum(n.get_double_value() for n in self._thr_nodes) / max(n_eng, 1)

    def _classify_gear(self) -> None:
        """Main and nose units of the loaded model, for the touchdown logic."""
        self.gear = classify_gear(self.fdm, self.model_name)

    def _place(self, initial: InitialState, h_cg_ft: float) -> None:
        """The initial state on top of the trim: a second ``run_ic``, trimmed controls kept."""
        place(self.fdm, initial_conditions(
            initial, alpha0_deg=self.alpha0_deg, theta0_deg=self.theta0_deg,
            v_fps=self.v_ref_fps, wind_fps=self.wind_fps, h_cg_ft=h_cg_ft))
        self.x0_ft = float(initial.x_ft)

    def _bind(self) -> None:
        """The property nodes (and their bound getters) the loop reads and writes."""
        fdm = self.fdm
        g = self._node
        self._run = fdm.run
        self._elev = g("fcs/elevator-cmd-norm")
        self._sb_cmd = g("fcs/speedbrake-cmd-norm")
        self._wind_n = g("atmosphere/wind-north-fps")
        self._wind_e = g("atmosphere/wind-east-fps")
        self._wind_d = g("atmosphere/wind-down-fps")
        self._wow_any = g("gear/wow").get_double_value
        gp = self.gear.prop
        self._wow_main = [g(gp(i, "WOW")).get_double_value for i in self.gear.main]
        self._wow_nose = [g(gp(i, "WOW")).get_double_value
                          for i in self.gear.nose + self.gear.structure]
        self._main_agl = [g(gp(i, "AGL-ft")).get_double_value for i in self.gear.main]
        self._fz_gear = g("forces/fbz-gear-lbs").get_double_value
        self._nlf = g("forces/load-factor").get_double_value
        self._u = g("velocities/u-fps").get_double_value
        self._w = g("velocities/w-fps").get_double_value
        self._q = g("velocities/q-rad_sec").get_double_value
        self._theta = g("attitude/theta-rad").get_double_value
        self._north = g("position/from-start-neu-n-ft").get_double_value
        self._hagl = g("position/h-agl-ft").get_double_value
        self._hdot = g("velocities/h-dot-fps").get_double_value
        self._vn = g("velocities/v-north-fps").get_double_value
        self._vt = g("velocities/vt-fps").get_double_value
        self._alpha_aero = g("aero/alpha-deg").get_double_value
        self._gamma = g("flight-path/gamma-deg").get_double_value
        self._vg = g("velocities/vg-fps").get_double_value
        self._elev_pos = g("fcs/elevator-pos-deg").get_double_value
        self._sb_pos = g("fcs/speedbrake-pos-norm").get_double_value
        self._tot_wind_n = g("atmosphere/total-wind-north-fps").get_double_value
        self._tot_wind_d = g("atmosphere/total-wind-down-fps").get_double_value

    def _start_air(self) -> None:
        """The constant wind (and JSBSim's Milspec turbulence if asked), after the final
        ``run_ic`` (``run_ic`` and the trim reset the wind); the elevator at its trim."""
        o, fdm = self.options, self.fdm
        self._wind_n.set_double_value(self.wind_fps)
        self._wind_e.set_double_value(0.0)
        self._wind_d.set_double_value(0.0)
        self._interval_wind = (self.wind_fps, 0.0)
        if o["turbulence"] == "milspec":
            fdm["atmosphere/randomseed"] = o["turbulence_seed"]
            fdm["atmosphere/turb-type"] = 3
            fdm["atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps"] = o["milspec_w20_fps"]
            fdm["atmosphere/turbulence/milspec/severity"] = o["milspec_severity"]
        self._elev.set_double_value(0.0)

    def _start_speed_control(self) -> None:
        """Autothrottle (PI on airspeed, every ``at_period_s``) and speedbrake at the trim."""
        o = self.options
        self._at_steps = max(1, round(o["at_period_s"] / self.dt_s))
        self._at_dt = self._at_steps * self.dt_s
        self._at_count = 0
        self.at = Autothrottle(self.v_ref_fps, self.throttle0, kp=o["at_kp_per_fps"],
                               ki=o["at_ki_per_fps_s"], retard_time_s=o["retard_time_s"])
        self._at_on = o["autothrottle"]
        ge = fdm_mod.ground_effect_lift(self.model_name)
        self._k_ge = self._node(ge).get_double_value if ge else (lambda: 1.0)
        self._speed_schedule = o["flare_speed"] == "ground_effect"
        self.sb = Speedbrake(o["speedbrake"], self.v_ref_fps,
                             self.aircraft.condition.speedbrake_norm,
                             margin_fps=o["speedbrake_margin_fps"])
        self.dump = LiftDump(self.model_name, o["lift_dump"], o["lift_dump_tau_s"],
                             self._k_ge() * self.v_ref_fps ** 2,
                             stated=self.aircraft.jsbsim.get("spoiler_lift"))
        self._sb_last = self.sb.cmd
        self._sb_cmd.set_double_value(self.sb.cmd)

    def _start_elevator(self) -> None:
        """Limits on the perturbation ``de``, around the trimmed surface position."""
        e, tr = self.aircraft.elevator, self.trim_result
        self._de_lo = e.min_deg - tr.elevator_deg
        self._de_hi = e.max_deg - tr.elevator_deg
        self._de_cur = 0.0
        self._sat = 0.0
        self._rate_sat = 0.0

    def _start_record(self) -> None:
        """Step count, mode, and the touchdown/bounce bookkeeping, cleared."""
        self._steps = 0
        self._flare = False
        self._mode = GLIDESLOPE
        self._touched = False
        self._t_td = 0.0
        self._main_air = False
        self._t_liftoff = 0.0
        self._bounce_counted = False
        self._failure: PlantEvent | None = None
        self.td = TouchdownRecord(rollout_s=self.options["rollout_s"])

    # ------------------------------------------------------------------ mode
    def set_mode(self, mode: str) -> None:
        """Tell the plant the command mode (``"glideslope"`` or ``"flare"``).

        Entering the flare starts the throttle retard (option ``flare_retard``; without it
        the speed hold goes on, at ``V_ref / sqrt(k_ge)`` with ``flare_speed: ground_effect``,
        ``k_ge`` the aircraft's ground-effect lift factor) and stops speedbrake deployment;
        returning to the glideslope resumes the speed hold.
        """
        if mode == FLARE:
            if not self._flare:
                self._flare = True
                if self.options["flare_retard"]:
                    self.at.retard()
        elif mode == GLIDESLOPE:
            if self._flare:
                self._flare = False
                if not self._touched:
                    self.at.resume(self._vt())
        else:
            raise ValueError(f"unknown mode {mode!r}: expected {GLIDESLOPE!r} or {FLARE!r}")
        self._mode = mode

    # ------------------------------------------------------------------ stepping
    def _speed_update(self) -> None:
        at = self.at
        vt = self._vt()
        k_ge = self._k_ge()
        if self._speed_schedule and self._flare and not self._touched:
            # the lift at a given alpha ~ k_ge V^2: V_ref/sqrt(k_ge) keeps it what the design
            # model (no ground effect, speed held) assumes
            at.v_ref = self.v_ref_fps / math.sqrt(k_ge)
        if self._at_on or at.retarding:
            c = at.update(vt, self._at_dt)
            for n in self._thr_nodes:
                n.set_double_value(c)
        sb = self.sb.update(vt, at.at_idle_s, self._flare or self._touched)
        if self.dump.phase != "off":
            sb = max(sb, self.dump.update(k_ge * vt * vt, self._at_dt, flare=self._flare,
                                          touched=self._touched))
        if sb != self._sb_last:
            self._sb_cmd.set_double_value(sb)
            self._sb_last = sb

    def advance(self, de_deg: float, ug_fps: float, wg_fps: float,
                duration_s: float) -> PlantEvent | None:
        """Fly ``duration_s`` (s) with ``de_deg`` and the gust ``(ug, wg)`` (ft/s) held.

        Returns the touchdown event at the JSBSim step of first main-gear contact (the state
        is then the state at that step), a failure event, or None.
        """
        if self._failure is not None:
            return self._failure
        de = float(de_deg)
        if not math.isfinite(de):
            return self._fail(f"elevator command is not finite ({de_deg!r})")
        sat = 0.0
        if de < self._de_lo:
            de, sat = self._de_lo, 1.0
        elif de > self._de_hi:
            de, sat = self._de_hi, 1.0
        self._sat = sat
        self._wind_n.set_double_value(self.wind_fps + ug_fps)
        self._wind_d.set_double_value(wg_fps)
        n = max(1, round(duration_s / self.dt_s))
        run, wow_any = self._run, self._wow_any
        set_elev, k = self._elev.set_double_value, self._k_norm
        if self.faults is not None:  # the scenario's faults: (harness.jsbsim.faults)
            k *= self.faults.update(self)
        rstep = self._rate_step
        cur = self._de_cur
        rate_sat = 0.0
        # The step count and the autothrottle countdown are locals of the loop, written back
        # before anything that reads them (the gear callbacks, the return): the loop's Python
        # is a quarter of a step's cost.
        steps, at_count, at_steps = self._steps, self._at_count, self._at_steps
        touched = self._touched  # changes only in a touchdown, which returns
        first = True
        for _ in range(n):
            if cur != de:
                d = de - cur
                if d > rstep:
                    cur += rstep
                    rate_sat = 1.0
                elif d < -rstep:
                    cur -= rstep
                    rate_sat = 1.0
                else:
                    cur = de
                set_elev(k * cur)
            at_count -= 1
            if at_count <= 0:
                at_count = at_steps
                self._speed_update()
            run()
            steps += 1
            if first:  # JSBSim's wind model runs before it integrates: this step's wind
                self._interval_wind = (self._tot_wind_n(), self._tot_wind_d())
                first = False
            if wow_any():
                self._steps, self._at_count = steps, at_count
                ev = self._on_ground()
                if ev is not None:
                    self._de_cur, self._rate_sat = cur, rate_sat
                    self._update_state()
                    if ev.kind == "failure":
                        self._failure = ev
                    return ev
            elif touched:  # main gear off the ground after touchdown (_main_air only then)
                self._steps = steps
                if self._main_air:
                    self._air_step()
                else:
                    self._left_ground()
        self._steps, self._at_count = steps, at_count
        self._de_cur, self._rate_sat = cur, rate_sat
        self._update_state()
        return self._check()

    def _on_ground(self) -> PlantEvent | None:
        """A step with some gear unit on the ground."""
        main = False
        for f in self._wow_main:
            if f() > 0.0:
                main = True
                break
        td = self.td
        if self._touched:
            fz = -self._fz_gear()
            if fz > td.max_gear_force_lbs:
                td.max_gear_force_lbs = fz
            nz = self._nlf()
            if nz > td.max_normal_load_factor:
                td.max_normal_load_factor = nz
            if main:
                if self._main_air:
                    self._landed_again()
            elif not self._main_air:
                self._left_ground()
            else:
                self._air_step()
            return None
        t = self._steps * self.dt_s
        if not main:
            td.nose_gear_first = True
            td.t_nose_contact_s = t
            return PlantEvent("failure", reason=f"nose gear first ground strike at t = {t:.3f} s "
                                                f"(theta {self._theta() * R2D:.2f} deg)")
        self._touched = True
        self._t_td = t
        td.touched_down = True
        td.t_first_contact_s = t
        td.h_ft_at_contact = self._hagl() - self.cg_height_on_gear_ft
        td.main_gear_agl_ft_at_contact = min(f() for f in self._main_agl)
        td.alpha_aero_deg_at_contact = self._alpha_aero()
        td.ground_speed_fps_at_contact = self._vg()
        td.airspeed_fps_at_contact = self._vt()
        td.sink_rate_fps_at_contact = self._hdot()
        td.max_gear_force_lbs = max(0.0, -self._fz_gear())
        td.max_normal_load_factor = self._nlf()
        self.at.retard()
        if self.options["ground_spoilers"]:
            self.fdm["fcs/spoiler-cmd-norm"] = 1.0
        self._update_state()
        s = self._state
        return PlantEvent("touchdown", contact=Contact(
            t_s=s.t_s, x_ft=s.x_ft, xdot_fps=s.xdot_fps, hdot_fps=s.hdot_fps,
            dtheta_deg=s.dtheta_deg, theta_deg=s.dtheta_deg + self.theta0_deg,
            airspeed_fps=td.airspeed_fps_at_contact))

    def _left_ground(self) -> None:
        """All main gear units off the ground after touchdown: a lift-off (maybe a bounce)."""
        self._main_air = True
        self._t_liftoff = self._steps * self.dt_s
        self.td.liftoff_count += 1

    def _air_step(self) -> None:
        """A step with the main gear off the ground after touchdown: height, bounce."""
        td = self.td
        h = self._hagl() - self.cg_height_on_gear_ft
        if h > td.max_bounce_h_ft:
            td.max_bounce_h_ft = h
        if not self._bounce_counted and \
                self._steps * self.dt_s - self._t_liftoff >= self.options["bounce_min_s"] - 1e-12:
            self._bounce_counted = True
            td.bounced = True
            td.bounce_count += 1

    def _landed_again(self) -> None:
        """Main gear back on the ground after a lift-off."""
        self._main_air = False
        self._bounce_counted = False
        air = self._steps * self.dt_s - self._t_liftoff
        if air > self.td.max_airborne_after_contact_s:
            self.td.max_airborne_after_contact_s = air

    def _fail(self, reason: str) -> PlantEvent:
        self._failure = PlantEvent("failure", reason=reason)
        return self._failure

    def _check(self) -> PlantEvent | None:
        """Divergence checks at the end of a controller period."""
        s, o = self._state, self.options
        if not all(map(math.isfinite, (s.dalpha_deg, s.q_dps, s.dtheta_deg, s.x_ft, s.h_ft,
                                       s.hdot_fps, s.xdot_fps))):
            return self._fail("state became NaN/inf")
        if not self._touched or self._main_air:
            a = self._alpha_aero()
            if a > o["alpha_max_deg"]:
                return self._fail(f"stall: aero alpha {a:.2f} deg > {o['alpha_max_deg']:g} deg "
                                  f"at t = {s.t_s:.2f} s")
        th = s.dtheta_deg + self.theta0_deg
        if th < o["theta_min_deg"] or th > o["theta_max_deg"]:
            return self._fail(f"excessive pitch: theta {th:.2f} deg outside "
                              f"[{o['theta_min_deg']:g}, {o['theta_max_deg']:g}] deg at "
                              f"t = {s.t_s:.2f} s")
        if s.h_ft > o["h_max_ft"]:
            return self._fail(f"h {s.h_ft:.1f} ft above h_max_ft {o['h_max_ft']:g}")
        if s.h_ft < -2.0 * self.cg_height_on_gear_ft:
            return self._fail(f"h {s.h_ft:.1f} ft: CG below the ground (gear through runway)")
        if self._touched:
            self.td.rollout_time_flown_s = s.t_s - self._t_td
        return None

    def _update_state(self) -> None:
        s = self._state
        s.t_s = self._steps * self.dt_s
        s.dalpha_deg = math.atan2(self._w(), self._u()) * R2D - self.alpha0_deg
        s.q_dps = self._q() * R2D
        s.dtheta_deg = self._theta() * R2D - self.theta0_deg
        s.x_ft = self.x0_ft + self._north()
        s.h_ft = self._hagl() - self.cg_height_on_gear_ft
        s.hdot_fps = self._hdot()
        s.xdot_fps = self._vn()
        s.de_deg = self._de_cur
        s.airspeed_fps = self._vt()

    # ------------------------------------------------------------------ outputs
    @property
    def state(self) -> PlantState:
        return self._state

    @property
    def mode(self) -> str:
        return self._mode

    def rollout_complete(self) -> bool:
        """True once ``rollout_s`` has been flown after the first main-gear contact."""
        return self._touched and (self._state.t_s - self._t_td) >= self.options["rollout_s"] - 1e-9

    def extras(self) -> tuple[float, ...]:
        # map(call, getters), not comprehensions: this runs every logged period.
        return (
            self._vt(), self._vg(), self._alpha_aero(), self._theta() * R2D, self._gamma(),
            self.at.cmd, sum(map(call, self._thrust)), self._sb_pos(), self._elev_pos(),
            self._sat, self._rate_sat, float(max(map(call, self._wow_main)) > 0.0),
            float(max(map(call, self._wow_nose), default=0.0) > 0.0),
            max(0.0, -self._fz_gear()), min(map(call, self._main_agl)),
            self._tot_wind_n(), self._tot_wind_d(),
            (self._state.t_s - self._t_td) if self._touched else 0.0,
        )

    def interval_extras(self) -> tuple[float, ...]:
        """Values of :attr:`interval_columns` over the interval :meth:`advance` last flew."""
        return self._interval_wind

    def touchdown_details(self) -> dict:
        """Gear-side touchdown record for the run summary (see :class:`TouchdownRecord`)."""
        d = self.td.as_dict()
        if self._touched and self._main_air:  # still airborne after a lift-off
            air = self._steps * self.dt_s - self._t_liftoff
            d["max_airborne_after_contact_s"] = max(d["max_airborne_after_contact_s"], air)
        d["speedbrake_deployments"] = self.sb.deployments
        d["failure"] = self._failure.reason if self._failure is not None else None
        return d

    def info(self) -> dict:
        tr, ac = self.trim_result, self.aircraft
        d = {
            "plant": "jsbsim", "jsbsim_version": jsbsim.__version__, "model": self.model_name,
            "dt_s": self.dt_s, "options": dict(self.options), "wind_fps": self.wind_fps,
            "runway_heading_deg": 0.0, "height_reference": "CG AGL minus cg_height_on_gear_ft",
            "cg_height_on_gear_ft": self.cg_height_on_gear_ft,
            "rollout_s": self.options["rollout_s"],
            "weight_lbs": getattr(self, "weight_lbs", None), "cg_x_in": getattr(self, "cg_x_in", None),
            "alpha": "inertial atan2(w, u); aero alpha in extra column alpha_aero_deg",
        }
        if tr is not None:
            d["trim"] = {
                "h_agl_ft": tr.h_agl_ft, "vt_fps": tr.vt_fps, "alpha_deg": self.alpha0_deg,
                "theta_deg": self.theta0_deg, "gamma_deg": tr.gamma_deg,
                "pitch_trim_norm": tr.pitch_trim_norm, "elevator_deg": tr.elevator_deg,
                "throttle_norm": self.throttle0,
                "residuals": {"udot_fps2": tr.udot_fps2, "wdot_fps2": tr.wdot_fps2,
                              "qdot_rps2": tr.qdot_rps2},
                "minus_file_trim": {
                    "alpha_deg": self.alpha0_deg - ac.trim.alpha_deg,
                    "theta_deg": self.theta0_deg - ac.trim.theta_deg,
                    "pitch_trim_norm": tr.pitch_trim_norm - ac.trim.pitch_trim_norm,
                    "throttle_norm": self.throttle0 - ac.trim.throttle_norm},
            }
            d["gear"] = {"main_units": list(self.gear.main), "nose_units": list(self.gear.nose),
                         "names": list(self.gear.names)}
            d["elevator_limits_deg"] = [self._de_lo, self._de_hi]
        return d

    def close(self) -> None:
        self.fdm = None
