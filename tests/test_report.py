"""analysis.report and analysis.plot on their own: the why in the HTML report, the variants table,
the registries of figures and observables, and the glance figure from synthetic records."""

import jinja2

from analysis import plot, report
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
    assert figure_functions() == set(plot.FIGURE_FUNCTIONS)
    for kind in SCENE_KINDS.values():
        assert {f.rsplit(".", 1)[0] for f in kind.figures} <= set(plot.FIGURE_FUNCTIONS)
    for c in registry.claims():
        assert c["theory"] in registry.THEORY
        assert "observable" not in c or c["observable"] in OBSERVABLES
    assert registry.EXACT_SOLUTION <= set(registry.THEORY)


def test_the_glance_figure_lists_its_claims_top_to_bottom(tmp_path):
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
        rows = plot.verdicts_at_a_glance(records, tmp_path / "g.png")
    except KeyError as e:  # the glance row reads fields a real record carries: name it
        raise AssertionError(f"a verdict record field the glance figure needs: {e}") from None
    assert rows == ["n10.t_star", "pulse.crest_coefficient"]
    assert (tmp_path / "g.png").read_bytes()[:4] == b"\x89PNG"
