"""Comparing two run logs (typically the linear and the JSBSim plant flying one scenario).

One module per job, in the order a comparison uses them:

* :mod:`harness.verify.compare.identity`: whether two logs are of the same scenario
  (:func:`~harness.verify.compare.identity.flight_hash`);
* :mod:`harness.verify.compare.tolerances`: the signal names and the tolerance grammar, and
  judging one tolerance against a comparison;
* :mod:`harness.verify.compare.align`: B aligned on A's grid (along-track and in time) and the
  per-signal statistics, touchdown and event differences
  (:func:`~harness.verify.compare.align.compare_logs`);
* :mod:`harness.verify.compare.result`: the result types (``SignalDiff``, ``Verdict``,
  ``Comparison``);
* :mod:`harness.verify.compare.text`: the plain-text report;
* :mod:`harness.verify.compare.overlay`: overlay plots of several logs of one scenario.
"""
