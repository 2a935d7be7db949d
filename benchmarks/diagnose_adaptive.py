"""Why the adaptation moves the linear-plant touchdown (issue 11), on tuning draws only.

    python benchmarks/diagnose_adaptive.py [--runs 200] [--out runs/diagnose_adaptive]

Flies the frozen design and ``dhp_adaptive`` on the **linear plant** over the draws of
``campaigns/adaptive_vs_frozen_jsbsim.yaml`` with its seed replaced by the tuning seed (2026,
:mod:`tune_adaptive`), and switches the causes on one at a time:

* condition ``design``: the checkpoint's own glideslope (2.75 deg), no tailwind, calm air;
  only the initial state is dispersed. The linear plant is then the design problem itself.
* ``dispersed_calm``: the campaign's glideslope and tailwind dispersion, calm air (the plant's
  kinematics and the flare law then differ from the ones the checkpoint was trained for).
* ``design_gusts``: the design condition with the campaign's Dryden gusts.
* ``full``: the campaign's dispersion.

for two starting points (the committed ``dhp_single_2p75`` and a checkpoint holding the exact
LQ fixed point of the same problems, ``tests/_adaptive_util.py``) and two forms of the DHP
targets (``next_state: measured``, the default, and ``next_state: model`` with
``rls_p0: 0.01``). Prints the change of the touchdown means against the frozen design (per
cent of the frozen mean) and the paired t value of the hdot_TD shift.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests"))

from _adaptive_util import optimal_checkpoint  # noqa: E402
from adaptive_targets import load_records, targets  # noqa: E402
from tune_adaptive import CAMPAIGN, TUNE_SEED  # noqa: E402

from harness.campaign.execute import run_campaign  # noqa: E402
from harness.campaign.spec import parse_campaign  # noqa: E402
from linear_model.validation import read_yaml  # noqa: E402

ONE = lambda v: {"dist": "choice", "values": [v]}  # noqa: E731
CONDITIONS = {
    "design": {"w20_fps": ONE(0.0), "gamma_deg": ONE(2.75), "tailwind_fps": ONE(0.0)},
    "dispersed_calm": {"w20_fps": ONE(0.0)},
    "design_gusts": {"gamma_deg": ONE(2.75), "tailwind_fps": ONE(0.0)},
    "full": {},
}
TARGETS = {"measured": {}, "model_p0_0p01": {"next_state": "model", "rls_p0": 0.01}}


def fly(out: Path, runs: int, ckpt: str, condition: dict, params: dict) -> dict:
    raw = read_yaml(CAMPAIGN, what="campaign")
    disp = {k: v for k, v in raw["dispersions"].items()
            if k not in ("weight_delta_lbs", "cg_delta_in")}  # JSBSim-only dispersions
    disp.update(condition)
    raw.update(seed=TUNE_SEED, runs=runs, plants=["linear"], dispersions=disp,
               outputs={"plots": False, "report": False},
               controllers=[{"name": "dhp_frozen", "type": "dhp", "params": {"checkpoint": ckpt}},
                            {"name": "dhp_adaptive", "type": "dhp_adaptive",
                             "params": {"checkpoint": ckpt, **params}}])
    camp = parse_campaign(raw, file=str(CAMPAIGN), base_dir=CAMPAIGN.parent)
    run_campaign(camp, out, workers=0, quiet=True)
    return targets(load_records(out))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--out", default="runs/diagnose_adaptive")
    a = ap.parse_args(argv)
    out = Path(a.out) / f"seed{TUNE_SEED}_runs{a.runs}"
    lq = optimal_checkpoint(out / "lq_checkpoint")
    ckpts = {"dhp_single_2p75": "checkpoints/dhp_single_2p75", "exact_lq": str(lq)}
    print(f"linear plant, campaign seed {TUNE_SEED}, {a.runs} draws; change of the touchdown "
          "means adaptive vs frozen (% of the frozen mean), paired t of the hdot_TD shift")
    print(f"{'checkpoint':16s} {'targets':14s} {'condition':15s} {'x_TD %':>7s} "
          f"{'hdot_TD %':>9s} {'theta_TD %':>10s} {'t hdot':>7s}")
    for cn, ck in ckpts.items():
        for tn, tp in TARGETS.items():
            for kn, cond in CONDITIONS.items():
                r = fly(out / f"{cn}_{tn}_{kn}", a.runs, ck, cond, tp)
                m = r["linear_mean_rel_change"]
                print(f"{cn:16s} {tn:14s} {kn:15s} {100 * m['x_td_ft']['rel']:7.2f} "
                      f"{100 * m['hdot_td_fps']['rel']:9.2f} {100 * m['theta_td_deg']['rel']:10.2f}"
                      f" {m['hdot_td_fps']['t']:7.2f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
