# PID, LQR and DHP on the same 200 dispersed draws (common random numbers), linear plant.
# autoland campaign campaigns/compare_controllers_linear.yaml [--json]
name: compare_controllers_linear
description: PID vs LQR vs DHP, linear plant, Dryden gusts, dispersed W20, wind, glideslope, IC.
base_scenario: paper_fig4_pid_gust
runs: 200
seed: 1997
plants: [linear]
controllers:
  - {name: pid, type: pid}
  - {name: lqr, type: lqr}            # the paper's 1 s design, held between samples
  - {name: dhp, type: dhp, params: {checkpoint: dhp_single_2p75}}
gust_model: dryden2
dispersions:
  w20_fps: {dist: uniform, lo: 0.0, hi: 30.0}
  tailwind_fps: {dist: normal, mean: 0.0, std: 4.0, lo: -10.0, hi: 10.0}
  gamma_deg: {dist: choice, values: [2.5, 2.75, 3.0]}
  dh0_ft: {dist: normal, mean: 0.0, std: 10.0, lo: -30.0, hi: 30.0}
  dx0_ft: {dist: uniform, lo: -200.0, hi: 200.0}
  dw0_fps: {dist: normal, mean: 0.0, std: 2.0, lo: -6.0, hi: 6.0}
