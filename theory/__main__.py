"""Command line of the theory package.

    python -m theory claims [--json]     every registry claim: printed, computed, agrees
    python -m theory exact --n N [--json] the exact N-particle chain (units v0, 1/omega)
    python -m theory energy --n N [--json] the pulse's energy from the exact N-chain (theory.similarity)

Bad arguments give a one-line message and exit code 2.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        print(f"python -m theory: {message}", file=sys.stderr)
        raise SystemExit(2)


#: The largest chain the exact solver is asked for: its cost grows as about N^1.5 (N = 2000
#: takes 20 s, bench/exact_solver.py), so 20000 is about ten minutes.
MAX_N = 20000


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--n = {text!r}: allowed range [1, {MAX_N}], a whole number") from None
    if not 1 <= n <= MAX_N:
        raise argparse.ArgumentTypeError(
            f"--n = {n}: allowed range [1, {MAX_N}] (the exact solver's cost grows "
            f"as about N^1.5: N = 2000 takes 20 s here)"
        )
    return n


def main(argv=None) -> int:
    p = _Parser(prog="python -m theory")
    sub = p.add_subparsers(dest="cmd", required=True, parser_class=_Parser)
    c = sub.add_parser("claims", help="every claim of the registry, recomputed")
    c.add_argument("--json", action="store_true")
    e = sub.add_parser("exact", help="exact solution of an N-particle chain")
    e.add_argument("--n", type=_positive_int, required=True)
    e.add_argument("--json", action="store_true")
    g = sub.add_parser("energy", help="the pulse's energy eps from the exact N-chain's rebounds (similarity, step 6)")
    g.add_argument("--n", type=_positive_int, required=True)
    g.add_argument("--json", action="store_true")
    a = p.parse_args(argv)

    if a.cmd == "claims":
        from .registry import agrees, claims, compute

        rows = []
        for entry in claims():
            value = compute(entry)
            rows.append(
                {
                    "id": entry["id"],
                    "where": entry["where"],
                    "printed": entry["printed"],
                    "computed": value,
                    "agrees": agrees(entry, value),
                    **({"hsj": entry["hsj"]} if "hsj" in entry else {}),
                }
            )
        if a.json:
            print(json.dumps(rows, indent=1))
        else:
            for r in rows:
                comp = np.round(np.asarray(r["computed"], float), 6)
                print(
                    f"{'agrees  ' if r['agrees'] else 'DIFFERS '} {r['id']:34s} printed {r['printed']} "
                    f"computed {comp.tolist()}"
                )
    elif a.cmd == "energy":
        from .similarity import pulse_energy

        try:
            out = pulse_energy(a.n)
        except ValueError as err:
            p.error(f"--n = {a.n}: {err}")
        if a.json:
            print(json.dumps(out))
        else:
            print(f"eps = {out['value']!r} +- {out['sigma']:.2g} (one sigma): {out['method']}")
    else:
        from .exact import solve_chain

        sol = solve_chain(a.n)
        out = {
            "n": a.n,
            "final_velocities": sol.final_velocities.tolist(),
            "detach_times": sol.detach_times.tolist(),
            "t_star": sol.t_star,
        }
        if a.json:
            print(json.dumps(out))
        else:
            print(f"n = {a.n}: t* = {sol.t_star!r}; final velocities {np.round(sol.final_velocities, 6).tolist()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
