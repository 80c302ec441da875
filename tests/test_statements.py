"""The paper's qualitative statements as relations (theory.statements, theory.registry.holds), and
the verdict records of the claims no scene measures (analysis.judging.verdicts.theory_record)."""

from __future__ import annotations

import re

import numpy as np
import pytest

from analysis.judging.decisions import NOTE_ENTRIES
from analysis.judging.verdicts import theory_record, theory_records
from theory import registry, statements
from theory.exact import exact_chain


def _entry(kind, printed=0.0, bound=0.0, **extra):
    return {"id": "x.test", "printed": printed, "relation": {"kind": kind, "bound": bound, "reading": "x"}, **extra}


def test_relations_hold_with_their_margin():
    assert registry.holds(_entry("less"), -0.1) and not registry.holds(_entry("less"), 0.1)
    assert not registry.holds(_entry("less"), -0.1, margin=0.2)  # 3 sigma must clear the threshold
    assert registry.holds(_entry("greater", 0.5), 0.9) and not registry.holds(_entry("greater", 0.5), 0.4)
    assert registry.holds(_entry("within", bound=0.01), 0.009)
    assert not registry.holds(_entry("within", bound=0.01), 0.011)
    assert registry.holds(_entry("within", bound=0.01), 0.011, margin=0.002)
    assert registry.rounding(_entry("within", bound=0.01)) == 0.01
    assert registry.relation_words(_entry("less")) == "x < 0"
    assert registry.relation_words(_entry("within", bound=0.5)) == "|x| <= 0.5"


def test_a_phase_is_compared_modulo_its_period():
    entry = {"printed": [-11 / 7, 5 / 14], "decimals": 7, "modulo": 2.0}
    assert registry.holds(entry, [-11 / 7 + 2.0, 5 / 14 - 4.0])
    assert not registry.holds(entry, [-11 / 7 + 1.0, 5 / 14])


def test_the_pieces_of_a_chain_that_peels_from_the_struck_end():
    # Four particles: contact 0 opens, then 1, then 2 -> particle 1 has 2 pieces, 2 has 3, 3 has 4.
    events = [(1.0, 0, "open"), (2.0, 1, "open"), (3.0, 2, "open")]
    pieces = statements.motion_pieces(events, 4)
    assert pieces.tolist() == [2, 3, 4, 4]
    assert statements.peeling_mismatches(pieces) == 0
    # The middle contact opening first breaks the rule for particle 1 (3 pieces, where 2 belong).
    swapped = statements.motion_pieces([(1.0, 1, "open"), (2.0, 0, "open"), (3.0, 2, "open")], 4)
    assert statements.peeling_mismatches(swapped) > 0


def test_the_exact_ten_chain_peels_one_particle_at_a_time():
    opens = [t for t, _, kind in sorted(exact_chain(10).events) if kind == "open"]
    assert len(opens) >= 9
    assert statements.peeling_order(10) == 0


def test_fig4_measures_read_a_made_up_series_right():
    ns = np.arange(10, 17)
    v = np.array([0.9, 0.5, 0.1, -0.01, -0.02, -0.021, -0.021])
    assert statements.tenth_maximum_margin(ns, v) == pytest.approx(0.4)
    assert statements.tenth_decrease_to_negative(ns, v) == pytest.approx(-0.021)
    rising = np.array([0.9, 0.5, 0.1, 0.2, -0.02, -0.021, -0.021])
    assert statements.tenth_decrease_to_negative(ns, rising) > 0  # it rises once while positive
    assert statements.tenth_rebound_settling(ns, v) == pytest.approx(0.0, abs=1e-15)
    # The sign changes between N = 12 and 13 (at 12.909): its distance 2.909 less half a wavelength.
    n0 = 12 + 0.1 / 0.11
    assert statements.tenth_sign_change_gap(ns, v) == pytest.approx(n0 - 10 - statements.half_wavelength(n0))


def test_five_particles_and_the_share_of_energy():
    # Particles 2-6 hold the share: the struck particle and those ahead of g's front do not.
    assert statements.kinetic_share_of_five([0, 1, 1, 1, 1, 1, 0]) == 1.0
    assert statements.kinetic_share_of_five([1, 1, 1, 1, 1, 0, 0]) == pytest.approx(0.8)
    assert statements.kinetic_share_of_five(np.ones(10)) == pytest.approx(0.5)


