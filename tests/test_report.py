"""analysis.reporting.report and analysis.figures.plot on their own: the why in the HTML report, the variants table,
the registries of figures and observables, and the glance figure from synthetic records."""

from pathlib import Path

import jinja2
import numpy as np
import pytest

from analysis.observables import OBSERVABLES
from analysis.reporting import report
from pipeline.scenes import SCENE_KINDS, figure_functions
from theory import registry


def test_the_html_report_fills_in_the_why_of_the_config_it_is_made_with(tmp_path):
    """why_rst is the Jinja expression snakemake --report renders with snakemake.config: the
    config's why as it was written, one paragraph of escaped raw HTML, and an empty one when the
    scene has none.  A why that holds reStructuredText (an include of a file outside the work directory, a
    raw block, across any line break docutils knows) or HTML reaches the page as text."""
    import docutils.core

    class Snakemake:
        config = {"scenes": {"pulse": {"why": "a `code` t* reason"}, "flyoff": {}}}

    env = jinja2.Environment()

    def page(key):
        rst = env.from_string(report.why_rst(key)).render(snakemake=Snakemake)
        return docutils.core.publish_parts(rst, writer="html")["body"]

    assert page("scenes.pulse").strip() == "<p>a `code` t* reason</p>"
    assert page("scenes.flyoff").strip() == "<p></p>"
    assert "`scenes.pulse.why`" in report.why_words("scenes.pulse")
    secret = tmp_path / "secret.txt"
    secret.write_text("SECRET-LINE")
    for brk in ("\n", "\r\n", "\u2028", "\x0c", "\x85"):
        Snakemake.config["scenes"]["pulse"]["why"] = brk.join(
            ["x", "", ".. raw:: html", "", "   <img src=x onerror=alert(2)>", "", f".. include:: {secret}", "", "end"]
        )
        body = page("scenes.pulse")
        assert "SECRET" not in body and "<img" not in body and "&lt;img src=x onerror=alert(2)&gt;" in body, repr(brk)
        assert body.count("<p>") == 1, body


def test_the_variants_table_compares_like_with_like():
    """A law's variant row sets the variant's fit over the paper's range beside the kind's fit over
    the same range (at_paper_range), never beside the kind's limit; any other claim's row the two
    claims' verdicts.  Both rows carry the claim's statement."""
    from analysis.judging.verdicts import paper_range_judgement, variant_judgement

    law = "pulse.amplitude_exponent"
    own = [
        {"claim": "pulse.fig7_energy", "scene": "pulse", "simulation": 0.48, "verdict": "fail"},
        {
            "claim": law,
            "scene": "pulse",
            "simulation": -0.16682,  # the limit: a different footing
            "verdict": "pass",
            "at_paper_range": {"value": -0.16877, "paper_range_verdict": "fail"},
        },
    ]
    variants = [
        variant_judgement(
            {"claim": "pulse.fig7_energy", "scene": "pulse_stiff", "simulation": 0.4800000001, "verdict": "fail"},
            "pulse",
        ),
        paper_range_judgement(
            {"claim": law, "scene": "pulse_stiff", "simulation": -0.1687700001, "verdict": "fail", "tolerance": 1e-3}
        ),
    ]
    lines = report.variants_section(own, variants)
    footing = "each scene's verdict on its own runs"
    assert lines[-2].startswith(f"| `pulse.fig7_energy` | {report.says('pulse.fig7_energy')} | {footing} |")
    assert lines[-2].endswith("| `pulse_stiff` | 0.48 | fail | `pulse` | 0.48 | fail |")
    assert lines[-1].startswith(f"| `{law}` | {report.says(law)} | the paper's range (full chains) |")
    assert lines[-1].endswith("| `pulse_stiff` | -0.16877 | fail | `pulse` | -0.16877 | fail |")
    assert "verdict" not in variants[1] and variants[1]["paper_range_verdict"] == "fail"
    assert "verdict" not in variants[0] and variants[0]["variant_verdict"] == "fail"
    assert "from scene pulse" in variants[0]["judges"]
    assert report.variants_section(own, []) == []
    # Each variant is named with what sets it apart from its kind's scene.
    named = report.variants_section(own, variants, {"pulse_stiff": {"k": 4.0}})
    assert named[-1].endswith("| `pulse_stiff` (k = 4.0) | -0.16877 | fail | `pulse` | -0.16877 | fail |")


