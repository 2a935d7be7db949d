"""The ``autoland`` command line. Nothing imports this module."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("JSBSIM_DEBUG", "0")  # before any jsbsim import: silences the banner

from linear_model.validation import InputError  # noqa: E402

REPO = Path(__file__).resolve().parent.parent


def _plants(scenario, override: str | None) -> list[str]:
    choice = override or scenario.resolved["plant"]
    return ["linear", "jsbsim"] if choice == "both" else [choice]


def cmd_run(args) -> int:
    from .outputs import summary_table, write_run
    from .runner import run
    from .scenario import load_scenario

    scenario = load_scenario(args.scenario)
    results = [run(scenario, p) for p in _plants(scenario, args.plant)]
    out = Path(args.out) if args.out else Path("runs") / scenario.name
    files = {r.plant: write_run(r, out) for r in results}
    if args.json:
        payload = {"scenario": scenario.name, "scenario_hash": scenario.hash,
                   "plants": {r.plant: r.summary for r in results}, "files": files}
        print(json.dumps(payload, indent=2, default=float))
    else:
        print(summary_table(results))
        print(f"files in {out}/")
    return 0


def cmd_linearize(args) -> int:
    from .linearize import run_linearize

    return run_linearize(args.aircraft, check=args.check)


def cmd_train(args) -> int:
    from .train import run_train

    return run_train(args.config, args.out, quiet=args.quiet)


def cmd_demo(args) -> int:
    args.scenario = str(REPO / "scenarios" / "paper_fig4_pid_gust.yaml")
    args.plant = None
    args.json = False
    return cmd_run(args)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="autoland", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("run", help="fly a scenario file")
    r.add_argument("scenario")
    r.add_argument("--plant", choices=["linear", "jsbsim", "both"])
    r.add_argument("--out", help="output folder (default runs/<scenario name>)")
    r.add_argument("--json", action="store_true", help="print the summary as JSON")
    r.set_defaults(func=cmd_run)

    li = sub.add_parser("linearize", help="trim and linearize an aircraft file (in place)")
    li.add_argument("aircraft")
    li.add_argument("--check", action="store_true",
                    help="recompute and compare with the file; exit 1 if they differ")
    li.set_defaults(func=cmd_linearize)

    t = sub.add_parser("train", help="train a DHP controller from a training config")
    t.add_argument("config")
    t.add_argument("--out", help="output folder (default: the config's output key)")
    t.add_argument("--quiet", action="store_true")
    t.set_defaults(func=cmd_train)

    d = sub.add_parser("demo", help="the main job on embedded defaults")
    d.add_argument("--out", default="runs/demo")
    d.set_defaults(func=cmd_demo)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except InputError as exc:
        print(f"autoland: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("autoland: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
