"""The HTML report as a reader sees it: headless Chromium renders report.html (make test-browser).

The page's own JavaScript builds the report, so the checks run on the DOM after it has run:
the first page carries the verdict table (one row per claim of verdicts.json, with its
verdict), and every image on it has loaded.
"""

import json
import os
import shutil
import subprocess
from html.parser import HTMLParser

import pytest
import yaml

from tests.conftest import snakemake, tiny_config

pytestmark = pytest.mark.skipif(not os.environ.get("GCV_BROWSER"), reason="make test-browser runs these")

#: Appended to a copy of the report: after the app has rendered, count the images that failed,
#: and say where the first page's title and its verdict table stand in the window that opened.
IMAGE_CHECK = """<script>window.addEventListener("load", () => setTimeout(() => {
  const imgs = [...document.images];
  const bad = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).length;
  const d = document.createElement("div"); d.id = "image-check";
  d.textContent = `images ${imgs.length} broken ${bad}`; document.body.appendChild(d);
  const top = (el) => (el ? el.getBoundingClientRect().top : NaN);
  const title = [...document.querySelectorAll("h1")].find(h => h.textContent.includes("Granular-chain"));
  const caption = [...document.querySelectorAll("caption")].find(c => c.textContent.includes("One verdict per claim"));
  const panel = title ? title.closest(".overflow-auto") : null;
  const left = title && panel ? title.getBoundingClientRect().left - panel.getBoundingClientRect().left : NaN;
  const p = document.createElement("div"); p.id = "page-check";
  p.textContent = `title ${top(title)} table ${top(caption)} left ${left}`;
  document.body.appendChild(p);
  const found = [...document.querySelectorAll("h1, h2, h3")].find(h => h.textContent.includes("What was found"));
  const words = found ? found.nextElementSibling : null;
  const glance = [...document.images].find(i => i.alt === "verdicts_glance");
  const s = document.createElement("div"); s.id = "first-screen";
  const bottom = (el) => (el ? el.getBoundingClientRect().bottom : NaN);
  s.textContent = `words ${top(words)} ${bottom(words)} glance ${top(glance)} height ${window.innerHeight}`;
  document.body.appendChild(s);
  const t = document.createElement("div"); t.id = "found-words";
  t.textContent = words ? words.textContent : ""; document.body.appendChild(t);
}, 3000));</script>"""


class Tables(HTMLParser):
    """Rows of every table (cell texts), keyed by the table's caption."""

    def __init__(self):
        super().__init__()
        self.tables, self._rows, self._cell, self._caption, self._in_caption = {}, None, None, "", False

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self._rows, self._caption = [], ""
        elif tag == "caption":
            self._in_caption = True
        elif tag == "tr" and self._rows is not None:
            self._rows.append([])
        elif tag in ("td", "th") and self._rows is not None:
            self._cell = ""

    def handle_endtag(self, tag):
        if tag == "caption":
            self._in_caption = False
        elif tag in ("td", "th") and self._cell is not None:
            self._rows[-1].append(self._cell.strip())
            self._cell = None
        elif tag == "table" and self._rows is not None:
            self.tables[self._caption.strip()] = self._rows
            self._rows = None

    def handle_data(self, data):
        if self._in_caption:
            self._caption += data
        elif self._cell is not None:
            self._cell += data


