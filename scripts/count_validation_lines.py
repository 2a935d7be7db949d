"""Count the hand-written validation lines of the user-file loaders at a git revision.

    python scripts/count_validation_lines.py [REV ...]     (default: HEAD)

Counts code lines (no blank, comment or docstring lines) of the functions and constants that
validate user files, by name, in the files that held them before issue 13 (the list below);
a name absent at a revision counts 0. ``schemas/`` (the declarative models) is counted apart,
without ``tables.py``/``__main__.py`` (the README generator). Used for the issue-13 closing
note: how many hand-written lines the schemas replaced.
"""

from __future__ import annotations

import ast
import io
import subprocess
import sys
import tokenize

#: file (``old|new`` path: the harness re-layout moved some) -> the names (functions,
#: classes' methods as Class.method, constants) that validate.
VALIDATION = {
    "linear_model/validation.py": ["require_number", "require_int", "require_mapping",
                                   "require_choice"],
    "harness/scenario.py": ["DEFAULTS", "load_scenario", "_merge", "parse_scenario"],
    "harness/checks.py|harness/verify/checks.py": [
        "CHECK_KEYS", "PLANT_KEYS", "_limits", "_criteria", "parse_golden",
        "parse_compare_block", "parse_checks"],
    "harness/compare.py|harness/verify/compare.py|harness/verify/compare/tolerances.py": [
        "validate_tolerances"],
    "harness/criteria.py|harness/verify/criteria.py": ["resolve_criteria"],
    "harness/campaign/spec.py": ["TOP_KEYS", "DISTS", "MAX_RUNS", "_num", "parse_dist",
                                 "parse_on_path", "parse_campaign", "parse_axes", "parse_only"],
    "harness/campaign/envelope.py": ["ENVELOPE_KEYS", "DEFAULT_TOLERANCES", "TOLERANCE_KEYS",
                                     "MAX_SEEDS", "load_envelope"],
    "harness/jsbsim_plant.py|harness/jsbsim/plant.py": [
        "JSBSIM_OPTION_DEFAULTS", "_BOOLS", "resolve_jsbsim_options"],
    "harness/controllers.py|harness/controllers/__init__.py": ["build_pid"],
    "harness/controllers_optimal.py|harness/controllers/optimal.py": [
        "_LQR_KEYS", "_max_rate", "build_lqr", "build_dhp", "build_dhp_adaptive"],
    "linear_model/dhp/config.py": ["_TOP", "_TRAIN_INT", "DESIGN_DEFAULTS", "TrainConfig.t",
                                   "_hidden", "load_config"],
    "linear_model/pid.py": ["PID_DEFAULTS"],
    "linear_model/dhp/adaptive.py": ["ADAPTIVE_DEFAULTS"],
    "aircraft/model.py": ["DERIVATIVE_KEYS", "OPTIONAL_DERIVATIVE_KEYS", "_TOP", "_section",
                          "_numbers", "load_aircraft"],
    "aircraft/family.py": ["_TOP", "load_family"],
}
SCHEMAS = ["schemas/__init__.py", "schemas/_base.py", "schemas/scenario.py",
           "schemas/checks.py", "schemas/controllers.py", "schemas/campaign.py",
           "schemas/envelope.py", "schemas/training.py", "schemas/aircraft.py"]


def _show(rev: str, path: str) -> str | None:
    p = subprocess.run(["git", "show", f"{rev}:{path}"], capture_output=True, text=True)
    return p.stdout if p.returncode == 0 else None


def _code_lines(src: str, lo: int, hi: int, skip: set[int]) -> int:
    """Lines lo..hi (1-based) holding a token other than a comment, NL or a docstring."""
    lines: set[int] = set()
    for tok in tokenize.generate_tokens(io.StringIO(src).readline):
        if tok.type in (tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE, tokenize.INDENT,
                        tokenize.DEDENT, tokenize.ENDMARKER):
            continue
        for ln in range(tok.start[0], tok.end[0] + 1):
            if lo <= ln <= hi and ln not in skip:
                lines.add(ln)
    return len(lines)


def _docstrings(tree: ast.AST) -> set[int]:
    out: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(
                    getattr(body[0], "value", None), ast.Constant) and isinstance(
                    body[0].value.value, str):
                out.update(range(body[0].lineno, body[0].end_lineno + 1))
    return out


def _find(tree: ast.Module, name: str):
    cls, _, meth = name.partition(".")
    for node in tree.body:
        if meth and isinstance(node, ast.ClassDef) and node.name == cls:
            return next((n for n in node.body if isinstance(n, ast.FunctionDef)
                         and n.name == meth), None)
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and node.name == name:
            return node
        if isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if any(isinstance(t, ast.Name) and t.id == name for t in targets):
                return node
    return None


def count(rev: str) -> tuple[int, int, dict[str, int]]:
    per: dict[str, int] = {}
    for paths, names in VALIDATION.items():
        path, src = next(((p, s) for p in paths.split("|") if (s := _show(rev, p)) is not None),
                         (paths, None))
        if src is None:
            continue
        tree = ast.parse(src)
        skip = _docstrings(tree)
        n = 0
        for name in names:
            node = _find(tree, name)
            if node is not None:
                start = min([node.lineno] + [d.lineno for d in getattr(node, "decorator_list",
                                                                       [])])
                n += _code_lines(src, start, node.end_lineno, skip)
        per[path] = n
    schema = 0
    for path in SCHEMAS:
        src = _show(rev, path)
        if src is not None:
            tree = ast.parse(src)
            schema += _code_lines(src, 1, len(src.splitlines()), _docstrings(tree))
    return sum(per.values()), schema, per


def main() -> None:
    for rev in sys.argv[1:] or ["HEAD"]:
        total, schema, per = count(rev)
        print(f"{rev}: hand-written validation {total} lines, schemas/ {schema} lines")
        for path, n in per.items():
            print(f"  {path}: {n}")


if __name__ == "__main__":
    main()
