"""Issue 13: the README's key tables are the schemas' (generated, so they cannot drift)."""

from pathlib import Path

from schemas.tables import TABLES, block, rewrite, stale

README = Path(__file__).resolve().parent.parent / "README.md"


def test_readme_tables_equal_the_generated_ones():
    assert stale(README.read_text(encoding="utf-8")) == [], \
        "README key tables differ from schemas/: run `python -m schemas --write README.md`"


def test_an_edited_table_is_caught_and_rewritten():
    text = README.read_text(encoding="utf-8")
    edited = text.replace(block("scenario"), block("scenario").replace("<= 10", "<= 12", 1))
    assert edited != text and stale(edited) == ["scenario"]
    assert rewrite(edited) == text


def test_every_file_type_has_a_table():
    models = {m.__name__ for _, m, _ in TABLES.values()}
    assert {"ScenarioFile", "ChecksBlock", "PIDParams", "LQRParams", "DHPParams",
            "AdaptiveParams", "CampaignFile", "EnvelopeFile", "TrainingConfig",
            "AircraftFile", "FamilyFile"} <= models
