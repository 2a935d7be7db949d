"""``autoland train CONFIG [--out DIR]``: DHP training of both modes and the checkpoint.

Prints one line per adaptive-critic cycle (losses, costate and gain errors against the
Riccati solution, elapsed time), shows a progress bar with an ETA over the cycles of both modes
(stderr, only on a terminal, off with ``--quiet``, like the campaigns) and writes ``model.safetensors`` + ``metadata.json``
(:mod:`linear_model.dhp.checkpoint`) into ``--out`` or the config's ``output``.
"""

from __future__ import annotations

import platform
import sys
import time
from pathlib import Path

import torch

from aircraft.model import load_aircraft
from linear_model.dhp import checkpoint, problems
from linear_model.dhp.config import load_config
from linear_model.paths import name_for
from linear_model.dhp.run import MODES, train_mode
from linear_model.dynamics import model_for_aircraft
from linear_model.validation import InputError


def regenerate_command(cfg, out_dir: str | None) -> str:
    """The command that trains the checkpoint again: a packaged config by name, another by
    the path it was given (from the working directory it was trained in)."""
    name = name_for(cfg.file, kind="config", base_dir=Path.cwd())
    return f"autoland train {name}" + (f" --out {out_dir}" if out_dir else "")


def run_train(config_path: str, out_dir: str | None, *, quiet: bool = False,
              progress: bool | None = None) -> int:
    """Train the config's networks and write the checkpoint; returns the exit code (0).

    ``progress``: the cycle progress bar (default: on when stderr is a terminal and not
    ``quiet``).

    Raises
    ------
    InputError
        Bad config or aircraft file (the CLI prints it as one line, exit 2).
    """
    cfg = load_config(config_path)
    if cfg.kind == "family":
        from harness.training.family import run_train_family

        return run_train_family(cfg, config_path, out_dir, quiet=quiet)
    ac_path = cfg.aircraft_path()
    if not ac_path.is_file():
        raise InputError(cfg.file, "aircraft", "an existing aircraft file", cfg.aircraft)
    ac = load_aircraft(ac_path)
    model = model_for_aircraft(ac)
    from linear_model.dhp.run import design

    dsn = design(cfg, model_for_aircraft(ac, keep_speed=True), ac.trim.throttle_norm)
    torch.set_num_threads(cfg.t("threads"))
    out = cfg.output_path(out_dir)
    from tqdm import tqdm

    if progress is None:
        progress = not quiet and sys.stderr.isatty()
    bar = tqdm(total=len(MODES) * cfg.t("cycles"), unit="cycle", file=sys.stderr,
               disable=not progress, smoothing=0.3, desc=f"train {Path(config_path).stem}")
    # the cycle lines go above the bar (tqdm.write), not through it
    say = ((lambda *a: None) if quiet else
           (lambda *a: tqdm.write(" ".join(map(str, a)), file=sys.stdout)) if progress else
           (lambda *a: print(*a, flush=True)))
    t0 = time.perf_counter()
    nets, results = {}, {}
    for k, mode in enumerate(MODES):
        say(f"[{mode}] training ({cfg.kind}, dt {cfg.dt_s} s)")

        def log(row, mode=mode):
            bar.update(1)
            say(f"[{mode}] cycle {row['cycle']:3d}  critic loss {row['critic_loss']:.3e}  "
                f"action loss {row['action_loss']:.3e}  costate err {row['costate_error']:.4f}  "
                f"gain err {row['gain_error']:.4f}  elapsed {row['elapsed_s']:.1f} s")

        tr, res, bound = train_mode(cfg, model, mode, log=log, dsn=dsn)
        bar.n = (k + 1) * cfg.t("cycles")  # a mode that stopped early: skip its rest
        bar.refresh()
        nets[mode] = (res.action, res.critic, torch.as_tensor(res.critic_out_scale))
        results[mode] = {"final": res.final, "history": res.history, "seconds": res.seconds,
                         "rank2_costate_error_bound": bound, "cycles_run": len(res.history),
                         "state_scale": list(tr.p.scale), "critic_out_scale":
                         [float(v) for v in res.critic_out_scale]}
    bar.close()
    seconds = time.perf_counter() - t0
    meta = {  # files named as linear_model.paths reads them back: from the checkpoint directory
        "aircraft_file": name_for(ac_path, kind="aircraft", base_dir=out),
        "aircraft_sha256": checkpoint.sha256_file(ac_path),
        "aircraft_name": ac.name, "derivatives": ac.derivatives,
        "trim": {"alpha_deg": ac.trim.alpha_deg, "theta_deg": ac.trim.theta_deg,
                 "gamma_deg": ac.trim.gamma_deg, "vt_fps": ac.condition.vt_fps,
                 "h_agl_ft": ac.condition.h_agl_ft},
        "config_file": name_for(cfg.file, kind="config", base_dir=out),
        "config_sha256": checkpoint.sha256_file(cfg.file),
        "kind": cfg.kind, "dt_s": cfg.dt_s,
        "weights": dict(zip(("a1", "a2", "a3"), cfg.weights),
                        **({"a4": cfg.a4} if cfg.a4 is not None else {})),
        **({"flare_weights": dict(zip(("a1", "a2", "a3"), cfg.flare_weights))}
           if cfg.flare_weights else {}),
        "gamma_deg": cfg.gamma_deg if cfg.kind == "single" else None,
        "gamma_range_deg": list(cfg.gamma_range_deg) if cfg.kind == "multi" else None,
        "flare": {"h_f_ft": cfg.h_f_ft, "hdot_td_fps": cfg.hdot_td_fps,
                  "tau_x_ft": cfg.tau_x_ft},
        "state_scaling": {"glideslope": list(problems.state_scale("glideslope", dsn)),
                          "flare": list(problems.state_scale("flare", dsn)),
                          "u_scale_deg": problems.U_SCALE,
                          "gamma_feature": "(gamma_deg - 4.5) / 2.5"},
        "network_sizes": {"action_hidden": cfg.action_hidden, "critic_hidden": cfg.critic_hidden,
                          "linear_skip": cfg.linear_skip},
        "seed": cfg.seed, "training": {k: cfg.t(k) for k in (
            "cycles", "points", "horizon_steps", "flare_horizon_steps", "tube", "tube_sigma",
            "critic_sweeps", "fit_iters", "init_iters", "threads", "l2", "critic_target")
            + (("target_steps",) if cfg.t("target_steps") > 1 else ())
            + (("engine",) if cfg.t("engine") != "reference" else ())
            + (("trajectory_bound",) if cfg.t("trajectory_bound") is not None else ())},
        "training_time_s": seconds, "modes": results,
        "final_errors": {m: {k: results[m]["final"].get(k) for k in
                             ("costate_error", "gain_error", "gain_fit_error")} for m in MODES},
        **({"design": dict(cfg.design, incremental=cfg.a4 is not None,
                           retard=(vars(dsn.retard) if dsn and dsn.retard else None))}
           if dsn is not None else {}),
        "torch_version": torch.__version__, "python": platform.python_version(),
        "regenerate": regenerate_command(cfg, out_dir),
    }
    checkpoint.save(out, nets, meta)
    for m in MODES:
        fe = meta["final_errors"][m]
        say(f"[{m}] final costate err {fe['costate_error']:.4f}  gain err {fe['gain_error']:.4f}")
    say(f"wrote {out} in {seconds:.1f} s")
    return 0

