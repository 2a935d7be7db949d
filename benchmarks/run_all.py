"""Run every ``bench_*.py`` in this folder in turn (``make bench``); each prints its own table."""

import os
import runpy
import sys
from pathlib import Path

# Before any script loads torch's OpenMP (as the autoland command does): idle threads sleep.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

here = Path(__file__).parent
only = sys.argv[1:]
for script in sorted(here.glob("bench_*.py")):
    if only and script.stem not in only:
        continue
    print(f"== {script.stem} ==", flush=True)
    sys.argv = [str(script)]  # each script's own defaults, not this one's arguments
    try:
        runpy.run_path(str(script), run_name="__main__")
    except SystemExit as exc:  # a script's sys.exit(main()) must not end the others
        if exc.code not in (None, 0):
            print(f"{script.stem} exited with {exc.code}", flush=True)
    print(flush=True)
