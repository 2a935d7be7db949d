"""Kill a campaign mid-way (SIGKILL of the CLI process), start it again: it skips what is
finished and the final summary equals an uninterrupted campaign's."""

import os
import signal
import subprocess
import sys
import time

from _campaign_util import REPO, write_campaign
from harness.campaign.execute import run_campaign
from harness.campaign.spec import load_campaign


def test_kill_and_resume_gives_identical_summary(tmp_path):
    f = write_campaign(tmp_path / "c.yaml", runs=10)
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "harness.cli", "campaign", str(f), "--out",
                             str(out), "--workers", "1", "--quiet"], cwd=REPO,
                            env=dict(os.environ, JSBSIM_DEBUG="0"), start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    runs = out / "runs"
    deadline = time.time() + 60
    while time.time() < deadline and len(list(runs.glob("*.json"))) < 3:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the CLI and its pool worker, mid-campaign
    proc.wait()
    n_before = len(list(runs.glob("*.json")))
    assert 3 <= n_before < 20, n_before
    assert not (out / "summary.csv").exists()
    before = {p.name: p.read_bytes() for p in runs.glob("*.json")}

    camp = load_campaign(f)
    res = run_campaign(camp, out, workers=1, quiet=True)
    assert res["n_runs"] == 20
    # finished records were kept untouched, not flown again
    for name, data in before.items():
        assert (runs / name).read_bytes() == data
    ref = tmp_path / "ref"
    run_campaign(camp, ref, workers=2, quiet=True)
    assert (out / "summary.csv").read_bytes() == (ref / "summary.csv").read_bytes()
    assert (out / "statistics.json").read_text().replace(str(out), "X") == \
        (ref / "statistics.json").read_text().replace(str(ref), "X")


def test_deleted_and_corrupt_records_are_flown_again(tmp_path):
    camp = load_campaign(write_campaign(tmp_path / "c.yaml", runs=3))
    out = tmp_path / "o"
    run_campaign(camp, out, workers=0, quiet=True)
    ref = (out / "summary.csv").read_bytes()
    recs = sorted((out / "runs").glob("*.json"))
    recs[0].unlink()
    recs[1].write_text('{"truncated": ')  # a torn file from a crash mid-write
    (out / "summary.csv").unlink()
    run_campaign(camp, out, workers=0, quiet=True)
    assert (out / "summary.csv").read_bytes() == ref
