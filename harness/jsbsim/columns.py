"""The JSBSim plant's log columns beyond the core ones (:data:`harness.outputs.log.CORE_COLUMNS`).

Kept apart from :mod:`harness.jsbsim.plant` so that the comparison's signal names
(:mod:`harness.verify.compare.tolerances`) can list them without loading JSBSim.
"""

#: ``JSBSimPlant.extra_columns``, in the order of ``JSBSimPlant.extras()``. Units in the names;
#: ``elevator_sat``, ``elevator_rate_sat``, ``wow_main`` and ``wow_nose`` are 0/1 flags.
EXTRA_COLUMNS: tuple[str, ...] = (
    "airspeed_fps", "ground_speed_fps", "alpha_aero_deg", "theta_deg", "gamma_deg",
    "throttle_norm", "thrust_lbs", "speedbrake_norm", "elevator_pos_deg", "elevator_sat",
    "elevator_rate_sat", "wow_main", "wow_nose", "gear_force_lbs", "main_gear_agl_ft",
    "wind_north_fps", "wind_down_fps", "rollout_time_s",
)
