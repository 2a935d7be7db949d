# Paper Fig. 6: the elevator of the single-trajectory DHP controller (calm air, paper ICs).
# The large deflection of the first 3-5 s is the push-over from the level trim onto the
# 2.75 deg path: see <name>_linear_elevator.png. checks: pins the early deflection.
name: paper_fig6_dhp_elevator
description: DHP single-trajectory controller, calm air; elevator against time.
aircraft: b737_approach
plant: linear
controller:
  type: dhp
  params: {checkpoint: checkpoints/dhp_single_2p75}
glideslope: {gamma_deg: 2.75}
flare: {h_f_ft: 50.0, hdot_td_fps: -2.5}
gusts: {model: none}
checks:
  plants: [linear]
  criteria: true
  limits:
    max_abs_de_deg: [15.0, 24.1]   # the large early push-over deflection (Fig. 6)
    max_abs_h_err_ft_glideslope: 20.0
