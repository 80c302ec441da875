"""The report: what was found (words and counts from verdicts.json), the glance figure, what a
verdict means, Findings, the verdict table, the laws that hold, sections, the HTML front page and
the figures' captions (report.md, report_front.rst, captions/).  Every table that lists claims
shows each claim's statement and where the paper makes it (``says``).  The notes' sentences come
from the decision table (analysis.judging.decisions), each record's detail after its note.

"Theory" is the paper's own model recomputed by ``theory/`` (exact solver, modes, profile
g(x), the laws of Secs. VI-VII); "simulation" is LAMMPS (full chains and the moving window).
"""

from __future__ import annotations

import base64
import re
from collections import Counter
from functools import cache
from pathlib import Path

from analysis.cost.tradeoff import ORDER_FIT_MAX_DT, cost_at_accuracy, fitted_order
from analysis.fitting import COVERAGE
from analysis.judging.decisions import evidence, fmt_number, max_abs, relative, size_words
from analysis.paths import GLANCE_FIGURE, WINDOW_FIGURES, caption_name, limit_figure
from analysis.records.files import write_text
from theory import registry

#: The terms the report uses without defining them on the spot (t*, the Airy length, the chord
#: law, atom-steps, ...), each defined once there.
GLOSSARY = Path(__file__).resolve().parents[2] / "docs" / "glossary.md"
GLOSSARY_WORDS = "The terms of this report (t*, the Airy length, the chord law, atom-steps, ...) are defined in"


GLOSSARY_TITLE = "Glossary"


def glossary_link(md: bool = True) -> str:
    """The sentence that points to the glossary: a link from results/report.md; on the HTML page
    (one self-contained file, which links to nothing beside it) a link to its own copy of the
    glossary, its last section (``glossary_rst``)."""
    rel = GLOSSARY.relative_to(GLOSSARY.parent.parent).as_posix()
    if md:
        return f"{GLOSSARY_WORDS} [{rel}](../{rel})."
    return f"{GLOSSARY_WORDS} the {GLOSSARY_TITLE}_ at the end of this page (the project's {rel})."


def glossary_terms() -> list[tuple[str, str]]:
    """docs/glossary.md's terms and their definitions, in its order: each paragraph that opens with
    a bold term and a dash ("**t\\*** — the time ..."), its lines joined."""
    found = []
    for para in GLOSSARY.read_text(encoding="utf-8").split("\n\n"):
        m = re.match(r"\*\*(.+?)\*\* — (.*)", " ".join(para.split()), re.S)
        if m:
            found.append((m[1], m[2]))
    return found


def _rst_of_markdown(text: str) -> str:
    """A glossary paragraph's markdown as rst text: a link as its words, markdown's escaped star
    kept as rst's (the same ``\\*``), the rest as _rst escapes it."""
    text = re.sub(r"\[([^\]]+)\]\([^)]*\)", r"\1", text).replace("\\*", "\0")
    return _rst(text).replace("\0", "\\*")


def glossary_rst() -> list[str]:
    """The HTML page's Glossary: docs/glossary.md's terms as a definition list, so that the page,
    one file, holds what its link points to."""
    out = _heading(GLOSSARY_TITLE)  # its title is the target the link names
    for term, text in glossary_terms():
        out += [_rst_of_markdown(term), "    " + _rst_of_markdown(text), ""]
    return out


#: The README, whose "What a verdict means" opens the report too: one text for both.
README = Path(__file__).resolve().parents[2] / "README.md"
VERDICT_MEANING = "## What a verdict means"


@cache
def intro() -> str:
    """The report's introduction: the first paragraph of the README's "What a verdict means"."""
    text = README.read_text(encoding="utf-8")
    if f"\n{VERDICT_MEANING}\n" not in text:
        raise ValueError(f"{README}: no section {VERDICT_MEANING!r}, whose first paragraph opens the report")
    paragraphs = text.split(f"\n{VERDICT_MEANING}\n", 1)[1].strip().split("\n\n")
    return " ".join(next(p for p in paragraphs if not p.startswith("<!--")).split())


def contradicted(records: list[dict]) -> tuple[list[str], list[str]]:
    """The Findings' model: one sentence per contradicted claim, largest relative difference first
    (a claim about a vanishing value, which has no relative scale, after them by its absolute
    difference), and the claims that differ in the last printed digit only (report.md and the HTML page render it)."""
    rows, digits = [], []
    for r in records:
        # A record judged by theory alone may carry no simulation class: "agree" leaves it to theory.
        c = {"simulation": "agree", "rel_simulation": 0.0, **r["classes"]}
        entry = registry.claim(r["claim"])
        sim = f"simulation {fmt_number(r['simulation'], 6)}, " if r.get("simulation") is not None else ""
        if c["simulation"] in ("contradict", "no_limit") or c["theory"] == "contradict":
            size = max(
                c["rel_simulation"] if c["simulation"] in ("contradict", "no_limit") else 0.0,
                c["rel_theory"] if c["theory"] == "contradict" else 0.0,
            )
            claimed = (
                f"claimed {registry.relation_words(entry)}"
                if "relation" in entry
                else f"printed {fmt_number(entry['printed'])}"
            )
            printed = entry["printed"] if isinstance(entry["printed"], list) else [entry["printed"]]
            vanishing = all(float(x) == 0 for x in printed)  # no relative scale
            rows.append(
                (
                    (vanishing, -size),
                    f"`{r['claim']}`, {says(r['claim'])} ({r['verdict']}; evidence: {evidence(entry, c)}): {claimed}, "
                    f"{sim}theory {fmt_number(r['theory'], 6)}: {size_words(size, entry['printed'])}." + _right_law(r),
                )
            )
        elif "last_digit" in (c["simulation"], c["theory"]):
            size = max(
                c.get("rel_simulation", 0.0) if c["simulation"] == "last_digit" else 0.0,
                c["rel_theory"] if c["theory"] == "last_digit" else 0.0,
            )
            digits.append(f"`{r['claim']}`, {says(r['claim'])} ({relative(size)})")
    return [line for _, line in sorted(rows, key=lambda x: x[0])], digits


