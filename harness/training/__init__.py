"""``autoland train``: DHP training entry points (single/multi model and the model family)."""