def test_every_registered_function_is_one_a_claim_or_a_kind_can_name():
    """The registries fill themselves where the functions are defined: every scene figure of
    every kind has its function (and the config check's source reading finds the same set), every
    claim's observable and theory function is registered, and the exact solutions are theory
    functions."""
    from analysis.figures import plot  # here, not at collection: only the worker that runs it loads matplotlib

    assert figure_functions() == set(plot.FIGURE_FUNCTIONS)
    for kind in SCENE_KINDS.values():
        assert {f.rsplit(".", 1)[0] for f in kind.figures} <= set(plot.FIGURE_FUNCTIONS)
    for c in registry.claims():
        assert c["theory"] in registry.THEORY
        assert "observable" not in c or c["observable"] in OBSERVABLES
    assert registry.EXACT_SOLUTION <= set(registry.THEORY)


def test_the_glance_figure_lists_its_claims_top_to_bottom(tmp_path):
    from analysis.figures import glance  # here, not at collection: only the worker that runs it loads matplotlib

    records = [
        {
            "claim": claim,
            "printed": 1.0,
            "paper": 1.0,
            "simulation": 1.0 + d,
            "theory": 1.0,
            "tolerance": 0.01,
            "uncertainty": 0.001,
            "verdict": "pass" if abs(d) < 0.01 else "fail",
            "classes": {},
        }
        for claim, d in (("n10.t_star", 0.001), ("pulse.crest_coefficient", 0.03))
    ]
    try:
        rows = glance.verdicts_at_a_glance(records, tmp_path / "g.png")
    except KeyError as e:  # the glance row reads fields a real record carries: name it
        raise AssertionError(f"a verdict record field the glance figure needs: {e}") from None
    assert rows == ["n10.t_star", "pulse.crest_coefficient"]
    assert (tmp_path / "g.png").read_bytes()[:4] == b"\x89PNG"


def test_report_md_and_the_html_page_render_one_model(tmp_path, monkeypatch):
    """The verdict table and the Findings are one model each (verdict_cells, contradicted), which
    report.md and the HTML front page both render: the same rows, cell for cell, and the same
    findings; both open with the README's "What a verdict means", its first paragraph."""
    import re

    records = [
        {
            "claim": claim,
            "scene": "ten_particle",
            "paper": registry.claim(claim)["printed"],
            "theory": 1.0,
            "simulation": sim,
            "uncertainty": 1e-4,
            "verdict": "fail" if bad else "pass",
            "note": "a note",
            "cost": {"loop_s": 1.0, "atom_steps": 10},
            "classes": {
                "simulation": "contradict" if bad else "agree",
                "theory": "agree",
                "rel_simulation": 0.5 if bad else 0.0,
                "rel_theory": 0.0,
            },
        }
        for claim, sim, bad in (("n10.t_star", 2.9, True), ("n10.v1_rebound", -0.13, False))
    ]
    monkeypatch.setattr(report, "theory_rows", lambda records: [])  # every claim's theory: not this test's
    md = "\n".join(report.report_lines(records, {}))
    rst = report.front_page_rst(records, {}, tmp_path)
    table = md.split("\n## Verdicts\n", 1)[1].split("\n## ", 1)[0]
    md_rows = [[c.strip().strip("*") for c in line.strip("|").split("|")] for line in table.splitlines()]
    md_rows = [r for r in md_rows if r[0] in {"claim", *(x["claim"] for x in records)}]
    rst_table = rst.split(".. list-table:: One verdict per claim", 1)[1].split("\n\n", 2)[1]
    rst_rows = [[c[7:] for c in row.split("\n")] for row in re.split(r"\n(?=   \* - )", rst_table.rstrip())]
    rows = [list(report.VERDICT_COLUMNS), *map(list, map(report.verdict_cells, records))]
    assert md_rows == rows and rst_rows == [[report._rst(c) for c in row] for row in rows]
    # Each claim's own words and where the paper makes them stand beside its id (theory/claims.toml).
    for r in records:
        entry = registry.claim(r["claim"])
        assert report.verdict_cells(r)[1] == f"{entry['statement']} ({entry['where']})"
    items, _ = report.contradicted(records)
    assert len(items) == 1 and "`n10.t_star`" in items[0]
    assert f"- {items[0]}" in md and "* " + report._rst(items[0]) in rst
    section = report.README.read_text().split("## What a verdict means", 1)[1].split("\n## ", 1)[0]
    assert report.intro().startswith("`pass`:") and report.intro() in " ".join(section.split())
    assert report.intro() in md and report._rst(report.intro()) in rst


