"""The examples run: a user controller package installed into a fresh venv and flown by its
registered name; a policy trained in the Gymnasium environment (reduced size), exported to
TorchScript and flown on both plants and in a small campaign."""

import json
import runpy
import shutil
import sys
from pathlib import Path

import pytest
import yaml

from _wheel_venv import install_wheel, run
from harness.cli import main

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "examples"
TRAIN = EXAMPLES / "train_policy" / "train.py"
GUST = REPO / "scenarios" / "paper_fig4_pid_gust.yaml"

pytestmark = pytest.mark.slow


def _scenario(path: Path, controller: dict) -> Path:
    doc = yaml.safe_load(GUST.read_text())
    doc = {k: doc[k] for k in ("gusts", "flare", "glideslope", "initial") if k in doc}
    doc.update(name=path.stem, controller=controller, outputs={"plots": False})
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.fixture(scope="module")
def venv_with_example(tmp_path_factory):
    """A fresh venv (no pip), the checkout and this environment's packages on its path, and
    the example package built as a wheel and installed into it (no index, no download)."""
    tmp = tmp_path_factory.mktemp("example_pkg")
    src = tmp / "src"
    shutil.copytree(EXAMPLES / "my_autopilot", src,
                    ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    py, _ = install_wheel(src, tmp, "my_autopilot-*.whl", pth_name="_autoland_example.pth",
                          extra_paths=(REPO,))
    return py, tmp


def test_installed_controller_flies_by_name_on_both_plants(venv_with_example, capsys):
    py, tmp = venv_with_example
    sc = _scenario(tmp / "mine.yaml", {"type": "my_pitch", "params": {"k_q": 2.5}})
    out = tmp / "out"
    code = ("import sys, json; from harness.cli import main; "
            f"rc = main(['run', {str(sc)!r}, '--plant', 'both', '--out', {str(out)!r}, "
            "'--no-fail']); sys.exit(rc)")
    run([py, "-c", code], cwd=tmp)
    for plant in ("linear", "jsbsim"):
        side = json.loads((out / f"mine_{plant}.json").read_text())
        assert side["summary"]["controller"] == "my_pitch"
        assert side["summary"]["touchdown"] is not None, side["summary"]["reason"]
    # the name is the installed package's: without it (this process has no my_autopilot) the
    # type is unknown (one line, exit 2)
    capsys.readouterr()
    assert main(["run", str(sc), "--out", str(tmp / "o2")]) == 2
    err = capsys.readouterr().err
    assert "registered controller type" in err and len(err.strip().splitlines()) == 1


def test_trained_policy_flies_both_plants_and_a_campaign(tmp_path, monkeypatch):
    pol = tmp_path / "policy"
    # the script as ``python train.py ...`` runs it, in this process: a subprocess would spend
    # most of its time importing torch again
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", [str(TRAIN), "--out", str(pol), "--aircraft", "8",
                                      "--iterations", "1", "--clone-epochs", "100",
                                      "--t-max-s", "35"])
    with pytest.raises(SystemExit) as done:
        runpy.run_path(str(TRAIN), run_name="__main__")
    assert done.value.code == 0
    report = json.loads((pol / "training.json").read_text())
    assert len(report["iterations"]) == 1
    side = json.loads((pol / "policy.json").read_text())
    assert side["period_s"] == 0.05 and [o["name"] for o in side["observation"]][:2] == [
        "dtheta_deg", "q_dps"]
    import autoland

    sc = _scenario(tmp_path / "pol.yaml", {"type": "torchscript", "file": "policy/policy.pt"})
    for plant in ("linear", "jsbsim"):
        s = autoland.fly(sc, plant=plant).summary
        assert s["controller"] == "torchscript:policy" and s["outcome"] in (
            "landed", "out_of_window", "failed")
    res = autoland.campaign({"base_scenario": str(sc), "seed": 77, "runs": 6,
                             "plants": ["linear"], "outputs": {"plots": False, "report": False},
                             "controllers": [{"name": "policy", "type": "torchscript",
                                              "file": str(pol / "policy.pt")}]},
                            out=tmp_path / "camp")
    assert res.statistics["n_runs"] == 6 and set(res.statistics["groups"]) == {"policy/linear"}
