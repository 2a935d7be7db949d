# The LQR optimum of paper section 3.3 (the DHP's fixed point) on the Fig. 4 conditions:
# 2.75 deg glideslope from the paper's initial conditions, Dryden gusts, 50 ft flare; flown
# on both plants. The LQR is designed at the paper's 1 s sample time and its output held.
name: lqr_2p75_gust
description: LQR (1 s design), 2.75 deg glideslope, light Dryden turbulence, flare; linear and JSBSim.
aircraft: b737_approach
plant: both
controller: {type: lqr}
glideslope: {gamma_deg: 2.75}
flare: {h_f_ft: 50.0, hdot_td_fps: -2.5}
gusts: {model: dryden2, seed: 6, w20_fps: 25.0}
checks:
  plants: [linear]
  criteria: true
