"""The chord law (theory.flyoff) against the measured fly-off: the ``similarity`` records of the
claims it predicts at finite N, and the curves their figures draw.

Three claims compare finite-N numbers instead of a limit (registry ``similarity`` names them):

- ``chord_counts`` (flyoff.count_coefficient): the law's count at every N the run measures, full
  chains and window; ``agrees`` when every measured count is within one particle of it.
- ``chord_count_exponent`` (flyoff.count_exponent): the law's counts at the same N read by the
  same estimator as LAMMPS's (the local exponents' mean over the same tail,
  analysis.fitting.limits.series_tail_mean); ``agrees`` within the combined 3 sigma.
- ``chord_velocities`` (Fig. 12): the largest deviation of the measured v N^(1/6) from the law;
  ``agrees`` when it is within LAMMPS's 3 sigma plus the law's own lattice error at that N,
  measured against theory.exact.

The law's values at finite N (registry ``finite_n``: a function of theory.flyoff) are drawn as
curves on the laws' compensated figures and named in their notes.
"""

from __future__ import annotations

import inspect

import numpy as np

from analysis.fitting import COVERAGE, limits
from analysis.judging.decisions import fmt_number, max_abs
from analysis.observables.measured import COUNT_ROUNDING_SIGMA
from analysis.observables.pulse_reading import flyoff_velocities
from analysis.records.files import read_json
from theory import flyoff, similarity

#: The longest chain theory.exact is asked for here (its cost grows as about N^1.2: 12 s at 2000).
EXACT_REACH = 2000
#: Points of a law's curve on a figure, log-spaced over the measured range.
CURVE_POINTS = 60


def needs_energy(name: str) -> bool:
    """Whether the ``finite_n`` function of theory.flyoff takes the pulse's energy (the velocities
    do; the count does not, step 6)."""
    return "energy" in inspect.signature(getattr(flyoff, name)).parameters


def exact_chain_lengths(entries: list[dict], ns) -> list[int]:
    """The chains, of lengths ``ns``, whose exact solutions a scene's comparison reads: those up to
    EXACT_REACH, where one of its claims (``entries``) sets the chord law beside the exact chain."""
    if not any(e.get("similarity") in ("chord_counts", "chord_velocities") for e in entries):
        return []
    return sorted(int(n) for n in ns if n <= EXACT_REACH)


def exact_chains_of(content) -> dict:
    """{N: final velocities} of what ``python -m theory chains`` writes, parsed (ValueError when it
    is not that: a chain without its N velocities, a missing key)."""
    try:
        chains = {int(c["n"]): np.asarray(c["final_velocities"], dtype=float) for c in content["chains"]}
    except (KeyError, TypeError, ValueError) as e:
        raise ValueError(f"not the exact chains python -m theory chains writes ({e})") from None
    short = [n for n, v in chains.items() if v.shape != (n,)]
    if short:
        raise ValueError(f"not the exact chains python -m theory chains writes (N = {short} lack velocities)")
    return chains


class ExactChainsError(ValueError):
    """The exact chains' file a job was handed (``python -m theory chains``'s) is at fault: it
    cannot be read, or lacks a chain a scene needs.  The job names it and removes it, so that the
    next run makes it again."""


def read_exact_chains(path) -> dict:
    """{N: final velocities} of a file ``python -m theory chains`` wrote (ExactChainsError naming it)."""
    try:
        content = read_json(path)
    except (OSError, ValueError) as e:  # json.JSONDecodeError is a ValueError
        raise ExactChainsError(f"{path}: not the exact chains python -m theory chains writes ({e})") from None
    try:
        return exact_chains_of(content)
    except ValueError as e:
        raise ExactChainsError(f"{path}: {e}") from None


def finite_n(name: str, n: float, energy: float | None) -> float:
    """The chord law's value at finite N of the registry's ``finite_n`` function of theory.flyoff
    (``energy`` for the functions that take it)."""
    f = getattr(flyoff, name)
    return float(f(n, energy) if needs_energy(name) else f(n))


def curve(name: str, lo: float, hi: float, energy: float | None) -> list[list[float]]:
    """[N, value] of the chord law's ``finite_n`` function, log-spaced over [lo, hi]."""
    ns = np.geomspace(lo, hi, CURVE_POINTS)
    return [ns.tolist(), [finite_n(name, n, energy) for n in ns]]


