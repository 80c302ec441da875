"""The default horizon against the long one: do the law verdicts change with the range?

    .venv/bin/python bench/horizon.py results/verdicts.json long/results/verdicts.json [OTHER ...]

Prints, for every law claim, the verdict, the limit (or why there is none) and whether the
similarity pulse agrees with it, in each verdicts.json; then the number of verdicts and of
`agrees` values that differ from the first file's.  The default horizon is the shortest whose
verdicts all equal those of the longest (README), and its `agrees` values too (issue 19).
"""

import json
import sys
from pathlib import Path


def law_rows(path: Path) -> dict:
    return {r["claim"]: r for r in json.loads(Path(path).read_text()) if "asymptotic" in r}


def limit_text(r: dict) -> str:
    a = r["asymptotic"]
    return f"{a['value']:.5g} +- {a['three_sigma']:.2g}" if "value" in a else "no limit"


def agrees_text(r: dict) -> str:
    """Whether the similarity pulse agrees with the limit ("-" for a record without it)."""
    return str(r["similarity"]["agrees"]) if "similarity" in r else "-"


def main(paths) -> int:
    if len(paths) < 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    missing = [p for p in paths if not Path(p).is_file()]
    if missing:
        for p in missing:
            how = "; `make run-long` makes it" if "long" in Path(p).parts else ""
            print(f"bench/horizon.py: no file {p}{how}", file=sys.stderr)
        return 2
    try:
        runs = [law_rows(p) for p in paths]
    except (ValueError, KeyError, TypeError, AttributeError) as e:  # JSON, or JSON of another shape
        print(
            f"bench/horizon.py: {' or '.join(paths)}: not a results/verdicts.json ({type(e).__name__}: {e})",
            file=sys.stderr,
        )
        return 2
    print(f"{'claim':34s} " + " | ".join(f"{Path(p).parent.parent.name or p:>24s}" for p in paths))
    for claim in runs[0]:
        print(
            f"{claim:34s} "
            + " | ".join(
                f"{r[claim]['verdict']:4s} {limit_text(r[claim]):>19s} {agrees_text(r[claim]):>6s}" for r in runs
            )
        )
    for p, r in zip(paths[1:], runs[1:]):
        diff = [c for c in runs[0] if r[c]["verdict"] != runs[0][c]["verdict"]]
        print(f"{p}: {len(diff)} verdicts differ from {paths[0]}" + (f": {', '.join(diff)}" if diff else ""))
        diff = [c for c in runs[0] if agrees_text(r[c]) != agrees_text(runs[0][c])]
        print(f"{p}: {len(diff)} agrees values differ from {paths[0]}" + (f": {', '.join(diff)}" if diff else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
