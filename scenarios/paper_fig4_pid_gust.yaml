# Paper Fig. 4: PID baseline on the 2.75 deg glideslope with Dryden gusts, flare at 50 ft.
name: paper_fig4_pid_gust
description: PID baseline, 2.75 deg glideslope, light Dryden turbulence, exponential flare.
aircraft: b737_approach
plant: linear
controller: {type: pid}
glideslope: {gamma_deg: 2.75}
flare: {h_f_ft: 50.0, hdot_td_fps: -2.5}
gusts: {model: dryden2, seed: 1, w20_fps: 25.0}
