"""Every committed aircraft file loads; bad files raise InputError naming file and key."""

import math

import pytest
import yaml

from aircraft import AIRCRAFT_DIR, load_aircraft
from linear_model.validation import InputError

# Aircraft files only: a family index (``members:``) lists aircraft files, it is not one.
COMMITTED = sorted(p for p in AIRCRAFT_DIR.glob("*.yaml")
                   if "\nmembers:" not in p.read_text())
BASE = AIRCRAFT_DIR / "b737_approach.yaml"


def test_there_are_committed_files():
    names = {p.name for p in COMMITTED}
    assert {"b737_approach.yaml", "b737_glideslope_2p75.yaml", "example_published.yaml"} <= names


@pytest.mark.parametrize("path", COMMITTED, ids=lambda p: p.name)
def test_committed_file_loads(path):
    ac = load_aircraft(path)
    assert all(math.isfinite(v) for v in ac.derivatives.values())
    assert ac.elevator.deg_per_norm > 0
    assert ac.derivatives["Mq"] < 0 and ac.derivatives["MdE"] < 0  # stable, TE down = nose down


def _mutated(tmp_path, edit):
    raw = yaml.safe_load(BASE.read_text())
    edit(raw)
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(raw))
    return p


CASES = {
    "unknown top key": (lambda r: r.update(colour="red"), "colour"),
    "unknown derivative": (lambda r: r["derivatives"].update(Xdelta=1.0), "derivatives.Xdelta"),
    "wrong type": (lambda r: r["condition"].update(vt_fps="fast"), "condition.vt_fps"),
    "NaN": (lambda r: r["derivatives"].update(Mq=float("nan")), "derivatives.Mq"),
    "negative speed": (lambda r: r["condition"].update(vt_fps=-10.0), "condition.vt_fps"),
    "zero scaling": (lambda r: r["elevator"].update(deg_per_norm=0.0), "elevator.deg_per_norm"),
    "missing derivative": (lambda r: r["derivatives"].pop("MdE"), "derivatives.MdE"),
    "bad sign": (lambda r: r["elevator"].update(sign=2), "elevator.sign"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_value_names_file_and_key(tmp_path, case):
    edit, key = CASES[case]
    p = _mutated(tmp_path, edit)
    with pytest.raises(InputError) as exc:
        load_aircraft(p)
    assert exc.value.key == key and exc.value.file == str(p)
    assert str(p) in str(exc.value) and key in str(exc.value)


def test_missing_file(tmp_path):
    p = tmp_path / "nope.yaml"
    with pytest.raises(InputError) as exc:
        load_aircraft(p)
    assert exc.value.file == str(p)
