"""Verification: touchdown criteria, log comparison, scenario checks, golden logs, nonlinear diagnostics."""
