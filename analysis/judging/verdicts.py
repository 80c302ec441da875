"""One verdict record per claim: the scenes' records, and for a law its limit.

A law's claim (Eqs. 33, 34, 38-41, Fig. 7's share: registry entries with ``limit``) is a
claim about x -> infinity.  Its record keeps the scene's fit over the paper's own range
as ``at_paper_range`` and takes its verdict from the limit (analysis.fitting.limits), measured
along the longest series the workflow has: the moving window when the config runs it,
the scene's full chains otherwise.  The tolerance is the printed rounding plus 3 sigma
of the limit; a coefficient whose limit cannot be estimated is not supported (fail).

Every record's ``note`` is one sentence of one decision table (analysis.judging.decisions.note); what
follows it is the record's ``detail``.

A law's record also carries ``similarity``: the limit the similarity pulse predicts
(theory.similarity, the project's own theory) from the pulse's energy out of the exact
solver, and whether the LAMMPS limit agrees with it within the combined 3 sigma.  The
paper's verdict stays about the printed value.
"""

from __future__ import annotations

from typing import Any, TypedDict

import numpy as np

from analysis.fitting import COVERAGE, limits
from analysis.judging import chord
from analysis.judging.decisions import (
    beside_sentence,
    classify,
    continuum_sentence,
    detail,
    law_variable,
    note,
    similarity_sentence,
    threshold_sentence,
)
from analysis.observables.pulse_reading import FRONT_FRACTION
from analysis.records.identity import KEY
from analysis.records.steps import COARSE, FINE, richardson_error
from theory import registry, similarity, statements


class VerdictRecord(TypedDict, total=False):
    """One record of results/verdicts.json, one per claim: the one description of its fields.

    Numbers are in the claim's units (v0, 1/omega, particle numbers; a list for a claim about
    several particles).  A law's ``simulation`` ... ``verdict`` are about its limit; its value over
    the paper's own range is ``at_paper_range``."""

    claim: str  #: the registry id (theory/claims.toml)
    scene: str  #: the scene that measured it (a row of pipeline.scenes.SCENE_KINDS)
    paper: Any  #: the printed value
    theory: Any  #: the paper's model recomputed (theory/)
    simulation: Any  #: LAMMPS at omega*dt; for a law its limit (or its last local value)
    simulation_2dt: Any  #: the same quantity from the runs at 2 omega*dt
    uncertainty: Any  #: one sigma: dt (Richardson), fit, frame sampling, and a law's tail start and tail model
    difference: Any  #: simulation - paper
    tolerance: Any  #: printed rounding + 3 x uncertainty
    tolerance_reason: str  #: what the tolerance is made of, in words
    verdict: str  #: "pass" when |difference| <= tolerance (a law without a limit: "fail")
    #: "lammps" (a scene measured it) or "theory" (no scene measures it: scene and simulation are
    #: null, and the verdict is theory's value against the printed one)
    judged_by: str
    #: the preset the run was judged at (the verdicts job's --preset): a make tradeoff preset's
    #: verdicts.json, whose verdicts may differ, names its own
    preset: str
    derived_from: list  #: a claim about two laws: the claims whose limits it combines
    across: dict  #: a claim that a key changes nothing: the claim it compares, the key and the variant scene
    relation: dict  #: a qualitative statement's relation: kind, bound, reading (theory/claims.toml)
    remark: str  #: what the claim's entry says beside the verdict (a slip of the paper's text, a scene's choice)
    units: str  #: the claim's units
    cost: dict  #: the scene's LAMMPS loop seconds (loop_s) and atom-steps
    simulation_extrapolated: Any  #: an unfitted value's Richardson extrapolation in dt
    fit_range: str  #: the range of a fitted value (not a law's: see at_paper_range)
    hsj: float  #: Hinch and Saint-Jean's (1999) value, where they give one
    hsj_inside: bool  #: whether it lies within the tolerance of the simulation
    #: further measured quantities of the claim (the solitary wave's speed coefficient and profile,
    #: the striker's impact), each: quantity, simulation, simulation_2dt, uncertainty (one sigma),
    #: range, theory, theory_inside, and where there is one continuum, continuum_inside
    beside: list
    #: the continuum's value (Nesterenko's wave, where hsj stands for the linear chain): the claim's own
    #: (its ``continuum``: the compacton's K/U), else that of the first of ``beside``
    continuum: Any
    #: whether it lies within the tolerance of the simulation (as hsj_inside; the first of ``beside``'s:
    #: within its 3 sigma)
    continuum_inside: bool
    #: the arguments the scene ran at where the claim is about others ({argument: [the scene's, the
    #: claim's]}: a hertz scene at another contact_exponent); the note opens with them
    at: dict
    thresholds: list  #: a pulse edge read at each crest fraction: simulation, theory, differs
    #: a law over the paper's range: value, value_2dt, three_sigma, range, paper_range_verdict,
    #: paper_range_tolerance
    at_paper_range: dict
    #: a law's limit: value, three_sigma, sigma (one sigma), method, range, source; or, when the data
    #: determine none, not_extrapolable (why), last, trend_per_decade
    asymptotic: dict
    printed_value_matches_at: Any  #: where the local coefficient equals the printed one (x), or None
    hsj_matches_at: Any  #: the same for Hinch and Saint-Jean's value
    #: a law's similarity-pulse prediction (theory.similarity): value, three_sigma, sigma (one sigma),
    #: energy, energy_three_sigma, energy_source, law, agrees, combined_three_sigma, note
    similarity: dict
    classes: dict  #: the decision table's classes of the record (analysis.judging.decisions.classify)
    #: the identity of the scene's runs it was measured on (analysis.records.identity; pipeline.verify checks it)
    inputs_sha256: str
    note: str  #: one sentence of the decision table (analysis.judging.decisions.note)
    #: what follows it: where a law's numbers stand, the edge's thresholds, the similarity pulse
    #: (analysis.judging.decisions.detail and the sentences after it); empty when there is nothing more
    detail: str


