# Calm air, small initial perturbation, reference ON the 2.75 deg glideslope: the case where
# the linear model and the JSBSim 737 should agree closely. The aircraft file is trimmed
# descending at -2.75 deg, so on the glideslope the perturbation state (alpha, q, theta, and
# the throttle around its trim) stays small the whole way and the only differences left are
# the linear-model error itself (plus the autothrottle, which the linear model replaces by
# "thrust cancels u"). Compare the glideslope segment; the flare adds ground effect and the
# throttle retard, which the linear model does not have.
name: calm_small_perturbation
description: PID, calm air, on the 2.75 deg glideslope from a glideslope trim, small w/q offset.
aircraft: b737_glideslope_2p75
plant: both
controller: {type: pid}
initial: {w_fps: 0.5, q_dps: 0.05, dtheta_deg: 0.0, x_ft: -6245.0, h_ft: 300.0}
glideslope: {gamma_deg: 2.75}
flare: {enabled: true, h_f_ft: 50.0, hdot_td_fps: -2.5}
gusts: {model: none}
# Flare retard over 8 s (the plant default): see scenarios/jsbsim_fig4_pid_gust.yaml.
jsbsim: {retard_time_s: 8.0}
