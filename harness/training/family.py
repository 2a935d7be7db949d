"""``autoland train CONFIG`` for ``kind: family``: the DHP across a model family.

Same cycle lines and checkpoint format as :mod:`harness.training.dhp`; the metadata names the
family index and every member file with its sha256 and trim (the controller's trim
schedule), and holds each member's final costate and gain errors against its own Riccati
solution (:func:`linear_model.dhp.family.member_errors`).
"""

from __future__ import annotations

import platform
import time

import torch

from aircraft.family import load_family
from linear_model.dhp import checkpoint, problems
from linear_model.paths import name_for
from linear_model.dhp.family import train_family_mode
from linear_model.dhp.run import MODES
from linear_model.family import FamilyModel
from linear_model.validation import InputError


def run_train_family(cfg, config_path: str, out_dir: str | None, *, quiet: bool = False) -> int:
    from harness.training.dhp import regenerate_command

    idx = cfg.aircraft_path()
    if not idx.is_file():
        raise InputError(cfg.file, "aircraft", "an existing aircraft family index", cfg.aircraft)
    if cfg.tau_x_ft is None:
        raise InputError(cfg.file, "flare", "a fixed flare.tau_x_ft for kind: family",
                         "a tangent flare (h_f_ft)")
    fam_file = load_family(idx)
    family = FamilyModel(fam_file.gammas_deg, fam_file.aircraft())
    torch.set_num_threads(cfg.t("threads"))
    out = cfg.output_path(out_dir)
    say = (lambda *a: None) if quiet else (lambda *a: print(*a, flush=True))
    t0 = time.perf_counter()
    nets, results = {}, {}
    for mode in MODES:
        say(f"[{mode}] training (family of {len(family.models)} models, dt {cfg.dt_s} s)")

        def log(row, mode=mode):
            say(f"[{mode}] cycle {row['cycle']:3d}  critic loss {row['critic_loss']:.3e}  "
                f"action loss {row['action_loss']:.3e}  costate err {row['costate_error']:.4f}  "
                f"gain err {row['gain_error']:.4f}  elapsed {row['elapsed_s']:.1f} s")

        tr, res, members = train_family_mode(cfg, family, mode, log=log)
        nets[mode] = (res.action, res.critic, torch.as_tensor(res.critic_out_scale))
        results[mode] = {"final": res.final, "history": res.history, "seconds": res.seconds,
                         "members": members, "cycles_run": len(res.history),
                         "state_scale": list(tr.p.scale),
                         "critic_out_scale": [float(v) for v in res.critic_out_scale]}
        for m in members:
            say(f"[{mode}] gamma {m['gamma_deg']:4.1f}  costate err {m['costate_error']:.4f}  "
                f"gain err {m['gain_error']:.4f}")
    seconds = time.perf_counter() - t0
    meta = {  # files named as linear_model.paths reads them back: from the checkpoint directory
        "kind": "family",
        "family_file": name_for(idx, kind="aircraft", base_dir=out),
        "family_sha256": checkpoint.sha256_file(idx),
        "members": [{"gamma_deg": m.gamma_deg,
                     "aircraft_file": name_for(m.path, kind="aircraft", base_dir=out),
                     "aircraft_sha256": checkpoint.sha256_file(m.path),
                     "trim": {"alpha_deg": ac.trim.alpha_deg, "theta_deg": ac.trim.theta_deg,
                              "elevator_deg": ac.trim.elevator_deg,
                              "gamma_deg": ac.trim.gamma_deg},
                     "speedbrake": m.speedbrake}
                    for m, ac in zip(fam_file.members, family.aircraft)],
        "vt_fps": family.v_fps,
        "config_file": name_for(cfg.file, kind="config", base_dir=out),
        "config_sha256": checkpoint.sha256_file(cfg.file),
        "dt_s": cfg.dt_s, "weights": dict(zip(("a1", "a2", "a3"), cfg.weights)),
        "gamma_range_deg": list(cfg.gamma_range_deg),
        "flare": {"h_f_ft": cfg.h_f_ft, "hdot_td_fps": cfg.hdot_td_fps, "tau_x_ft": cfg.tau_x_ft},
        "state_scaling": {"glideslope": list(problems.GS_SCALE),
                          "flare": list(problems.FLARE_SCALE), "u_scale_deg": problems.U_SCALE,
                          "gamma_feature": "(gamma_deg - 4.5) / 2.5"},
        "network_sizes": {"action_hidden": cfg.action_hidden, "critic_hidden": cfg.critic_hidden,
                          "linear_skip": cfg.linear_skip},
        "seed": cfg.seed, "training": {k: cfg.t(k) for k in (
            "cycles", "points", "critic_sweeps", "fit_iters", "init_iters", "threads", "l2",
            "critic_target")},
        "training_time_s": seconds, "modes": results,
        "final_errors": {m: {k: results[m]["final"].get(k) for k in
                             ("costate_error", "gain_error", "gain_fit_error")} for m in MODES},
        "member_errors": {m: results[m]["members"] for m in MODES},
        "torch_version": torch.__version__, "python": platform.python_version(),
        "regenerate": regenerate_command(cfg, out_dir),
    }
    checkpoint.save(out, nets, meta)
    say(f"wrote {out} in {seconds:.1f} s")
    return 0
