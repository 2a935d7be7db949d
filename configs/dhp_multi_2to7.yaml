# DHP multiple trajectories (paper 3.2): random states, glideslope 2..7 deg as a constant extra
# input, 10^6 points per cycle. Regenerate: .venv/bin/autoland train configs/dhp_multi_2to7.yaml
aircraft: b737_approach
output: dhp_multi_2to7
seed: 0
kind: multi
dt_s: 1.0
weights: {a1: 0.01, a2: 1.0, a3: 0.009}
gamma_range_deg: [2.0, 7.0]
# The flare keeps a 5 s time constant at every angle (tau_x = 1178 ft; it engages at the
# tangent height, which follows gamma): see scenarios/paper_fig7_dhp_multi_7.yaml. The
# training problem does not depend on hdot_td_fps; the flare law flown (and checked) does.
flare: {tau_x_ft: 1178.0, hdot_td_fps: -2.0}
network: {action_hidden: [2, 2], critic_hidden: [2, 2], linear_skip: true}
# The paper's size: 10^6 points, 17 cycles. Two critic sweeps per cycle once the action
# stabilises the model, with the full critic target (eq. 3.9 plus the action-Jacobian term),
# which eq. 3.9 alone does not survive (see linear_model/dhp/trainer.py).
training: {cycles: 17, points: 1000000, critic_sweeps: 2, critic_target: full, fit_iters: 50,
           init_iters: 100, threads: 2}
