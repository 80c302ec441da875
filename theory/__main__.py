"""Command line of the theory package.

    python -m theory claims [--json]     every registry claim: printed, computed, agrees
    python -m theory exact --n N [--json] the exact N-particle chain (units v0, 1/omega)
    python -m theory energy --n N [--json] the pulse's energy from the exact N-chain (theory.similarity)
    python -m theory flyoff --n N [--energy EPS | --energy-chain M] [--json]
                                          the chord law at the free end (theory.flyoff): every
                                          fly-off velocity down to the first negative one, the count
    python -m theory solitary --alpha A [--json]
                                          the discrete solitary wave of contacts F = k delta^A
                                          (theory.hertz): speed coefficient, widths, energy
                                          partition, and Nesterenko's compacton beside it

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


#: The largest chain the exact solver is asked for: its cost grows as about N^1.5
#: (bench/exact_solver.py), which bounds a command's time to minutes.
MAX_N = 20000


def _whole(text: str) -> int:
    """A whole number given as one ("1000") or in float notation ("1e15"), exact below 2^53 (ValueError else)."""
    try:
        return int(text)
    except ValueError:
        x = float(text)
        if not (x.is_integer() and abs(x) <= 2.0**53):
            raise ValueError(text) from None
        return int(x)


def _positive_int(text: str) -> int:
    try:
        n = _whole(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--n = {text!r}: allowed range [1, {MAX_N}], a whole number") from None
    if not 1 <= n <= MAX_N:
        raise argparse.ArgumentTypeError(
            f"--n = {n}: allowed range [1, {MAX_N}] (the exact solver's cost grows as about N^1.5: "
            "bench/exact_solver.py measures it)"
        )
    return n


#: The fly-off law's chain lengths: from the shortest checked against the exact solver to where
#: Ai^2 at the zero-velocity chord is still a normal float64.
FLYOFF_N = (13, 10**15)
#: The exact chain the fly-off command takes its energy from unless told: the one config.yaml's
#: similarity.exact_chain names (a test keeps them equal), so that the command and the report use
#: one energy (eps to 2e-5, about a second).
FLYOFF_ENERGY_CHAIN = 300


def _flyoff_n(text: str) -> int:
    lo, hi = FLYOFF_N
    try:
        n = _whole(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--n = {text!r}: allowed range [{lo}, {hi:.0e}], a whole number") from None
    if not lo <= n <= hi:
        raise argparse.ArgumentTypeError(
            f"--n = {n}: allowed range [{lo}, {hi:.0e}] ({lo} is the shortest chain the law is checked at "
            f"against the exact solver)"
        )
    return n


def _energy(text: str) -> float:
    try:
        eps = float(text)
    except ValueError:
        eps = float("nan")
    if not 0.0 < eps <= 0.5:  # NaN fails too: the pulse carries at most the impact's energy 1/2
        raise argparse.ArgumentTypeError(
            f"--energy = {text!r}: allowed range (0, 0.5], the pulse's energy in m v0^2 (finite)"
        )
    return eps


def _energy_chain(text: str, option: str = "--energy-chain") -> int:
    from .similarity import MIN_ENERGY_CHAIN

    try:
        n = _whole(text)
    except ValueError:
        n = None
    if n is None or not MIN_ENERGY_CHAIN <= n <= MAX_N:
        raise argparse.ArgumentTypeError(
            f"{option} = {text!r}: allowed range [{MIN_ENERGY_CHAIN}, {MAX_N}], a whole number (the energy sums "
            f"the rebounds of particles 1..N/2, at least {MIN_ENERGY_CHAIN // 2}; the exact solver's cost grows as "
            "about N^1.5)"
        )
    return n


def _alpha(text: str) -> float:
    from .hertz import ALPHA_RANGE

    lo, hi = ALPHA_RANGE
    try:
        alpha = float(text)
    except ValueError:
        alpha = float("nan")
    if not lo <= alpha <= hi:  # NaN fails too
        raise argparse.ArgumentTypeError(
            f"--alpha = {text!r}: allowed range [{lo:g}, {hi:g}] (the contact force k delta^alpha; "
            f"at alpha = 1 there is no solitary wave, and below {lo:g} it is wider than 20 particles)"
        )
    return alpha


def _flyoff(a) -> dict:
    """The chord law at N, with the energy it used."""
    from . import flyoff
    from .similarity import pulse_energy

    if a.energy is not None:
        energy = {"value": a.energy, "sigma": 0.0, "source": "--energy"}
    else:
        e = pulse_energy(a.energy_chain)
        energy = {"value": e["value"], "sigma": e["sigma"], "source": f"theory.exact, {a.energy_chain}-chain"}
    v = flyoff.flyoff_velocities(a.n, energy["value"])
    scale = a.n ** (-flyoff.AMPLITUDE_EXPONENT)
    return {
        "n": a.n,
        "energy": energy,
        "velocities": [
            {"depth": s, "particle": a.n - s, "v": float(x), "v_n_one_sixth": float(x * scale)} for s, x in enumerate(v)
        ],
        "count": int(np.sum(v > 0)),
        "end_velocity_coefficient": float(v[0] * scale),
        "continuous_count": flyoff.continuous_count(a.n),
        "count_local_exponent": flyoff.count_local_exponent(a.n),
    }


def differing_entries(entry: dict, value) -> list[int]:
    """For a claim that is a list, the indices (from 0) whose recomputed value differs from the
    printed one beyond its rounding; empty for a single number."""
    from .registry import holds

    printed = np.asarray(entry["printed"], float)
    if printed.ndim == 0:
        return []
    value = np.asarray(value, float)
    kinds = np.broadcast_to(np.asarray(entry.get("relation", {}).get("kind", "within")), printed.shape)
    one = [
        {**entry, "printed": float(p), "relation": {**entry.get("relation", {}), "kind": str(k)}}
        for p, k in zip(printed, kinds)
    ]
    if "relation" not in entry:
        one = [{k: v for k, v in e.items() if k != "relation"} for e in one]
    return [i for i, (e, v) in enumerate(zip(one, value)) if not holds(e, v)]


def main(argv=None) -> int:
    p = _Parser(prog="python -m theory")
    sub = p.add_subparsers(dest="cmd", required=True, parser_class=_Parser)
    c = sub.add_parser("claims", help="every claim of the registry, recomputed")
    c.add_argument("--json", action="store_true")
    e = sub.add_parser("exact", help="exact solution of an N-particle chain")
    e.add_argument("--n", type=_positive_int, required=True)
    e.add_argument("--json", action="store_true")
    ch = sub.add_parser(
        "chains", help="final velocities of exact N-chains (theory.exact), as JSON, for the jobs that compare with them"
    )
    ch.add_argument("--n", type=_positive_int, nargs="+", required=True)
    g = sub.add_parser("energy", help="the pulse's energy eps from the exact N-chain's rebounds (similarity, step 6)")
    g.add_argument("--n", type=lambda text: _energy_chain(text, "--n"), required=True)
    g.add_argument("--json", action="store_true")
    f = sub.add_parser("flyoff", help="the chord law at the free end of an N-chain (theory.flyoff)")
    f.add_argument("--n", type=_flyoff_n, required=True)
    src = f.add_mutually_exclusive_group()
    src.add_argument("--energy", type=_energy, help="the pulse's energy in m v0^2 (default: from the exact chain)")
    src.add_argument(
        "--energy-chain",
        type=_energy_chain,
        default=FLYOFF_ENERGY_CHAIN,
        help=f"the exact chain the energy comes from (default {FLYOFF_ENERGY_CHAIN})",
    )
    f.add_argument("--json", action="store_true")
    w = sub.add_parser("solitary", help="the discrete solitary wave of contacts k delta^alpha (theory.hertz)")
    w.add_argument("--alpha", type=_alpha, required=True)
    w.add_argument("--json", action="store_true")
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
            for entry, r in zip(claims(), rows):
                comp = np.round(np.asarray(r["computed"], float), 6)
                where = differing_entries(entry, r["computed"])
                print(
                    f"{'agrees  ' if r['agrees'] else 'DIFFERS '} {r['id']:34s} printed {r['printed']} "
                    f"computed {comp.tolist()}" + (f"; differs at entries {where}" if where else "")
                )
    elif a.cmd == "flyoff":
        out = _flyoff(a)
        if a.json:
            print(json.dumps(out))
        else:
            e = out["energy"]
            print(f"N = {a.n}: the chord law at eps = {e['value']!r} ({e['source']})")
            print("  depth  particle             v    v N^(1/6)")
            for r in out["velocities"]:
                print(f"  {r['depth']:5d}  {r['particle']:8d}  {r['v']:12.6g}  {r['v_n_one_sixth']:11.6g}")
            print(
                f"count {out['count']} (continuous {out['continuous_count']:.4g}, local exponent "
                f"{out['count_local_exponent']:.4f}); v(N) N^(1/6) = {out['end_velocity_coefficient']:.6f}"
            )
    elif a.cmd == "solitary":
        from .hertz import summary

        out = summary(a.alpha)
        if a.json:
            print(json.dumps(out))
        else:
            d, c = out["discrete"], out["compacton"]
            print(f"alpha = {a.alpha:g} ({out['units']}): c = C v_max^{out['speed_exponent']:.6g}")
            print(f"  virial identity <K>/<U> = (alpha+1)/2 = {out['virial_ratio']:.6g}")
            for name, x in (("discrete wave", d), ("Nesterenko compacton", c)):
                widths = ", ".join(f"{v:.6g} above {f} of the crest" for f, v in x["widths"].items())
                print(f"  {name:21s} C = {x['speed_coefficient']:.10g}; width {widths}")
            print(f"  discrete wave: <K>/<U> = {d['energy_partition']:.12g} from its profile; {d['method']}")
    elif a.cmd == "chains":
        from .exact import exact_chain

        chains = [{"n": n, "final_velocities": exact_chain(n).final_velocities.tolist()} for n in sorted(set(a.n))]
        print(json.dumps({"source": "theory.exact", "chains": chains}))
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
            print(f"detach times (each particle after its last contact) {np.round(sol.detach_times, 6).tolist()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
