"""The verdict layer: law records from limits, one record per claim, one sentence per case."""

import itertools
import json

import numpy as np
import pytest

from analysis.judging import decisions, verdicts
from tests.conftest import exact_chains
from theory import registry


def _scene_record(claim, x, y, y2, sim_at_range=1.0, sigma=1e-3, verdict="fail", sy=None):
    """A law's record as its scene's verdicts.json holds it: the judgement named the paper range's."""
    entry = registry.claim(claim)
    return verdicts.paper_range_judgement(
        {
            "claim": claim,
            "scene": entry["scene"],
            "paper": entry["printed"],
            "theory": registry.compute(entry),
            "simulation": sim_at_range,
            "uncertainty": sigma,
            "tolerance": 0.01,
            "verdict": verdict,
            "difference": 0.0,
            "tolerance_reason": "",
            "cost": {"loop_s": 1.0, "atom_steps": 1},
            "units": entry.get("units", ""),
            "fit_range": "N = 200..1000",
            "series": {"dt": [x, y, sy], "2dt": [x, y2, sy]},
        }
    )


N = np.geomspace(100, 1e4, 12)


def test_a_drifting_coefficient_fails():
    """v(N) N^(1/6) still rising as N^0.02 at the end: no limit, fail, though it passes 1.386 near N = 200."""
    y = 1.386 * (N / 200) ** 0.02 * N ** (-1 / 6)
    r, fig = verdicts.law_record(_scene_record("flyoff.end_velocity_coefficient", N, y, y, verdict="pass"), None)
    assert r["verdict"] == "fail" and "not_extrapolable" in r["asymptotic"]
    assert r["at_paper_range"]["paper_range_verdict"] == "pass"
    assert r["printed_value_matches_at"] == pytest.approx(200, rel=0.05)


def test_a_converging_coefficient_passes():
    y = (1.386 + 0.05 * N**-0.5) * N ** (-1 / 6)
    r, _ = verdicts.law_record(_scene_record("flyoff.end_velocity_coefficient", N, y, y), None)
    assert r["verdict"] == "pass", r["asymptotic"]
    assert abs(r["asymptotic"]["value"] - 1.386) < r["asymptotic"]["three_sigma"]


def test_a_coefficient_converging_elsewhere_fails_with_its_crossing():
    """Converging to 1.406 from below: it passes through 1.386 on the way (the crossing), then fails."""
    y = (1.406 - 0.3 * N**-0.5) * N ** (-1 / 6)
    r, _ = verdicts.law_record(_scene_record("flyoff.end_velocity_coefficient", N, y, y), None)
    assert r["verdict"] == "fail" and abs(r["asymptotic"]["value"] - 1.406) < 1e-3
    assert r["printed_value_matches_at"] == pytest.approx((0.3 / 0.02) ** 2, rel=0.05)


def test_a_truncation_in_the_last_digit():
    """0.730262 against the printed 0.7302 is a last-digit difference, not a contradiction."""
    entry = registry.claim("pulse.width_coefficient")
    rec = {"simulation": 0.730262, "theory": 0.730262, "uncertainty": 1e-7, "verdict": "fail"}
    c = decisions.classify(entry, rec)
    assert c["theory"] == "last_digit" and c["simulation"] == "last_digit"
    text = decisions.sentence(c, entry["printed"], 0.730262, 0.730262)
    assert "last digit" in text and "0.008 %" in text and "ontradict" not in text


CLASSES = {
    "simulation": ["agree", "last_digit", "contradict", "no_limit"],
    "theory": ["agree", "last_digit", "contradict"],
    "simulation_theory": ["agree", "differ"],
}


@pytest.mark.parametrize("sim,th,st", list(itertools.product(*CLASSES.values())))
def test_every_case_has_one_sentence_that_agrees_with_its_verdict(sim, th, st):
    c = {
        "simulation": sim,
        "theory": th,
        "simulation_theory": st,
        "rel_simulation": 0.01,
        "rel_theory": 0.02,
        "rel_simulation_theory": 0.03,
    }
    text = decisions.sentence(c, 1.0, 1.01, 1.02, why="a reason")
    assert text.count(".") >= 1 and text
    first = text.split(":")[0] + text.split(";")[0]
    if sim == "agree":  # pass: the sentence says the printed value is supported
        assert "support" in text and "Contradiction by" not in text and "Not supported" not in text
    else:  # fail: never says the simulation supports the printed value
        assert "supported by the simulation" not in text and "both support" not in text
        assert "Agreement" not in first


def test_the_table_covers_exactly_the_cases():
    keys = {(s, t, None if s == "no_limit" else st) for s, t, st in itertools.product(*CLASSES.values())}
    assert set(decisions.SENTENCES) == keys