def test_a_figure_is_laid_out_by_fixed_margins_unless_a_label_overflows_them(tmp_path):
    """canvas.save lays a figure out by MARGINS without measuring it; a label the margins cannot
    hold (a long tick label here) is caught from the draw that saved the figure, and the figure
    is laid out around its texts instead, so nothing is cut at an edge."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from analysis.figures.canvas import MARGINS, _overflows, plt, save

    def fits(fig):  # drawn again on a canvas of its own: save closed it
        FigureCanvasAgg(fig).draw()
        return not _overflows(fig)

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot([1.0, 2.0], [1e-3, 2e-3])
    ax.set_xlabel("omega t")
    ax.set_ylabel("y / omega t^(-0.1667)")
    save(fig, tmp_path / "short.png", "a title")
    assert fig.subplotpars.left == pytest.approx(MARGINS["left"] / 6.4) and fits(fig)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.set_yticks([1.0, 2.0], ["a tick label far too long for any fixed margin", "b"])
    save(fig, tmp_path / "long.png", "a title")
    assert fig.subplotpars.left > 2 * MARGINS["left"] / 6.4 and fits(fig)
    assert (tmp_path / "long.png").stat().st_size > 1000


def test_a_kept_figure_draws_the_same_file_as_a_new_one(tmp_path):
    """canvas.subplots keeps one figure per set of options (its size), cleared for each use: a figure drawn
    after others of its size (one of them laid out around a long label) is the same file, byte for
    byte, as the same figure drawn on a new one, and a job holds one figure per size."""
    from analysis.figures.canvas import plt, save, subplots

    def draw(path, long_label=False):
        fig, ax = subplots(figsize=(6.4, 4.2))
        ax.loglog([10.0, 1e4], [1e-3, 2e-3], "o", label="points")
        if long_label:
            ax.set_yscale("linear")
            ax.set_yticks([1e-3, 2e-3], ["a tick label far too long for any fixed margin", "b"])
            ax.annotate("a note", (1e4, 2e-3), xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel("omega t")
        ax.legend(fontsize=7)
        save(fig, path, "a title")

    plt.close("all")
    draw(tmp_path / "first.png")
    draw(tmp_path / "long.png", long_label=True)
    draw(tmp_path / "again.png")
    assert len(plt.get_fignums()) == 1
    plt.close("all")
    draw(tmp_path / "new.png")
    plt.close("all")
    new = (tmp_path / "new.png").read_bytes()
    assert (tmp_path / "again.png").read_bytes() == new and (tmp_path / "first.png").read_bytes() == new
    assert (tmp_path / "long.png").read_bytes() != new


@pytest.mark.parametrize(
    "case, overflows",
    [
        ("fits", False),
        ("long y tick label", True),
        ("long title", True),
        ("long x label", True),
        ("legend outside", True),
        ("annotation outside", True),
    ],
)
def test_the_texts_of_the_saving_draw_tell_an_overflow_as_measuring_the_figure_does(tmp_path, case, overflows):
    """canvas.save reads an overflow from the texts the draw that saved the figure put on it; the
    figure measured afterwards (every artist's extent) gives the same answer, at each edge."""
    from analysis.figures.canvas import MARGINS, _adjusted, _overflows, _reaches_beyond, _saved_with_its_texts, plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.loglog([10.0, 1e4], [1e-3, 2e-3], "o", label="points")
    ax.set_xlabel("omega t")
    ax.set_ylabel("y")
    ax.legend(fontsize=7)
    fig.suptitle("a title", fontsize=10)
    if case == "long y tick label":
        ax.set_yscale("linear")
        ax.set_yticks([1e-3, 2e-3], ["a tick label far too long for any fixed margin", "b"])
    elif case == "long title":
        fig.suptitle("a title " * 30, fontsize=10)
    elif case == "long x label":
        ax.set_xlabel("omega t " * 25)
    elif case == "legend outside":
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.05, 1.0))
    elif case == "annotation outside":
        ax.annotate("a note", (1e4, 2e-3), xytext=(60, 0), textcoords="offset points")
    fig.subplots_adjust(**_adjusted(fig, MARGINS))
    drawn = _saved_with_its_texts(fig, tmp_path / "f.png", None)
    assert drawn is not None and len(drawn) >= 5  # tick labels, axis labels, title, legend
    assert _reaches_beyond(fig, drawn) is overflows
    assert _overflows(fig) is overflows
    plt.close(fig)


