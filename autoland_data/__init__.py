"""The packaged data: paper scenarios (with their golden logs), committed checkpoints,
training configs, campaigns and envelopes, found by name through :mod:`importlib.resources`
(:mod:`linear_model.paths`). Aircraft files are package data of :mod:`aircraft`.

An installed package holds them in the subpackages ``autoland_data.scenarios``,
``.checkpoints``, ``.configs``, ``.campaigns`` and ``.envelopes``, which ``pyproject.toml``
maps to the repository's directories of those names (``[tool.setuptools.package-dir]``). In a
checkout on ``PYTHONPATH`` those directories are at the repository root, beside this package,
so the root is added to this package's search path: the same import names reach the same
files in both cases.
"""

from pathlib import Path

_HERE = Path(__file__).resolve().parent
#: True in a checkout (the data directories are the repository's), False when installed.
CHECKOUT = not (_HERE / "scenarios").is_dir() and (_HERE.parent / "pyproject.toml").is_file()
if CHECKOUT:
    __path__.append(str(_HERE.parent))  # noqa: F821 (a package's module-level __path__)