@exact_chains
def test_one_record_per_claim_and_every_measured_claim_has_one():
    scene_records = []
    for entry in registry.claims():
        if "observable" not in entry:
            continue
        v = registry.compute(entry)
        if "limit" in entry:
            y = np.full(N.size, float(v)) * (
                N ** registry.EXPONENTS[entry["limit"]["power"]] if entry["limit"]["quantity"] == "coefficient" else 1.0
            )
            if entry["limit"]["quantity"] == "exponent":
                y = N ** float(v)
            scene_records.append(_scene_record(entry["id"], N, y, y, sim_at_range=float(v)))
        else:
            scene_records.append(
                {
                    "claim": entry["id"],
                    "scene": entry["scene"],
                    "judged_by": "lammps",
                    "paper": entry["printed"],
                    "theory": v,
                    "simulation": v,
                    "simulation_2dt": v,
                    "uncertainty": 1e-6,
                    "verdict": "pass",
                    "tolerance": 1e-3,
                    "difference": 0.0,
                    "tolerance_reason": "",
                    "cost": {},
                }
            )
    by_id = {r["claim"]: r for r in scene_records}
    stiff = {"kind": "ten_particle", "primary": "ten_particle", "differs": ["k"]}
    variant = {c["across"]["of"]: dict(by_id[c["across"]["of"]], scene="ten_stiff") for c in ACROSS}
    records, figures = verdicts.final_records(
        scene_records, theory=verdicts.theory_records(), variants={"ten_stiff": (stiff, variant)}
    )
    ids = [r["claim"] for r in records]
    # Every claim once: measured, combined from two measured laws (derived), across a variant, or theory alone.
    assert len(ids) == len(set(ids)) == len(registry.claims())
    assert {r["claim"] for r in records if r["judged_by"] == "theory"} == {
        c["id"] for c in registry.claims() if registry.judged_by_theory_alone(c)
    }
    for r in records:
        assert r["note"] and r["verdict"] in ("pass", "fail")
        assert_one_sentence(r["note"])
        if "limit" in registry.claim(r["claim"]):
            assert {"at_paper_range", "asymptotic", "printed_value_matches_at"} <= set(r)
            assert "Over the paper's range" in r["detail"], r  # the detail, after the note's sentence
        else:
            assert "Over the paper's range" not in r["detail"]
    with pytest.raises(ValueError, match="two scenes"):
        verdicts.final_records(scene_records + scene_records[:1])
    with pytest.raises(ValueError, match="judged by theory alone"):
        verdicts.final_records(scene_records, theory=verdicts.theory_records()[:1] * 2)


#: The claims that a key changes nothing, judged from a variant scene (analysis.judging.verdicts.across_record).
ACROSS = [c for c in registry.claims() if "across" in c]


def _ten(claim: str, scene: str, fine, coarse) -> dict:
    return {"claim": claim, "scene": scene, "simulation": fine, "simulation_2dt": coarse, "cost": {}}


def test_a_claim_across_a_key_is_the_largest_change_to_the_variant_with_the_changes_own_richardson_error():
    entry = registry.claim("n10.omega_free_velocities")
    own = _ten(entry["across"]["of"], "ten_particle", [0.1, 0.2, 0.3], [0.1, 0.2, 0.3])
    close = _ten(own["claim"], "ten_stiff", [0.1, 0.2 + 1e-6, 0.3], [0.1, 0.2 + 4e-6, 0.3])
    r = verdicts.across_record(entry, own, close, "ten_stiff")
    assert r["simulation"] == pytest.approx(1e-6) and r["uncertainty"] == pytest.approx(1e-6)
    assert r["verdict"] == "pass" and r["across"]["variant"] == "ten_stiff" and r["judged_by"] == "lammps"
    # A change of the third decimal, however well resolved, is a change the words exclude.
    far = _ten(own["claim"], "ten_stiff", [0.1, 0.2, 0.301], [0.1, 0.2, 0.301])
    r = verdicts.across_record(entry, own, far, "ten_stiff")
    assert r["simulation"] == pytest.approx(1e-3) and r["uncertainty"] == 0 and r["verdict"] == "fail"


