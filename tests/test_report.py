"""analysis.report and analysis.plot on their own: the why in the HTML report, the variants table,
the registries of figures and observables, and the glance figure from synthetic records."""

import jinja2
import pytest

from analysis import report
from analysis.observables import OBSERVABLES
from pipeline.scenes import SCENE_KINDS, figure_functions
from theory import registry


def test_the_html_report_fills_in_the_why_of_the_config_it_is_made_with():
    """why_rst is the Jinja expression snakemake --report renders with snakemake.config: the
    config's why, escaped as report._rst escapes text (backticks doubled, an asterisk kept
    literal), and nothing when the scene has none."""

    class Snakemake:
        config = {"scenes": {"pulse": {"why": "a `code` t* reason"}, "flyoff": {}}}

    env = jinja2.Environment()
    text = env.from_string(report.why_rst("scenes.pulse")).render(snakemake=Snakemake)
    assert text == report._rst("a `code` t* reason") == "a ``code`` t\\* reason"
    assert env.from_string(report.why_rst("scenes.flyoff")).render(snakemake=Snakemake) == ""
    assert "`scenes.pulse.why`" in report.why_words("scenes.pulse")


def test_the_variants_table_sets_each_variant_beside_the_claims_record():
    own = [{"claim": "pulse.a", "scene": "pulse", "simulation": 1.25, "verdict": "pass"}]
    variants = [{"claim": "pulse.a", "scene": "pulse_stiff", "simulation": 1.2500000001, "verdict": "pass"}]
    lines = report.variants_section(own, variants)
    assert lines[-1] == "| `pulse.a` | `pulse_stiff` | 1.25 | pass | `pulse` | 1.25 | pass |"
    assert report.variants_section(own, []) == []


def test_every_registered_function_is_one_a_claim_or_a_kind_can_name():
    """The registries fill themselves where the functions are defined: every scene figure of
    every kind has its function (and the config check's source reading finds the same set), every
    claim's observable and theory function is registered, and the exact solutions are theory
    functions."""
    from analysis import plot  # here, not at collection: only the worker that runs it loads matplotlib

    assert figure_functions() == set(plot.FIGURE_FUNCTIONS)
    for kind in SCENE_KINDS.values():
        assert {f.rsplit(".", 1)[0] for f in kind.figures} <= set(plot.FIGURE_FUNCTIONS)
    for c in registry.claims():
        assert c["theory"] in registry.THEORY
        assert "observable" not in c or c["observable"] in OBSERVABLES
    assert registry.EXACT_SOLUTION <= set(registry.THEORY)


def test_the_glance_figure_lists_its_claims_top_to_bottom(tmp_path):
    from analysis import glance  # here, not at collection: only the worker that runs it loads matplotlib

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
    monkeypatch.setattr(report, "theory_table", lambda records: [])  # every claim's theory: not this test's
    md = "\n".join(report.report_lines(records, {}))
    rst = report.front_page_rst(records, {}, tmp_path)
    table = md.split("\n## Verdicts\n", 1)[1].split("\n## ", 1)[0]
    md_rows = [[c.strip().strip("*") for c in line.strip("|").split("|")] for line in table.splitlines()]
    md_rows = [r for r in md_rows if r[0] in {"claim", *(x["claim"] for x in records)}]
    rst_table = rst.split(".. list-table:: One verdict per claim", 1)[1].split("\n\n", 2)[1]
    rst_rows = [[c[7:] for c in row.split("\n")] for row in re.split(r"\n(?=   \* - )", rst_table.rstrip())]
    assert md_rows == rst_rows == [list(report.VERDICT_COLUMNS), *map(list, map(report.verdict_cells, records))]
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

    from analysis.canvas import MARGINS, _overflows, plt, save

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
    from analysis.canvas import plt, save, subplots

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
    from analysis.canvas import MARGINS, _adjusted, _overflows, _reaches_beyond, _saved_with_its_texts, plt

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

    from analysis.canvas import MARGINS, _adjusted, _saved_with_its_texts, plt, save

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
