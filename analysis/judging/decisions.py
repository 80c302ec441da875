"""The decision table: the one sentence of every verdict record's note, its classes, and the
number formats the notes and the report share.  analysis.judging.verdicts writes the notes with it;
analysis.reporting.report prints them.

"Theory" is the paper's own model recomputed by ``theory/``; "simulation" is LAMMPS.
"""

from __future__ import annotations

import numpy as np

from analysis.fitting import COVERAGE
from theory import registry

#: (simulation against the printed value, theory against it, simulation against theory) -> sentence.
#: Simulation: "agree" (the verdict passes), "last_digit" (fails by at most one unit of the last
#: printed digit beyond its uncertainty), "contradict", or "no_limit" (a law whose limit the
#: data do not determine).  Theory: "agree" (rounds to the printed value), "last_digit",
#: "contradict".  Simulation against theory: "agree" within 3 sigma, or "differ".
SENTENCES = {
    ("agree", "agree", "agree"): "Agreement: the simulation ({s}) and theory ({t}) both support the printed {p}.",
    (
        "agree",
        "agree",
        "differ",
    ): "The printed {p} is supported: the simulation ({s}) and theory ({t}) are both within its tolerance, "
    "though they differ from each other by {rst}.",
    (
        "agree",
        "last_digit",
        "agree",
    ): "The printed {p} is supported by the simulation ({s}); theory gives {t}, a difference in the last "
    "printed digit only ({rt}).",
    (
        "agree",
        "last_digit",
        "differ",
    ): "The printed {p} is supported by the simulation ({s}); theory gives {t}, a difference in the last "
    "printed digit only ({rt}), and differs from the simulation by {rst}.",
    (
        "agree",
        "contradict",
        "agree",
    ): "The printed {p} is supported by the simulation ({s}) within its uncertainty; theory gives {t}, {rt} away.",
    (
        "agree",
        "contradict",
        "differ",
    ): "The printed {p} is supported by the simulation ({s}) but not by theory, which gives {t} ({rt} away).",
    (
        "last_digit",
        "agree",
        "agree",
    ): "Last printed digit: the simulation gives {s}, {rs} from the printed {p}; theory ({t}) "
    "rounds to the printed value.",
    (
        "last_digit",
        "agree",
        "differ",
    ): "Last printed digit: the simulation gives {s}, {rs} from the printed {p}; theory ({t}) "
    "rounds to the printed value and differs from the simulation by {rst}.",
    (
        "last_digit",
        "last_digit",
        "agree",
    ): "Last printed digit: the simulation ({s}) and theory ({t}) agree and differ from the printed {p} "
    "in its last digit only ({rs}), a rounding or truncation.",
    (
        "last_digit",
        "last_digit",
        "differ",
    ): "Last printed digit: the simulation ({s}, {rs}) and theory ({t}, {rt}) both differ "
    "from the printed {p} in its last digit only, and from each other by {rst}.",
    (
        "last_digit",
        "contradict",
        "agree",
    ): "The simulation gives {s}, differing from the printed {p} in its last digit only ({rs}); "
    "theory gives {t}, contradicting it by {rt}.",
    (
        "last_digit",
        "contradict",
        "differ",
    ): "The simulation gives {s}, differing from the printed {p} in its last digit only ({rs}); "
    "theory gives {t}, contradicting it by {rt}, and differs from the simulation by {rst}.",
    (
        "contradict",
        "agree",
        "agree",
    ): "Contradiction by the simulation: it gives {s}, {rs} from the printed {p}; theory ({t}) "
    "rounds to the printed value.",
    (
        "contradict",
        "agree",
        "differ",
    ): "Contradiction by the simulation: it gives {s}, {rs} from the printed {p}, while theory "
    "({t}) reproduces the printed value; the paper's model is off by {rst}.",
    (
        "contradict",
        "last_digit",
        "agree",
    ): "Contradiction by the simulation: it gives {s}, {rs} from the printed {p}; theory ({t}) "
    "differs from the printed value in its last digit only.",
    (
        "contradict",
        "last_digit",
        "differ",
    ): "Contradiction by the simulation: it gives {s}, {rs} from the printed {p}; theory gives {t}, "
    "the printed value to its last digit ({rt}), so the paper's model is off by {rst}.",
    (
        "contradict",
        "contradict",
        "agree",
    ): "Contradiction by both: the simulation ({s}) and theory ({t}) agree with each other and differ from "
    "the printed {p} by {rs}.",
    (
        "contradict",
        "contradict",
        "differ",
    ): "Contradiction by both: the simulation gives {s} ({rs} from the printed {p}) and theory "
    "gives {t} ({rt}); they also differ from each other by {rst}.",
    (
        "no_limit",
        "agree",
        None,
    ): "Not supported: the data do not determine a limit ({why}); the last local value is {s}, {rs} "
    "from the printed {p}; theory ({t}) rounds to the printed value.",
    (
        "no_limit",
        "last_digit",
        None,
    ): "Not supported: the data do not determine a limit ({why}); the last local value is {s}, {rs} "
    "from the printed {p}; theory gives {t}, the printed value to its last digit.",
    (
        "no_limit",
        "contradict",
        None,
    ): "Not supported: the data do not determine a limit ({why}); the last local value is {s}, {rs} "
    "from the printed {p}; theory gives {t}, {rt} from it.",
}