def test_only_a_variant_that_differs_in_the_key_alone_judges_a_claim_across_it():
    entry = registry.claim("n10.omega_scaled_time")
    own = {entry["across"]["of"]: _ten(entry["across"]["of"], "ten_particle", 2.5681, 2.5681)}
    recs = {entry["across"]["of"]: _ten(entry["across"]["of"], "ten_more", 2.6, 2.6)}
    two = {"kind": "ten_particle", "primary": "ten_particle", "differs": ["k", "omega_dt"]}
    assert verdicts.across_records(own, {"ten_more": (two, recs)}) == []
    other = {"kind": "pulse", "primary": "pulse", "differs": ["k"]}
    assert verdicts.across_records(own, {"ten_more": (other, recs)}) == []
    (r,) = verdicts.across_records(own, {"ten_more": (dict(two, differs=["k"]), recs)})
    assert r["claim"] == entry["id"] and r["simulation"] == pytest.approx(0.0319)
    # The theory job's values (record_theory, at the paper's arguments) are the same theory.
    values = json.loads(json.dumps(verdicts.record_theory()))
    (same,) = verdicts.across_records(own, {"ten_more": (dict(two, differs=["k"]), recs)}, values)
    assert same == r and values[entry["id"]] == pytest.approx(registry.compute(entry), abs=0)
    assert verdicts.record_theory_problem({"records": values}) == ""
    assert "not theory/claims.toml's" in verdicts.record_theory_problem({"records": {}})


def test_a_variants_difference_is_its_run_keys_not_its_words():
    from pipeline.scenes import variant_differences

    ten = {"kind": "ten_particle", "k": 1.0, "omega_dt": 0.01, "why": "the chain"}
    out = variant_differences(
        {"ten_particle": ten, "ten_stiff": dict(ten, k=4.0, why="stiffer"), "ten_fine": dict(ten, omega_dt=0.005)}
    )
    assert out["ten_stiff"] == {"kind": "ten_particle", "primary": "ten_particle", "differs": ["k"]}
    assert out["ten_fine"]["differs"] == ["omega_dt"] and "ten_particle" not in out


def test_a_claim_about_two_laws_combines_their_limits_and_sigmas():
    """pulse.a2_lambda: a^2 lambda of the two limits, its sigma propagated from theirs."""
    entry = registry.claim("pulse.a2_lambda")
    parts = [
        {"claim": c, "scene": "pulse", "simulation": x, "simulation_2dt": x, "uncertainty": s, "cost": {}}
        for c, x, s in (("pulse.amplitude_coefficient", 1.2, 0.01), ("pulse.width_coefficient", 0.68, 0.02))
    ]
    r = verdicts.derived_record(entry, parts)
    assert r["simulation"] == pytest.approx(1.2**2 * 0.68)
    assert r["uncertainty"] == pytest.approx(np.hypot(2 * 1.2 * 0.68 * 0.01, 1.2**2 * 0.02), rel=1e-6)
    assert r["verdict"] == ("pass" if abs(1.2**2 * 0.68 - 1) <= 5e-5 + 3 * r["uncertainty"] else "fail")
    assert r["derived_from"] == entry["derived"]["of"] and r["judged_by"] == "lammps"


def test_a_contradiction_names_the_theory_it_rests_on():
    """The exact solver answers t*, the paper's model recomputed answers the pulse laws."""
    from analysis.judging.decisions import evidence
    from theory import registry

    theory_only = {"simulation": "agree", "theory": "contradict"}
    assert evidence(registry.claim("n10.t_star"), theory_only) == "exact solver"
    assert evidence(registry.claim("n10.eigenvalues"), theory_only) == "exact solver"
    assert evidence(registry.claim("pulse.amplitude_coefficient"), theory_only) == "recomputed model"
    assert (
        evidence(registry.claim("pulse.amplitude_coefficient"), {"simulation": "contradict", "theory": "agree"})
        == "LAMMPS"
    )


def assert_one_sentence(text: str) -> None:
    """One sentence: a capital letter first, a full stop last, and no full stop, question or
    exclamation mark followed by a space and a capital in between (a decimal point has no space)."""
    import re

    assert text[0].isupper() and text.endswith("."), text
    assert not re.search(r"[.!?]\s+[A-Z]", text[:-1]), text


def test_a_law_without_a_limit_names_why_in_one_sentence_and_keeps_the_whole_reason_for_the_detail():
    """The note quotes the reason's first clause; the detail gives it whole."""
    from analysis.judging import decisions

    entry = registry.claim("flyoff.count_coefficient")
    reason = "the chord law grows without a limit, logarithmically: at 1e+04 it gives 2.061; no power law fits"
    r = {
        "claim": entry["id"],
        "simulation": 2.04,
        "theory": 1.7412,
        "uncertainty": 0.01,
        "verdict": "fail",
        "asymptotic": {"not_extrapolable": reason, "last": [1e4, 2.04]},
        "at_paper_range": {"value": 1.79, "three_sigma": 0.1, "range": "N = 200..1000", "paper_range_verdict": "pass"},
        "printed_value_matches_at": 233.0,
    }
    r["classes"] = decisions.classify(entry, r)
    note = decisions.note(entry, r)
    assert_one_sentence(note)
    assert "(the chord law grows without a limit, logarithmically)" in note and "2.061" not in note
    detail = decisions.detail(entry, r)
    assert detail.startswith(f"No limit: {reason}.") and "N ≈ 233" in detail
    assert decisions.first_clause("from 300: the fit did not converge; more") == "the fit did not converge"
    assert (
        decisions.first_clause("2 points over 173..548: a tail fit needs 4")
        == "2 points over 173..548: a tail fit needs 4"
    )