#: A law's record in its scene's verdicts.json judges the fit over the paper's range, not the claim
#: (whose verdict is on its limit, in results/verdicts.json): the fields of that judgement carry
#: its name (paper_range_verdict, ...), so that no scene file reads as the claim's verdict.
PAPER_RANGE_FIELDS = ("verdict", "tolerance", "tolerance_reason")
PAPER_RANGE_JUDGES = (
    "the fit over the paper's range (full chains); the claim's verdict, on its limit, is in results/verdicts.json"
)


def paper_range_judgement(scene_record: dict) -> dict:
    """A law's scene record with its judgement named after what it judges, the paper's range
    (PAPER_RANGE_FIELDS, each as paper_range_<field>), and ``judges`` saying so."""
    return _judgement_named(scene_record, "paper_range", PAPER_RANGE_JUDGES)


def variant_judgement(scene_record: dict, primary: str) -> dict:
    """A variant scene's record of a claim that is no law (its kind's scene, ``primary``, holds the
    claim's verdict): its judgement named variant_<field> (PAPER_RANGE_FIELDS' fields), and
    ``judges`` saying whose verdict it is, so that no variant's file reads as the claim's verdict."""
    judges = f"this variant scene's own runs; the claim's verdict is in results/verdicts.json, from scene {primary}"
    return _judgement_named(scene_record, "variant", judges)


def _judgement_named(scene_record: dict, prefix: str, judges: str) -> dict:
    out = {k: v for k, v in scene_record.items() if k not in PAPER_RANGE_FIELDS}
    out.update({f"{prefix}_{k}": scene_record[k] for k in PAPER_RANGE_FIELDS if k in scene_record})
    return {**out, "judges": judges}


def _out(x):
    """A number or a list of numbers as JSON holds it (floats)."""
    a = np.asarray(x, dtype=float)
    return a.tolist() if a.ndim else float(a)