def test_texts_drawn_past_the_renderers_draw_text_are_measured_instead(tmp_path):
    """With path effects on every artist (rcParams), texts are drawn as paths, not through the
    renderer's draw_text: the draw shows no text, and canvas.save measures the figure instead."""
    import matplotlib.patheffects as pe

    from analysis.figures.canvas import MARGINS, _adjusted, _saved_with_its_texts, plt, save

    with plt.rc_context({"path.effects": [pe.Normal()]}):
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        ax.set_yticks([1.0, 2.0], ["a tick label far too long for any fixed margin", "b"])
        fig.subplots_adjust(**_adjusted(fig, MARGINS))
        assert _saved_with_its_texts(fig, tmp_path / "f.png", None) is None
        plt.close(fig)
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        ax.set_yticks([1.0, 2.0], ["a tick label far too long for any fixed margin", "b"])
        save(fig, tmp_path / "g.png", "a title")
        assert fig.subplotpars.left > 2 * MARGINS["left"] / 6.4  # measured, and laid out around it


def _records(*rows):
    """Minimal verdict records: (claim, verdict, classes or None[, judged_by])."""
    out = []
    for claim, verdict, classes, *judge in rows:
        r = {"claim": claim, "verdict": verdict, **({"classes": classes} if classes else {})}
        out.append({**r, **({"judged_by": judge[0]} if judge else {})})
    return out


def test_the_opening_counts_every_verdict_value_and_every_judge_from_the_records():
    """What was found is counted from the records, whatever their number, their verdict values and
    who judged them: a verdict other than pass or fail is counted as itself, and a record judged
    by theory alone (judged_by) is named."""
    contra = {"simulation": "contradict", "theory": "agree", "rel_simulation": 0.5, "rel_theory": 0.0}
    digit = {"simulation": "last_digit", "theory": "agree", "rel_simulation": 1e-4, "rel_theory": 0.0}
    records = _records(
        ("n10.t_star", "fail", contra),
        ("pulse.amplitude_exponent", "pass", None),
        ("pulse.width_exponent", "pass", None),
        ("pulse.width_coefficient", "fail", digit),
        ("n10.eigenvalues", "fail", None, "theory"),
        ("not.in_the_registry", "undetermined", None),
    )
    fails = sum(r["verdict"] == "fail" for r in records)
    assert report.verdict_counts(records) == (
        f"{fails} of {len(records)} claims fail; 2 pass; 1 undetermined. LAMMPS judges 5 of the {len(records)}, "
        "theory alone 1."
    )
    kinds = report.headline(records)
    assert "of those on the laws' exponents, all 2 hold" in kinds
    assert "of those on the laws' coefficients and limits, all 1 fail" in kinds
    assert "of the other claims, all 1 fail" in kinds  # the claim the registry does not hold
    assert "of the claims on the exact short-chain solution (Secs. III-IV), all 2 fail" in kinds
    words = report.failure_counts(records)
    assert words.startswith(f"Of the {len(records) - 2} that do not pass, 1 is contradicted (1 by LAMMPS alone)")
    assert "1 is off in the last printed digit only" in words and "2 for another reason" in words
    assert report.verdict_counts(records[1:3]) == "2 of 2 claims pass."
    assert report.failure_counts(records[1:3]) == ""
    # The first sentence says in words how each kind fares, its words chosen by the counts.
    found = report.headline(records)
    assert found.startswith("Found: of the claims on the exact short-chain solution (Secs. III-IV), all 2 fail;")
    assert "of those on the laws' exponents, all 2 hold" in found and "of the other claims, all 1 fail" in found
    assert report.what_was_found(records)[0].startswith(found)
    assert [report._fares(k, 9) for k in (9, 0, 6, 3, 4)] == [
        "all 9 hold",
        "all 9 fail",
        "most hold (6 of 9)",
        "most fail (3 of 9 hold)",
        "some hold (4 of 9)",
    ]


