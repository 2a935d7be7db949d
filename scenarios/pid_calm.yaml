# PID baseline in calm air: the reference the gusty runs are compared with.
name: pid_calm
description: PID baseline, 2.75 deg glideslope, calm air.
controller: {type: pid}
gusts: {model: none}
# Linear-vs-JSBSim tolerances (autoland run --plant both / autoland compare).
compare:
  tolerances: {rms_h_ft: 5.0, max_h_ft: 15.0, rms_dtheta_deg: 1.0, x_td_ft: 300.0, t_flare_s: 1.5}
# Checks collected by the pytest plugin (pytest scenarios/). Add jsbsim to plants and
# `compare: true` once the JSBSim plant flies this scenario.
checks:
  plants: [linear]
  criteria: true
  limits:
    max_abs_h_err_ft_glideslope: 20.0
    max_abs_h_err_ft_flare: 10.0
    max_abs_de_deg: 25.0
    t_flare_s: [20.0, 24.0]
golden:
  linear:
    file: golden/pid_calm_linear.csv
    tolerances: {h_ft: 2.0, de_deg: 1.0, dtheta_deg: 0.5}
