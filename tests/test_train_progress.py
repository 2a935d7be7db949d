"""Training shows progress with an ETA like the campaigns (stderr; the cycle lines
stay on stdout), and nothing on stderr when it is off (quiet, or not a terminal)."""

import re

from harness.training.dhp import run_train

CONFIG = """aircraft: b737_approach
output: {out}
kind: single
training: {{cycles: 2, tube: 2, fit_iters: 5, init_iters: 5, horizon_steps: 10,
           flare_horizon_steps: 10, threads: 1}}
"""
# threads 1: the default 2 beside the other test worker on a 2-core machine puts two torch
# threads on each core, and the tiny training then runs many times slower


def _config(tmp_path):
    f = tmp_path / "tiny.yaml"
    f.write_text(CONFIG.format(out=tmp_path / "ck"))
    return f


def test_progress_bar_with_eta_on_stderr(tmp_path, capfd):
    assert run_train(str(_config(tmp_path)), str(tmp_path / "ck"), progress=True) == 0
    out, err = capfd.readouterr()
    assert "cycle   1" in out
    assert "train tiny" in err and "4/4" in err
    assert re.search(r"<\d\d:\d\d", err)  # tqdm's remaining-time estimate


def test_no_progress_when_quiet_or_not_a_terminal(tmp_path, capfd):
    assert run_train(str(_config(tmp_path)), str(tmp_path / "ck"), quiet=True) == 0
    out, err = capfd.readouterr()
    assert err == "" and out == ""
    assert run_train(str(_config(tmp_path)), str(tmp_path / "ck2")) == 0  # stderr: no TTY
    out, err = capfd.readouterr()
    assert "cycle   1" in out and err == ""