def verdict_record(
    entry: dict,
    simulation,
    uncertainty,
    *,
    theory,
    scene: str | None,
    judged_by: str,
    reason: str,
    supported: bool = True,
    continuum=None,
    **fields,
) -> dict:
    """The one builder of a verdict record's judgement (VerdictRecord; README, "What a verdict means").

    The claim's printed value against ``simulation`` (or, for a claim judged by theory alone,
    ``simulation=None``, against ``theory``) with its one-sigma ``uncertainty``: the tolerance is the
    printed rounding (or the bound a relation's words are read as) plus COVERAGE x the uncertainty,
    and the verdict "pass" when the value supports the statement with that margin
    (theory.registry.holds), never when ``supported`` is False (a law whose limit the data do not
    determine).  Where the claim gives Hinch and Saint-Jean's value, ``hsj_inside`` says whether it
    lies within the tolerance of the simulation, and so ``continuum_inside`` of a ``continuum`` value
    (Nesterenko's, for the Hertz chain).  ``reason`` says in words what the uncertainty is
    made of (``tolerance_reason``); ``fields`` are the rest of the record (its cost, a fit's range, a
    law's limit), set beside the judgement as they are.  The callers (analysis.judging.compare.scene_record,
    law_record, theory_record, derived_record, across_record) compute the numbers; the classes and the note
    follow from them (``worded``)."""
    value = theory if simulation is None else simulation
    # An inequality's tolerance is the 3 sigma its value must clear the threshold by; a "within"
    # relation's bound stands in for the printed rounding (theory.registry.holds).
    sigma = np.asarray(uncertainty, float)
    margin = COVERAGE * sigma
    tolerance = np.asarray(registry.rounding(entry), float) + margin
    record = {
        "claim": entry["id"],
        "scene": scene,
        "judged_by": judged_by,
        "paper": _out(entry["printed"]),
        "theory": _out(theory),
        "simulation": None if simulation is None else _out(simulation),
        "uncertainty": _out(sigma),
        "difference": _out(registry.difference(entry, value)),
        "tolerance": _out(tolerance),
        "tolerance_reason": reason,
        "verdict": "pass" if supported and registry.holds(entry, value, margin) else "fail",
        "units": entry.get("units", ""),
        **fields,
    }
    if "hsj" in entry and simulation is not None:
        record["hsj"] = entry["hsj"]
        record["hsj_inside"] = bool(supported and abs(float(value) - entry["hsj"]) <= float(tolerance))
    if continuum is not None and simulation is not None:
        record["continuum"] = _out(continuum)
        record["continuum_inside"] = bool(
            supported and np.all(np.abs(np.asarray(value, float) - np.asarray(continuum, float)) <= tolerance)
        )
    return record


def uninformative_pass(entry: dict, numbers: dict) -> str:
    """The clause a passing measured value's note ends with when its margin, COVERAGE sigma, is as
    large as the printed value itself: the pass then says only that the run cannot tell the value
    from 0 ("" otherwise, and for a relation, whose bound is its own)."""
    paper, sigma = numbers.get("paper"), numbers.get("uncertainty")
    if numbers.get("verdict") != "pass" or numbers.get("simulation") is None or "relation" in entry:
        return ""
    if not isinstance(paper, (int, float)) or not isinstance(sigma, (int, float)) or paper == 0:
        return ""
    margin = COVERAGE * sigma
    if margin < abs(paper):
        return ""
    return (
        f"but the simulation's {COVERAGE:g} sigma, {margin:.3g}, is as large as the printed value itself: "
        "the run cannot tell it from 0"
    )


