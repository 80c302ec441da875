"""docs/claims.md, the line-by-line audit of the paper, against the claims registry.

Each row of its table is one statement of the paper.  Its last cell holds the ids of the claims
that judge it, or "no claim yet:" or "not checkable:" with the reason.  The table and the registry
must agree both ways, and the counts the page states must be the table's own.  The order of the
rows (the paper's) is not testable.
"""

import re
from pathlib import Path

import pytest

from theory import registry

AUDIT = Path(__file__).resolve().parent.parent / "docs" / "claims.md"
HEADER = "| where | statement | judged by |"
#: A cell's limit, so that the table stays readable in a terminal and on GitHub.
MAX_CELL = 300
NOT_CHECKABLE = "not checkable:"
NO_CLAIM = "no claim yet:"
IN_PART = "in part:"
ID = re.compile(r"`([^`]*)`")
#: The counts the paragraph above the table states.
STATED = re.compile(
    r"\*\*(?P<rows>\d+)\*\* rows:\s+\*\*(?P<judged>\d+)\*\* judged by a claim\s+"
    r"\(\*\*(?P<in_part>\d+)\*\* of them in part\),\s+\*\*(?P<no_claim>\d+)\*\* checkable\s+"
    r"with no claim yet,\s+and\s+\*\*(?P<not_checkable>\d+)\*\* not checkable"
)


def audit_rows(text: str) -> list[tuple[str, str, str]]:
    """The table's rows (where, statement, judged by), each cell stripped; a row of another
    number of cells is an error naming it."""
    lines = text.splitlines()
    start = lines.index(HEADER) + 2  # the header and the |---| line
    rows = []
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 3:
            raise ValueError(f"docs/claims.md: a row of {len(cells)} cells (3 allowed): {line[:80]}")
        rows.append(tuple(cells))
    return rows


def kind(judged_by: str) -> str:
    """'judged', 'in part', 'no claim' or 'not checkable' of one row's last cell."""
    if judged_by.startswith(NOT_CHECKABLE):
        return "not checkable"
    if judged_by.startswith(NO_CLAIM):
        return "no claim"
    if judged_by.startswith("`"):
        return "in part" if IN_PART in judged_by else "judged"
    raise ValueError(f"docs/claims.md: {judged_by[:60]!r} is neither ids nor {NO_CLAIM!r} nor {NOT_CHECKABLE!r}")


@pytest.fixture(scope="module")
def text() -> str:
    return AUDIT.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def rows(text) -> list[tuple[str, str, str]]:
    return audit_rows(text)


def table_ids(rows) -> set[str]:
    return {i for _, _, judged_by in rows for i in ID.findall(judged_by)}


def test_every_row_has_three_short_cells_and_one_kind(rows):
    assert rows, "docs/claims.md has no table"
    for where, statement, judged_by in rows:
        for cell in (where, statement, judged_by):
            assert cell, f"an empty cell in the row of {where!r}: {statement[:60]!r}"
            assert len(cell) < MAX_CELL, f"{where}: a cell of {len(cell)} characters (< {MAX_CELL}): {cell[:60]!r}"
        k = kind(judged_by)
        if k in ("not checkable", "no claim"):
            assert not ID.search(judged_by), f"{where}: {k!r} names a claim: {judged_by[:60]!r}"
            reason = judged_by.split(":", 1)[1].strip()
            assert len(reason) > 3, f"{where}: {k!r} without a reason"
        if k == "in part":
            assert judged_by.split(IN_PART, 1)[1].strip(), f"{where}: 'in part' without what is missing"


def test_the_counts_stated_above_the_table_are_the_tables(text, rows):
    stated = STATED.search(text)
    assert stated, "docs/claims.md does not state its counts in the expected sentence"
    kinds = [kind(r[2]) for r in rows]
    counted = {
        "rows": len(rows),
        "judged": kinds.count("judged") + kinds.count("in part"),
        "in_part": kinds.count("in part"),
        "no_claim": kinds.count("no claim"),
        "not_checkable": kinds.count("not checkable"),
    }
    assert {k: int(v) for k, v in stated.groupdict().items()} == counted


def test_every_claim_id_of_the_table_is_in_the_registry(rows):
    known = {c["id"] for c in registry.claims()}
    unknown = sorted(table_ids(rows) - known)
    assert not unknown, f"docs/claims.md names {len(unknown)} ids that theory/claims.toml does not hold: {unknown}"


def test_every_claim_of_the_registry_has_a_row(rows):
    missing = sorted({c["id"] for c in registry.claims()} - table_ids(rows))
    assert not missing, f"claims of theory/claims.toml with no row in docs/claims.md: {missing}"


def test_a_row_of_four_cells_is_refused():
    """The parser refuses what it cannot split, rather than reading a wrong cell as the claim."""
    bad = f"{HEADER}\n|---|---|---|\n| Eq. 1 | a | b | `n10.t_star` |\n"
    with pytest.raises(ValueError, match="4 cells"):
        audit_rows(bad)


def test_the_readme_counts_the_statements_as_the_table_does(rows):
    """The README's "What it finds" gives the audit's counts: statements, judged, not yet, not checkable."""
    readme = " ".join((AUDIT.parent.parent / "README.md").read_text(encoding="utf-8").split())
    m = re.search(
        r"The paper makes (\d+) statements, .*?: (\d+) are judged by the registry's claims,? "
        r"(?:(\d+) could be and (?:are|is) not yet, )?and (\d+) cannot be",
        readme,
    )
    assert m, "the README gives no count of the paper's statements"
    kinds = [kind(judged_by) for _, _, judged_by in rows]
    judged = kinds.count("judged") + kinds.count("in part")
    counts = tuple(int(g or 0) for g in m.groups())  # none "not yet" where the README names none
    assert counts == (len(rows), judged, kinds.count("no claim"), kinds.count("not checkable"))
    findings = " ".join((AUDIT.parent / "findings.md").read_text(encoding="utf-8").split())
    m = re.search(
        r"The paper makes (\d+) statements \(\[claims\.md\]\(claims\.md\)\); (\d+) are judged by claims", findings
    )
    assert m and (int(m[1]), int(m[2])) == (len(rows), judged), "docs/findings.md's count of the statements"
