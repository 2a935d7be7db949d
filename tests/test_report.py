"""The HTML report: self-contained, with the tables, pass/fail colours and decodable PNGs."""

import base64
import binascii
from html.parser import HTMLParser
from pathlib import Path

import pytest

from harness.cli import main

REPO = Path(__file__).resolve().parent.parent
PNG = b"\x89PNG\r\n\x1a\n"


class _Parser(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tables, self.imgs, self.classes, self.h2 = 0, [], [], []
        self._in_h2 = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self.tables += 1
        if tag == "img":
            self.imgs.append(a.get("src", ""))
        if "class" in a:
            self.classes.append(a["class"])
        self._in_h2 = tag == "h2"

    def handle_data(self, data):
        if self._in_h2:
            self.h2.append(data.strip())
            self._in_h2 = False


def _check(path: Path) -> _Parser:
    p = _Parser()
    p.feed(path.read_text())
    p.close()
    assert p.imgs, "no figures"
    for src in p.imgs:
        assert src.startswith("data:image/png;base64,"), src[:40]
        try:
            data = base64.b64decode(src.split(",", 1)[1], validate=True)
        except binascii.Error as exc:  # pragma: no cover - the assertion message
            raise AssertionError(f"bad base64: {exc}")
        assert data.startswith(PNG) and len(data) > 1000
    return p


def test_run_report_beside_logs(tmp_path):
    out = tmp_path / "run"
    assert main(["run", str(REPO / "scenarios" / "pid_calm.yaml"), "--out", str(out)]) == 0
    p = _check(out / "report.html")
    assert {"Conditions", "Checks", "Summary", "Criteria verdicts", "Events",
            "Figures"} <= set(p.h2)
    assert p.tables >= 3 and "pass" in p.classes
    # the h-x figure is the run's own PNG (read, not drawn again); the signals one is drawn
    figs = [base64.b64decode(src.split(",", 1)[1]) for src in p.imgs]
    assert len(figs) == 2 and figs[0] == (out / "pid_calm_linear_h_x.png").read_bytes()
    assert figs[1] != (out / "pid_calm_linear_elevator.png").read_bytes()


@pytest.fixture(scope="module")
def two_plants(tmp_path_factory) -> Path:
    """``pid_calm`` flown on both plants, its report read (not written) by the tests below."""
    out = tmp_path_factory.mktemp("two_plants") / "run"
    assert main(["run", "pid_calm", "--plant", "both", "--out", str(out), "--no-fail"]) in (0, 1)
    return out


def test_run_report_of_two_plants_embeds_the_overlay_pngs(two_plants):
    out = two_plants
    figs = [base64.b64decode(src.split(",", 1)[1]) for src in _check(out / "report.html").imgs]
    assert figs == [(out / f"pid_calm_compare_{k}.png").read_bytes() for k in ("h_x", "signals")]


def test_compare_report(tmp_path):
    for name in ("pid_calm", "paper_fig4_pid_gust"):  # the logs; the figures are compare's
        assert main(["run", str(REPO / "scenarios" / f"{name}.yaml"), "--out", str(tmp_path),
                     "--json", "--no-plots"]) == 0
    rep = tmp_path / "cmp" / "report.html"
    plot = tmp_path / "cmp" / "compare_h_x.png"
    rc = main(["compare", str(tmp_path / "pid_calm_linear.csv"),
               str(tmp_path / "paper_fig4_pid_gust_linear.csv"), "--allow-different",
               "--tol", "rms_h_ft=0.001", "--tol", "t_flare_s=10", "--out",
               str(tmp_path / "cmp")])
    assert rc == 1  # the rms_h_ft tolerance fails
    p = _check(rep)
    assert any(h.startswith("Comparison") for h in p.h2)
    assert p.tables >= 6 and "fail" in p.classes and "pass" in p.classes
    assert plot.read_bytes().startswith(PNG)
    assert (tmp_path / "cmp" / "compare.json").is_file()


def test_report_opens_with_verdict_and_conditions_and_links_relatively(two_plants):
    """The verdict is the first thing after the title; the conditions, the agreement and the
    JSBSim notes follow; every link is relative to the report's folder."""
    out = two_plants
    text = (out / "report.html").read_text()
    body = text.split("</h1>", 1)[1]
    assert body.index('id="verdict"') < body.index("<h2>")
    for heading in ("Conditions", "Agreement", "Checks", "JSBSim notes"):
        assert f"<h2>{heading}</h2>" in text, heading
    for row in ("glideslope", "gust model", "W20", "gust seed", "steady wind", "controller"):
        assert f'<td class="l">{row}' in text, row
    assert "airspeed fell" in text  # a note the terminal prints
    hrefs = [h.split('"', 1)[0] for h in text.split('href="')[1:]]
    assert "pid_calm_linear.csv" in hrefs and "pid_calm_jsbsim.csv" in hrefs
    assert not any(h.startswith("/") or str(out.parent) in h for h in hrefs), hrefs