def worded(entry: dict, numbers: dict, more: tuple[str, ...] = ()) -> VerdictRecord:
    """A record's numbers (verdict_record's) with the claim's relation and remark, the decision
    table's classes, its note and its detail (the law's numbers, then the sentences ``more``)."""
    numbers = {**numbers, **{k: entry[k] for k in ("relation", "remark") if k in entry}}
    classes = classify(entry, numbers)
    judged = {**numbers, "classes": classes}
    detail_words = " ".join(m for m in (detail(entry, judged), *more) if m)
    words = note(entry, judged)
    if weak := uninformative_pass(entry, numbers):
        words = f"{words.rstrip('.')}; {weak}."
    if numbers.get("at"):  # judged elsewhere than the paper makes the statement: said first
        where = ", ".join(f"{arg} = {ours} (the claim's: {its})" for arg, (ours, its) in numbers["at"].items())
        words = f"At the scene's {where}. {words}"
    return VerdictRecord(**numbers, classes=classes, note=words, detail=detail_words)


def _local(series, quantity: str, power: float):
    x, y, sy = (None if v is None else np.asarray(v, float) for v in series)
    if quantity == "exponent":
        return limits.local_exponents(x, y, sy)
    return limits.local_coefficients(x, y, power, sy)


def raw_series(entry: dict, scene_record: dict, window: dict | None) -> dict:
    """The measured series [x, y, one-sigma of y or None] of one law at dt and 2 dt from each source:
    {"full": {spacing: ...}, "window": {spacing: ...}} (the window only where it measures the law)."""
    lim = entry["limit"]
    sources = {"full": scene_record.get("series", {})}
    if window and lim["series"] in window.get("law_series", {}).get(FINE, {}):
        sources["window"] = {sp: window["law_series"][sp][lim["series"]] for sp in (FINE, COARSE)}
    return {name: per_spacing for name, per_spacing in sources.items() if per_spacing}


def local_series(entry: dict, scene_record: dict, window: dict | None) -> dict:
    """The local coefficients (or local exponents) of one law at dt and 2 dt from each source:
    {"full": ..., "window": ...} (raw_series read by analysis.fitting.limits)."""
    lim = entry["limit"]
    power = registry.EXPONENTS[lim["power"]]
    return {
        name: {
            sp: [np.asarray(a).tolist() if a is not None else None for a in _local(series, lim["quantity"], power)]
            for sp, series in per_spacing.items()
        }
        for name, per_spacing in raw_series(entry, scene_record, window).items()
    }


def similarity_record(entry: dict, asymptotic: dict, energy: dict, local: dict | None = None) -> dict:
    """The similarity pulse's limit of one law (theory.similarity, step 5) at the pulse's energy
    ``energy`` ({value, sigma, ...} of theory.similarity.pulse_energy), against the LAMMPS limit:
    ``agrees`` when they lie within 3 sigma of each other, both sigmas combined.  For a law with a
    finite-N value (``finite_n``), the note adds the chord law's value at the largest N of ``local``."""
    value, sigma = similarity.law(entry["similarity"], energy["value"], energy["sigma"], FRONT_FRACTION)
    rec = {
        "value": value,
        "three_sigma": COVERAGE * sigma,
        "sigma": sigma,
        "energy": energy["value"],
        "energy_three_sigma": COVERAGE * energy["sigma"],
        "energy_source": energy["source"],
        "law": entry["similarity"],
    }
    if "value" in asymptotic:
        combined = float(np.hypot(sigma, asymptotic["sigma"]))
        rec["agrees"] = bool(abs(asymptotic["value"] - value) <= COVERAGE * combined)
        rec["combined_three_sigma"] = COVERAGE * combined
    else:
        rec["agrees"] = False
    rec["note"] = similarity_sentence(rec, asymptotic)
    if "finite_n" in entry and local:
        x, c = (np.asarray(v, float) for v in _largest_x(local))
        n = float(x.max())
        rec["at_largest_n"] = {"n": n, "value": chord.finite_n(entry["finite_n"], n, energy["value"])}
        rec["note"] += " " + chord.finite_n_words(entry, n, float(c[np.argmax(x)]), energy["value"])
    return rec