def test_report_md_opens_with_what_was_found_then_the_glance_then_what_a_verdict_means(tmp_path, monkeypatch):
    """report.md and the HTML page both: the counts first, then the glance figure, then the
    definition of a verdict, then the Findings."""
    agree = {"simulation": "agree", "theory": "agree", "rel_simulation": 0.0, "rel_theory": 0.0}
    records = _records(("n10.t_star", "fail", agree), ("n10.v1_rebound", "pass", agree))
    for r in records:
        r.update(scene="ten_particle", paper=1.0, theory=1.0, simulation=1.0, uncertainty=0.0, note="n")
    theory = [(registry.claim("n10.t_star"), 2.0, False)]
    md = "\n".join(report.report_lines(records, {}, theory=theory))
    counts = report.verdict_counts(records)
    assert md.index("## What was found") < md.index(counts) < md.index("(verdicts_glance.png)")
    assert md.index("(verdicts_glance.png)") < md.index("## What a verdict means") < md.index("## Findings")
    assert "differs from the printed value beyond its printed precision for 1 of the registry's 1 claims" in md
    (tmp_path / "verdicts_glance.png").write_bytes(b"\x89PNG")
    rst = report.front_page_rst(records, {}, tmp_path, theory=theory)
    assert rst.index("What was found") < rst.index(counts) < rst.index('alt="verdicts_glance"')
    assert rst.index('alt="verdicts_glance"') < rst.index("What a verdict means") < rst.index("\nFindings\n")


#: The terms a reader of the report meets undefined (issue 44): each has its entry in the glossary.
GLOSSARY_TERMS = (
    "t\\*",
    "zeta_2 intercept",
    "Airy length",
    "chord law",
    "posterior half of the pulse",
    "atom-steps",
    "lambda(N), x_max",
    "printed value is local at",
)


def test_the_report_links_a_glossary_that_defines_every_term_it_leaves_undefined(tmp_path, monkeypatch):
    """docs/glossary.md has an entry (a bold term opening a paragraph) for each term, and both
    report.md and the HTML page point to it below the definition of a verdict."""
    import re

    text = report.GLOSSARY.read_text()
    entries = re.findall(r"^\*\*(.+?)\*\*(?!\*)", text, re.M)
    for term in GLOSSARY_TERMS:
        assert any(e.startswith(term) for e in entries), (term, entries)
    monkeypatch.setattr(report, "theory_rows", lambda records: [])
    md = "\n".join(report.report_lines([], {}))
    link = re.search(r"\[docs/glossary.md\]\(([^)]+)\)", md)
    assert link and (Path(report.__file__).parents[2] / "results" / link[1]).resolve() == report.GLOSSARY
    assert md.index("## What a verdict means") < md.index(link[0]) < md.index("## Findings")
    assert "docs/glossary.md" in report.front_page_rst([], {}, tmp_path)


def test_a_variants_figures_name_the_scene_and_what_sets_it_apart():
    """Two scenes drawing the same figure: each title's second line names its scene and the settings
    that differ; a figure only one scene draws gets none."""
    from analysis.figures.plot import scene_note

    def runs(k):
        return {140: {"attrs": {"scene": {"k": k, "n": 140, "omega_dt": 0.02}}}}

    by_scene = {"pulse": runs(1.0), "pulse_stiff": runs(4.0), "flyoff": runs(1.0)}
    figures = [Path(p) for p in ("pulse/fig9_front_rear.png", "pulse_stiff/fig9_front_rear.png", "flyoff/fig12.png")]
    assert scene_note(figures[1], figures, by_scene) == "scene pulse_stiff: k = 4.0"
    assert scene_note(figures[0], figures, by_scene) == "scene pulse: k = 1.0"
    assert scene_note(figures[2], figures, by_scene) is None