FINDINGS_LEAD = (
    "Contradicted claims, largest relative difference first, then those about a value that vanishes "
    "(a relation's bound, or a printed 0), largest absolute difference first:"
)


def last_digit_words(digits: list[str]) -> str:
    return "Differences in the last printed digit only (relative size): " + ", ".join(digits) + "."


def findings(records: list[dict]) -> list[str]:
    """report.md's Findings (the model: ``contradicted``)."""
    items, digits = contradicted(records)
    lines = ["## Findings", "", FINDINGS_LEAD, ""] + [f"- {x}" for x in items or ["none"]]
    return lines + (["", last_digit_words(digits)] if digits else [])


#: The kinds of claim the opening counts, each recognised from its registry entry (the first test
#: that holds): a claim of another kind (a relation, a theory-only record) falls to the last row.
CLAIM_KINDS = (
    ("the exact short-chain solution (Secs. III-IV)", registry.is_exact_solution),
    ("the laws' exponents", lambda e: e.get("limit", {}).get("quantity") == "exponent"),
    ("the laws' coefficients and limits", lambda e: "limit" in e),
    ("the relations (signs, inequalities, trends)", lambda e: "relation" in e),
    ("the other claims", None),
)

#: Who judged a record (its ``judged_by``; a record without one was judged by LAMMPS), in words.
JUDGES = {"lammps": "LAMMPS", "theory": "theory alone"}


#: The column beside a claim's id in every table: the claim's own words and where the paper makes
#: them (its statement and where in theory/claims.toml).
SAYS = "the paper says (where)"


def says(claim_id: str) -> str:
    """A claim's statement and its place in the paper (section, equation, figure), from the registry
    (a bar, which would split a table's cell, as /)."""
    e = _entry(claim_id)
    return f"{e['statement']} ({e['where']})".replace("|", "/") if e else ""


def claim_kind(entry: dict | None) -> str:
    """The kind of a claim (CLAIM_KINDS' label) from its registry entry (None: not in the registry)."""
    return next((label for label, test in CLAIM_KINDS[:-1] if entry and test(entry)), CLAIM_KINDS[-1][0])


def _entry(claim_id: str) -> dict | None:
    """A claim's registry entry, or None for a record of a claim the registry does not hold."""
    try:
        return registry.claim(claim_id)
    except KeyError:
        return None


def _are(n: int) -> str:
    return "is" if n == 1 else "are"


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" + ("" if n == 1 else "s")


def verdict_counts(records: list[dict]) -> str:
    """How many claims got each verdict, most frequent first ("23 of 33 claims fail; 10 pass"),
    then, when not every record was judged by LAMMPS, who judged how many of all of them."""
    counts = Counter(r["verdict"] for r in records)
    order = sorted(counts, key=lambda v: (-counts[v], v))
    if not order:
        return "No claim was judged."
    words = f"{counts[order[0]]} of {_plural(len(records), 'claim')} {order[0]}"
    words += "".join(f"; {counts[v]} {v}" for v in order[1:])
    judges = Counter(r.get("judged_by", "lammps") for r in records)
    if set(judges) != {"lammps"}:  # a sentence of its own: the split is of all the claims, not of the last verdict
        first, *rest = sorted(judges)
        words += f". {JUDGES.get(first, first)} judges {judges[first]} of the {len(records)}"
        words += "".join(f", {JUDGES.get(j, j)} {judges[j]}" for j in rest)
    return words + "."


def _fares(k: int, n: int) -> str:
    """How a group of claims fares, in plain words, from its k passing of n."""
    if k == n:
        return f"all {n} hold"
    if k == 0:
        return f"all {n} fail"
    if 3 * k >= 2 * n:
        return f"most hold ({k} of {n})"
    if 3 * k <= n:
        return f"most fail ({k} of {n} hold)"
    return f"some hold ({k} of {n})"


def headline(records: list[dict]) -> str:
    """The report's first sentence: what was found in plain words, each kind of claim (CLAIM_KINDS)
    with how it fares (_fares), every word chosen by the counts of the records (the similarity
    pulse's tally follows the counts: laws_tally)."""
    groups: dict[str, list[dict]] = {}
    for r in records:
        groups.setdefault(claim_kind(_entry(r["claim"])), []).append(r)
    parts = [
        f"of {label if label.startswith('the other') else ('the claims' if not i else 'those') + ' on ' + label}, "
        f"{_fares(sum(r['verdict'] == 'pass' for r in groups[label]), len(groups[label]))}"
        for i, label in enumerate(label for label, _ in CLAIM_KINDS if groups.get(label))
    ]
    return ("Found: " + "; ".join(parts) + ".") if parts else ""


def failure_counts(records: list[dict]) -> str:
    """What makes the failing claims fail, counted: the Findings' classes (``contradicted``), and for
    a contradiction what contradicts it (``evidence``)."""
    failed = [r for r in records if r["verdict"] != "pass"]
    if not failed:
        return ""
    by, digits, other = Counter(), 0, 0
    for r in failed:
        c, entry = r.get("classes"), _entry(r["claim"])
        if not c or not entry:
            other += 1
        elif c.get("simulation") in ("contradict", "no_limit") or c.get("theory") == "contradict":
            by[evidence(entry, c)] += 1
        elif "last_digit" in (c.get("simulation"), c.get("theory")):
            digits += 1
        else:
            other += 1
    words = {"LAMMPS": "by LAMMPS alone", "both": "by LAMMPS and the paper's model recomputed alike"}
    parts = []
    if by:
        how = ", ".join(f"{n} {words.get(e, 'by the ' + e)}" for e, n in by.most_common())
        parts.append(f"{sum(by.values())} {_are(sum(by.values()))} contradicted ({how})")
    parts += [f"{digits} {_are(digits)} off in the last printed digit only"] if digits else []
    parts += [f"{other} for another reason (its note says which)"] if other else []
    return (
        f"Of the {len(failed)} that do not pass, "
        + ", ".join(parts[:-1])
        + " and " * (len(parts) > 1)
        + parts[-1]
        + "."
    )