def collapse_similarity(entry: dict, window: dict) -> dict:
    """``profile_collapse`` (Fig. 8): how well the moving window's pulse profiles inside the claim's
    window of omega t collapse onto the similarity pulse (analysis.fitting.asymptotics.profile_convergence:
    each frame's offset fitted, the largest deviation over the pulse in units of the crest), set
    beside the record's own number for Eq. 27's g; ``agrees`` when it meets the claim's relation
    with 3 sigma (the Richardson error of dt against 2 dt)."""
    lo, hi = entry["obs_args"]["window"]
    conv = window["profile_convergence"]

    def worst(spacing):
        t, dev = (np.asarray(c, float) for c in conv[spacing][:2])
        sel = (t >= lo) & (t <= hi)
        if not sel.any():
            raise ValueError(f"{entry['id']}: the window has no pulse profile at omega t = {lo:g}..{hi:g}")
        return float(dev[sel].max()), int(sel.sum())

    (value, frames), (coarse, _) = worst(FINE), worst(COARSE)
    sigma = float(richardson_error(value, coarse))
    agrees = bool(registry.holds(entry, value, COVERAGE * sigma))
    return {
        "value": value,
        "three_sigma": COVERAGE * sigma,
        "sigma": sigma,
        "energy": conv["energy"],
        "law": entry["similarity"],
        "frames": frames,
        "agrees": agrees,
        "note": (
            f"The similarity pulse (theory.similarity) deviates from the moving window's {frames} profiles at "
            f"omega t = {lo:g}..{hi:g} by {value:.3g} of the crest at most, each offset fitted as for g, "
            + ("within the bound the words are read as." if agrees else "beyond the bound the words are read as.")
        ),
    }


def _largest_x(local: dict):
    """(x, c) at dt of the source of ``local`` that reaches farthest."""
    return max((src[FINE][:2] for src in local.values()), key=lambda xc: max(xc[0]))


def law_similarity(entry: dict, asymptotic: dict, energy: dict, scene_record: dict, raw: dict, local: dict) -> dict:
    """A law's ``similarity``: the similarity pulse's limit, or for the fly-off count and its exponent
    the chord law at every N measured (analysis.judging.chord)."""
    kind = entry["similarity"]
    if kind == "chord_counts":
        measured = {name: per_spacing[FINE][:2] for name, per_spacing in raw.items()}
        return chord.counts_similarity(entry, measured, scene_record.get("exact_counts", []), energy)
    if kind == "chord_count_exponent":
        source = asymptotic.get("source", "full")
        return chord.exponent_similarity(entry, asymptotic, raw[source][FINE], energy)
    return similarity_record(entry, asymptotic, energy, local)


