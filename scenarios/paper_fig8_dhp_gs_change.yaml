# Paper Fig. 8: online glideslope change 2.75 -> 7 deg at 150 ft, with gusts, one action
# network throughout (the multi-trajectory DHP: the angle is an input, paper 3.2).
# Checkpoint: .venv/bin/autoland train configs/dhp_multi_2to7.yaml
#
# How the new path is anchored: when h first falls to 150 ft the 7 deg path starts from the
# *commanded* point at that instant, so h_cmd is continuous and only its slope changes; the
# aim point moves 150/tan(2.75) - 150/tan(7) = 1901.2 ft back towards the aircraft
# (linear_model/commands.py).
# To land in the runway window after that move, the initial 2.75 deg path aims at
# x = 550.5 ft, so that the 7 deg path aims at -1350.7 ft and its fixed-tau flare
# (tau_x 1178 ft, engaging at 134.6 ft, aiming at a 2.0 ft/s sink: see
# paper_fig7_dhp_multi_7.yaml) commands touchdown at x = 700 ft.
# The change happens at x = -2572.3 ft.
name: paper_fig8_dhp_gs_change
description: Multi-trajectory DHP, 2.75 -> 7 deg at 150 ft online, light Dryden turbulence.
aircraft: b737_approach
plant: linear
controller:
  type: dhp
  params: {checkpoint: checkpoints/dhp_multi_2to7}
initial: {x_ft: -5695.1, h_ft: 300.0}
glideslope:
  gamma_deg: 2.75
  aim_x_ft: 550.5
  schedule: [{h_ft: 150.0, gamma_deg: 7.0}]
flare: {h_f_ft: null, tau_x_ft: 1178.0, hdot_td_fps: -2.0}
gusts: {model: dryden2, seed: 1, w20_fps: 25.0}
checks:
  plants: [linear]
  criteria: true
  limits:
    t_glideslope_change_s: [12.0, 15.0]