def test_the_similarity_pulse_solves_eq19_and_the_papers_pulse_does_not():
    """The residual's check: Ai^2 (theory.similarity, an exact similarity solution of Eq. 19's
    right-going form) leaves only V_tt, which falls as t^(-2/3); the paper's g leaves a residual of
    the size of the equation's terms at every time."""
    from scipy.special import airy

    c = 2.0 ** (1.0 / 3.0)

    def ai2(y, k):
        z = c * np.asarray(y, float)
        ai, aip, _, _ = airy(z)
        d = {
            0: ai**2,
            1: 2 * ai * aip,
            2: 2 * aip**2 + 2 * z * ai**2,
            4: 12 * ai * aip + 8 * z * aip**2 + 8 * z**2 * ai**2,
        }[k]
        return c**k * d

    y = np.linspace(-2.3, 6.0, 2001)  # from the rear (Ai's first zero, z = -2.34) to the front
    r3 = statements.moving_frame_residual(ai2, 1.0, 1e3, 0.0, y)
    r4 = statements.moving_frame_residual(ai2, 1.0, 1e4, 0.0, y)
    assert r3 < 0.02
    assert r4 / r3 == pytest.approx(10 ** (-2 / 3), rel=0.05)
    assert statements.eq27_residual(7, 1e3) > 0.5 and statements.eq27_residual(7, 1e4) > 0.5


def test_the_crest_of_a_long_chains_g_is_its_global_maximum():
    from theory.profile import initial_pulse

    for n in (7, 10, 20):
        p = initial_pulse(n)
        x = np.linspace(1.0, n, 20 * n)
        assert p.crest[1] >= np.max(p.g(x)) - 1e-12
        assert 2.0 < p.crest[0] < 3.0


def test_every_claim_no_scene_measures_has_a_theory_record():
    records = theory_records()
    ids = [e["id"] for e in registry.claims() if registry.judged_by_theory_alone(e)]
    assert [r["claim"] for r in records] == ids
    for r in records:
        entry = registry.claim(r["claim"])
        assert r["judged_by"] == "theory" and r["scene"] is None and r["simulation"] is None
        assert r["verdict"] == ("pass" if registry.holds(entry, r["theory"]) else "fail")
        assert r["note"].count(". ") == 0 or "relation" in entry  # one sentence
        # a list shows at most NOTE_ENTRIES of its entries there (the record's fields hold all)
        for shown in re.findall(r"\[([^\]]*)\]", r["note"]):
            assert len([x for x in shown.split(", ") if x != "..."]) <= NOTE_ENTRIES, (r["claim"], shown)
    b = next(r for r in records if r["claim"] == "n7.b_coefficients")
    assert len(b["theory"]) == 42 and "(42 entries)" in b["note"] and len(b["note"]) < 300, b["note"]


def test_a_relation_record_says_what_it_read_into_the_words():
    r = theory_record(registry.claim("wave.higher_terms"))
    assert r["verdict"] == "fail"
    assert "very little is at most 1 %" in r["note"] and r["relation"]["bound"] == 0.01


def test_eq10s_nine_frequencies_are_judged_and_the_record_says_why_they_differ():
    entry = registry.claim("n10.eq10_frequencies")
    assert len(entry["printed"]) == 9
    r = theory_record(entry)
    assert len(r["theory"]) == 9 and r["theory"][-1] == 0.0
    assert "10-particle chain" in r["remark"]
    # The printed nine are the whole chain's (n10.eigenvalues), which theory reproduces.
    assert registry.agrees(entry, registry.compute(registry.claim("n10.eigenvalues")))


def test_findings_md_quotes_theorys_numbers_for_the_statements():
    """docs/findings.md's table of the qualitative statements: each x is theory's, to its printed
    digits, and its "holds" column is theory's verdict."""
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parent.parent / "docs/findings.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| `([\w.]+)` \| [^|]*(?:\\\|[^|]*)*\| (-?[\d.]+) \| (yes|no)\b", text, re.M)
    assert len(rows) >= 10, rows
    for claim, shown, verdict in rows:
        entry = registry.claim(claim)
        value = float(registry.compute(entry))
        digits = len(shown.split(".")[1]) if "." in shown else 0
        assert abs(value - float(shown)) <= max(0.5 * 10**-digits, 5e-5 * abs(value)), (claim, value, shown)
        assert (verdict == "yes") == registry.holds(entry, value), claim


@pytest.mark.parametrize(
    "side",
    [
        lambda printed: statements.eq30_left_side(7, 100.0, printed),
        lambda printed: statements.particle_profile_rate(7, 100.0, printed),
    ],
    ids=["eq30", "dg_n/dt"],
)
def test_the_algebra_checks_find_the_corrected_form_and_refuse_the_printed(side, monkeypatch):
    """The numerical differences that judge Eq. 30 and dg_n/dt: the form the substitution gives
    agrees with them to far below the claims' bound at the steps used and at half of them (so the
    differences are converged), and the printed form does not."""
    for scale in (1.0, 0.5):
        monkeypatch.setattr(statements, "TIME_STEP", 0.05 * scale)
        monkeypatch.setattr(statements, "SPACE_STEP", 0.05 * scale)
        corrected, computed = side(False)
        assert statements._relative(corrected - computed, computed) < 1e-7
        printed, computed = side(True)
        assert statements._relative(printed - computed, computed) > 0.1