def law_record(scene_record: dict, window: dict | None, energy: dict | None = None) -> tuple[dict, dict]:
    """The law's numbers (the fields of VerdictRecord a law's record carries, before its classes
    and note) and its figure data (local series, limit, crossings).  Built here once, from the
    scene's record at the paper's range and the limit; nothing is copied and then changed."""
    entry = registry.claim(scene_record["claim"])
    raw = raw_series(entry, scene_record, window)
    local = local_series(entry, scene_record, window)
    source = "window" if "window" in local else "full"
    fine, coarse = (local[source][sp] for sp in (FINE, COARSE))
    approach = chord.approach(entry)
    coarse_limit = limits.extrapolate(*coarse, approach=approach)
    asym = limits.limit_with_dt(limits.extrapolate(*fine, approach=approach), coarse_limit)
    printed, rnd = float(entry["printed"]), float(registry.rounding(entry))
    what = {"window": "the moving window", "full": "the full chains"}[source]
    if "value" in asym:
        value, sigma = asym["value"], asym["sigma"]
        asymptotic = {
            "value": value,
            "three_sigma": asym["three_sigma"],
            "sigma": sigma,
            "method": f"{asym['method']}, along {what}; one sigma of fit "
            f"{asym['sigma_fit']:.2g}, tail start {asym['sigma_range']:.2g}, tail model "
            f"{asym['sigma_model']:.2g} and dt {asym['sigma_dt']:.2g}",
            "range": asym["range"],
            "source": source,
        }
        reason = f"printed rounding {rnd:g} plus 3 sigma of the limit (fit, tail start, tail model, dt)"
    else:
        x_last, value = asym["last"]
        k = int(np.argmax(fine[0]))
        own = 0.0 if fine[2] is None else float(fine[2][k])
        sigma = float(np.hypot(richardson_error(value, coarse[1][int(np.argmax(coarse[0]))]), own))
        asymptotic = {
            "not_extrapolable": asym["not_extrapolable"],
            "last": [x_last, value],
            "trend_per_decade": asym.get("trend_per_decade"),
            "range": asym["range"],
            "source": source,
            **({"tail_mean": asym["tail_mean"]} if "tail_mean" in asym else {}),
        }
        reason = (
            f"printed rounding {rnd:g} plus 3 sigma of the last local value (dt, and its "
            f"own error); no limit could be estimated, so the printed constant is not supported"
        )
    x, c = np.asarray(fine[0]), np.asarray(fine[1])
    r = verdict_record(
        entry,
        float(value),
        float(sigma),
        theory=scene_record["theory"],
        scene=scene_record["scene"],
        judged_by="lammps",
        reason=reason,
        supported="value" in asym,
        # The same quantity at 2 dt: the limit (or last local value) of the 2 dt series.
        simulation_2dt=float(coarse_limit["value"] if "value" in coarse_limit else coarse_limit["last"][1]),
        cost=scene_record["cost"],
        **{k: scene_record[k] for k in (KEY, "thresholds") if k in scene_record},
        at_paper_range={
            "value": scene_record["simulation"],
            "value_2dt": scene_record.get("simulation_2dt"),
            "three_sigma": COVERAGE * scene_record["uncertainty"],
            "range": scene_record.get("fit_range", ""),
            "paper_range_verdict": scene_record["paper_range_verdict"],
            "paper_range_tolerance": scene_record["paper_range_tolerance"],
        },
        asymptotic=asymptotic,
        printed_value_matches_at=limits.crossing(x, c, printed),
        **({"hsj_matches_at": limits.crossing(x, c, entry["hsj"])} if "hsj" in entry else {}),
    )
    if energy is not None:
        r["similarity"] = law_similarity(entry, asymptotic, energy, scene_record, raw, local)
    figure = {
        "claim": entry["id"],
        "series": entry["limit"]["series"],
        "quantity": entry["limit"]["quantity"],
        "power": registry.EXPONENTS[entry["limit"]["power"]],
        "variable": law_variable(entry["limit"]["series"]),
        "local": local,
        "asymptotic": asymptotic,
        "printed": printed,
        "hsj": entry.get("hsj"),
        "theory": r["theory"],
        "printed_value_matches_at": r["printed_value_matches_at"],
        "hsj_matches_at": r.get("hsj_matches_at"),
        "similarity": r.get("similarity"),
        **({"finite_n": finite_n_curve(entry, local, energy)} if "finite_n" in entry else {}),
    }
    return r, figure


def finite_n_curve(entry: dict, local: dict, energy: dict | None) -> dict | None:
    """The chord law's finite-N value over the measured range, for the law's figure (analysis.judging.chord)."""
    name = entry["finite_n"]
    if chord.needs_energy(name) and energy is None:
        return None
    xs = [x for src in local.values() for x in src[FINE][0]]
    return {"name": name, "curve": chord.curve(name, min(xs), max(xs), energy["value"] if energy else None)}


def theory_record(entry: dict) -> VerdictRecord:
    """The record of a claim that no scene measures: theory's value (theory.registry.compute, exact
    to round-off) against the printed one, within the printed rounding or the relation's bound."""
    numbers = verdict_record(
        entry,
        None,
        0.0,
        theory=registry.compute(entry),
        scene=None,
        judged_by="theory",
        reason="theory alone (exact to round-off): "
        + ("the printed rounding" if "relation" not in entry else registry.relation_words(entry)),
    )
    return worded(entry, numbers)


