# ILLUSTRATIVE ONLY: hand-typed, plausible jet-transport approach derivatives (orders of
# magnitude of published large-transport data), NOT taken from JSBSim or from any one
# aircraft's data. It shows that an aircraft can be added without code: the linear plant
# needs only this file. There is no `jsbsim:` section, so `autoland linearize` refuses it.
# Units: see aircraft/model.py (u, w in ft/s; q in rad/s; dE in deg, TE down positive).
name: Illustrative jet transport (hand-typed)
description: >-
  Illustrative example of a user-supplied aircraft file with published-style derivatives,
  approach configuration at 230 ft/s and 300 ft. Not a real aircraft; do not cite.
condition:
  vt_fps: 230.0
  h_agl_ft: 300.0
  gamma_deg: 0.0
  flaps_norm: 1.0
  gear_down: true
trim:
  alpha_deg: 5.0
  theta_deg: 5.0
  gamma_deg: 0.0
  elevator_deg: -5.0
  throttle_norm: 0.6
derivatives:
  Xu: -0.035      # 1/s
  Xw: 0.08        # 1/s
  Xq: 0.0         # ft/s per rad/s
  Zu: -0.28       # 1/s (about -2 g / V)
  Zw: -0.55       # 1/s
  Zq: 0.0         # ft/s per rad/s
  Mu: 0.0         # 1/(ft s)
  Mw: -0.004      # 1/(ft s)
  Mq: -0.75       # 1/s
  XdE: 0.0        # ft/s^2 per deg
  ZdE: -0.09      # ft/s^2 per deg
  MdE: -0.013     # rad/s^2 per deg
  XdT: 12.0       # ft/s^2 per unit throttle
  ZdT: -0.8       # ft/s^2 per unit throttle
  MdT: 0.01       # rad/s^2 per unit throttle
elevator:
  deg_per_norm: 20.0
  sign: 1
  min_deg: -20.0
  max_deg: 20.0
  rate_limit_dps: 40.0
geometry:
  cg_height_on_gear_ft: 5.0
provenance:
  source: hand-typed illustrative values (see header comment); not generated
