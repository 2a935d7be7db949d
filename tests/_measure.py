"""Measurements shared by test files within one pytest session (not a test module).

Each scenario run, comparison and campaign is flown once per session (cached here), so the
README-number test and the held-out claims test share the runs they both need.
"""

from __future__ import annotations

import atexit
import functools
import importlib
import shutil
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
_TMP = Path(tempfile.mkdtemp(prefix="autoland_measure_"))
atexit.register(shutil.rmtree, _TMP, ignore_errors=True)


@functools.lru_cache(maxsize=None)
def log(scenario: str, plant: str):
    """The loaded log of ``scenario`` (path relative to the repository) on ``plant``."""
    from harness.log import load_log
    from harness.pipeline import write_log
    from harness.runner import run
    from harness.scenario import load_scenario

    sc = load_scenario(REPO / scenario)
    return load_log(write_log(run(sc, plant), _TMP / "runs" / Path(scenario).stem))


@functools.lru_cache(maxsize=None)
def comparison(scenario: str):
    from harness.compare import compare_logs

    return compare_logs(log(scenario, "linear"), log(scenario, "jsbsim"),
                        use_scenario_tolerances=False)


@functools.lru_cache(maxsize=None)
def campaign(file: str) -> dict:
    """``statistics.json`` groups of a committed campaign, flown in this process."""
    from harness.campaign.execute import run_campaign
    from harness.campaign.spec import load_campaign

    camp = load_campaign(REPO / file)
    return run_campaign(camp, _TMP / "campaigns" / camp.name, workers=0, quiet=True)["groups"]


@functools.lru_cache(maxsize=None)
def call(target: str) -> dict:
    """``module:function`` (a module in the repository or in scripts/) called without
    arguments, its result cached."""
    import sys

    sys.path.insert(0, str(REPO / "scripts"))
    mod, _, fn = target.partition(":")
    return getattr(importlib.import_module(mod), fn)()


def dig(obj, path: str):
    """``a.b.c`` into nested mappings (string keys)."""
    for part in path.split("."):
        obj = obj[part]
    return obj