def approach(entry: dict) -> dict | None:
    """How theory says a law's local series approaches its limit (analysis.fitting.limits.extrapolate's
    ``approach``), for the entries whose ``finite_n`` function theory.flyoff.APPROACH describes."""
    name = entry.get("finite_n")
    if name not in flyoff.APPROACH:
        return None
    form, limit = flyoff.APPROACH[name]
    return {
        "at": lambda n: finite_n(name, n, None),
        "limit": limit,
        "form": form,
        "name": f"the chord law (theory.flyoff.{name})",
    }


def exact_counts(ns, exact: dict | None = None) -> list[list[int]]:
    """[N, count] of the exact solver's fly-off for every N it reaches (EXACT_REACH); ``exact``:
    the chains' final velocities where the job was handed them (theory.flyoff.exact_flyoff)."""
    return [[int(n), int(flyoff.exact_flyoff(n, exact).size)] for n in sorted(ns) if n <= EXACT_REACH]


def _energy_fields(energy: dict) -> dict:
    return {
        "energy": energy["value"],
        "energy_three_sigma": COVERAGE * energy["sigma"],
        "energy_source": energy["source"],
    }


def counts_similarity(entry: dict, measured: dict, exact: list, energy: dict) -> dict:
    """``chord_counts``: the law's count at every measured N; ``measured`` is source -> (N, count)."""
    rows, worst = {}, 0
    for source, (ns, counts) in measured.items():
        rows[source] = [[int(n), int(round(c)), flyoff.flyoff_count(int(n))] for n, c in zip(ns, counts)]
        worst = max([worst] + [abs(m - law) for _, m, law in rows[source]])
    n_max = max(r[0] for rs in rows.values() for r in rs)
    value = flyoff.flyoff_count(n_max) / n_max**similarity.WIDTH_EXPONENT
    agrees = worst <= 1
    where = "; ".join(
        f"{source}: N = {', '.join(str(r[0]) for r in rs)} give {', '.join(str(r[1]) for r in rs)} against "
        f"{', '.join(str(r[2]) for r in rs)}"
        for source, rs in rows.items()
    )
    exact_words = (
        f" theory.exact gives {', '.join(str(c) for _, c in exact)} at N = {', '.join(str(n) for n, _ in exact)}."
        if exact
        else ""
    )
    return {
        "value": float(value),
        "three_sigma": 0.0,
        "sigma": 0.0,
        **_energy_fields(energy),
        "law": entry["similarity"],
        "counts": rows,
        "exact": exact,
        "largest_difference": int(worst),
        "agrees": bool(agrees),
        "note": (
            f"The chord law (theory.flyoff) counts the particles that fly off at every N measured ({where}): "
            + ("every count is within one particle of it." if agrees else f"they differ by up to {worst} particles.")
            + exact_words
            + f" Its count / N^(1/3) is {value:.4g} at N = {n_max} and grows as (ln N)^(2/3) without a limit "
            f"({flyoff.count_coefficient(1e9):.3g} at N = 10^9), so no constant coefficient exists."
        ),
    }


def exponent_similarity(entry: dict, asymptotic: dict, raw: list, energy: dict) -> dict:
    """``chord_count_exponent``: the law's counts at the N of ``raw`` (the source's [N, count,
    sigma]) read by LAMMPS's own estimator over the same tail, against LAMMPS's tail mean."""
    ns = np.asarray(raw[0], float)
    counts = np.array([flyoff.continuous_count(n) for n in ns])
    sigma = None if raw[2] is None else np.full(ns.size, COUNT_ROUNDING_SIGMA)
    law = limits.series_tail_mean(*limits.local_exponents(ns, counts, sigma))
    measured = asymptotic.get("tail_mean") or (
        {"value": asymptotic["value"], "sigma": asymptotic["sigma"], "range": asymptotic["range"]}
        if "value" in asymptotic
        else None
    )
    rec = {
        "value": law["value"],
        "three_sigma": 0.0,
        "sigma": 0.0,
        **_energy_fields(energy),
        "law": entry["similarity"],
        "range": law["range"],
    }
    limit = flyoff.APPROACH[entry["finite_n"]][1]
    band = COVERAGE * measured["sigma"] if measured else 0.0
    reach = _within(limit, band)
    logs = (
        f"The chord law's local exponent approaches {limit:.4g} only logarithmically, as 1/ln N: "
        f"{flyoff.count_local_exponent(1e4):.3f} at N = 10^4, {flyoff.count_local_exponent(1e9):.3f} at 10^9"
        + (f"; it comes within the 3 sigma {band:.2g} of it only from N = {reach:.2g}." if reach else ".")
    )
    if measured is None:
        rec.update(
            agrees=False,
            note=f"The chord law gives {law['value']:.4g} over {law['range']}; "
            f"LAMMPS measures no tail to compare it with. {logs}",
        )
        return rec
    combined = float(measured["sigma"])
    agrees = abs(measured["value"] - law["value"]) <= COVERAGE * combined
    rec.update(
        agrees=bool(agrees),
        combined_three_sigma=COVERAGE * combined,
        measured=measured,
        note=(
            f"The chord law's counts read the same way give {law['value']:.4g} over {law['range']}; LAMMPS's "
            f"{measured['value']:.4g} +- {COVERAGE * combined:.2g} over {measured['range']} "
            + ("agrees." if agrees else f"disagrees by {measured['value'] - law['value']:.3g}.")
            + f" {logs}"
        ),
    )
    return rec