def test_the_glance_figure_shades_the_side_an_inequality_allows(tmp_path):
    """A passing inequality's point lies in its shaded region: x > 0 shades from its 3 sigma to the
    right edge, x < 1 from the left edge to its 3 sigma; a claim of a printed value, both sides."""
    from matplotlib.patches import Rectangle

    from analysis.figures import canvas, glance

    base = {"tolerance": 1e-3, "uncertainty": 3e-4, "verdict": "pass"}
    records = [
        {
            **base,
            "claim": "flyoff.fastest_at_end",
            "paper": 0.0,
            "simulation": 0.014,
            "theory": 0.014,
            "relation": {"kind": "greater"},
        },
        {
            **base,
            "claim": "pulse.energy_shed",
            "paper": 1.0,
            "simulation": 0.5,
            "theory": 0.5,
            "relation": {"kind": "less"},
        },
        {**base, "claim": "n10.t_star", "paper": 2.0, "simulation": 2.0001, "theory": 2.0},
    ]
    assert [glance._glance_row(r)["allows"] for r in records] == ["greater", "less", "within"]
    kept = []
    real_save = glance.save
    glance.save = lambda fig, *a, **k: (kept.append(fig), canvas.plt.close(fig))  # noqa: E731
    try:
        glance.verdicts_at_a_glance(records, tmp_path / "g.png")
    finally:
        glance.save = real_save
    ax = kept[0].axes[0]
    bands = sorted(
        (
            (p.get_y() + p.get_height() / 2, p.get_x(), p.get_x() + p.get_width())
            for p in ax.patches
            if isinstance(p, Rectangle)
        ),
        reverse=True,
    )  # top row first
    lo, hi = ax.get_xlim()
    (_, l0, r0), (_, l1, r1), (_, l2, r2) = bands
    assert l0 == pytest.approx(1e-3) and r0 == pytest.approx(hi) and 0.014 > l0  # x > 0: right of its tolerance
    assert l1 == pytest.approx(lo) and r1 == pytest.approx(-1e-3) and -0.5 < r1  # x < 1: the left side
    assert (l2, r2) == pytest.approx((-1e-3 / 2, 1e-3 / 2))  # around the printed 2: its tolerance, relative


def test_the_glance_figure_says_where_a_claim_printed_as_zero_goes(tmp_path):
    """A claim printed as 0 has no relative scale: its row is the absolute difference, and its
    tick label and the axis label say so."""
    from analysis.figures import glance

    row = glance._glance_row(
        {
            "claim": "flyoff.eq41_velocities",
            "paper": 0.0,
            "simulation": 1.35,
            "theory": 1.35,
            "tolerance": 1e-5,
            "uncertainty": 1e-6,
            "verdict": "fail",
        }
    )
    assert row["absolute"] and row["lammps"] == 1.35
    assert not glance._glance_row(
        {
            "claim": "n10.t_star",
            "paper": 2.0,
            "simulation": 2.2,
            "theory": 2.0,
            "tolerance": 1e-3,
            "uncertainty": 1e-4,
            "verdict": "fail",
        }
    )["absolute"]


def test_the_legend_check_sees_a_legend_over_a_point_a_line_and_a_band():
    """analysis.figures.canvas.legend_overlaps finds a legend drawn over data, and none beside the axes."""
    from analysis.figures import canvas

    fig, ax = canvas.plt.subplots()
    ax.plot([0.5], [0.5], "o", label="point")
    ax.axhline(0.5, label="line")
    ax.axhspan(0.45, 0.55, alpha=0.3, label="band")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.legend(loc="center")
    assert {w.split("covers ")[1] for w in canvas.legend_overlaps(fig)} == {"point", "line", "band"}
    canvas.legend_beside(ax)
    assert canvas.legend_overlaps(fig) == []
    canvas.plt.close(fig)