def chromium() -> str:
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    assert exe, "make test-browser installs Debian's chromium"
    return exe


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    work = tmp_path_factory.mktemp("browser")
    (work / "tiny.yaml").write_text(yaml.safe_dump(tiny_config()))
    r = snakemake(work, work / "tiny.yaml")
    assert r.returncode == 0, r.stderr[-3000:]
    r = snakemake(work, work / "tiny.yaml", "--report", str(work / "results/report.html"))
    assert r.returncode == 0, r.stderr[-3000:]
    page = work / "page.html"
    page.write_text((work / "results/report.html").read_text() + IMAGE_CHECK)
    dom = subprocess.run(
        [
            chromium(),
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--window-size=1400,900",  # a desktop's window: the first page is far taller
            "--virtual-time-budget=20000",
            "--dump-dom",
            page.as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert dom.returncode == 0, dom.stderr[-2000:]
    return work, dom.stdout


def test_the_first_page_carries_the_verdict_table(rendered):
    work, dom = rendered
    parser = Tables()
    parser.feed(dom)
    rows = parser.tables.get("One verdict per claim")
    assert rows, f"no verdict table in the rendered page (tables: {list(parser.tables)})"
    head, body = rows[0], rows[1:]
    assert head[0] == "claim" and head[-1] == "verdict"
    records = json.loads((work / "results/verdicts.json").read_text())
    assert {row[0]: row[-1] for row in body} == {r["claim"]: r["verdict"] for r in records}
    assert "Findings" in dom


def test_every_figure_on_the_page_loads(rendered):
    """Every image decodes in the browser, and the page carries every figure whole: the bytes
    behind each img are those of a figure file (a cut image still shows its size)."""
    import base64
    import hashlib
    import re

    work, dom = rendered
    check = dom.split('id="image-check">')[1].split("<")[0]
    n, broken = int(check.split()[1]), int(check.split()[3])
    figures = list((work / "results").glob("*/fig*.png")) + list((work / "results/limits").glob("*.png"))
    assert broken == 0 and n >= len(figures), check
    shown = {
        hashlib.sha256(base64.b64decode(re.sub(r"\s", "", m))).hexdigest()
        for m in re.findall(r'src="data:image/png;base64,([^"]+)"', dom)
    }
    for fig in figures:
        assert hashlib.sha256(fig.read_bytes()).hexdigest() in shown, f"{fig.name} is not on the page whole"


def test_the_report_opens_at_its_title_and_the_verdict_table_follows(rendered):
    """The reader lands on the first page's top left corner: nothing of it lies above or left of
    the scroll origin (Snakemake centres its panel, which hid the top of a tall page and the left
    edge of a wide one; analysis.reporting.report.FRONT_PAGE_STYLE)."""
    _, dom = rendered
    check = dom.split('id="page-check">')[1].split("<")[0].split()
    title, table, left = float(check[1]), float(check[3]), float(check[5])
    assert 0 <= title < 200, check
    assert title < table, check  # below the title and the Findings, reached by scrolling down
    assert 0 <= left, check  # the text's left edge inside the panel, not cut off


def test_the_first_screen_shows_what_was_found_with_its_counts_and_the_glance_figure(rendered):
    """At 1400 x 900 the reader sees, without scrolling, the findings in words whole (with the
    counts of verdicts.json: how many claims fail, and of how many) and the top of the glance
    figure below them."""
    import html

    work, dom = rendered
    check = dom.split('id="first-screen">')[1].split("<")[0].split()
    words_top, words_bottom, glance_top, height = (float(check[i]) for i in (1, 2, 4, 6))
    assert 0 <= words_top < words_bottom <= height, check
    assert words_bottom < glance_top < height - 100, check  # at least 100 px of the figure shows
    words = html.unescape(dom.split('id="found-words">')[1].split("</div>")[0])
    records = json.loads((work / "results/verdicts.json").read_text())
    failed = sum(r["verdict"] == "fail" for r in records)
    passed = sum(r["verdict"] == "pass" for r in records)
    assert f"{failed} of {len(records)} claims fail" in words or f"{passed} of {len(records)} claims pass" in words, (
        words
    )


def test_the_glossary_the_page_links_to_is_on_the_page(rendered):
    """The page's link to the glossary points into the page itself, whose last section holds
    every term of docs/glossary.md."""
    from analysis.reporting.report import glossary_terms

    _, dom = rendered
    assert 'href="#glossary"' in dom and 'id="glossary"' in dom
    assert dom.split('id="glossary"')[1].split("</dl>")[0].count("<dt>") == len(glossary_terms())
