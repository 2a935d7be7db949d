"""The speed figures of docs/benchmarks.md are the committed benchmark outputs'.

Each published figure is paired with the line of its run's output in ``benchmarks/results/``
(written by the command at the top of each file); a figure edited on the page without its
run, or a run committed without updating the page, fails here. Timings are not re-measured:
no test times anything. Watched failing: with the in-process campaign landing on the page
changed by one hundredth of a millisecond.
"""

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "benchmarks" / "results"
PAGE = REPO / "docs" / "benchmarks.md"

#: (result file, text of its output, text on the page)
FIGURES = [
    ("bench_jsbsim_before.txt", "30.56 us/step", "30.56 / 7.26 us a step, **4.207x**"),
    ("bench_jsbsim_before.txt", "4.207", "**4.207x**"),
    ("bench_jsbsim_before.txt", "8.99 us/step", "8.99 us a step, 1.238x"),
    ("bench_jsbsim_before.txt", "130.51 ms", "130.51 / 38.62 ms, **3.380x**"),
    ("bench_jsbsim_before.txt", "245.74 ms", "245.74 / 38.62 ms, **6.364x**"),
    ("bench_jsbsim_before.txt", "121.84 ms", "| 121.84 ms |"),
    ("bench_jsbsim.txt", "15.38 us/step", "15.38 / 8.08 us a step, **1.905x**"),
    ("bench_jsbsim.txt", "1.905", "**1.905x**"),
    ("bench_jsbsim.txt", "9.77 us/step", "9.77 us a step, 1.210x"),
    ("bench_jsbsim.txt", "1.210 x bare", "1.210x the bare loop"),
    ("bench_jsbsim.txt", "12.91 us/step                    1.598 x bare", "1.598x the bare loop"),
    ("bench_jsbsim.txt", "10.00 us/step                    1.238 x bare", "1.238x"),
    ("bench_jsbsim.txt", "69.34 ms", "69.34 / 42.49 ms, **1.632x**"),
    ("bench_jsbsim.txt", "1.632", "**1.632x**"),
    ("bench_jsbsim.txt", "103.60 ms", "103.60 / 42.49 ms, **2.438x**"),
    ("bench_jsbsim.txt", "2.438", "**2.438x**"),
    ("bench_jsbsim.txt", "87.80 ms  2.066 x bare", "87.80 ms\nagainst 103.60 ms, 2.066x"),
    ("bench_jsbsim.txt", "66.87 ms", "| 66.87 ms |"),
    ("bench_campaign_whole.txt", "flying alone (run_batch)               11.9",
     "20.4 / 11.9 CPU s, **1.71x**, peak 519 MiB"),
    ("bench_campaign_whole.txt", "1 worker      20.4  peak RSS 519 MiB", "**1.71x**"),
    ("bench_campaign_whole.txt", "1.71 (target <= 1.5 MISSED)", "1.5x: missed"),
    ("bench_campaign_largest.txt", "1 worker: wall     207.1", "207.1 s wall, 206.5 CPU s"),
    ("bench_campaign_largest.txt", "206.5  peak RSS 643 MiB; 300,000 records in 300 shards",
     "peak 643 MiB, 300 shards"),
    ("bench_campaign_largest.txt", "0.69 ms CPU a landing", "3 x 100,000 at 643 MiB"),
    ("bench_envelope_full.txt", "local pool             228.7s     447.2s          711 MiB",
     "**3 min 49 s** wall, 447 CPU s, largest process 711 MiB"),
    ("bench_envelope_full.txt", "Dask LocalCluster      278.9s     521.3s",
     "4 min 39 s wall, 521 CPU s"),
    ("bench_envelope_full.txt", "within 4 min on 2 workers OK", "| 4 min: met twice"),
    ("bench_envelope_rerun.txt", "within 4 min on 2 workers OK", "| 4 min: met twice"),
    ("bench_envelope_rerun.txt", "within 4 min on 2 workers MISSED", "missed four times"),
    ("bench_envelope_rerun.txt", "local pool             247.5s     472.4s",
     "4 min 8 s / 472 CPU s"),
    ("bench_envelope_rerun.txt", "local pool             213.4s     410.6s          716 MiB  = committed",
     "**3 min 33 s** / 411 CPU s"),
    ("bench_envelope_full.txt", "= committed", "verdicts identical to the committed"),
    ("bench_envelope_rerun.txt", "local pool             245.3s     472.9s", "4 min 5 s / 473 CPU s"),
    ("bench_envelope_rerun.txt", "local pool             240.0s     470.1s", "4 min 0 s / 470 CPU s"),
    ("bench_envelope_rerun.txt", "local pool             247.9s     484.1s", "4 min 8 s / 484 CPU s after"),
    ("bench_envelope_rerun.txt", "290.8s     542.7s          735 MiB  = committed",
     "verdicts identical every time"),
    ("bench_campaign_dask.txt", "local process pool, 1 worker                           14.8",
     "| 14.8 s | 8.3 s | 88.9 % |"),
    ("bench_campaign_dask.txt", "pool                                             88.9%",
     "88.9 %"),
    ("bench_campaign_dask.txt", "1 worker       16.1", "| 16.1 s | 9.5 s | 84.5 % |"),
    ("bench_campaign_dask.txt", "150 records: yes", "equal the one-worker pool's"),
    ("bench_dhp.txt", "wall  677.0 s  cpu  557.7 s", "default engine 677 s / 558 CPU s"),
    ("bench_dhp.txt", "wall  125.2 s  cpu  133.6 s", "`training.engine: fused` 125 s / 134 CPU s"),
    ("bench_dhp.txt", "wall  135.3 s  cpu  139.2 s", "135 s / 139 CPU s"),
    ("bench_dhp_fused.txt", "wall   55.8 s  cpu   99.5 s", "**55.8 s / 99.5 CPU s**"),
    ("bench_dhp_fused.txt", "wall   50.1 s  cpu   90.2 s", "**50.1 s / 90.2 CPU s**"),
    ("bench_dhp_fused.txt", "wall   90.9 s  cpu   97.2 s", "91 s and 62 s with both cores busy"),
    ("bench_dhp_fused.txt", "wall   62.0 s  cpu   96.2 s", "91 s and 62 s with both cores busy"),
    ("bench_dhp_fused.txt", "gain 0.0041", "0.0041 against the reference engine's 0.0037"),
]


@pytest.mark.parametrize("result, output, page", FIGURES, ids=lambda v: str(v)[:40])
def test_page_figure_is_the_committed_output(result, output, page):
    text = (RESULTS / result).read_text()
    assert text.startswith("# "), f"{result}: the command that made it comes first"
    assert output in text, f"{result} does not hold {output!r}"
    assert page in PAGE.read_text(), f"docs/benchmarks.md does not say {page!r}"


def test_every_result_names_its_command():
    for f in sorted(RESULTS.glob("*.txt")):
        first = f.read_text().splitlines()[0]
        assert "benchmarks/bench_" in first, f"{f.name}: {first!r}"
