"""The ``autoland`` command line. Nothing imports this module.

Conventions every command keeps: each argument has a help line and each command an example
(``autoland COMMAND --help``); what a command writes goes under ``runs/<command>/<name>``
unless ``--out`` names another place; a committed or packaged file is replaced only when the
command is told to (``--in-place``); bad input is one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("JSBSIM_DEBUG", "0")  # before any jsbsim import: silences the banner
# Before torch loads OpenMP: idle OpenMP threads sleep instead of spinning. With other work on
# the cores, spinning threads slowed DHP training over ten times (benchmarks/bench_dhp.py);
# the work each thread does, so every result, is the same.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from harness.outputs import default_out  # noqa: E402
from linear_model.validation import InputError  # noqa: E402


def _plants(scenario, override: str | None) -> list[str]:
    choice = override or scenario.resolved["plant"]
    return ["linear", "jsbsim"] if choice == "both" else [choice]


def cmd_run(args) -> int:
    """Fly a scenario. Exit 0 when every criterion, check and tolerance passes, 1 when any
    fails (listed under ``verdict``), 2 for bad input; ``--no-fail``: 0 whatever the verdict."""
    from harness.scenario import load_scenario, start_offset_warning

    scenario = load_scenario(args.scenario)
    warning = start_offset_warning(scenario)
    if warning:
        print(f"autoland: warning: {warning}", file=sys.stderr)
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
    out = Path(args.out) if args.out else default_out("run", scenario.name)
    return _fly_and_report(scenario, plants, out, as_json=args.json, no_fail=args.no_fail)


def _fly_and_report(scenario, plants, out: Path, *, as_json: bool, no_fail: bool,
                    beside=None, finding=None) -> int:
    """Fly, write the run's files and print its summary and verdict (``run`` and ``demo``).

    ``beside``: another scenario flown on the same plants into ``out/<its name>/`` and shown
    next to this one in the summary and the report; ``finding``: a function of the flown
    :class:`harness.pipeline.RunSet` giving one line, printed before the verdict and written
    under the report's verdict.
    """
    from harness.outputs.files import summary_table
    from harness.pipeline import run_scenario

    rs = run_scenario(scenario, plants, out, finding=finding, beside=beside)
    fails = rs.failures
    verdict = {"passed": not fails,
               "failures": [{"item": f.name, "message": f.message} for f in fails]}
    if as_json:
        payload = {"scenario": scenario.name, "scenario_hash": scenario.hash,
                   "plants": {r.plant: r.summary for r in rs.results}, "files": rs.files,
                   "comparison": rs.comparison.to_dict() if rs.comparison else None,
                   "comparison_error": rs.comparison_error or None,
                   "report": rs.extra_files.get("report"), "verdict": verdict}
        if rs.beside is not None:
            payload["beside"] = {"scenario": rs.beside.scenario_name,
                                 "plants": {r.plant: r.summary for r in rs.beside.results}}
        print(json.dumps(payload, indent=2, default=float))
        return 1 if fails and not no_fail else 0
    print(summary_table(rs.results))
    if rs.comparison is not None:
        from harness.verify.compare.text import comparison_text

        print(comparison_text(rs.comparison))
    if rs.comparison_error:
        print(f"no comparison: {rs.comparison_error}")
    if rs.beside is not None:
        from harness.outputs.files import side_by_side_table

        print(side_by_side_table(rs.results, rs.beside.results))
    print(f"files in {out}/")
    print(f"report: {rs.extra_files['report']}")
    if rs.finding:
        print(rs.finding)
    if fails:
        print(f"verdict: FAIL ({len(fails)})" + ("; --no-fail: exit status 0" if no_fail
                                                 else ""))
        for f in fails:
            print(f"  {f.name}: {f.message}")
    else:
        print("verdict: PASS")
    return 1 if fails and not no_fail else 0


def cmd_compare(args) -> int:
    from harness.outputs.log import load_log
    from harness.outputs.report import draw_figures, write_report
    from harness.verify.compare.align import compare_logs
    from harness.verify.compare.text import comparison_text
    from harness.verify.compare.tolerances import parse_tol_options
    from linear_model.atomic import write_atomic

    tols = parse_tol_options(args.tol)
    a, b = load_log(args.log_a), load_log(args.log_b)
    c = compare_logs(a, b, tolerances=tols, allow_different=args.allow_different)
    name = a.meta.get("scenario_name") or Path(args.log_a).stem
    out = Path(args.out) if args.out else default_out("compare", name)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "compare.json", json.dumps(c.to_dict(), indent=2, default=float) + "\n")
    drawn = {} if args.no_plots else draw_figures(
        [a, b], name, {"h_x": out / "compare_h_x.png", "signals": out / "compare_signals.png"})
    report = write_report(out / "report.html", [a, b], c, with_figures=not args.no_plots,
                          written=drawn)
    if args.json:
        print(json.dumps(c.to_dict(), indent=2, default=float))
    else:
        print(comparison_text(c))
        print(f"files in {out}/")
        print(f"report: {report}")
    return 0 if c.passed else 1


def cmd_linearize(args) -> int:
    from harness.jsbsim.linearize import run_linearize

    if args.check:
        return run_linearize(args.aircraft, check=True)
    if args.in_place:
        return run_linearize(args.aircraft, out=None)
    out = Path(args.out) if args.out else (default_out("linearize", Path(args.aircraft).stem)
                                           .with_suffix(".yaml"))
    return run_linearize(args.aircraft, out=out)


def cmd_train(args) -> int:
    from harness.training.dhp import run_train

    if args.in_place:  # the config's output key: a committed checkpoint folder, rewritten
        out = None
    else:
        out = args.out or str(default_out("train", Path(args.config).stem))
    return run_train(args.config, out, quiet=args.quiet)


def cmd_design(args) -> int:
    from harness.design import run_design

    out = args.out or str(default_out("design", Path(args.aircraft).stem))
    return run_design(args.aircraft, out, reduced=args.reduced)


def cmd_campaign(args) -> int:
    from harness.campaign.cli import cmd_campaign as run_it

    return run_it(args)


def cmd_rerun(args) -> int:
    from harness.campaign.cli import cmd_rerun as run_it

    return run_it(args)


def cmd_envelope(args) -> int:
    from harness.campaign.cli import cmd_envelope as run_it

    return run_it(args)


def cmd_list(args) -> int:
    from harness.catalogue import catalogue

    kinds = [args.kind] if args.kind else ["scenarios", "checkpoints", "aircraft"]
    for n, kind in enumerate(kinds):
        items = catalogue(kind)
        if len(kinds) > 1:
            print(("\n" if n else "") + f"{kind}:")
        width = max((len(name) for name, _ in items), default=0)
        for name, line in items:
            print(f"  {name:<{width}}  {line}".rstrip())
    return 0


#: The main job: the packaged Fig. 8 scenario (online glideslope change, DHP, flying the
#: packaged checkpoint dhp_multi_2to7) on both plants, with the design that survives JSBSim
#: (dhp_best, calm air) flown beside it.
DEMO_SCENARIO = "paper_fig8_dhp_gs_change"
DEMO_BESIDE = "dhp_best_calm"
DEMO_PLANTS = ["linear", "jsbsim"]


def _in_window(summary: dict) -> bool:
    from harness.verify.criteria import X_TD_WINDOW_FT

    td = summary.get("touchdown") or {}
    return td.get("x_td_ft") is not None and X_TD_WINDOW_FT[0] <= td["x_td_ft"] <= \
        X_TD_WINDOW_FT[1]


def demo_finding(rs) -> str:
    """The demo's one line: whether this run shows the documented finding (the paper's
    design misses the touchdown window on JSBSim, dhp_best lands in it on both plants)."""
    from harness.outputs.files import conditions_line

    paper = {r.plant: r.summary for r in rs.results}
    best = {r.plant: r.summary for r in rs.beside.results} if rs.beside else {}
    paper_misses = "jsbsim" in paper and not _in_window(paper["jsbsim"])
    best_lands = bool(best) and all(s["outcome"] == "landed" for s in best.values())
    cond = conditions_line(rs.beside.results[0].scenario.resolved) if best else "-"
    tail = (f" (dhp_best flies its own scenario {DEMO_BESIDE}, {cond}: not the same "
            "commands, see the conditions side by side)")
    if paper_misses and best_lands:
        return ("expected finding: the paper's DHP design, tuned on the linear model, misses "
                "the touchdown window on JSBSim; dhp_best (an incremental DHP with its own "
                "flare law) lands in it on both plants" + tail)
    return ("NOT the documented finding: the paper's design "
            + ("misses" if paper_misses else "lands in") + " the touchdown window on JSBSim "
            "and dhp_best " + ("lands" if best_lands else "does not land")
            + " on both plants" + tail)


def cmd_demo(args) -> int:
    from harness.scenario import load_scenario

    scenario = load_scenario(DEMO_SCENARIO)
    beside = load_scenario(DEMO_BESIDE)
    # --no-fail: the demo shows the verdict; `autoland run` is the gate
    return _fly_and_report(scenario, DEMO_PLANTS, Path(args.out), as_json=False, no_fail=True,
                           beside=beside, finding=demo_finding)


def cmd_figure(args) -> int:
    from harness.outputs.figures import fig7, fig7_table

    out = Path(args.out) if args.out else default_out("figure", args.name)
    payload = fig7(out)
    print(json.dumps(payload, indent=2, default=float) if args.json else fig7_table(payload))
    return 0


def _version() -> str:
    from importlib import metadata

    try:
        return metadata.version("autoland")
    except metadata.PackageNotFoundError:  # a checkout without `pip install -e .`
        return "unknown (not installed)"


class _Help(argparse.RawDescriptionHelpFormatter):
    """Keeps the epilog's example lines as written (each help line states its default)."""


