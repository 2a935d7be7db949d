"""The ``autoland`` command line. Nothing imports this module."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("JSBSIM_DEBUG", "0")  # before any jsbsim import: silences the banner

from linear_model.validation import InputError  # noqa: E402


def _plants(scenario, override: str | None) -> list[str]:
    choice = override or scenario.resolved["plant"]
    return ["linear", "jsbsim"] if choice == "both" else [choice]


def cmd_run(args) -> int:
    """Fly a scenario. Exit 0 when every criterion, check and tolerance passes, 1 when any
    fails (listed under ``verdict``), 2 for bad input; ``--no-fail``: 0 whatever the verdict."""
    from harness.verify.checks import run_verdict
    from harness.outputs.files import summary_table
    from harness.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    if getattr(args, "no_plots", False):
        scenario = scenario.with_overrides(outputs={**scenario.resolved["outputs"],
                                                    "plots": False})
    plants = _plants(scenario, args.plant)
    if getattr(args, "update_golden", False):
        from harness.verify.golden import update_golden

        done = update_golden(scenario, None if args.plant is None else plants)
        for plant, path, summary in done:
            print(f"golden {plant}: {path} ({summary['outcome']})")
        return 0
    from harness.pipeline import run_scenario

    out = Path(args.out) if args.out else Path("runs") / scenario.name
    rs = run_scenario(scenario, plants, out)
    fails = run_verdict(scenario, rs.logs, rs.comparison, rs.comparison_error)
    verdict = {"passed": not fails,
               "failures": [{"item": f.name, "message": f.message} for f in fails]}
    if args.json:
        payload = {"scenario": scenario.name, "scenario_hash": scenario.hash,
                   "plants": {r.plant: r.summary for r in rs.results}, "files": rs.files,
                   "comparison": rs.comparison.to_dict() if rs.comparison else None,
                   "comparison_error": rs.comparison_error or None,
                   "report": rs.extra_files.get("report"), "verdict": verdict}
        print(json.dumps(payload, indent=2, default=float))
    else:
        print(summary_table(rs.results))
        if rs.comparison is not None:
            from harness.verify.compare import comparison_text

            print(comparison_text(rs.comparison))
        if rs.comparison_error:
            print(f"no comparison: {rs.comparison_error}")
        print(f"files in {out}/")
        print(f"report: {rs.extra_files['report']}")
        if fails:
            print(f"verdict: FAIL ({len(fails)})" + ("; --no-fail: exit status 0"
                                                     if args.no_fail else ""))
            for f in fails:
                print(f"  {f.name}: {f.message}")
        else:
            print("verdict: PASS")
    return 1 if fails and not args.no_fail else 0


def cmd_compare(args) -> int:
    from harness.verify.compare import (comparison_text, compare_logs, parse_tol_options,
                          write_comparison_plot)
    from harness.outputs.log import load_log

    tols = parse_tol_options(args.tol)
    a, b = load_log(args.log_a), load_log(args.log_b)
    c = compare_logs(a, b, tolerances=tols, allow_different=args.allow_different)
    if args.plot:
        write_comparison_plot(a, b, args.plot, a.meta.get("scenario_name", "comparison"))
    if args.report:
        from harness.outputs.report import write_report

        write_report(args.report, [a, b], c)
    if args.json:
        print(json.dumps(c.to_dict(), indent=2, default=float))
    else:
        print(comparison_text(c))
    return 0 if c.passed else 1


def cmd_linearize(args) -> int:
    from harness.jsbsim.linearize import run_linearize

    return run_linearize(args.aircraft, check=args.check)


def cmd_train(args) -> int:
    from harness.training.dhp import run_train

    return run_train(args.config, args.out, quiet=args.quiet)


def cmd_campaign(args) -> int:
    from harness.campaign.cli import cmd_campaign as run_it

    return run_it(args)


def cmd_rerun(args) -> int:
    from harness.campaign.cli import cmd_rerun as run_it

    return run_it(args)


def cmd_envelope(args) -> int:
    from harness.campaign.cli import cmd_envelope as run_it

    return run_it(args)


#: The main job: the packaged Fig. 8 scenario (online glideslope change, DHP, flying the
#: packaged checkpoint dhp_multi_2to7) on both plants.
DEMO_SCENARIO = "paper_fig8_dhp_gs_change"
DEMO_PLANT = "both"


def cmd_demo(args) -> int:
    args.scenario = DEMO_SCENARIO
    args.plant = DEMO_PLANT
    args.json = False
    args.update_golden = False
    args.no_fail = True  # the demo shows the verdict; `autoland run` is the gate
    return cmd_run(args)


def cmd_figure(args) -> int:
    from harness.outputs.figures import fig7, fig7_table

    out = Path(args.out) if args.out else Path("runs") / args.name
    payload = fig7(out)
    print(json.dumps(payload, indent=2, default=float) if args.json else fig7_table(payload))
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="autoland", description="Adaptive-critic autolanding (Saini & Balakrishnan 1997) on "
        "the linear model and on the nonlinear JSBSim 737: scenarios, comparison, campaigns.")
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("run", help="fly a scenario file")
    r.add_argument("scenario")
    r.add_argument("--plant", choices=["linear", "jsbsim", "both"])
    r.add_argument("--out", help="output folder (default runs/<scenario name>)")
    r.add_argument("--json", action="store_true", help="print the summary as JSON")
    r.add_argument("--no-plots", action="store_true",
                   help="no PNGs and no figures in report.html (outputs.plots: false)")
    r.add_argument("--update-golden", action="store_true",
                   help="rewrite the scenario's golden CSV(s) and nothing else")
    r.add_argument("--no-fail", action="store_true",
                   help="exit 0 even when a criterion, check or tolerance fails")
    r.set_defaults(func=cmd_run)

    c = sub.add_parser("compare", help="compare two run logs (B against A)")
    c.add_argument("log_a")
    c.add_argument("log_b")
    c.add_argument("--json", action="store_true", help="print the comparison as JSON")
    c.add_argument("--plot", metavar="FILE", help="write an overlay PNG")
    c.add_argument("--report", metavar="FILE", help="write a self-contained HTML report")
    c.add_argument("--tol", action="append", metavar="NAME=VALUE",
                   help="tolerance, e.g. rms_h_ft=5 (repeatable; overrides the scenario's)")
    c.add_argument("--allow-different", action="store_true",
                   help="compare logs of different scenarios")
    c.set_defaults(func=cmd_compare)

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

    from harness.campaign.cli import add_campaign_parsers

    add_campaign_parsers(sub, cmd_campaign, cmd_rerun)
    from harness.campaign.cli import add_envelope_parser

    add_envelope_parser(sub, cmd_envelope)

    fg = sub.add_parser("figure", help="paper figures made of several runs (fig7)")
    fg.add_argument("name", choices=["fig7"])
    fg.add_argument("--out", help="output folder (default runs/<name>)")
    fg.add_argument("--json", action="store_true")
    fg.set_defaults(func=cmd_figure)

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
    except BrokenPipeError:  # e.g. piped into `head`: not an error of ours
        sys.stderr.close()
        return 0
    except KeyboardInterrupt:
        print("autoland: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
