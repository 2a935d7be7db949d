"""Monte Carlo landing campaigns: dispersions, executors (process pool, Dask, vectorised
batch), resumable per-run records, statistics against the criteria and a report.

Modules: :mod:`.spec` (campaign YAML, seed derivation, the job plan), :mod:`.execute`
(workers, executors, the resumable store, ``rerun``), :mod:`.batch` (vectorised linear plant),
:mod:`.stats` (summary table, statistics, Clopper-Pearson), :mod:`.report` (PNGs, HTML).
"""