def _sub(sub, name: str, help_: str, example: str, **kw) -> argparse.ArgumentParser:
    return sub.add_parser(name, help=help_, description=help_[0].upper() + help_[1:] + ".",
                          epilog="example:\n" + example, formatter_class=_Help, **kw)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="autoland", formatter_class=_Help,
        description="Adaptive-critic autolanding (Saini & Balakrishnan 1997) on the linear "
        "model and on the nonlinear JSBSim 737: scenarios, comparison, campaigns.",
        epilog="example:\n  autoland run pid_calm --plant both\n\n"
        "Outputs go to runs/<command>/<name> unless --out says otherwise. Exit status: 0 "
        "pass, 1 a check failed, 2 bad input.")
    p.add_argument("--version", action="version", version=f"autoland {_version()}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    r = _sub(sub, "run", "fly a scenario file on one plant or both",
             "  autoland run pid_calm --plant both\n"
             "  autoland run my_scenario.yaml --out runs/try1 --json\n\n"
             "exit status: 0 every criterion, check and tolerance passes; 1 one fails (listed "
             "under verdict);\n2 bad input (one line on stderr, nothing written).")
    r.add_argument("scenario", help="a scenario file, or the name of a packaged scenario "
                   "(autoland list scenarios)")
    r.add_argument("--plant", choices=["linear", "jsbsim", "both"],
                   help="the plant(s) to fly (default: the scenario's plant key)")
    r.add_argument("--out", metavar="DIR", help="output folder (default: "
                   "runs/run/<scenario name>)")
    r.add_argument("--json", action="store_true", help="print the summary as JSON")
    r.add_argument("--no-plots", action="store_true",
                   help="no PNGs and no figures in report.html (outputs.plots: false)")
    r.add_argument("--update-golden", action="store_true",
                   help="rewrite the scenario's golden CSV(s) and nothing else")
    r.add_argument("--no-fail", action="store_true",
                   help="exit 0 even when a criterion, check or tolerance fails")
    r.set_defaults(func=cmd_run)

    c = _sub(sub, "compare", "compare two run logs (B against A)",
             "  autoland compare runs/run/pid_calm/pid_calm_linear.csv "
             "runs/run/pid_calm/pid_calm_jsbsim.csv --tol rms_h_ft=5")
    c.add_argument("log_a", help="reference log A (a run's CSV; its .json sidecar beside it)")
    c.add_argument("log_b", help="log B, compared against A")
    c.add_argument("--out", metavar="DIR", help="folder for compare.json, compare_h_x.png, "
                   "compare_signals.png and report.html (default: runs/compare/<A's scenario "
                   "name>)")
    c.add_argument("--json", action="store_true", help="print the comparison as JSON")
    c.add_argument("--no-plots", action="store_true",
                   help="no overlay PNG and no figures in report.html")
    c.add_argument("--tol", action="append", metavar="NAME=VALUE",
                   help="tolerance, e.g. rms_h_ft=5 (repeatable; overrides the scenario's)")
    c.add_argument("--allow-different", action="store_true",
                   help="compare logs of different scenarios")
    c.set_defaults(func=cmd_compare)

    li = _sub(sub, "linearize", "trim and linearize an aircraft file on JSBSim",
              "  autoland linearize my_aircraft.yaml            "
              "# writes runs/linearize/my_aircraft.yaml\n"
              "  autoland linearize my_aircraft.yaml --in-place # rewrites my_aircraft.yaml\n"
              "  autoland linearize b737_approach --check")
    li.add_argument("aircraft", help="an aircraft file with a jsbsim: section, or a packaged "
                    "aircraft name (autoland list aircraft)")
    li.add_argument("--out", metavar="FILE", help="where the recomputed file goes (default: "
                    "runs/linearize/<aircraft stem>.yaml)")
    li.add_argument("--in-place", action="store_true",
                    help="rewrite the aircraft file itself (refused inside an installed "
                    "package)")
    li.add_argument("--check", action="store_true",
                    help="recompute and compare with the file; exit 1 if they differ; writes "
                    "nothing")
    li.set_defaults(func=cmd_linearize)

    t = _sub(sub, "train", "train a DHP controller from a training config",
             "  autoland train dhp_single_2p75                 "
             "# writes runs/train/dhp_single_2p75/\n"
             "  autoland train my_config.yaml --in-place        "
             "# writes the config's output folder")
    t.add_argument("config", help="a training config file, or a packaged config name")
    t.add_argument("--out", metavar="DIR", help="checkpoint folder (default: "
                   "runs/train/<config name>)")
    t.add_argument("--in-place", action="store_true",
                   help="write the checkpoint folder the config's output key names (for a "
                   "packaged config in a checkout: the committed checkpoint)")
    t.add_argument("--quiet", action="store_true", help="no per-cycle lines, no progress bar")
    t.set_defaults(func=cmd_train)

    de = _sub(sub, "design", "design the PID (gain search), LQR and single-trajectory DHP on "
              "an aircraft's linear model, with scenarios to fly them",
              "  autoland design b747_approach                  # writes runs/design/b747_approach/")
    de.add_argument("aircraft", help="a linearized aircraft file, or a packaged aircraft name")
    de.add_argument("--out", metavar="DIR", help="output folder (default: "
                    "runs/design/<aircraft stem>)")
    de.add_argument("--reduced", action="store_true", help="a quick version: two tuning seeds, "
                    "the grid's corners, 10 DHP cycles")
    de.set_defaults(func=cmd_design)

    from harness.campaign.cli import add_campaign_parsers, add_envelope_parser

    add_campaign_parsers(sub, cmd_campaign, cmd_rerun, make=_sub)
    add_envelope_parser(sub, cmd_envelope, make=_sub)

    fg = _sub(sub, "figure", "paper figures made of several runs (fig7)",
              "  autoland figure fig7")
    fg.add_argument("name", choices=["fig7"], help="the figure: fig7, DHP against the LQR "
                    "optimum at three glideslopes")
    fg.add_argument("--out", metavar="DIR", help="output folder (default: runs/figure/<name>)")
    fg.add_argument("--json", action="store_true", help="print the figure's numbers as JSON")
    fg.set_defaults(func=cmd_figure)

    ls = _sub(sub, "list", "list the packaged scenarios, checkpoints and aircraft",
              "  autoland list scenarios")
    ls.add_argument("kind", nargs="?", choices=["scenarios", "checkpoints", "aircraft"],
                    help="what to list (default: all three)")
    ls.set_defaults(func=cmd_list)

    d = _sub(sub, "demo", "the main job: the paper's Fig. 8 DHP design and dhp_best on both "
             "plants", "  autoland demo")
    d.add_argument("--out", metavar="DIR", default="runs/demo",
                   help="output folder (default: runs/demo)")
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
    except OSError as exc:  # a folder or file the user named that cannot be made or read
        where = exc.filename if exc.filename is not None else "a file"
        print(f"autoland: error: {where}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("autoland: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
