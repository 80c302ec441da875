"""The claims registry (theory/claims.toml) and the theory function of each claim.

The printed values in the registry are references only: every ``THEORY`` function
recomputes its claim from first principles.
"""

from __future__ import annotations

import importlib
import pkgutil
import tomllib
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from . import flyoff, pulse, wave
from .exact import exact_chain, solve_chain
from .modes import eigenfrequencies, impact_coefficients, to_modes
from .profile import initial_pulse
from .registrar import EXACT_SOLUTION, THEORY, exact_solution, model

# Every module of theory/ files its claims' functions in THEORY (``@model``, ``@exact_solution``)
# as it loads, and each is loaded here: a new kind's theory module needs no line of this file.
for _module in pkgutil.iter_modules([str(Path(__file__).parent)]):
    if not _module.name.startswith("_") and _module.name != "registry":
        importlib.import_module(f"{__package__}.{_module.name}")


@exact_solution
def t_star(n: int) -> float:
    """t*: contact 1-2 opens (Sec. III, zeta_1(t*) = zeta_2(t*)), units 1/omega."""
    return exact_chain(n).t_star


@exact_solution
def first_rebound_velocity(n: int) -> float:
    """eta_1(t*), particle 1's velocity after it detaches (Eq. 9), units v0."""
    return float(exact_chain(n).final_velocities[0])


@exact_solution
def final_velocities(n: int) -> list[float]:
    """Final velocity of every particle once all contacts are lost (Sec. III), units v0."""
    return exact_chain(n).final_velocities.tolist()


@exact_solution
def energy_share_last(n: int, last: int) -> float:
    """Share of the impact energy v0^2/2 carried by the last ``last`` particles (Sec. III)."""
    v = exact_chain(n).final_velocities
    return float(np.sum(v[-last:] ** 2))  # impact energy is 1/2 in units m = v0 = 1


@exact_solution
def eigenvalues(n: int) -> list[float]:
    """lambda_1..lambda_{n-1} of the free n-chain (Tables I and II)."""
    return eigenfrequencies(n)[1:].tolist()


def system_matrix(n: int) -> np.ndarray:
    """H of Eq. 3 for the n-chain with every contact closed, omega = 1: d/dt [u, v] = H [u, v],
    the upper right block the identity, the lower left minus the chain's Laplacian (free ends)."""
    lap = np.diag(np.r_[1.0, np.full(n - 2, 2.0), 1.0]) - np.eye(n, k=1) - np.eye(n, k=-1)
    return np.block([[np.zeros((n, n)), np.eye(n)], [-lap, np.zeros((n, n))]])


@exact_solution
def jacobian_roots(n: int) -> list[float]:
    """Eqs. 6-7: [the zero roots of H, the pairs of conjugate pure imaginary roots], from H's
    eigenvalues by numpy (not from theory.modes): a root is zero below 1e-6 (a double zero with one
    eigenvector, a 2x2 Jordan block, splits to about 1e-8 in float64), pure imaginary where its real
    part is below 1e-9 of omega."""
    roots = np.linalg.eigvals(system_matrix(n))
    zero = np.abs(roots) < 1e-6
    imaginary = ~zero & (np.abs(roots.real) < 1e-9)
    return [float(zero.sum()), float(np.sum(imaginary & (roots.imag > 0)))]


@exact_solution
def zero_roots_rigid_motion(n: int) -> float:
    """Sec. II: "The two zero roots represent the common rigid movement of the chain": H's null space
    (its one eigenvector of the zero root) and the vector the 2x2 Jordan block adds (H w = the null
    vector), each set against the rigid motion, every particle displaced alike (u = 1, v = 0) and
    every particle moving alike (u = 0, v = 1): the larger of 1 - |cos| of the two angles, zero when
    the zero roots are exactly the chain's common translation and drift."""
    h = system_matrix(n)
    _, sing, vt = np.linalg.svd(h)
    null = vt[-1]  # the right singular vector of the one zero singular value
    shift, drift = np.r_[np.ones(n), np.zeros(n)], np.r_[np.zeros(n), np.ones(n)]
    w = np.linalg.lstsq(h, null, rcond=None)[0]  # H w = null: the Jordan block's second vector
    w -= (w @ null) * null  # its part along the null vector is free

    def off(vec, rigid):
        return 1.0 - abs(vec @ rigid) / (np.linalg.norm(vec) * np.linalg.norm(rigid))

    return float(max(off(null, shift), off(w, drift)))