def theory_counts(rows: list[tuple[dict, object, bool]]) -> str:
    """How many of the registry's claims the paper's model, recomputed, reproduces as printed."""
    differs = sum(not ok for _, _, ok in rows)
    return (
        f"The paper's own model, recomputed by `theory/`, differs from the printed value beyond its "
        f"printed precision for {differs} of the registry's {len(rows)} claims."
    )


def theory_rows(records: list[dict] = ()) -> list[tuple[dict, object, bool]]:
    """Every registry claim: its entry, the value theory recomputes (a measured claim's from its
    record, where the compare job computed it) and whether it rounds to the printed value."""
    known = {r["claim"]: r["theory"] for r in records if "theory" in r}
    rows = []
    for entry in registry.claims():
        value = known[entry["id"]] if entry["id"] in known else registry.compute(entry)
        rows.append((entry, value, registry.agrees(entry, value)))
    return rows


def what_was_found(records: list[dict], theory: list | None = None) -> list[str]:
    """The report's opening paragraph: what was found, in words and counts computed from the
    records (verdicts.json) and, when given, the registry's theory rows (``theory_rows``)."""
    words = [headline(records), verdict_counts(records), failure_counts(records)]
    laws = [r for r in records if "similarity" in r]
    if laws:
        words.append(laws_tally(laws))
    if theory:
        words.append(theory_counts(theory))
    words.append("Each failure, largest difference first, is under Findings below the definition of a verdict.")
    return [" ".join(w for w in words if w)]


#: What the chord law (theory.flyoff) predicts, in words, for its comparisons at finite N.
CHORD_WORDS = {
    "chord_counts": "counts the particles that fly off at every N",
    "chord_count_exponent": "gives the count's local exponent over the range measured, still drifting to 1/3",
    "chord_velocities": "gives every fly-off velocity",
}


def _right_law(r: dict) -> str:
    """For a law: the limit the similarity pulse predicts instead, and whether LAMMPS bears it out."""
    sim = r.get("similarity")
    if not sim:
        return ""
    if sim["law"] == "profile_collapse":
        return f"  Beside it, the similarity pulse: {sim['value']:.3g} of the crest at most" + (
            ", within the bound." if sim["agrees"] else ", beyond the bound too."
        )
    if sim["law"] in CHORD_WORDS:
        what = f"the chord law (the similarity pulse at the free end) {CHORD_WORDS[sim['law']]}"
        return f"  The right law: {what}, and LAMMPS agrees." if sim["agrees"] else f"  {what}; LAMMPS disagrees."
    if sim["agrees"]:
        return f"  The right law: the similarity pulse predicts {sim['value']:.6g}, and the LAMMPS limit agrees."
    return f"  The similarity pulse predicts {sim['value']:.6g}, and LAMMPS does not bear it out either."


def laws_intro(sim: dict) -> str:
    """The sentence that opens "The laws that hold", from one law's ``similarity`` (its energy)."""
    return (
        "The similarity pulse V = A t^(-1/6) Ai^2(2^(1/3) (x - t - delta) / t^(1/3)), the paper's own Eq. 19 "
        "solved at long times (`theory/similarity.py`), predicts every limit of Secs. VI-VII from one number, "
        f"the pulse's energy {sim['energy']:.6g} +- {sim['energy_three_sigma']:.2g} m v0^2 (3 sigma; source "
        f"`{sim['energy_source']}`, never LAMMPS); at the free end the same pulse, reflected, gives every "
        "fly-off velocity and the count at each N (the chord law, `theory/flyoff.py`).  `agrees`: LAMMPS lies "
        "within the combined 3 sigma (for the counts: every count within one particle)."
    )


def laws_tally(rows: list[dict]) -> str:
    """How many of the claims the similarity pulse is compared on it predicts (LAMMPS agrees)."""
    held = sum(r["similarity"]["agrees"] for r in rows)
    missed = [r["claim"] for r in rows if not r["similarity"]["agrees"]]
    return f"The similarity pulse predicts {held} of the {len(rows)} claims it is compared on" + (
        f"; LAMMPS does not bear it out for {', '.join(f'`{c}`' for c in missed)}." if missed else "."
    )