def test_the_preflight_rebuilds_a_scene_file_that_names_a_laws_paper_range_verdict_as_the_claims():
    """pipeline.verify refuses a scene's verdicts.json in which a law's record (one with its series)
    holds a ``verdict``: written before the judgement carried its name; the current form passes."""
    from analysis.records.identity import KEY
    from pipeline.verify import _scene_verdicts_check

    law = {"claim": "pulse.amplitude_exponent", "series": {}, KEY: "abc", "verdict": "fail"}
    plain = {"claim": "pulse.fig7_energy", KEY: "abc", "verdict": "fail"}
    check = _scene_verdicts_check("abc")
    assert "pulse.amplitude_exponent" in check([plain, law]) and "older version" in check([plain, law])
    assert check([plain, verdicts.paper_range_judgement(law)]) == ""
    assert "other runs" in _scene_verdicts_check("xyz")([plain])


def test_the_preflight_rebuilds_a_scene_file_whose_claims_the_registry_no_longer_gives():
    """A scene's verdicts.json written before a claim of its kind was added (or after one went) is
    refused by pipeline.verify, naming the claims that differ: no stale file is reused."""
    from analysis.records.identity import KEY
    from pipeline.verify import _scene_verdicts_check

    ids = [e["id"] for e in registry.claims() if e.get("scene") == "ten_particle" and "observable" in e]
    full = [{"claim": c, KEY: "abc", "verdict": "pass"} for c in ids]
    check = _scene_verdicts_check("abc", "ten_particle")
    assert check(full) == ""
    assert ids[-1] in check(full[:-1]) and "theory/claims.toml" in check(full[:-1])


def test_fig8s_record_sets_the_similarity_pulses_collapse_beside_gs():
    """pulse.fig8_collapse's ``similarity``: the largest window deviation inside the claim's window
    only (a worse profile outside it does not count), judged by the claim's own relation."""
    from analysis.judging.verdicts import collapse_similarity
    from theory import registry

    entry = registry.claim("pulse.fig8_collapse")
    lo, hi = entry["obs_args"]["window"]
    times = [lo / 2, lo, (lo + hi) / 2, hi, 2 * hi]
    window = {
        "profile_convergence": {
            "dt": [times, [0.5, 0.02, 0.01, 0.005, 0.4], [0] * 5],
            "2dt": [times, [0.5, 0.021, 0.01, 0.005, 0.4], [0] * 5],
            "energy": 0.48,
        }
    }
    sim = collapse_similarity(entry, window)
    assert sim["value"] == 0.02 and sim["frames"] == 3 and sim["agrees"]
    for spacing in ("dt", "2dt"):
        window["profile_convergence"][spacing][1][2] = 0.09
    assert not collapse_similarity(entry, window)["agrees"]


def test_an_outside_relation_that_fails_says_whether_its_3_sigma_decides_it():
    """shape.six_incomplete (|x| > 5e-4): a value beyond the bound whose 3 sigma reaches inside is
    undecided, not the other side; a value inside the bound by its 3 sigma is the other side."""
    from analysis.judging.decisions import _beyond

    entry = registry.claim("shape.six_incomplete")
    assert registry.holds(entry, 1.06e-3) and not registry.holds(entry, 1.06e-3, 1e-3)
    assert not _beyond(entry, 1.06e-3, 1e-3)
    assert _beyond(entry, 1e-4, 1e-4) and not _beyond(entry, 4.5e-4, 1e-4)


def test_a_pass_within_a_margin_as_large_as_the_value_says_so():
    """A measured value that passes only because its 3 sigma is as large as the printed value
    (the rear's offset of a short run: 1.35 +- 2.16 against 2.6835) says so in its note; a pass
    with a margin smaller than the value does not."""
    from analysis.judging.verdicts import verdict_record, worded
    from theory import registry

    entry = registry.claim("pulse.rear_offset")

    def record(sim, sigma):
        return worded(
            entry, verdict_record(entry, sim, sigma, theory=2.6832, scene="pulse", judged_by="lammps", reason="r")
        )

    weak = record(1.35, 2.16)
    assert weak["verdict"] == "pass" and weak["note"].endswith("the run cannot tell it from 0."), weak["note"]
    strong = record(2.683, 0.001)
    assert strong["verdict"] == "pass" and "as large as the printed value" not in strong["note"]
