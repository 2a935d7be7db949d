# DHP single trajectory (paper 3.1) at the implementation rate dt_s = 0.05 s (issue 10, item 1):
# the paper's weights, glideslope and flare law, only the sample time changed. The horizons
# keep the paper's 40 s / 30 s of flight; the critic target covers 1 s of model steps per
# sweep (target_steps), which the 1 s design does in one.
# Regenerate: .venv/bin/autoland train configs/dhp_single_0p05.yaml
aircraft: aircraft/b737_approach.yaml
output: checkpoints/dhp_single_0p05
seed: 0
kind: single
dt_s: 0.05
weights: {a1: 0.01, a2: 1.0, a3: 0.009}
gamma_deg: 2.75
flare: {h_f_ft: 50.0, hdot_td_fps: -2.5}
network: {action_hidden: [2, 2], critic_hidden: [2, 2], linear_skip: true}
training: {cycles: 30, horizon_steps: 800, flare_horizon_steps: 600, tube: 20, tube_sigma: 0.3,
           critic_sweeps: 3, critic_target: full, target_steps: 20, fit_iters: 50,
           init_iters: 100, threads: 2}