def _within(limit: float, band: float) -> float | None:
    """The N beyond which the chord law's local exponent lies within ``band`` of ``limit`` (it falls
    monotonically), or None above N = 10^300."""
    from scipy.optimize import brentq  # lazy: the Snakefile's parse imports this module, not it

    lo, hi = 1e2, 1e300
    f = lambda ln: flyoff.count_local_exponent(np.exp(ln)) - limit - band  # noqa: E731
    if band <= 0 or f(np.log(hi)) > 0:
        return None
    if f(np.log(lo)) <= 0:
        return lo
    return float(np.exp(brentq(f, np.log(lo), np.log(hi), xtol=1e-6)))


def flyoff_record(runs: dict, exact: dict | None = None) -> dict:
    """What Fig. 12's comparison needs of a scene's runs (``runs``: N -> run at dt), kept in its
    record by the compare job: every N's fly-off velocities from LAMMPS and, up to EXACT_REACH,
    from the exact solver (theory.exact; ``exact``, where the job was handed the chains), in chain
    order."""
    ns = sorted(runs)
    return {
        "n": [int(n) for n in ns],
        "lammps": [flyoff_velocities(runs[n]).tolist() for n in ns],
        "exact": [flyoff.exact_flyoff(n, exact).tolist() if n <= EXACT_REACH else None for n in ns],
    }


def velocities_similarity(entry: dict, record: dict, energy: dict) -> dict:
    """``chord_velocities``: the largest deviation of the measured fly-off v N^(1/6) (the record's
    ``flyoff``, flyoff_record) from the chord law, N by N, against LAMMPS's 3 sigma plus the law's
    own error at that N (its deviation from the exact chain; beyond EXACT_REACH, the error at the
    longest exact chain measured, an upper bound since it falls with N)."""
    eps, fly = energy["value"], record["flyoff"]
    sigma = max_abs(record["uncertainty"])
    rows, lattice_at_reach = [], None
    for n, measured, exact in zip(fly["n"], fly["lammps"], fly["exact"]):
        dev = flyoff.law_deviation(measured, n, eps)
        if exact is not None:
            lattice = lattice_at_reach = flyoff.law_deviation(exact, n, eps)
        else:
            lattice = lattice_at_reach if lattice_at_reach is not None else flyoff.lattice_error(EXACT_REACH, eps)
        rows.append([int(n), dev, lattice, bool(dev <= COVERAGE * sigma + lattice)])
    value = max(r[1] for r in rows)
    agrees = all(r[3] for r in rows)
    per_n = "; ".join(f"N = {n}: {fmt_number(d, 3)} (law's own {fmt_number(lat, 2)})" for n, d, lat, _ in rows)
    return {
        "value": float(value),
        "three_sigma": 0.0,
        "sigma": 0.0,
        **_energy_fields(energy),
        "law": entry["similarity"],
        "per_n": rows,
        "agrees": bool(agrees),
        "combined_three_sigma": COVERAGE * sigma,
        "note": (
            f"The chord law (theory.flyoff) lies {fmt_number(value, 3)} from the measured v N^(1/6) at most "
            f"({per_n}); "
            + (
                "within LAMMPS's 3 sigma plus the law's own lattice error at every N: agrees."
                if agrees
                else f"beyond LAMMPS's 3 sigma {COVERAGE * sigma:.2g} plus the law's own error: disagrees."
            )
        ),
    }


def finite_n_words(entry: dict, n: float, measured: float | None, energy: float) -> str:
    """A sentence on the law's value at the largest N measured, beside the limit."""
    value = finite_n(entry["finite_n"], n, energy)
    return (
        f"At N = {n:.3g} the chord law gives {value:.5g}"
        + (f" (LAMMPS's local value {measured:.5g})" if measured is not None else "")
        + "."
    )
