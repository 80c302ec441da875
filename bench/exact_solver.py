"""Benchmark: wall time of the exact event-driven solver against N (target: N = 2000 in <= 60 s).

    .venv/bin/python bench/exact_solver.py [N ...]

Prints N, seconds, events, and the energy and momentum errors.  Figures, not a test.
"""

import sys
import time

from theory.exact import solve_chain


def main(sizes):
    print(f"{'N':>6} {'seconds':>9} {'events':>7} {'energy err':>11} {'momentum err':>13} {'s/N':>9}")
    for n in sizes:
        t0 = time.perf_counter()
        sol = solve_chain(n)
        dt = time.perf_counter() - t0
        v = sol.final_velocities
        print(
            f"{n:6d} {dt:9.2f} {len(sol.events):7d} {abs(0.5 * (v**2).sum() - 0.5):11.2e} "
            f"{abs(v.sum() - 1):13.2e} {dt / n:9.2e}"
        )


#: The longest chain this bench solves: the solver's events grow as N^2 (minutes beyond this).
MAX_N = 100_000


def chain_lengths(args) -> list[int]:
    """The N given (positive whole numbers), or SystemExit naming the first that is not one."""
    out = []
    for a in args:
        try:
            n = int(a)
        except ValueError:
            n = 0
        if not 1 <= n <= MAX_N:
            sys.exit(f"bench/exact_solver.py: N = {a!r}: allowed: a whole number in [1, {MAX_N}]")
        out.append(n)
    return out


if __name__ == "__main__":
    main(chain_lengths(sys.argv[1:]) or [100, 250, 500, 1000, 2000])