def _rel(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = np.abs(a - b)
    return float(np.max(np.where(b != 0, d / np.where(b != 0, np.abs(b), 1.0), d)))


def _category(diff, rnd, extra=0.0) -> str:
    """ "agree" within the printed rounding (half a unit of the last digit), "last_digit" when
    the value rounded to the printed digits is at most one unit off (rounding or truncation:
    |diff| <= 1.5 units), "contradict" beyond; ``extra`` widens both by the estimate's 3 sigma."""
    diff = np.abs(np.asarray(diff, float))
    if np.all(diff <= rnd * (1 + 1e-9) + extra):
        return "agree"
    if np.all(diff <= 3 * rnd * (1 + 1e-9) + extra):
        return "last_digit"
    return "contradict"


#: A relation's sentence (theory.registry.RELATIONS): (simulation, theory) -> sentence, where the
#: simulation "agree"s when its verdict passes and theory when its value holds the relation; "none"
#: is a claim judged by theory alone.  {rel} is the relation in x, {reading} what x is, {beyond}
#: whether a failing simulation stands on the other side beyond its 3 sigma or leaves it undecided.
RELATION_SENTENCES = {
    ("agree", "agree"): "Holds: the simulation ({s}) and theory ({t}) both give {rel}, where {reading}.",
    ("agree", "contradict"): "The simulation ({s}) gives {rel} and theory ({t}) does not, where {reading}.",
    ("contradict", "agree"): "Theory ({t}) gives {rel} and the simulation ({s}) does not, {beyond}, where {reading}.",
    ("contradict", "contradict"): "Does not hold: neither the simulation ({s}, {beyond}) nor theory ({t}) "
    "gives {rel}, where {reading}.",
    ("none", "agree"): "Holds in theory: it gives {t}, so {rel}, where {reading}.",
    ("none", "contradict"): "Does not hold: theory gives {t}, not {rel}, where {reading}.",
}

#: A claim judged by theory alone (no scene measures it): theory's class -> sentence.
THEORY_SENTENCES = {
    "agree": "Theory ({t}) rounds to the printed {p}; no scene measures it.",
    "last_digit": "Theory gives {t}, the printed {p} to its last digit only ({rt}); no scene measures it.",
    "contradict": "Theory contradicts the printed {p}: it gives {t}, {rt} away; no scene measures it.",
}


def classify(entry: dict, r: dict) -> dict:
    """The decision table's inputs for one record, with the relative sizes (a claim judged by theory
    alone has simulation "none"; a relation's classes are whether each value holds it)."""
    p = np.asarray(entry["printed"], float)
    rnd = np.asarray(registry.rounding(entry), float)
    t = np.asarray(r["theory"], float)
    if "relation" in entry:
        theory = "agree" if registry.holds(entry, t) else "contradict"
    else:
        theory = _category(registry.difference(entry, t), rnd)
    if r.get("simulation") is None:
        return {"simulation": "none", "theory": theory, "simulation_theory": None, "rel_theory": _rel(t, p)}
    s = np.asarray(r["simulation"], float)
    sigma = float(np.max(r["uncertainty"]))
    if "relation" in entry:
        sim = "agree" if r["verdict"] == "pass" else "contradict"
    elif "not_extrapolable" in r.get("asymptotic", {}):
        sim = "no_limit"
    elif r["verdict"] == "pass":
        sim = "agree"
    else:
        sim = "last_digit" if _category(s - p, rnd, COVERAGE * sigma) != "contradict" else "contradict"
    st = "agree" if np.all(np.abs(s - t) <= COVERAGE * sigma + 1e-12) else "differ"
    return {
        "simulation": sim,
        "theory": theory,
        "simulation_theory": st,
        "rel_simulation": _rel(s, p),
        "rel_theory": _rel(t, p),
        "rel_simulation_theory": _rel(s, t),
    }


#: The variable a law's series runs along, for the words and the figures.
LAW_VARIABLE = {"rebound": "n", "flyoff_count": "N", "flyoff_end_velocity": "N"}


def law_variable(series: str) -> str:
    return LAW_VARIABLE.get(series, "omega t")


def relative(r: float) -> str:
    """A relative size in words, always a percentage: whole from 10 % on, two significant figures
    down to 0.1 %, one below."""
    if r >= 0.1:
        return f"{100 * r:.0f} %"
    return f"{100 * r:.2g} %" if r >= 1e-3 else f"{100 * r:.1g} %"


def size_words(size: float, base) -> str:
    """A size of _rel against ``base`` in words: relative, or absolute where the base is 0 (a claim
    that something vanishes has no relative scale, and _rel is then the absolute difference)."""
    if np.all(np.asarray(base, float) == 0):
        return f"{size:.3g} absolute"
    return relative(size) + " relative"


def size_from(a, b) -> str:
    """How far ``a`` lies from ``b``, in words (size_words)."""
    return size_words(_rel(a, b), b)


def sentence(classes: dict, printed, simulation, theory, why: str = "") -> str:
    """The decision table: exactly one sentence for each combination of the classes."""
    key = (
        classes["simulation"],
        classes["theory"],
        None if classes["simulation"] == "no_limit" else classes["simulation_theory"],
    )
    return SENTENCES[key].format(
        p=fmt_number(printed, 6, NOTE_ENTRIES),
        s=fmt_number(simulation, 6, NOTE_ENTRIES),
        t=fmt_number(theory, 6, NOTE_ENTRIES),
        why=why,
        rs=size_from(simulation, printed),
        rt=size_from(theory, printed),
        rst=size_from(simulation, theory),
    )


def _where(x, var) -> str:
    return f"{var} ≈ {x:.3g}"


def _beyond(entry: dict, value, margin) -> bool:
    """Whether ``value`` stands on the other side of the claim's relation by more than ``margin`` (its
    3 sigma): for an inequality, the opposite inequality with that margin; for "outside", inside the
    bound by the margin (theory.registry.holds gives a "within" the margin's benefit instead)."""
    if "outside" in np.atleast_1d(entry["relation"]["kind"]):
        return bool(np.all(np.abs(registry.difference(entry, value)) + margin <= registry.rounding(entry)))
    return registry.holds(registry.opposite(entry), value, margin)


def relation_sentence(entry: dict, r: dict) -> str:
    """A relation's one sentence (RELATION_SENTENCES)."""
    c = r["classes"]
    beyond = ""
    if c["simulation"] == "contradict":
        margin = np.asarray(r["tolerance"], float) - np.asarray(registry.rounding(entry), float)
        beyond = (
            "beyond its 3 sigma" if _beyond(entry, r["simulation"], margin) else "which its 3 sigma leaves undecided"
        )
    return RELATION_SENTENCES[c["simulation"], c["theory"]].format(
        s=fmt_number(r["simulation"], 6, NOTE_ENTRIES) if r.get("simulation") is not None else "",
        t=fmt_number(r["theory"], 6, NOTE_ENTRIES),
        rel=registry.relation_words(entry),
        reading=entry["relation"]["reading"].rstrip("."),
        beyond=beyond,
    )


#: A reason's clause before its first colon is the one a note keeps (first_clause) when it has this many words; a
#: shorter one ("4 points over 10..100") keeps what follows the colon, to its first semicolon.
FIRST_CLAUSE_WORDS = 5


def first_clause(reason: str) -> str:
    """A reason (a limit's not_extrapolable) as the one sentence of a note quotes it: its first
    clause, without the place it starts from ("from 100: ...") or the evidence after a colon or
    a semicolon; the whole reason is the record's detail."""
    head = reason.split(": ", 1)[1] if reason.startswith("from ") and ": " in reason else reason
    first = head.split("; ", 1)[0]
    before = first.split(": ", 1)[0]
    return before if len(before.split()) >= FIRST_CLAUSE_WORDS else first


def note(entry: dict, r: dict) -> str:
    """The record's note: the one sentence of the decision table (``sentence``); a law without a
    limit names why in its first clause (``first_clause``).  Where the numbers stand: ``detail``."""
    if "relation" in entry:
        return relation_sentence(entry, r)
    if r["classes"]["simulation"] == "none":
        return THEORY_SENTENCES[r["classes"]["theory"]].format(
            p=fmt_number(entry["printed"], 6, NOTE_ENTRIES),
            t=fmt_number(r["theory"], 6, NOTE_ENTRIES),
            rt=size_from(r["theory"], entry["printed"]),
        )
    why = r.get("asymptotic", {}).get("not_extrapolable", "")
    return sentence(r["classes"], entry["printed"], r["simulation"], r["theory"], first_clause(why))


def beside_sentence(b: dict) -> str:
    """A further quantity of a claim (one of its ``beside``): the simulation against theory and, where
    the record has one, the continuum, each with its largest relative distance (a list's elements alike)."""

    def beside(ok: bool, value) -> str:
        rel = relative(float(np.max(np.abs(np.subtract(b["simulation"], value)) / np.abs(value))))
        return f"{fmt_number(value, 6)} ({'within' if ok else 'outside'} that, {rel} away)"

    continuum = f"; the continuum {beside(b['continuum_inside'], b['continuum'])}" if "continuum" in b else ""
    return (
        f"Its {b['quantity']}: the simulation gives {fmt_number(b['simulation'], 6)} +- "
        f"{fmt_number(COVERAGE * np.asarray(b['uncertainty']), 2)} (3 sigma); the discrete theory "
        f"{beside(b['theory_inside'], b['theory'])}{continuum}."
    )


def continuum_sentence(r: dict) -> str:
    """A claim's own continuum value (its ``continuum``: Nesterenko's wave, as HSJ's for the linear
    chain) beside the simulation, with its relative distance."""
    rel = relative(float(np.max(np.abs(np.subtract(r["simulation"], r["continuum"])) / np.abs(r["continuum"]))))
    return (
        f"The continuum (Nesterenko's long-wave wave) gives {fmt_number(r['continuum'], 6)}, "
        f"{'within' if r['continuum_inside'] else 'outside'} the simulation's tolerance ({rel} away)."
    )


def detail(entry: dict, r: dict) -> str:
    """What a reader may want after the note's sentence, for a law: why no limit is determined (in
    full), the fit over the paper's range and the limit, and where the local value equals the
    printed value and Hinch and Saint-Jean's; for a relation a scene measures, whether the
    simulation and theory agree on its number (the note says only whether each holds the
    relation).  Empty for any other claim."""
    if "relation" in entry and r.get("simulation") is not None:
        s, t = r["simulation"], r["theory"]
        # absolute: a relation's number is often near zero, where a relative size means nothing
        gap = f"{max_abs(np.subtract(s, t)):.2g}"
        within = f"{fmt_number(s, 6)} +- {fmt_number(COVERAGE * np.asarray(r['uncertainty']), 2)}, 3 sigma"
        if r["classes"]["simulation_theory"] == "agree":
            return f"The simulation ({within}) and theory ({fmt_number(t, 6)}) agree within that (apart by {gap})."
        return f"The simulation ({within}) differs from theory ({fmt_number(t, 6)}) by {gap}, beyond that."
    if "at_paper_range" not in r:
        return ""
    asym = r.get("asymptotic", {})
    words = [f"No limit: {asym['not_extrapolable']}."] if "not_extrapolable" in asym else []
    a = r["at_paper_range"]
    var = law_variable(entry["limit"]["series"])
    words.append(
        f"Over the paper's range ({a['range']}) the fit gives {a['value']:.5g} +- {a['three_sigma']:.2g} "
        f"({a['paper_range_verdict']} there); the limit is "
        + (f"{asym['value']:.5g} +- {asym['three_sigma']:.2g} (3 sigma)." if "value" in asym else "not determined.")
    )
    m = r.get("printed_value_matches_at")
    words.append(
        f"The local value equals the printed {entry['printed']:g} at {_where(m, var)}."
        if m
        else f"The local value never equals the printed {entry['printed']:g} in the range measured."
    )
    if entry.get("hsj") is not None:
        h = r.get("hsj_matches_at")
        words.append(
            f"Hinch and Saint-Jean's {entry['hsj']:g} is the local value at {_where(h, var)}."
            if h
            else f"Hinch and Saint-Jean's {entry['hsj']:g} is never the local value in the range measured."
        )
    return " ".join(words)


def similarity_sentence(sim: dict, asymptotic: dict) -> str:
    """What the similarity pulse predicts for a law's limit and whether the LAMMPS limit agrees."""
    pred = f"The similarity pulse gives {sim['value']:.6g}" + (
        f" +- {sim['three_sigma']:.2g}" if sim["three_sigma"] > 0 else " (independent of the energy)"
    )
    if "value" not in asymptotic:
        return f"{pred}; LAMMPS determines no limit to compare it with, so it is not supported."
    lim = f"the LAMMPS limit {asymptotic['value']:.6g} +- {asymptotic['three_sigma']:.2g}"
    if sim["agrees"]:
        return f"{pred}; {lim} agrees."
    diff = asymptotic["value"] - sim["value"]
    return (
        f"{pred}; {lim} disagrees by {diff:.3g} ({relative(abs(diff) / abs(sim['value']))} relative, beyond the "
        f"combined 3 sigma {sim['combined_three_sigma']:.2g})."
    )


def threshold_sentence(rows: list[dict]) -> str:
    """Whether the edge's disagreement with theory survives the choice of the crest fraction."""
    differs = [row["differs"] for row in rows]
    vals = "; ".join(
        f"at {row['fraction']:g} of the crest {row['simulation']:.4g} against theory's {row['theory']:.4g}"
        for row in rows
    )
    verdict = (
        "the difference from theory survives every threshold"
        if all(differs)
        else "the simulation agrees with theory at every threshold"
        if not any(differs)
        else "the difference from theory depends on the threshold"
    )
    return f"Read at other thresholds (paper's range, full chain): {vals}: {verdict}."


def evidence(entry: dict, classes: dict) -> str:
    """What contradicts the printed value: LAMMPS, the exact solver (or the recomputed model), or both."""
    sim = classes["simulation"] in ("contradict", "no_limit")
    th = classes["theory"] == "contradict"
    model = "exact solver" if registry.is_exact_solution(entry) else "recomputed model"
    return "both" if sim and th else "LAMMPS" if sim else model


#: A list in a note shows this many of its entries at most (its first ones and its last): a note is
#: one sentence, and the record's theory, simulation and paper fields hold every entry.
NOTE_ENTRIES = 4


def fmt_number(x, digits=5, most: int | None = None):
    """A number (or a list) to ``digits`` significant figures: the one format of notes and tables.
    ``most``: a longer list shows its first ``most - 1`` entries, an ellipsis and its last, with its length."""
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return f"{float(a):.{digits}g}"
    shown = [f"{y:.{digits - 1}g}" for y in a.ravel()]
    if most is not None and len(shown) > most:
        return "[" + ", ".join(shown[: most - 1]) + f", ..., {shown[-1]}] ({len(shown)} entries)"
    return "[" + ", ".join(shown) + "]"


def max_abs(x):
    """The largest magnitude of a number or a list (a list-valued claim's uncertainty)."""
    return float(np.max(np.abs(np.asarray(x, dtype=float))))