@exact_solution
def b_coefficients(n: int) -> list[float]:
    """b_ij of Eq. 11 (Table III), row by row."""
    return impact_coefficients(n).ravel().tolist()


@exact_solution
def ballistic_intercept(n: int, particle: int) -> float:
    """c in zeta_i(t) = c - |v_i| t after particle i's last detachment (Eqs. 9 and 10)."""
    sol = exact_chain(n)
    i = particle - 1
    return float(sol.final_displacements[i] - sol.final_velocities[i] * sol.t_end)


@exact_solution
def detachment_time(n: int, particle: int) -> float:
    """When particle i loses its last contact (Eq. 10 for i = 2), units 1/omega."""
    return float(exact_chain(n).detach_times[particle - 1])


@exact_solution
def t_star_difference(n_long: int, n_short: int) -> float:
    """t*(n_long) - t*(n_short) (Sec. IV)."""
    return t_star(n_long) - t_star(n_short)


@exact_solution
def last_velocity_at_t_star(n: int) -> float:
    """eta_n(t*): the last particle's velocity when particle 1 detaches (Sec. IV)."""
    sol = solve_chain(n, times=[t_star(n)])
    return float(sol.velocities[0, -1])


def second_particle_branch(n: int) -> tuple[float, np.ndarray, np.ndarray]:
    """Eq. 10's middle branch recomputed: after t* particles 2..n form one free cluster, so

        zeta_2(tau) = zeta_0 + V tau + sum_j phi_j(2) (q_j cos(l_j tau) + p_j sin(l_j tau) / l_j),

    with l_j the frequencies of the (n-1)-particle chain (Sec. III).  Returns the drift V
    (the cluster's centre-of-mass velocity), the amplitudes |phi_j(2)| sqrt(q_j^2 + (p_j/l_j)^2)
    and the frequencies l_j, j = 1..n-2, from the exact state at t*.
    """
    sol = solve_chain(n, times=[t_star(n)])
    u, v = sol.displacements[0, 1:], sol.velocities[0, 1:]
    q, p = to_modes(u), to_modes(v)
    m = n - 1
    lam = eigenfrequencies(m)
    j = np.arange(m)
    phi = np.cos(j * np.pi * 0.5 / m) * np.where(j == 0, np.sqrt(1.0 / m), np.sqrt(2.0 / m))
    amp = np.abs(phi[1:]) * np.hypot(q[1:], p[1:] / lam[1:])
    return float(v.mean()), amp, lam[1:]


@exact_solution
def eq10_drift_velocity(n: int) -> float:
    """The drift velocity of Eq. 10's middle branch: the (n-1)-cluster's centre of mass, units v0."""
    return second_particle_branch(n)[0]


@exact_solution
def eq10_amplitudes(n: int, printed_terms: int) -> list[float]:
    """Amplitudes of Eq. 10's middle branch, in the order of the cluster's frequencies.

    The (n-1)-particle cluster has n-2 oscillating modes; the paper prints ``printed_terms``
    (it uses the n-chain's frequencies), so the terms the cluster lacks are 0.
    """
    amp = second_particle_branch(n)[1]
    return np.concatenate([amp, np.zeros(max(0, printed_terms - amp.size))]).tolist()


@exact_solution
def eq10_frequencies(n: int) -> list[float]:
    """The frequencies of Eq. 10's middle branch: after t* particles 2..n form one free cluster of n - 1,
    whose modes are its n - 2 oscillating frequencies and its rigid drift (frequency 0, last)."""
    return [*eigenfrequencies(n - 1)[1:].tolist(), 0.0]


@model
def profile_amplitudes(n: int) -> list[float]:
    """A_j of Eqs. 15a-f."""
    return initial_pulse(n).amplitudes.tolist()


@model
def profile_s_coefficients(n: int) -> list[float]:
    """Coefficients of s(x) in Eq. 20: A_j lambda_j cos(lambda_j t*)."""
    p = initial_pulse(n)
    return (p.amplitudes * p.frequencies * np.cos(p.frequencies * p.t_star)).tolist()


