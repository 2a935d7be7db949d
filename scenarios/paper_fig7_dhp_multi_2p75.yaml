# Paper Fig. 7: the multi-trajectory DHP controller (one action network, glideslope angle as
# an input; paper 3.2) on the 2.75 deg glideslope, calm air. `autoland figure fig7` flies this
# and the LQR optimum on the same scenario and overlays them (largest path difference in ft).
# Checkpoint: .venv/bin/autoland train configs/dhp_multi_2to7.yaml
#
# Departures from the paper, all for steep angles (the paper flew Figs. 7-8 in glideslope
# mode only):
# - The flare keeps a fixed distance constant tau_x = 1178 ft (a 5 s time constant at
#   235.6 ft/s) and engages at its tangent height h_f = tau_x (V tan g - 2.0)/V (46.6 ft at
#   2.75 deg, 93.1 at 5, 134.6 at 7). The 737's flight path lags pitch by ~1/Z_w = 2.3 s, so
#   the paper's 50 ft flare (1.9 s at 7 deg) cannot be followed on a steep path.
# - The flare aims at a 2.0 ft/s touchdown sink (the paper's figures: 2.5) for margin in the
#   [-3, 0] ft/s window at 7 deg.
# - Each angle starts ON its own path at 300 ft (the paper started all three at x = -6245 ft,
#   which puts the aircraft 246 ft below the 5 deg path and 467 ft below the 7 deg one), and
#   the aim point is placed so that the commanded touchdown, x_aim - h_f/tan g +
#   tau_x ln(V tan g / 2.0), is at x = 700 ft: aim_x_ft = -371.8 ft here.
name: paper_fig7_dhp_multi_2p75
description: Multi-trajectory DHP, 2.75 deg glideslope, calm air, fixed-tau flare.
aircraft: b737_approach
plant: linear
controller:
  type: dhp
  params: {checkpoint: checkpoints/dhp_multi_2to7}
initial: {x_ft: -6617.5, h_ft: 300.0}
glideslope: {gamma_deg: 2.75, aim_x_ft: -371.8}
flare: {h_f_ft: null, tau_x_ft: 1178.0, hdot_td_fps: -2.0}
gusts: {model: none}
checks:
  plants: [linear]
  criteria: true
