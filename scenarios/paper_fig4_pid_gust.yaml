# Paper Fig. 4: PID baseline on the 2.75 deg glideslope with Dryden gusts, flare at 50 ft.
name: paper_fig4_pid_gust
description: PID baseline, 2.75 deg glideslope, light Dryden turbulence, exponential flare.
aircraft: b737_approach
plant: linear
controller: {type: pid}
glideslope: {gamma_deg: 2.75}
flare: {h_f_ft: 50.0, hdot_td_fps: -2.5}
gusts: {model: dryden2, seed: 1, w20_fps: 25.0}
# Linear-vs-JSBSim tolerances (autoland run --plant both / autoland compare).
compare:
  tolerances: {rms_h_ft: 8.0, rms_dtheta_deg: 1.5, x_td_ft: 400.0, t_flare_s: 2.0}
# Checks collected by the pytest plugin (pytest scenarios/). The paper: flare at about 22 s.
checks:
  plants: [linear]
  criteria: true
  limits:
    t_flare_s: [20.0, 24.0]
    max_abs_h_err_ft_glideslope: 20.0
    max_abs_de_deg_flare: 5.0