def test_eq28_is_eq19_in_the_moving_frame_and_a_wrong_frame_is_not():
    """Eq. 28's check is zero for the frame moving at omega and not for one at another speed."""
    assert statements.eq28_frame_change(7, 100.0) < 1e-7
    assert statements.eq28_frame_change(7, 100.0, frame_speed=1.01) > 1e-3


def test_the_particles_ahead_of_the_front_and_the_last_before_t_star():
    """Only the particles past the front count, and the last particle's speed up to t* is its
    precursor's (far below the 4 printed decimals)."""
    assert statements.largest_speed_ahead([0.5, 0.3, 1e-4, -2e-4], 2.5) == pytest.approx(2e-4)
    with pytest.raises(ValueError, match="ahead of the front"):
        statements.largest_speed_ahead([0.5, 0.3], 2.5)
    assert 0 < statements.last_particle_before_t_star(10) < 1e-6


def test_the_settling_time_is_the_last_window_that_still_swings():
    """A made-up forward energy that rings until t = 30 and is flat after: the last window of 10 that
    still swings by 1e-3 starts before 30, and a flat series settles at 0."""
    t = np.arange(0.0, 101.0)
    e = 0.48 + np.where(t < 30, 0.01 * np.cos(t), 0.0)
    x = statements.settling_time(t, e, 10.0, 1e-3)
    assert 19 <= x < 30
    assert statements.settling_time(t, np.full_like(t, 0.48), 10.0, 1e-3) == 0.0
    assert statements.energy_shed(t, 0.5 - 1e-4 * t, [10, 20], [80, 100]) == pytest.approx(-1e-4 * 75)


def test_the_exact_forward_energy_is_the_impact_energy_at_first():
    """At t = 0 only the striker moves, at v0: the forward energy is E0."""
    times, e = statements.exact_forward_energy(220, 200.0)
    assert times[0] == 0.0 and e[0] == pytest.approx(1.0)
    assert times.size == 201


def test_the_ratio_trend_reads_doublings_not_neighbours():
    """An error that falls by decades with a ripple from one particle to the next falls all along
    at the doublings; one that grows somewhere between two doublings does not."""
    n = np.arange(1, 301)
    ripple = 0.2 * n ** (-2 / 3) * (1 + 1e-2 * (-1) ** n)
    assert statements.largest_rise(ripple) < 0
    assert np.max(np.diff(ripple)) > 0
    assert statements.largest_rise(np.r_[ripple[:100], ripple[100:] + 0.05]) > 0


def test_eq8s_form_is_the_exact_chain_until_t_star_and_not_after():
    """Eq. 8a, t/10 plus sines, is the exact 10-chain's motion up to t* (to round-off), starts at
    rest with particle 1 at v0, and misses the chain once particle 1 has left (a deviation the
    claim's bound would see)."""
    from theory.exact import exact_chain, solve_chain

    n = 10
    assert np.all(statements.eq8_displacements(n, [0.0]) == 0.0)
    h = 1e-6  # the velocity at t = 0 by a central difference of Eq. 8a: particle 1 alone moves
    v0 = (statements.eq8_displacements(n, [h]) - statements.eq8_displacements(n, [-h]))[0] / (2 * h)
    assert abs(v0[0] - 1.0) < 1e-8 and np.max(np.abs(v0[1:])) < 1e-8
    assert statements.eq8_form(n) < 1e-12
    t_star = exact_chain(n).t_star
    late = np.linspace(t_star + 1.0, t_star + 2.0, 5)
    assert statements.eq8_deviation(solve_chain(n, times=late).displacements, late, n) > 1e-3


def test_the_drift_law_fit_recovers_every_term_and_the_papers_edges_give_x_max_and_unit_speed():
    t = np.array([50.0, 100.0, 200.0, 400.0, 800.0])
    coef, sigma = statements.drift_law_fit(t, 1.5 + 0.998 * t - 0.7 * t ** (1 / 3))
    assert coef == pytest.approx([1.5, 0.998, -0.7], abs=1e-9) and np.all(sigma < 1e-9)
    # A position off the law by noise gives each term a one-sigma error that covers it.
    rng = np.random.default_rng(3)
    noisy = 1.5 + t + 0.6 * t ** (1 / 3) + rng.normal(0.0, 0.01, t.size)
    coef, sigma = statements.drift_law_fit(t, noisy)
    assert np.all(sigma > 0) and abs(coef[0] - 1.5) < 5 * sigma[0]
    x_max = statements.initial_pulse(7).crest[0]
    for edge in ("front", "rear"):
        assert statements.edge_law_term(t.tolist(), edge, "offset") == pytest.approx(x_max, abs=1e-9)
        assert statements.edge_law_term(t.tolist(), edge, "speed") == pytest.approx(1.0, abs=1e-12)
