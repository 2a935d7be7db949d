"""Shared fixtures, and which tests share a worker when the suite runs in parallel.

``make test`` runs the suite on two processes (pytest-xdist, ``--dist loadgroup``). The
expensive measurements of :mod:`_measure` are computed once per process (cached there), so
every test that reads one measurement is put in that measurement's group and flies on the
worker that computes it. Likewise the tests sharing a module-scoped fixture: spread over
both workers, each would make it. The other tests are spread one by one, and each starts
with torch on one thread (see :func:`_one_torch_thread_per_worker`).
"""

import os
import sys
from pathlib import Path

import pytest

pytest_plugins = ["pytester"]

REPO = Path(__file__).resolve().parent.parent

#: Test files whose tests read one cached measurement of :mod:`_measure`, by that measurement
#: (the entries of ``tests/readme_numbers.yaml`` are grouped by their own source below).
MEASURE_OF_FILE = {
    "test_adaptive_bleed_reference.py": "call:_measure:adaptive_speed_reduced",
    "test_adaptive_speed_campaign_reduced.py": "call:_measure:adaptive_speed_reduced",
    "test_adaptive_margin_campaign_reduced.py": "call:_measure:adaptive_margin_reduced",
    "test_adaptive_speed_input.py": "call:_measure:adaptive_speed_calm",
    "test_default_choices.py": "call:sweep_retard_time:sweep",
    "test_lift_dump.py": "call:_measure:lift_dump_seeds",
}

def _readme_group(entry: dict) -> str:
    """The cached measurement a registry entry is reproduced from (``_measure``'s keys)."""
    if "call" in entry:
        return "call:" + entry["call"]
    if "campaign" in entry:
        return "campaign:" + entry["campaign"]
    if "compare" in entry:
        return "run:" + entry["compare"]  # a comparison flies the scenario's two logs
    if "run" in entry:
        return "run:" + entry["run"]
    return "static"


def _heldout_group(item) -> str:
    """The committed campaign a held-out claim reads (``_measure.campaign``, shared with the
    registry's entries of the same campaign)."""
    params = item.callspec.params if hasattr(item, "callspec") else {}
    return "campaign:" + params.get("file", item.module.CAMPAIGN)


def _module_group(item) -> str | None:
    """A test using a module-scoped fixture of its own module: all such tests of the module
    in one group, so that the fixture is made once, not once on each worker."""
    module = item.nodeid.split("::", 1)[0]
    info = getattr(item, "_fixtureinfo", None)
    for defs in (info.name2fixturedefs.values() if info is not None else ()):
        if any(d.scope != "function" and d.baseid == module for d in defs):
            return "module:" + module
    return None


def pytest_collection_modifyitems(config, items):
    """Put the tests of one cached measurement in one xdist group, and the tests sharing a
    module-scoped fixture in another (no-op without xdist)."""
    if not config.pluginmanager.hasplugin("xdist"):
        return
    for item in items:
        name = Path(str(item.fspath)).name
        group = MEASURE_OF_FILE.get(name)
        if name == "test_readme_numbers.py" and hasattr(item, "callspec"):
            entry = item.callspec.params.get("entry")
            if isinstance(entry, dict) and item.originalname == "test_number_is_reproduced":
                group = _readme_group(entry)
        if name == "test_heldout_seed_claims.py":
            group = _heldout_group(item)
        if group is None:
            group = _module_group(item)
        if group is not None:
            item.add_marker(pytest.mark.xdist_group(group))


@pytest.fixture
def repo_root() -> Path:
    return REPO


#: The number of xdist workers of this run (1 without xdist).
WORKERS = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))


@pytest.fixture(autouse=True)
def _one_torch_thread_per_worker():
    """With a worker per core, torch's default of a thread per core in every worker puts two
    threads on each core, and its threads then spin waiting for each other: a training step
    measured 30 times slower than alone. Each test starts on one thread; a test that sets its
    own count keeps it until it ends."""
    torch = sys.modules.get("torch")
    if WORKERS > 1 and torch is not None and torch.get_num_threads() != 1:
        torch.set_num_threads(1)