@model
def profile_landmark(which: str) -> float:
    """x_f, x_b, x_max or g(x_max) of g(x) (Sec. VI, after Eq. 20)."""
    p = initial_pulse(7)
    return {"front": lambda: p.front, "rear": lambda: p.rear, "x_max": lambda: p.crest[0], "g_max": lambda: p.crest[1]}[
        which
    ]()


#: The exponents of Eqs. 33, 39-41 and Sec. VII by name; "none" for a law that tends to a constant.
EXPONENTS = {
    "amplitude": pulse.AMPLITUDE_EXPONENT,
    "width": pulse.WIDTH_EXPONENT,
    "momentum": pulse.MOMENTUM_EXPONENT,
    "rebound": pulse.REBOUND_EXPONENT,
    "flyoff_count": pulse.FLYOFF_EXPONENT,
    "flyoff_velocity": pulse.FLYOFF_VELOCITY_EXPONENT,
    "none": 0.0,
}


@model
def pulse_exponent(which: str) -> float:
    """The exponents of Eqs. 33, 39-41 and Sec. VII, derived from Eq. 32's a' ~ -a^7."""
    return EXPONENTS[which]


@model
def wave_coefficients(n: int) -> list[float]:
    """P_1..P_{n-1} of Eq. 18."""
    return wave.wave_coefficients(n).tolist()


@model
def laplacian_taylor(terms: int) -> list[float]:
    """The HSJ Taylor coefficients behind Eq. 19."""
    return wave.laplacian_taylor(terms).tolist()


@model
def equipartition_ratio(t: float) -> float:
    """KE/PE of the pulse V(x, t) on the lattice (Eq. 38)."""
    return pulse.equipartition_ratio(t)


@model
def rebound_first_particle_error(n: int, valid: int) -> float:
    """Largest 1 - eta(i)/v(i) over the first ``valid`` particles of an exact n-chain (Fig. 11).

    eta(i) is the exact rebound velocity, v(i) Eq. 40; ``valid`` keeps the far end's
    reflection out.  Returns the error at its maximum (the paper: the first particle).
    """
    eta = exact_chain(n).final_velocities[:valid]
    law = pulse.rebound_velocity(np.arange(1, valid + 1))
    return float(np.max(np.abs(1.0 - eta / law)))


@model
def flyoff_eq41_deviation(ns: list[int], exact: dict | None = None) -> float:
    """The largest deviation of the exact chains' fly-off velocities v N^(1/6) from Eq. 41 over
    the chain lengths ``ns`` (Fig. 12; theory.pulse.flyoff_eq41_deviation), units v0.  ``exact``:
    the chains' final velocities, {N: v}, where a job was handed them (theory chains); else
    each chain is solved here."""
    return max(pulse.flyoff_eq41_deviation(flyoff.exact_flyoff(n, exact), n) for n in ns)


def judged_by_theory_alone(entry: dict) -> bool:
    """Whether no scene measures the claim: neither an observable nor a pair of measured laws."""
    return not {"observable", "derived", "across"} & set(entry)


def law_claims(kinds) -> list[str]:
    """The law claims (entries with ``limit``) measured by scenes of the given kinds, in registry
    order: each has a compensated figure (analysis.paths.limit_figure)."""
    kinds = set(kinds)
    return [c["id"] for c in claims() if "limit" in c and c.get("scene") in kinds and "observable" in c]


def is_exact_solution(entry: dict) -> bool:
    """Whether the claim's theory value is the chain's exact solution (EXACT_SOLUTION)."""
    return entry["theory"] in EXACT_SOLUTION


@lru_cache(maxsize=1)
def _load() -> tuple:
    text = resources.files(__package__).joinpath("claims.toml").read_text()
    entries = tuple(tomllib.loads(text)["claim"])
    check_relations(entries)
    return entries


def claims() -> list[dict]:
    """Every registry entry, as dicts (copies)."""
    return [dict(c) for c in _load()]


def claim(claim_id: str) -> dict:
    for c in _load():
        if c["id"] == claim_id:
            return dict(c)
    raise KeyError(f"no claim {claim_id!r} in the registry")


def rounding(entry: dict):
    """Half a unit of the printed value's last digit (elementwise for significant figures); for a
    relation (``relation``), the bound its words were read as (0 for an inequality)."""
    if "relation" in entry:
        return float(entry["relation"].get("bound", 0.0))
    if "decimals" in entry:
        return 0.5 * 10.0 ** (-entry["decimals"])
    p = np.abs(np.asarray(entry["printed"], float))
    exp = np.floor(np.log10(np.where(p > 0, p, 1.0)))
    return 0.5 * 10.0 ** (exp - (entry["significant"] - 1))