def judged_from_records(entry: dict) -> bool:
    """Whether a claim is judged from other claims' records: ``across`` a variant scene, or
    ``derived`` from two laws' limits."""
    return "across" in entry or "derived" in entry


def record_theory() -> dict:
    """{claim id: theory's value at the paper's arguments, as JSON} of every claim judged from other
    records (judged_from_records): the theory job's too, so that the verdicts job, on the critical
    path, solves nothing."""
    return {
        e["id"]: np.asarray(registry.compute(e), float).tolist() for e in registry.claims() if judged_from_records(e)
    }


def record_theory_problem(content) -> str:
    """Why scene_theory.json holds no record_theory for the registry's claims, "" when it does."""
    got = content.get("records") if isinstance(content, dict) else None
    want = sorted(e["id"] for e in registry.claims() if judged_from_records(e))
    if not isinstance(got, dict) or sorted(got) != want:
        return "the theory values of the claims judged from other records are not theory/claims.toml's"
    return ""


def theory_records() -> list[VerdictRecord]:
    """theory_record of every registry claim no scene measures, in registry order."""
    return [theory_record(e) for e in registry.claims() if registry.judged_by_theory_alone(e)]


def derived_record(entry: dict, parts: list[dict], theory=None) -> VerdictRecord:
    """The record of a claim about two laws at once (``derived``): the relation of their limits
    (theory.statements.COMBINATIONS), its one sigma propagated from theirs (taken independent:
    the records hold no covariance), and the same fields as any measured record.  ``theory``: its
    theory value (record_theory's), else computed here."""
    combine = statements.COMBINATIONS[entry["derived"]["combine"]]
    x = np.array([p["simulation"] for p in parts], float)
    sig = np.array([p["uncertainty"] for p in parts], float)
    value = combine(*x)
    grad = [(combine(*(x + h)) - combine(*(x - h))) / (2 * h[k]) for k, h in enumerate(np.diag(np.maximum(sig, 1e-9)))]
    sigma = float(np.sqrt(np.sum((np.array(grad) * sig) ** 2)))
    numbers = verdict_record(
        entry,
        float(value),
        sigma,
        theory=registry.compute(entry) if theory is None else theory,
        scene=parts[0]["scene"],
        judged_by="lammps",
        reason=f"the bound the words are read as plus {COVERAGE:g} x the uncertainty, propagated "
        f"from the limits of {' and '.join(entry['derived']['of'])} (taken independent)",
        simulation_2dt=float(combine(*[p["simulation_2dt"] for p in parts])),
        cost=parts[0]["cost"],
        derived_from=list(entry["derived"]["of"]),
        **({KEY: parts[0][KEY]} if KEY in parts[0] else {}),
    )
    return worded(entry, numbers)


def across_record(entry: dict, own: dict, variant: dict, variant_scene: str, theory=None) -> VerdictRecord:
    """The record of a claim that a key does not change a measured claim (``across``: Sec. III's
    omega scaling out): the largest change of the claim ``across.of`` from its kind's own scene to the
    variant that differs in ``across.differs`` alone.  Both run at the same omega dt, so their dt^2
    errors are the same in scaled units: the change's own uncertainty is the Richardson error of the
    change itself, |change(dt) - change(2 dt)|/3, not the two records' in quadrature.  ``theory``:
    its theory value (record_theory's), else computed here."""
    fine, coarse = (
        np.abs(np.asarray(variant[k], float) - np.asarray(own[k], float)) for k in ("simulation", "simulation_2dt")
    )
    value = float(fine.max())
    sigma = float(np.max(richardson_error(fine, coarse)))
    numbers = verdict_record(
        entry,
        value,
        sigma,
        theory=registry.compute(entry) if theory is None else theory,
        scene=own["scene"],
        judged_by="lammps",
        reason=f"the bound the words are read as plus {COVERAGE:g} x the uncertainty, the Richardson "
        f"error of the change of {entry['across']['of']} from scene {own['scene']} to {variant_scene}",
        simulation_2dt=float(coarse.max()),
        cost=own["cost"],
        across={"of": entry["across"]["of"], "differs": entry["across"]["differs"], "variant": variant_scene},
        **({KEY: own[KEY]} if KEY in own else {}),
    )
    return worded(entry, numbers)


