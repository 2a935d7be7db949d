"""autoland compare on bad input: one line on stderr, exit 2, no traceback."""

import shutil
from pathlib import Path

import pytest

from harness.cli import main

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def two_logs(tmp_path_factory):
    out = tmp_path_factory.mktemp("bad")
    for name in ("pid_calm", "paper_fig4_pid_gust"):  # the logs only: no figures
        assert main(["run", str(REPO / "scenarios" / f"{name}.yaml"), "--out", str(out),
                     "--json", "--no-plots"]) == 0
    return out / "pid_calm_linear.csv", out / "paper_fig4_pid_gust_linear.csv"


def _refused(capsys, argv, *needles):
    capsys.readouterr()
    assert main(argv) == 2
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err and lines[0].startswith("autoland: error:")
    for n in needles:
        assert n in lines[0], lines[0]


def test_different_scenarios(two_logs, tmp_path, capsys):
    a, b = two_logs
    _refused(capsys, ["compare", str(a), str(b)], "scenario_name", "--allow-different")
    assert main(["compare", str(a), str(b), "--allow-different", "--no-plots",
                 "--out", str(tmp_path / "cmp")]) in (0, 1)


def test_missing_columns(two_logs, tmp_path, capsys):
    a, _ = two_logs
    lines = a.read_text().splitlines()
    head = lines[0].split(",")
    i = head.index("h_ft")
    cut = "\n".join(",".join(f for k, f in enumerate(ln.split(",")) if k != i) for ln in lines)
    bad = tmp_path / "cut.csv"
    bad.write_text(cut + "\n")
    _refused(capsys, ["compare", str(a), str(bad)], str(bad), "h_ft")


def test_empty_log(two_logs, tmp_path, capsys):
    a, _ = two_logs
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    _refused(capsys, ["compare", str(a), str(empty)], str(empty))
    header_only = tmp_path / "header.csv"
    header_only.write_text(a.read_text().splitlines()[0] + "\n")
    _refused(capsys, ["compare", str(header_only), str(a)], str(header_only))


def test_unreadable_file(two_logs, tmp_path, capsys):
    a, _ = two_logs
    _refused(capsys, ["compare", str(a), str(tmp_path / "nope.csv")], "nope.csv")
    _refused(capsys, ["compare", str(tmp_path), str(a)], str(tmp_path))
    binary = tmp_path / "bin.csv"
    binary.write_bytes(b"\xff\xfe\x00\x81garbage")
    _refused(capsys, ["compare", str(a), str(binary)], str(binary))


def test_no_sidecar_and_bad_tolerance(two_logs, tmp_path, capsys):
    a, _ = two_logs
    lone = tmp_path / "lone.csv"
    shutil.copy(a, lone)
    _refused(capsys, ["compare", str(a), str(lone)], "sidecar")
    _refused(capsys, ["compare", str(a), str(a), "--tol", "rms_h_ft"], "--tol")
    _refused(capsys, ["compare", str(a), str(a), "--tol", "bogus_metric=1"], "bogus_metric")