def compute(entry: dict, which: str = "theory", **scene_args):
    """The theory value of one claim (a float or a list of floats): at the paper's ``args``, or with
    the arguments its ``scene_args`` names set by the scene that measures it.  ``which="continuum"``:
    the continuum's value its ``continuum`` names instead (Nesterenko's wave for the Hertz chain)."""
    unknown = set(scene_args) - set(entry.get("scene_args", {}))
    if unknown:
        raise KeyError(f"claim {entry['id']}: no scene argument {sorted(unknown)}")
    return THEORY[entry[which]](**{**entry.get("args", {}), **scene_args})


#: The relations a claim can state about its one number x against the printed p (``relation.kind``):
#: "within" |x - p| <= bound (the bound the words are read as, in place of the printed rounding),
#: "less" x < p, "greater" x > p, "outside" |x - p| > bound (a change the words say there is); a list
#: of kinds, one per element of a list-valued claim.
RELATIONS = ("within", "less", "greater", "outside")


def check_relations(entries) -> None:
    """Refuse a claim whose relation has a kind not in RELATIONS, naming claim, kind and the kinds
    allowed: ``holds`` would read an unknown kind as "within"."""
    for entry in entries:
        if "relation" in entry:
            kind = entry["relation"].get("kind")
            for k in kind if isinstance(kind, list) else [kind]:
                if k not in RELATIONS:
                    raise ValueError(f"claim {entry['id']}: relation kind {k!r}: allowed {', '.join(RELATIONS)}")


def difference(entry: dict, value):
    """value - printed, reduced into [-m/2, m/2) for a claim compared modulo m (``modulo``: a phase)."""
    d = np.asarray(value, float) - np.asarray(entry["printed"], float)
    if "modulo" in entry:
        m = float(entry["modulo"])
        d = np.mod(d + m / 2, m) - m / 2
    return d


def holds(entry: dict, value, margin=0.0) -> bool:
    """Whether ``value`` supports the printed statement with ``margin`` to spare (3 sigma of its
    estimate, or 0 for theory): within the printed rounding (or a relation's bound) plus the margin,
    or, for an inequality, beyond the printed threshold by more than the margin."""
    d = difference(entry, value)
    kind = np.broadcast_to(np.asarray(entry.get("relation", {}).get("kind", "within")), d.shape)
    margin = np.asarray(margin, float)
    bound = np.asarray(rounding(entry), float)
    within = np.abs(d) <= bound * (1 + 1e-9) + margin
    outside = np.abs(d) > bound + margin  # the opposite of within (``opposite``)
    met = np.where(kind == "less", d + margin < 0, np.where(kind == "greater", d - margin > 0, within))
    return bool(np.all(np.where(kind == "outside", outside, met)))


def opposite(entry: dict) -> dict:
    """The claim that its relation fails: an inequality flipped, a bound |x - p| <= b turned into
    |x - p| > b (holds with a margin when the value lies beyond the bound by more than it)."""
    r = entry["relation"]
    flip = {"less": "greater", "greater": "less", "within": "outside", "outside": "within"}
    kinds = [flip[k] for k in r["kind"]] if isinstance(r["kind"], list) else flip[r["kind"]]
    return {**entry, "relation": {**r, "kind": kinds}}


def relation_words(entry: dict) -> str:
    """The statement a relation claim judges, as a formula in x (its one number)."""
    r, p = entry["relation"], entry["printed"]
    if isinstance(r["kind"], list):  # one relation per element: x_1, x_2, ...
        sign = {"less": "<", "greater": ">"}
        return ", ".join(f"x_{i + 1} {sign[k]} {q:.4g}" for i, (k, q) in enumerate(zip(r["kind"], p)))
    size = "|x|" if p == 0 else f"|x - {p:g}|"
    bound = f"{r.get('bound', 0.0):g}"
    words = {
        "less": f"x < {p:g}",
        "greater": f"x > {p:g}",
        "within": f"{size} <= {bound}",
        "outside": f"{size} > {bound}",
    }
    return words[r["kind"]]


def agrees(entry: dict, value) -> bool:
    """Whether a value rounds to the printed one, element by element (or satisfies its relation)."""
    return holds(entry, value)
