"""`autoland linearize --check` passes on the committed file and catches an edit."""

import shutil

import pytest
import yaml

from aircraft import AIRCRAFT_DIR
from harness.jsbsim.linearize import run_linearize
from linear_model.validation import InputError

B737 = AIRCRAFT_DIR / "b737_approach.yaml"


def test_committed_file_is_up_to_date():
    assert run_linearize(B737, check=True) == 0


def test_altered_derivative_is_named_and_file_untouched(tmp_path, capsys):
    copy = tmp_path / "b737.yaml"
    raw = yaml.safe_load(B737.read_text())
    raw["derivatives"]["MdE"] *= 1.001
    copy.write_text(yaml.safe_dump(raw, sort_keys=False))
    before = copy.read_bytes()
    mtime = copy.stat().st_mtime_ns
    assert run_linearize(copy, check=True) == 1
    out = capsys.readouterr().out
    assert "derivatives.MdE" in out and "derivatives.MdT" not in out
    assert copy.read_bytes() == before and copy.stat().st_mtime_ns == mtime


def test_regeneration_is_byte_identical(tmp_path, monkeypatch):
    (tmp_path / "aircraft").mkdir()
    shutil.copy(B737, tmp_path / "aircraft" / B737.name)
    monkeypatch.chdir(tmp_path)
    assert run_linearize(f"aircraft/{B737.name}", check=False) == 0
    assert (tmp_path / "aircraft" / B737.name).read_bytes() == B737.read_bytes()


def test_file_without_jsbsim_section_is_refused():
    with pytest.raises(InputError) as exc:
        run_linearize(AIRCRAFT_DIR / "example_published.yaml", check=True)
    assert exc.value.key == "jsbsim"