def test_bench_horizon_names_a_missing_long_run_and_how_to_make_it(tmp_path):
    """bench/horizon.py on a long run that is not there: one line naming the file and `make run-long`,
    exit 2, no traceback."""
    import subprocess
    import sys

    here = tmp_path / "verdicts.json"
    here.write_text("[]")
    missing = tmp_path / "long/results/verdicts.json"
    bench = Path(report.__file__).resolve().parents[2] / "bench/horizon.py"
    r = subprocess.run([sys.executable, str(bench), str(here), str(missing)], capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip() == f"bench/horizon.py: no file {missing}; `make run-long` makes it"


def test_a_record_judged_by_theory_alone_has_its_row_in_the_table_and_the_glance_figure(tmp_path):
    """A theory-only record (judged_by = "theory", no simulation) gets empty LAMMPS cells in the
    verdict table and a glance row of theory alone."""
    from analysis.figures import glance

    r = {
        "claim": "n10.eigenvalues",
        "paper": [0.3129, 0.618],
        "theory": [0.31287, 0.61803],
        "verdict": "pass",
        "judged_by": "theory",
        "tolerance": [5e-5, 5e-5],
    }
    cells = report.verdict_cells(r)
    assert cells[5:7] == ("", "") and cells[-1] == "pass"
    row = glance._glance_row(r)
    assert np.isnan(row["lammps"]) and abs(row["theory"]) < 1e-3
    measured = {
        "claim": "n10.t_star",
        "paper": 2.5681,
        "theory": 2.5678,
        "simulation": 2.5678,
        "uncertainty": 1e-5,
        "tolerance": 1e-4,
        "verdict": "fail",
    }
    assert glance.verdicts_at_a_glance([r, measured], tmp_path / "g.png") == ["n10.eigenvalues", "n10.t_star"]


def test_an_axis_range_is_chosen_from_what_the_figure_is_about(tmp_path, monkeypatch):
    """Fig. 7 on a synthetic run whose share starts at E0 = 1 and settles at 0.4803: the y range
    holds the run's last decade, int g^2 and the similarity pulse's share, not the impact's 1, and
    the legend counts the values left off the scale (plot.focus_y)."""
    from analysis.figures import canvas, plot
    from theory import pulse

    t = np.linspace(0.0, 800.0, 801)
    share = 0.4803 + 0.5197 * np.exp(-t / 3.0)
    runs = {840: {"thermo": {"time": t, "forward_kinetic_energy": share}, "attrs": {"scene": {"n": 840}}}}
    seen = {}
    original = canvas._layout_and_save

    def keep(fig, path, metadata, measured, margins):
        original(fig, path, metadata, measured, margins)
        ax = fig.axes[0]
        seen.update(ylim=ax.get_ylim(), labels=[h.get_label() for h in ax.get_legend().legend_handles])
        seen["covers"] = canvas.legend_overlaps(fig)

    monkeypatch.setattr(canvas, "_layout_and_save", keep)
    plot.fig7_forward_energy(runs, tmp_path / "fig7.png", {"value": 0.48002})
    lo, hi = seen["ylim"]
    assert lo < pulse.pulse_energy_fraction() < 0.48002 < 0.4803 < hi < 0.49, seen["ylim"]
    off = int(np.sum((share < lo) | (share > hi)))
    assert off > 0 and any(label.startswith(f"{off} earlier values") for label in seen["labels"]), seen["labels"]
    assert seen["covers"] == []


def test_the_tick_label_check_sees_labels_that_run_into_each_other():
    """analysis.figures.canvas.tick_label_overlaps finds matplotlib's minor labels 2, 3, 4, 6 x 10^n on a log
    axis with one power of ten in view, and none once sparse_minor_labels keeps 2 and 5."""
    from analysis.figures import canvas

    fig, ax = canvas.plt.subplots(figsize=(6.4, 4.2))
    ax.plot([120.0, 8500.0], [0.0, 1.0], "o")
    ax.set_xscale("log")
    ax.set_xlim(116.0, 8600.0)
    assert any("x tick labels" in w for w in canvas.tick_label_overlaps(fig)), canvas.tick_label_overlaps(fig)
    canvas.sparse_minor_labels(ax.xaxis)
    assert canvas.tick_label_overlaps(fig) == []
    canvas.plt.close(fig)


def test_a_records_remark_reaches_the_reader_after_its_note():
    """n10.t_second_detachment's remark (Sec. III's slip, 2.5681 where Eq. 10 gives 3.8912) shows
    in report.md's Notes below the note and the detail, as every record's remark does."""
    from analysis.reporting.report import note_lines
    from theory import registry

    entry = registry.claim("n10.t_second_detachment")
    record = {"claim": entry["id"], "verdict": "fail", "note": "A note.", "detail": "A detail."}
    record["remark"] = entry["remark"]
    lines = note_lines(record)
    assert lines[0].endswith("A note.") and lines[1] == "  - A detail." and "2.5681" in lines[2], lines
    assert note_lines({**record, "detail": None})[1:] == [f"  - {entry['remark']}"]


def _t_star_record(note: str) -> dict:
    """A failing n10.t_star record with ``note``: the one claim the front page tests draw."""
    return {
        "claim": "n10.t_star",
        "scene": "ten_particle",
        "paper": 2.5681,
        "theory": 2.5678,
        "simulation": 2.5678,
        "uncertainty": 1e-5,
        "verdict": "fail",
        "note": note,
        "cost": {"loop_s": 1.0, "atom_steps": 10},
        "classes": {"simulation": "contradict", "theory": "contradict", "rel_simulation": 1e-4, "rel_theory": 1e-4},
    }


def test_report_mds_further_sections_reach_the_html_page(tmp_path, monkeypatch):
    """The sections report.md carries beyond the verdicts (``extra``: the verdicts at every preset
    that make tradeoff adds, the variants, the window) are on the HTML front page too, tables as
    list-tables with a cell's own bars kept, and docutils renders the page without a warning: a
    bar or a star of a note's text is text, not rst markup (|x| was an undefined substitution)."""
    from docutils.core import publish_parts

    monkeypatch.setattr(report, "theory_rows", lambda records: [])
    extra = [
        "",
        "## Verdicts at every preset",
        "",
        "`make tradeoff` runs the workflow at each preset; **≠** marks a verdict that differs.",
        "",
        "| claim | relation | fast (omega*dt 0.05): value, Richardson, verdict |",
        "|---|---|---|",
        "| n10.t_star | \\|x\\| <= 0.5 | 2.5678, , pass **≠** |",
    ]
    record = _t_star_record("Does not hold: |x - 1| <= 0.001 fails, where x = a *starred* name.")
    rst = report.front_page_rst([record], {"ten_particle": {}}, tmp_path, extra=extra)
    assert "Verdicts at every preset\n------------------------" in rst
    assert "     - \\|x\\| <= 0.5" in rst and "pass ≠" in rst
    html = publish_parts(rst, writer="html", settings_overrides={"report_level": 2, "halt_level": 2})["body"]
    assert "Verdicts at every preset" in html and "<table" in html and "|x| &lt;= 0.5" in html
    assert "|x - 1| &lt;= 0.001" in html and "problematic" not in html  # a note's bars are text


def test_the_html_page_holds_the_glossary_its_link_names(tmp_path, monkeypatch):
    """The HTML page is one file: its link to the glossary is to its own last section, which holds
    every term of docs/glossary.md with its definition, rendered without a warning (a star of t*
    is text)."""
    from docutils.core import publish_parts

    monkeypatch.setattr(report, "theory_rows", lambda records: [])
    terms = report.glossary_terms()
    assert len(terms) >= 10 and terms[0][0] == "t\\*" and any(t == "atom-steps" for t, _ in terms)
    record = _t_star_record("A note.")
    rst = report.front_page_rst([record], {"ten_particle": {}}, tmp_path)
    html = publish_parts(rst, writer="html", settings_overrides={"report_level": 2, "halt_level": 2})["body"]
    assert 'href="#glossary"' in html and 'id="glossary"' in html and "problematic" not in html
    section = html.split('id="glossary"')[1]
    assert section.count("<dt>") == len(terms) and "<dt>t*</dt>" in section


def test_log_tick_labels_are_plain_text_on_the_ticks_matplotlib_labels():
    """analysis.figures.canvas.plain_log_labels, which save applies: a log axis keeps matplotlib's
    ticks and the labels it chooses for them, written in plain text (10³, 2×10⁻¹) instead of mathtext."""
    from analysis.figures.canvas import plain_log_labels, plain_number, plt, subplots

    fig, ax = subplots(figsize=(4, 3))
    ax.plot([0.2, 3e3], [1.0, 2.0])
    ax.set_xscale("log")
    fig.canvas.draw()
    before = [t.get_text() for t in ax.get_xticklabels()]
    plain_log_labels(fig)
    fig.canvas.draw()
    after = [t.get_text() for t in ax.get_xticklabels()]
    plt.close(fig)
    assert any("$" in t for t in before) and not any("$" in t for t in after)
    assert after == [plain_number(t) for t in before] and "10³" in after and "10⁻¹" in after
    assert plain_number(r"$\mathdefault{2\times10^{-3}}$") == "2×10⁻³" and plain_number("omega t") == "omega t"
