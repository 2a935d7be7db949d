"""Command-line conventions: --version, a help line for every argument and an example per
command, one default output root, a usable default worker count, ``autoland list``, and no
command writing over a committed or packaged file unless told to."""

import argparse
import os
import shutil
from pathlib import Path

import pytest

from harness.campaign.cli import default_workers
from harness.cli import build_parser, main
from linear_model.paths import packaged, packaged_names

REPO = Path(__file__).resolve().parent.parent


def _subparsers(parser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices
    raise AssertionError("no subcommands")


def test_version(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("autoland ") and out.split()[1][0].isdigit(), out


def test_every_argument_has_help_and_every_command_an_example():
    subs = _subparsers(build_parser())
    assert {"run", "compare", "linearize", "train", "campaign", "rerun", "envelope", "figure",
            "list", "demo"} <= set(subs)
    for name, sp in subs.items():
        assert sp.epilog and "example:" in sp.epilog and f"autoland {name}" in sp.epilog, name
        for a in sp._actions:
            if isinstance(a, argparse._HelpAction):
                continue
            assert a.help and a.help != argparse.SUPPRESS, (name, a.dest)


def test_no_op_batch_flag_is_gone(capsys):
    with pytest.raises(SystemExit) as e:
        main(["campaign", "pid_linear_1000", "--batch"])
    assert e.value.code == 2 and "--batch" in capsys.readouterr().err


def test_default_workers_leave_a_core():
    assert default_workers() == max(1, (os.cpu_count() or 1) - 1)
    args = build_parser().parse_args(["campaign", "x.yaml"])
    assert args.workers == default_workers()
    assert build_parser().parse_args(["envelope", "x.yaml"]).workers == default_workers()


def test_run_writes_under_runs_run_name_by_default(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["run", "calm_small_perturbation", "--no-plots", "--no-fail"]) in (0, 1)
    assert (tmp_path / "runs" / "run" / "calm_small_perturbation" / "report.html").is_file()
    csv = tmp_path / "runs" / "run" / "calm_small_perturbation" / \
        "calm_small_perturbation_linear.csv"
    assert main(["compare", str(csv), str(csv), "--no-plots"]) in (0, 1)
    assert (tmp_path / "runs" / "compare" / "calm_small_perturbation" / "compare.json").is_file()


def test_campaign_writes_under_runs_campaign_name_by_default(tmp_path, monkeypatch):
    (tmp_path / "base.yaml").write_text("controller: {type: pid}\nsim: {t_max_s: 40}\n"
                                        "outputs: {plots: false}\n")
    (tmp_path / "c.yaml").write_text(
        "name: tiny\nbase_scenario: base.yaml\nruns: 2\nseed: 5\nplants: [linear]\n"
        "controllers: [{name: pid, type: pid}]\ngust_model: dryden2\n"
        "dispersions: {w20_fps: {dist: uniform, lo: 0.0, hi: 30.0}}\n")
    monkeypatch.chdir(tmp_path)
    assert main(["campaign", "c.yaml", "--workers", "0", "--quiet"]) == 0
    assert (tmp_path / "runs" / "campaign" / "tiny" / "summary.csv").is_file()


@pytest.mark.parametrize("kind,package_kind", [("scenarios", "scenario"),
                                               ("checkpoints", "checkpoint"),
                                               ("aircraft", "aircraft")])
def test_list_names_every_packaged_item_with_a_description(kind, package_kind, capsys):
    assert main(["list", kind]) == 0
    lines = capsys.readouterr().out.splitlines()
    names = [ln.split()[0] for ln in lines]
    assert names == packaged_names(package_kind)
    for ln in lines:
        assert len(ln.split(None, 1)) == 2, f"no description: {ln!r}"


def test_linearize_writes_a_new_file_by_default(tmp_path, monkeypatch):
    """The packaged aircraft stays as it is; the recomputed file lands under runs/."""
    src = packaged("aircraft", "b737_approach")
    before = src.read_bytes()
    own = tmp_path / "mine.yaml"
    shutil.copy(src, own)
    monkeypatch.chdir(tmp_path)
    assert main(["linearize", str(own)]) == 0
    assert (tmp_path / "runs" / "linearize" / "mine.yaml").is_file()
    assert own.read_bytes() == before and src.read_bytes() == before
    assert main(["linearize", str(own), "--out", str(own)]) == 2  # the same file: --in-place


def test_train_does_not_write_into_the_committed_checkpoint(tmp_path, monkeypatch):
    from harness.cli import cmd_train
    import harness.training.dhp as dhp

    seen = {}
    monkeypatch.setattr(dhp, "run_train", lambda config, out, quiet=False:
                        seen.setdefault("out", out) and 0)
    monkeypatch.chdir(tmp_path)
    args = build_parser().parse_args(["train", "dhp_single_2p75"])
    cmd_train(args)
    assert seen["out"] == str(Path("runs") / "train" / "dhp_single_2p75")
    seen.clear()
    cmd_train(build_parser().parse_args(["train", "dhp_single_2p75", "--in-place"]))
    assert seen["out"] is None  # the config's own output key, only when told


@pytest.mark.parametrize("argv", [["run", "pid_calm", "--plant", "linear"],
                                  ["campaign", "pid_linear_1000"]])
def test_an_output_folder_that_cannot_be_made_is_a_one_line_error(argv, tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    assert main(argv + ["--out", str(blocker / "sub")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "Traceback" not in err, err
    assert err.startswith("autoland: error: ") and str(blocker / "sub") in err, err
    assert "Not a directory" in err, err