def across_records(by_id: dict, variants: dict, theory: dict | None = None) -> list[VerdictRecord]:
    """Every claim ``across`` a key whose variant the config runs: ``variants`` is {scene: (its
    difference, pipeline.scenes.variant_differences, and its records by claim)}; the first variant by
    name of the claim's kind that differs in that key alone judges it.  ``theory``: record_theory's
    values, else each is computed."""
    out = []
    for entry in registry.claims():
        spec = entry.get("across")
        if not spec or spec["of"] not in by_id:
            continue
        for name in sorted(variants):
            diff, recs = variants[name]
            if diff["kind"] == entry["scene"] and diff["differs"] == [spec["differs"]] and spec["of"] in recs:
                value = None if theory is None else theory[entry["id"]]
                out.append(across_record(entry, by_id[spec["of"]], recs[spec["of"]], name, value))
                break
    return out


def final_records(
    scene_records: list[dict],
    window: dict | None = None,
    energy: dict | None = None,
    theory: list[dict] = (),
    variants: dict | None = None,
    theory_values: dict | None = None,
) -> tuple[list[VerdictRecord], list[dict]]:
    """verdicts.json (one record per claim) and the laws' figure data; ``energy`` (the similarity
        pulse's, theory.similarity.pulse_energy) adds each law's ``similarity``.  Each record is its
        numbers (a law's from law_record, any other claim's the scene's record at the paper's range),
        then the classes and the note the decision table gives them; ``theory``, the records of the claims
    no scene measures (theory_records, the theory job's), follow them; ``variants`` (across_records)
    judges the claims that a key changes nothing; ``theory_values`` (record_theory's, the theory
    job's) are the theory of the claims derived from two laws and across a variant, else each is
    computed here."""
    seen, records, figures = set(), [], []
    for sr in scene_records:
        if sr["claim"] in seen:
            raise ValueError(f"claim {sr['claim']} measured by two scenes")
        seen.add(sr["claim"])
        entry = registry.claim(sr["claim"])
        if "limit" in entry:
            numbers, fig = law_record(sr, window, energy)
            figures.append(fig)
        else:
            numbers = {k: v for k, v in sr.items() if k not in ("series", "flyoff")}
            if entry.get("similarity") == "chord_velocities" and energy is not None:
                numbers["similarity"] = chord.velocities_similarity(entry, sr, energy)
            if entry.get("similarity") == "profile_collapse" and window is not None:
                numbers["similarity"] = collapse_similarity(entry, window)
        more = [numbers["similarity"]["note"]] if "similarity" in numbers else []
        if "thresholds" in numbers:
            more.insert(0, threshold_sentence(numbers["thresholds"]))
        if "continuum" in numbers and "beside" not in numbers:  # the claim's own (a beside's says it itself)
            more.append(continuum_sentence(numbers))
        more += [beside_sentence(b) for b in numbers.get("beside", [])]
        records.append(worded(entry, numbers, tuple(more)))
    by_id = {r["claim"]: r for r in records}
    for entry in registry.claims():
        if "derived" in entry and all(c in by_id for c in entry["derived"]["of"]):
            seen.add(entry["id"])
            value = None if theory_values is None else theory_values[entry["id"]]
            records.append(derived_record(entry, [by_id[c] for c in entry["derived"]["of"]], value))
    for r in across_records(by_id, variants or {}, theory_values):
        seen.add(r["claim"])
        records.append(r)
    for r in theory:
        if r["claim"] in seen or not registry.judged_by_theory_alone(registry.claim(r["claim"])):
            raise ValueError(f"claim {r['claim']} is measured by a scene and judged by theory alone")
        seen.add(r["claim"])
        records.append(VerdictRecord(**r))
    return records, figures