def laws_that_hold(records: list[dict]) -> list[str]:
    """One row per law: the printed value, the similarity pulse's limit, the LAMMPS limit, agreement."""
    rows = [r for r in records if "similarity" in r]
    if not rows:
        return []
    lines = [
        "## The laws that hold",
        "",
        laws_intro(rows[0]["similarity"]),
        "",
        laws_tally(rows),
        "",
        f"| claim | {SAYS} | printed | similarity pulse (3 sigma) | LAMMPS (3 sigma) | agrees |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        cells = law_cells(r)
        lines.append("| " + " | ".join(cells[:-1] + ("**no**" if cells[-1] == "no" else "yes",)) + " |")
    return lines


#: The columns of "The laws that hold" (``law_cells``), for report.md and the HTML page.
LAW_COLUMNS = ("claim", SAYS, "printed", "similarity pulse", "LAMMPS", "agrees")


def law_cells(r: dict) -> tuple[str, ...]:
    """One row of "The laws that hold", in LAW_COLUMNS' order.  A limit
    where LAMMPS determines one; for the chord law's comparisons at finite N, what they compare."""
    s, a = r["similarity"], r.get("asymptotic", {})
    if s["law"] == "chord_counts":
        n = max(row[0] for rows in s["counts"].values() for row in rows)
        sim = f"chord law: {s['value']:.4g} at N = {n}, no limit"
        lammps = f"every count within {s['largest_difference']} of the chord law's"
    elif s["law"] == "chord_count_exponent":
        sim = f"chord law: {s['value']:.4g} over {s['range']}"
        m = s.get("measured")
        # The verdict table's value (the last local one) first, so that one claim shows one value.
        last = (
            f"no limit; last local value {fmt_number(r['simulation'], 4)} +- {COVERAGE * max_abs(r['uncertainty']):.2g}"
        )
        lammps = last + (
            f", the tail's mean {m['value']:.4g} +- {COVERAGE * m['sigma']:.2g} over {m['range']}" if m else ""
        )
    elif s["law"] == "profile_collapse":
        sim = f"similarity pulse: {s['value']:.3g} of the crest at most ({s['frames']} window profiles)"
        lammps = f"Eq. 27's g: {fmt_number(r['simulation'], 3)} of the crest at most"
    elif s["law"] == "chord_velocities":
        sim = f"chord law: {s['value']:.3g} from LAMMPS at most"
        lammps = f"{fmt_number(r['simulation'], 4)} +- {COVERAGE * max_abs(r['uncertainty']):.2g} from Eq. 41"
    else:
        sim = f"{s['value']:.6g}" + (f" +- {s['three_sigma']:.2g}" if s["three_sigma"] > 0 else "")
        lammps = f"{a['value']:.6g} +- {a['three_sigma']:.2g}" if "value" in a else "no limit"
    return (r["claim"], says(r["claim"]), fmt_number(r["paper"]), sim, lammps, "yes" if s["agrees"] else "no")


#: The verdict table's columns: one model (``verdict_cells``) for report.md and the HTML page.
VERDICT_COLUMNS = ("claim", SAYS, "scene", "paper", "theory", "simulation", "3 sigma", "at paper's range", "verdict")
VERDICT_TABLE_NOTE = (
    "For a law, `simulation` is the limit (or the last local value where no limit is determined) "
    "and `at paper's range` the fit over the paper's own range."
)


def verdict_cells(r: dict) -> tuple[str, ...]:
    """One record's row of the verdict table, in VERDICT_COLUMNS' order (a record judged by theory
    alone has no simulation: its cells stay empty)."""
    a = r.get("at_paper_range")
    measured = r.get("simulation") is not None
    return (
        r["claim"],
        says(r["claim"]),
        r.get("scene") or "theory alone",
        fmt_number(r["paper"]),
        fmt_number(r["theory"], 7),
        fmt_number(r["simulation"], 7) if measured else "",
        f"{COVERAGE * max_abs(r['uncertainty']):.2g}" if measured and "uncertainty" in r else "",
        f"{a['value']:.5g} ({a['paper_range_verdict']})" if a else "",
        r["verdict"],
    )


def verdict_table(records: list[dict]) -> list[str]:
    """report.md's verdict table (the model: ``verdict_cells``)."""
    lines = ["## Verdicts", "", VERDICT_TABLE_NOTE, "", "| " + " | ".join(VERDICT_COLUMNS) + " |"]
    lines.append("|" + "---|" * len(VERDICT_COLUMNS))
    for r in records:
        *cells, verdict = verdict_cells(r)
        lines.append("| " + " | ".join([*cells, f"**{verdict}**"]) + " |")
    return lines


def theory_table(records: list[dict] = (), rows: list | None = None) -> list[str]:
    """Every registry claim: the printed value against the value theory recomputes (``theory_rows``,
    computed here unless given)."""
    lines = [
        "",
        "## Theory against the paper (every claim of the registry)",
        "",
        "Recomputed from first principles by `theory/` (exact solver, modes, profile, laws); "
        "`differs` means beyond the printed precision.",
        "",
        f"| claim | {SAYS} | printed | theory | HSJ | agrees |",
        "|---|---|---|---|---|---|",
    ]
    for entry, value, ok in theory_rows(records) if rows is None else rows:
        lines.append(
            f"| {entry['id']} | {says(entry['id'])} | {fmt_number(entry['printed'])} | {fmt_number(value, 7)} | "
            f"{entry.get('hsj', '')} | {'yes' if ok else '**differs**'} |"
        )
    return lines


def limits_section(records: list[dict], figures: list[str]) -> list[str]:
    """The laws' limits, where the printed values stand, and the compensated figures."""
    lines = [
        "",
        "## Limits of the laws",
        "",
        "Each law's local coefficient y/x^p (p the claimed exponent) or local exponent, along the full "
        "chains and the moving window; the limit with 3 sigma, or why none is determined.",
        "",
        f"| claim | {SAYS} | at paper's range | limit (3 sigma) | method or reason | printed value is local at |",
        "|---|---|---|---|---|---|",
    ]
    for r in records:
        if "asymptotic" not in r:
            continue
        a, s = r["asymptotic"], r["at_paper_range"]
        lim = (
            f"{a['value']:.5g} +- {a['three_sigma']:.2g}"
            if "value" in a
            else f"none; last {a['last'][1]:.5g} at {a['last'][0]:.3g}"
        )
        how = a.get("method", a.get("not_extrapolable", ""))
        at = r.get("printed_value_matches_at")
        lines.append(
            f"| {r['claim']} | {says(r['claim'])} | {s['value']:.5g} +- {s['three_sigma']:.2g} ({s['range']}) | "
            f"{lim} | {how} | "
            f"{'' if at is None else f'{at:.3g}'} |"
        )
    lines.append("")
    lines += [f"![{Path(f).stem}]({f})" for f in figures]
    return lines


def thresholds_section(records: list[dict]) -> list[str]:
    rows = [r for r in records if "thresholds" in r]
    if not rows:
        return []
    lines = [
        "",
        "## Edges of the pulse: the threshold decides the number",
        "",
        "The MD pulse has a precursor ahead and a rebounding tail behind, g(x) has neither; each edge is read "
        "where the velocity falls to a fraction of the crest, in LAMMPS and in theory (the same definition "
        "applied to g).",
        "",
        f"| claim | {SAYS} | fraction | simulation | theory | differs |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        for t in r["thresholds"]:
            lines.append(
                f"| {r['claim']} | {says(r['claim'])} | {t['fraction']:g} | {t['simulation']:.4g} +- "
                f"{COVERAGE * t['uncertainty']:.2g} | {t['theory']:.4g} | {'yes' if t['differs'] else 'no'} |"
            )
    return lines


def tradeoff_section(records: list[dict], presets: dict) -> list[str]:
    """Speed against accuracy: the order p, Richardson's gain, each preset's error and cost."""

    lines = ["", "## Speed against accuracy", "", "![tradeoff](tradeoff.png)", ""]
    cases = sorted({r["scene"] for r in records})
    for case in cases:
        lines.append(
            f"- `{case}`: plain Verlet error ~ (omega dt)^p with p = "
            f"{fitted_order(records, case):.2f} (fitted for omega*dt <= {ORDER_FIT_MAX_DT:g})."
        )
        for target in (1e-4, 1e-6):
            v = cost_at_accuracy(records, case, "verlet", target)
            r = cost_at_accuracy(records, case, "richardson", target)
            fmt = lambda c: f"{c:.3g} atom-steps" if c else "not reached in the sweep"
            ratio = f", ratio {r / v:.2f}" if v and r else ""
            lines.append(f"  - to reach max error {target:g}: Verlet {fmt(v)}, Richardson {fmt(r)}{ratio}")
        best = min((r for r in records if r["scene"] == case), key=lambda r: r["error_max"])
        lines.append(
            f"  - smallest error of the sweep: {best['error_max']:.2g} ({best['method']}, "
            f"omega*dt = {best['omega_dt']:g})"
        )
    lines += [
        "",
        "| preset | omega*dt | " + " | ".join(f"{c} max error | {c} atom-steps" for c in cases) + " |",
        "|---|---|" + "---|---|" * len(cases),
    ]
    for name, p in presets.items():
        row = f"| {name} | {p['omega_dt']:g} |"
        for case in cases:
            r = next(
                (
                    r
                    for r in records
                    if r["scene"] == case and r["method"] == "verlet" and abs(r["omega_dt"] - p["omega_dt"]) < 1e-12
                ),
                None,
            )
            row += f" {r['error_max']:.2g} | {r['atom_steps']:.3g} |" if r else " (not in the sweep) | |"
        lines.append(row)
    return lines


def _window_accuracy(w: dict | None) -> list[str]:
    """What the window itself leaves out, in the report's words."""
    if not w:
        return []
    return [
        f"The window to omega t = {w['omega_t']:g} at omega*dt = {w['omega_dt']:g} held at most "
        f"{w['atoms_max']} particles and retired {w['retired']}; it leaves out the precursor below "
        f"{w['tolerance']:g} of the crest, and {w['approaching_retired']} retired pairs still close slowly "
        f"(at most {w['max_swap_ratio']:.2g} of their speed, allowed {w['swap_tolerance']:.2g}: Verlet's "
        f"scatter), whose meeting would exchange two neighbours' records; "
        f"{w['recontacts_neglected']} such meetings happened at the window's back.",
        "",
    ]


#: The Variants table's columns (``variant_cells``).
VARIANT_COLUMNS = (
    "claim",
    SAYS,
    "judged on",
    "variant",
    "value",
    "verdict",
    "its kind's scene",
    "value",
    "verdict",
)
VARIANTS_LEAD = (
    "Each variant scene beside the scene of its kind whose records `results/verdicts.json` holds, on the "
    "same footing (values in the paper's scaled units, v0 and 1/omega).  A law's claim is judged on its "
    "limit, which only the kind's own scene extrapolates (along the moving window); a variant runs the "
    "full chains alone, so a law's row compares the two fits over the paper's range (each scene's "
    "`paper_range_verdict`, in verdicts.json under `at_paper_range`), never a variant's fit with the "
    "kind's limit.  Any other claim's row sets the variant's verdict on its own runs (its "
    "`variant_verdict`) beside the claim's."
)


def variant_cells(variant: dict, own: dict | None, apart: dict | None = None) -> tuple[str, ...]:
    """One row of the Variants table: a variant's record (its scene's verdicts.json) beside its
    kind's record in verdicts.json, on the same footing: a law's fit over the paper's range on both
    sides (analysis.judging.verdicts.paper_range_judgement), else the value and the claim's verdict;
    the variant named with what sets it apart (``apart``: {key: value})."""
    own = own or {}
    if "paper_range_verdict" in variant:
        mine = (variant["simulation"], variant["paper_range_verdict"])
        a = own.get("at_paper_range")
        theirs = (a["value"], a["paper_range_verdict"]) if a else None
        footing = "the paper's range (full chains)"
    else:  # the variant's own verdict (variant_judgement) beside the claim's
        mine = (variant["simulation"], variant["variant_verdict"])
        theirs = (own["simulation"], own["verdict"]) if "verdict" in own else None
        footing = "each scene's verdict on its own runs"
    return (
        f"`{variant['claim']}`",
        says(variant["claim"]),
        footing,
        f"`{variant['scene']}`" + (" (" + ", ".join(f"{k} = {v}" for k, v in apart.items()) + ")" if apart else ""),
        fmt_number(mine[0]),
        mine[1],
        f"`{own['scene']}`" if own else "",
        fmt_number(theirs[0]) if theirs else "",
        theirs[1] if theirs else "",
    )


def variants_section(records: list[dict], variants: list[dict], keys: dict | None = None) -> list[str]:
    """The scenes of a kind beside its own (scenes: {pulse_soft: {kind: pulse, ...}}): each variant's
    record of every claim it measures (its own results/{scene}/verdicts.json) next to the record
    verdicts.json holds (the scene named after the kind, else the first of that kind), compared
    like with like (``variant_cells``); ``keys``: {scene: {key: value}}, what sets each variant
    apart from its kind's scene (pipeline.scenes.variant_differences), named beside its name."""
    if not variants:
        return []
    own = {r["claim"]: r for r in records}
    lines = ["", "## Variants: other scenes of a kind", "", VARIANTS_LEAD, ""]
    lines += ["| " + " | ".join(VARIANT_COLUMNS) + " |", "|" + "---|" * len(VARIANT_COLUMNS)]
    lines += [
        "| " + " | ".join(variant_cells(r, own.get(r["claim"]), (keys or {}).get(r["scene"]))) + " |" for r in variants
    ]
    return lines


def window_section(result: dict) -> list[str]:
    """The report's section on the window: where its why is, what it simulated, what it leaves out,
    the free fits."""
    lines = (
        [
            "",
            "## Long times: the moving window (Eqs. 33, 34, 39-41)",
            "",
            why_words("window"),
            "",
            f"Cost: pulse {result['cost']['wall_s']:.3g} s wall, {result['cost']['atom_steps']:.3g} atom-steps"
            + (
                f"; fly-off {result['flyoff']['cost']['wall_s']:.3g} s wall, "
                f"{result['flyoff']['cost']['atom_steps']:.3g} atom-steps"
                if result["flyoff"]
                else ""
            )
            + " (runs at omega*dt and 2*omega*dt).",
            "",
        ]
        + _window_accuracy(result.get("window"))
        + [
            "Free power-law fits over the whole range and the approach of the local exponent "
            "(a free fit over one decade) to the theory's; the verdicts on the limits are in the first table.",
            "",
            "| law | range | exponent (1 sigma) | theory | local exponent - theory: first | last | rate |",
            "|---|---|---|---|---|---|---|",
        ]
    )
    for law in result["laws"]:
        ap = law.get("approach", {})
        first = f"{ap['first'][1]:+.4f} at {ap['first'][0]:.3g}" if ap else ""
        last = f"{ap['last'][1]:+.4f} at {ap['last'][0]:.3g}" if ap else ""
        rate = "" if "rate" not in ap else f"falls as x^-{ap['rate']:.2f}" if ap["rate"] > 0.1 else "does not fall"
        lines.append(
            f"| {law['law']} | {law['range']} | {law['exponent'][0]:.4f} +- {law['exponent'][1]:.2g} | "
            f"{law['theory_exponent']:.4f} | {first} | {last} | {rate} |"
        )
    return lines


def presets_section(result: dict) -> list[str]:
    """Verdicts at every preset: one row per claim, one column group per preset; a verdict that
    differs from the reference preset's is marked; the order of each claim's dt error."""
    names = sorted(result["presets"], key=lambda n: result["presets"][n]["omega_dt"])
    ref = result["reference"]
    by = {n: {r["claim"]: r for r in result["presets"][n]["records"]} for n in names}
    head = " | ".join(f"{n} (omega*dt {result['presets'][n]['omega_dt']:g}): value, Richardson, verdict" for n in names)
    lines = [
        "",
        "## Verdicts at every preset",
        "",
        f"`make tradeoff` runs the whole workflow at each preset; **≠** marks a verdict that differs from "
        f"`{ref}`.  Richardson (4 x(dt) - x(2 dt))/3 is given where the claim's dt error follows dt^2 across the "
        f"presets (fitted order p, smooth when |p - 2| <= {0.5:g}); a law's value is its limit, which the "
        "moving window measures at its own step, and its Richardson value that of its fit over the paper's range.",
        "",
        f"| claim | {SAYS} | dt order p | {head} |",
        "|---|---|---|" + "---|" * len(names),
    ]
    for c in by[ref]:
        o = result["orders"].get(c)
        order = "" if o is None else f"{o['order']:.2f} +- {o['sigma']:.2f}" + ("" if o["smooth"] else " (not smooth)")
        cells = []
        for n in names:
            r = by[n][c]
            rich = (
                "" if r["richardson"] is None or (o is not None and not o["smooth"]) else fmt_number(r["richardson"], 6)
            )
            mark = " **≠**" if r["verdict"] != by[ref][c]["verdict"] else ""
            cells.append(f"{fmt_number(r['simulation'], 6)}, {rich}, {r['verdict']}{mark}")
        lines.append(f"| {c} | {says(c)} | {order} | " + " | ".join(cells) + " |")
    cost = {n: result["presets"][n]["cost"] for n in names}
    lines += [
        "",
        "| preset | omega*dt | LAMMPS s | atom-steps | verdicts differing from " + ref + " |",
        "|---|---|---|---|---|",
    ]
    for n in names:
        d = result["differs"][n]
        lines.append(
            f"| {n} | {result['presets'][n]['omega_dt']:g} | {cost[n]['lammps_s']:.3g} | "
            f"{cost[n]['atom_steps']:.3g} | {len(d)}{': ' + ', '.join(d) if d else ''} |"
        )
    m = result["measured_default"]
    lines += [
        "",
        f"The cheapest preset whose verdicts all equal `{ref}`'s: **{m}**, at "
        f"{cost[m]['atom_steps'] / cost[ref]['atom_steps']:.2g} of its atom-steps (the config's default: "
        f"`{result['default']}`).",
        "",
        "![tradeoff_pareto](tradeoff_pareto.png)",
    ]
    return lines


def window_figures_lines() -> list[str]:
    return [f"![{Path(f).stem}](window/{f})" for f in WINDOW_FIGURES]


#: The opening's heading, in report.md and the HTML page.
FOUND = "What was found"


NOTES_LEAD = (
    "Each claim's note, one sentence, then what more its record says (`detail` in verdicts.json) and"
    " its entry's remark (`remark`: a slip of the paper's text, a scene's choice)."
)


def note_lines(r: dict) -> list[str]:
    """One claim in report.md's Notes: its note, and below it its detail and its remark where it
    has them."""
    head = f"- `{r['claim']}`, {says(r['claim'])} ({r['verdict']}): {r['note']}"
    return [head] + [f"  - {r[k]}" for k in ("detail", "remark") if r.get(k)]


def report_lines(
    records: list[dict], scene_info: dict[str, dict], limit_figures=(), extra=(), theory: list | None = None
) -> list[str]:
    """report.md: what was found (words and counts), the glance figure, what a verdict means, then
    Findings, the verdict table, notes, limits, thresholds, theory, then sections.  ``theory``: the
    registry's theory rows (``theory_rows``), computed here unless given."""
    theory = theory_rows(records) if theory is None else theory
    lines = ["# Granular-chain pulse validation: report", "", f"## {FOUND}", "", *what_was_found(records, theory), ""]
    lines += [f"![verdicts at a glance]({GLANCE_FIGURE})", ""]
    lines += [VERDICT_MEANING, "", intro(), "", glossary_link(), ""]
    lines += findings(records) + [""]
    lines += verdict_table(records)
    law_lines = laws_that_hold(records)
    lines += ([""] if law_lines else []) + law_lines
    lines += ["", "## Notes", "", NOTES_LEAD, ""] + [line for r in records for line in note_lines(r)]
    lines += limits_section(records, list(limit_figures))
    lines += thresholds_section(records)
    lines += list(extra)
    lines += theory_table(records, theory)
    for scene, info in scene_info.items():
        lines += ["", f"## Scene `{scene}`", "", why_words(f"scenes.{scene}"), ""]
        cost = next((r["cost"] for r in records if r["scene"] == scene), None)
        if cost:
            lines += [
                f"Cost: {cost['loop_s']:.3g} s in LAMMPS's loops, {cost['atom_steps']:.3g} atom-steps "
                f"(runs at omega*dt and 2*omega*dt).",
                "",
            ]
        for fig in info.get("figures", []):
            lines += [f"![{Path(fig).stem}]({fig})", ""]
    return lines


def _rst(text: str) -> str:
    """Markdown text as reStructuredText's: code as literal, bold dropped, and the characters rst
    reads as markup (a star, a bar: |x| would be a substitution) escaped."""
    return text.replace("`", "``").replace("**", "").replace("*", "\\*").replace("|", "\\|")


def why_words(key: str) -> str:
    """Where report.md points for a section's reasons: its ``why`` in the config.  No job carries
    a why (pipeline.runs.physics_of), so editing one plans no job; the HTML report shows it."""
    return f"Why it runs as it does: `{key}.why` of the config (the HTML report, `make report`, shows it)."


def why_rst(key: str) -> str:
    """A section's ``why`` in the HTML report's front page: a Jinja expression that
    ``snakemake --report`` fills in from the config it reads then (it renders the page with
    ``snakemake.config``), so the page shows the why of the config in use without any job having
    read it.  The words are the user's: they enter as one paragraph of raw HTML, escaped, their
    line breaks folded, so that no reStructuredText in them is read (an ``.. include::`` of a file
    outside the work directory, a raw block, a role) and no HTML in them is run."""
    path = "".join(f'["{part}"]' for part in key.split("."))
    folds = "".join(f' | replace("{sep}", " ")' for sep in WHY_LINE_BREAKS)
    return ".. raw:: html\n\n   <p>{{ snakemake.config" + path + '.get("why", "")' + folds + " | e }}</p>"


#: Every character docutils breaks a line at (str.splitlines'), as a Jinja string literal's escape.
WHY_LINE_BREAKS = ("\\r", "\\n", "\\x0b", "\\x0c", "\\x1c", "\\x1d", "\\x1e", "\\x85", "\\u2028", "\\u2029")


def _image(png: Path) -> list[str]:
    """A figure embedded in the page (the report is one self-contained file)."""
    # Wrapped base64: docutils limits a line's length, and URL parsing drops the newlines.
    data = base64.encodebytes(Path(png).read_bytes()).decode().splitlines()
    return [
        "",
        ".. raw:: html",
        "",
        f'   <img alt="{Path(png).stem}" width="640" src="data:image/png;base64,',
        *(f"   {line}" for line in data),
        '   ">',
        "",
    ]


#: Snakemake's report centres its main panel (a flex box with items-center, justify-center and
#: overflow-auto), so a first page taller or wider than the window overflows on both sides, and
#: what lies before the scroll origin - the title, the Findings and the verdict table, or the
#: left edge of the text - cannot be scrolled to.  Aligned to the start where the content
#: overflows ("safe center"), or outright where a browser does not know "safe"; the text column
#: is widened for the verdict table, within a laptop's window beside the rule graph.
#: make test-browser checks that the page opens at its title's top left corner.
FRONT_PAGE_STYLE = [
    ".. raw:: html",
    "",
    "   <style>",
    "   div.items-center.overflow-auto:has(div.document) {",
    "     align-items: flex-start; align-items: safe center;",
    "     justify-content: flex-start; justify-content: safe center;",
    "   }",
    "   div.prose:has(> div.document) { max-width: 44rem; }",
    "   </style>",
    "",
]


def _heading(title: str, underline: str = "-") -> list[str]:
    return [title, underline * len(title), ""]


def _list_table(rows, title: str = "") -> list[str]:
    """An rst list-table, its first row the header, every cell escaped as text (_rst)."""
    out = [f".. list-table::{' ' + title if title else ''}", "   :header-rows: 1", ""]
    for row in rows:
        out += [("   * - " if i == 0 else "     - ") + _rst(str(c)) for i, c in enumerate(row)]
    return out


def markdown_rst(lines, results: Path) -> list[str]:
    """report.md's further sections (``extra``: the variants, the verdicts at every preset, the
    window, the tradeoff) on the HTML page: "##" and "###" headings, tables as list-tables, "- "
    items, images embedded, every other line a paragraph's text, all in one model with report.md."""
    out, table = [], []

    def flush():
        if table:
            # A cell's own bars are escaped in markdown (\|x\|); _list_table escapes them again for rst.
            cells = [
                [c.strip().replace("\0", "|") for c in row.replace("\\|", "\0").strip().strip("|").split("|")]
                for row in table
            ]
            out.extend(["", *_list_table(cells), ""])
            table.clear()

    for line in lines:
        if line.startswith("|"):
            if not re.fullmatch(r"\|(\s*:?-+:?\s*\|)+", line.strip()):
                table.append(line)
            continue
        flush()
        image = re.fullmatch(r"!\[[^\]]*\]\(([^)]+)\)", line.strip())
        if line.startswith("### "):
            out += ["", *_heading(_rst(line[4:]), "~")]
        elif line.startswith("## "):
            out += ["", *_heading(_rst(line[3:]))]
        elif image and (Path(results) / image[1]).exists():
            out += _image(Path(results) / image[1])
        elif line.startswith("- "):
            out.append("* " + _rst(line[2:]))
        else:
            out.append(_rst(line))
    flush()
    return out


def front_page_rst(
    records: list[dict],
    scene_info: dict[str, dict],
    results: Path,
    limit_figures=(),
    theory: list | None = None,
    extra=(),
) -> str:
    """The HTML report's first page (Snakemake's workflow description), as report.md: what was
    found, the glance figure, what a verdict means, the Findings, the verdict table, report.md's
    further sections (``extra``: variants, verdicts at every preset, ...; markdown_rst), then every
    claim with its note and its figures, scene by scene."""

    theory = theory_rows(records) if theory is None else theory
    out = [
        *_heading("Granular-chain pulse validation", "="),
        *FRONT_PAGE_STYLE,
        *_heading(FOUND),
        *(_rst(p) for p in what_was_found(records, theory)),
        "",
    ]
    if (Path(results) / GLANCE_FIGURE).exists():
        out += [*_image(Path(results) / GLANCE_FIGURE), ""]
    out += [*_heading(VERDICT_MEANING.lstrip("# ")), _rst(intro()), "", _rst(glossary_link(md=False)), ""]
    items, digits = contradicted(records)
    out += ["Findings", "--------", "", _rst(FINDINGS_LEAD), ""]
    out += ["* " + _rst(x) for x in items or ["none"]]
    if digits:
        out += ["", _rst(last_digit_words(digits)), ""]
    out += ["", "Verdicts", "--------", "", _rst(VERDICT_TABLE_NOTE), ""]
    out += _list_table((VERDICT_COLUMNS, *map(verdict_cells, records)), "One verdict per claim")
    laws = [r for r in records if "similarity" in r]
    if laws:
        out += ["", "The laws that hold", "------------------", "", _rst(laws_intro(laws[0]["similarity"])), ""]
        out += [_rst(laws_tally(laws)), ""]
        out += _list_table((LAW_COLUMNS, *map(law_cells, laws)), "The similarity pulse against LAMMPS")
    out += markdown_rst(extra, results)
    out += ["", "Claims and their figures", "------------------------", ""]
    limits = set(limit_figures)
    for scene, info in scene_info.items():
        title = f"Scene {scene}"
        out += [title, "~" * len(title), "", why_rst(f"scenes.{scene}"), ""]
        for r in (r for r in records if r["scene"] == scene):
            out += [f"* {r['claim']}, {_rst(says(r['claim']))}: {r['verdict'].upper()}. {_rst(r['note'])}", ""]
            out += [line for k in ("detail", "remark") if r.get(k) for line in (f"  {_rst(r[k])}", "")]
            fig = f"limits/{limit_figure(r['claim'])}"
            if fig in limits:
                out += _image(Path(results) / fig)
        for fig in info.get("figures", []):
            out += _image(Path(results) / fig)
    out += ["", *glossary_rst()]
    return "\n".join(out) + "\n"


def build_report(
    records: list[dict],
    scene_info: dict[str, dict],
    out_md: Path,
    out_rst: Path | None = None,
    limit_figures=(),
    extra=(),
) -> None:
    theory = theory_rows(records)  # once for both pages: it solves the registry's exact chains
    write_text(out_md, "\n".join(report_lines(records, scene_info, limit_figures, extra, theory)) + "\n")
    if out_rst is not None:
        write_text(out_rst, front_page_rst(records, scene_info, Path(out_md).parent, limit_figures, theory, extra))


def figure_caption(records: list[dict]) -> str:
    """A figure's caption in the HTML report: the claims it shows and their verdicts."""
    lines = ["Claims shown:", ""]
    lines += [
        f"* ``{r['claim']}``, {_rst(says(r['claim']))}: **{r['verdict']}**. {_rst(r['note'])}" for r in records
    ] or ["* none"]
    return "\n".join(lines) + "\n"


def write_captions(records: list[dict], scene_info: dict[str, dict], limit_figures, outdir: Path) -> None:
    """One caption per figure: a scene's figures show that scene's claims, a law's figure its claim,
    the verdicts at a glance how many claims pass."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    passed = sum(r["verdict"] == "pass" for r in records)
    write_text(
        outdir / caption_name(GLANCE_FIGURE),
        f"Every claim on one row: {passed} of {len(records)} pass.  Relative difference from the printed value "
        "for LAMMPS (3 sigma bars), theory (the paper's model) and the similarity pulse; the tolerance shaded.\n",
    )
    for scene, info in scene_info.items():
        for fig in info.get("figures", []):
            write_text(outdir / caption_name(fig), figure_caption([r for r in records if r["scene"] == scene]))
    for fig in limit_figures:
        rs = [r for r in records if f"limits/{limit_figure(r['claim'])}" == fig]
        write_text(outdir / caption_name(fig), figure_caption(rs))
