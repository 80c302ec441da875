"""The paper's qualitative and secondary statements, each reduced to one number (Secs. III-VI).

A statement such as "becomes negative", "at its maximum", "almost zero" or "agree well" is judged
as a relation on one number (theory/claims.toml, ``relation``): each function here computes that
number from first principles, named after what it measures and citing the sentence it checks.
Units: omega = v0 = 1, positions in particle indices.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from . import flyoff, pulse, wave
from .exact import exact_chain, solve_chain
from .modes import eigenfrequencies, impact_coefficients
from .profile import fitted_amplitudes, initial_pulse, phase
from .registrar import exact_solution, model

# ------------------------------------------------------------------ Sec. III: the peeling order


def motion_pieces(events: list, n: int) -> np.ndarray:
    """How many pieces each particle's motion has (Sec. III: "a piecewise function with four
    parts"): one per cluster the particle belongs to, from the chain of n to its last, counted from
    the contact events [(time, contact, "open"|"close"), ...] in time order."""
    bonded = np.ones(n - 1, bool)
    pieces = np.ones(n, int)
    for _, c, kind in sorted(events):
        bonded[c] = kind == "close"
        # the event changes the cluster of every particle connected to either side of contact c
        lo = c
        while lo > 0 and bonded[lo - 1]:
            lo -= 1
        hi = c + 1
        while hi < n - 1 and bonded[hi]:
            hi += 1
        pieces[lo : hi + 1] += 1
    return pieces


def peeling_mismatches(pieces) -> int:
    """Particles i = 1..n-1 whose motion does not have i + 1 pieces (Sec. III: particle 1 two parts,
    particle 2 three, "the third ... four parts, and the fourth ... five parts, etc."): 0 when the
    particles leave one at a time from the impact end.  The last particle leaves with the one
    before it, when their contact opens, so the rule stops at n - 1."""
    pieces = np.asarray(pieces)
    i = np.arange(1, pieces.size)
    return int(np.count_nonzero(pieces[:-1] != i + 1))


@exact_solution
def peeling_order(n: int) -> int:
    """Sec. III's peeling order in the exact n-chain: particles whose piece count is not i + 1."""
    sol = exact_chain(n)
    return peeling_mismatches(motion_pieces(sol.events, n))


# ---------------------------------------------------------- Sec. IV and Fig. 4: the tenth particle


def tenth_particle_velocities(velocities: dict) -> tuple[np.ndarray, np.ndarray]:
    """(N, final velocity of particle 10) for the chains N >= 10 of {N: final velocities}."""
    ns = np.array(sorted(n for n in velocities if n >= 10))
    return ns, np.array([velocities[n][9] for n in ns], float)


def exact_final_velocities(chain_lengths) -> dict:
    return {int(n): exact_chain(int(n)).final_velocities for n in chain_lengths}


def tenth_maximum_margin(ns, v) -> float:
    """Fig. 4: "if N = 10 ... the velocity of the tenth particle will get positive maximum": v(10)
    less the largest v(N) of the longer chains (positive when N = 10 is the maximum)."""
    ns, v = np.asarray(ns), np.asarray(v, float)
    return float(v[ns == 10][0] - np.max(v[ns > 10]))


def tenth_decrease_to_negative(ns, v) -> float:
    """Fig. 4: "the positive velocity of such particle will decrease and finally become negative":
    the largest of the successive changes v(N+1) - v(N) while v(N) > 0 and of the last v (negative
    when it falls at every step while positive and ends below zero)."""
    v = np.asarray(v, float)
    steps = np.diff(v)[v[:-1] > 0]
    return float(max(np.max(steps, initial=-np.inf), v[-1]))


def tenth_rebound_settling(ns, v) -> float:
    """Fig. 4: "the absolute value of the rebounding velocity will increase with the length of the
    chain and get a limit value": the largest fall of |v| between successive rebounding chains, or
    the last change |v(N_max) - v(N_max - 1)| if larger (near zero when |v| grows to a limit)."""
    v = np.asarray(v, float)
    neg = np.flatnonzero(v < 0)
    falls = np.abs(v[neg[:-1]]) - np.abs(v[neg[:-1] + 1])
    return float(max(np.max(falls, initial=-np.inf), abs(v[-1] - v[-2])))


def half_wavelength(n) -> float:
    """Half the pulse's wavelength when it reaches the end of an N-chain (Eq. 34 at omega t = N)."""
    return 0.5 * pulse.wavelength_coefficient() * float(n) ** pulse.WIDTH_EXPONENT


def tenth_sign_change_gap(ns, v) -> float:
    """Sec. IV, Fig. 4: particle 10 moves forward "if the distance between the tenth particle and the
    end of the chain is smaller than half-wavelength": the distance N - 10 where its final velocity
    changes sign (linear between the chains) less the half-wavelength there (0 if they agree)."""
    ns, v = np.asarray(ns, float), np.asarray(v, float)
    k = np.flatnonzero((v[:-1] > 0) & (v[1:] <= 0))[0]
    n0 = ns[k] + v[k] / (v[k] - v[k + 1]) * (ns[k + 1] - ns[k])
    return float((n0 - 10.0) - half_wavelength(n0))


def tenth_beyond_wavelength_deviation(ns, v) -> float:
    """Sec. IV: "when the distance ... is greater than a complete wavelength, the limit value of the
    rebounding velocity will be reached": the largest |v(N) - v(N_max)| over the chains N < N_max
    whose distance N - 10 exceeds the wavelength at omega t = N (Eq. 34)."""
    ns, v = np.asarray(ns), np.asarray(v, float)
    far = (ns - 10 > 2 * np.array([half_wavelength(n) for n in ns])) & (ns < ns[-1])
    if not far.any():
        raise ValueError(f"no chain of {ns.tolist()} is a wavelength longer than 10 particles, short of the last")
    return float(np.max(np.abs(v[far] - v[-1])))


#: Fig. 4's statements, each a measure of (N, v_10(N)) over the chains (``measure`` of a claim's args).
FIG4_MEASURES = {
    f.__name__: f
    for f in (
        tenth_maximum_margin,
        tenth_decrease_to_negative,
        tenth_rebound_settling,
        tenth_sign_change_gap,
        tenth_beyond_wavelength_deviation,
    )
}


@exact_solution
def fig4_tenth_particle(chain_lengths: list[int], measure: str) -> float:
    """One of Fig. 4's statements (FIG4_MEASURES[measure]) in the exact chains of these lengths."""
    return FIG4_MEASURES[measure](*tenth_particle_velocities(exact_final_velocities(chain_lengths)))


# ------------------------------------------------------------------ Sec. IV: the shape at t*


def kinetic_share_of_five(velocities, profile: int = 7) -> float:
    """Sec. VI: "strongly localized with most of the kinetic energy in just five particles": the share
    of the chain's kinetic energy held by the five particles inside g's x_b..x_f (particles 2-6 of
    the g built from the ``profile``-chain, Sec. IV's "from the second particle to the sixth")."""
    p = initial_pulse(profile)
    e = np.asarray(velocities, float) ** 2
    i = np.arange(1, e.size + 1)
    inside = (i >= p.rear) & (i <= p.front)
    if inside.sum() != 5:
        raise ValueError(f"g's x_b..x_f ({p.rear:.4g}..{p.front:.4g}) holds {int(inside.sum())} particles, not five")
    return float(e[inside].sum() / e.sum())


def exact_velocities_at_t_star(n: int) -> np.ndarray:
    """Every particle's velocity at t* in the exact n-chain (analysis.observables.short_chain reads a run's)."""
    return solve_chain(n, times=[exact_chain(n).t_star]).velocities[0]


@exact_solution
def struck_particle_velocity(n: int, time: float) -> float:
    """Sec. V, Fig. 6: "an initial impulse wave has been generated at the time t = 2/omega": the
    struck particle's velocity at ``time`` in the exact n-chain, in v0.  Below zero, the particle
    has handed the wave all its forward motion and moves back: the impulse travels in the
    particles ahead of it, as a wave."""
    return float(solve_chain(n, times=[time]).velocities[0][0])


@exact_solution
def five_particle_kinetic_share(n: int) -> float:
    """kinetic_share_of_five at t* in the exact n-chain."""
    return kinetic_share_of_five(exact_velocities_at_t_star(n))


def largest_speed_ahead(velocities, front: float) -> float:
    """Sec. IV, Fig. 3: "The particles are at rest ahead of the wave": the largest speed, units v0,
    of the particles n > front (the front x_f of g, Sec. V, where the pulse reaches at t*)."""
    v = np.asarray(velocities, float)
    ahead = v[np.arange(1, v.size + 1) > front]
    if ahead.size == 0:
        raise ValueError(f"no particle of the {v.size}-chain lies ahead of the front {front:.4g}")
    return float(np.max(np.abs(ahead)))


@exact_solution
def rest_ahead_of_the_wave(n: int, profile: int = 7) -> float:
    """largest_speed_ahead at t* in the exact n-chain, ahead of the front of the profile g built
    from the ``profile``-chain (Sec. V)."""
    return largest_speed_ahead(exact_velocities_at_t_star(n), initial_pulse(profile).front)


#: Instants per 1/omega at which the last particle's speed is read up to t* (its precursor grows
#: monotonically there, so the largest is the last; the grid only has to reach t*).
BEFORE_T_STAR_SAMPLES = 64


@exact_solution
def last_particle_before_t_star(n: int) -> float:
    """Sec. IV: "the initial impulse wave has no influence upon the last particle before the first
    particle loses contact": the largest speed of particle n for t <= t* in the exact n-chain, v0."""
    t_star = exact_chain(n).t_star
    times = np.linspace(0.0, t_star, int(np.ceil(t_star * BEFORE_T_STAR_SAMPLES)) + 1)
    return float(np.max(np.abs(solve_chain(n, times=times).velocities[:, -1])))


def eq8_displacements(n: int, times) -> np.ndarray:
    """Eq. 8a: zeta_i(t) = t/n + sum_j b_ij sin(lambda_j t) (units v0/omega, t in 1/omega), the
    chain's motion while every contact holds: (times, particles)."""
    t = np.asarray(times, float)[:, None, None]
    b, lam = impact_coefficients(n), eigenfrequencies(n)[1:]
    return t[..., 0] / n + np.sum(b[None] * np.sin(lam[None, None, :] * t), axis=-1)


def eq8_deviation(displacements, times, n: int) -> float:
    """The largest |zeta_i(t) - Eq. 8a| over the particles and the given instants, units v0/omega:
    whether the motion up to t* has Eq. 8a's form (a drift v0/n of the centre of mass and sines)."""
    return float(np.max(np.abs(np.asarray(displacements, float) - eq8_displacements(n, times))))


@exact_solution
def eq8_form(n: int) -> float:
    """eq8_deviation of the exact n-chain on a grid up to t*."""
    t_star = exact_chain(n).t_star
    times = np.linspace(0.0, t_star, int(np.ceil(t_star * BEFORE_T_STAR_SAMPLES)) + 1)
    return eq8_deviation(solve_chain(n, times=times).displacements, times, n)


def shape_change(reference, others) -> float:
    """The largest change of the first len(reference) velocities at t* from the reference chain's,
    over the other chains' velocities at their own t* (Sec. IV: "not further affected by increase of
    the chain's length"), units v0."""
    ref = np.asarray(reference, float)
    return float(max(np.max(np.abs(np.asarray(o, float)[: ref.size] - ref)) for o in others))


@exact_solution
def shape_independent_of_n(n: int, longer: list[int]) -> float:
    """shape_change of the exact chains ``longer`` against the n-chain at t*."""
    return shape_change(exact_velocities_at_t_star(n), [exact_velocities_at_t_star(m) for m in longer])


# ------------------------------------------------------- Sec. V: Eqs. 14-16, Fig. 5, Fig. 6


def phases_over_pi(n: int) -> np.ndarray:
    """The phases of Eq. 14 at x = 0 (the constants of Eqs. 15a-f), in units of pi."""
    j = np.arange(1, n)
    return phase(n, j, 0.0) / np.pi


@model
def eq15_phases(n: int) -> list[float]:
    """The phases of Eqs. 15a-f from Eq. 14, in units of pi (compared modulo 2)."""
    return phases_over_pi(n).tolist()


@model
def eq20_phases(n: int) -> list[float]:
    """The phases of s(x) in Eq. 20 (the phases of Eq. 14 again: s is sum_j A_j lambda_j cos(lambda_j
    t*) sin(phase_j)), in units of pi, reduced to [0, 2)."""
    return np.mod(phases_over_pi(n), 2.0).tolist()


@exact_solution
def eq14_residual(chains: list[int]) -> float:
    """Eq. 14 and Fig. 5: the largest |f_j(i) - b_ij| of the least-squares fit (Eq. 15's A_j) over
    every particle i and mode j of each n-chain (Table III's 7-chain, Fig. 5's 10-chain)."""
    worst = 0.0
    for n in chains:
        b = impact_coefficients(n)
        i = np.arange(1, n + 1)[:, None]
        j = np.arange(1, n)[None, :]
        worst = max(worst, float(np.max(np.abs(fitted_amplitudes(n) * np.sin(phase(n, j, i)) - b))))
    return worst


@exact_solution
def fig6_deviation(n: int, times: list[float]) -> float:
    """Fig. 6: the largest |du/dt(i, t) - eta_i(t)| between Eq. 16 and the exact n-chain at the
    particles, at the given times and at t*, in units of the crest g(x_max)."""
    p = initial_pulse(n)
    ts = [*times, p.t_star]
    exact = solve_chain(n, times=ts).velocities
    x = np.arange(1, n + 1)
    return float(max(np.max(np.abs(p.u_dot(x, t) - exact[k])) for k, t in enumerate(ts)) / p.crest[1])


@model
def eq16_residual(n: int) -> float:
    """Sec. V: Eq. 16 "can be taken as the wave-type solution": the largest residual of Eq. 19,
    u_tt - u_xx - u_xxxx/12, on Eq. 16's u(x, t) over the chain 1 <= x <= n and 0 <= t <= t*, in
    units of the largest of the terms u_xx and u_xxxx/12.  Each mode j of Eq. 16 leaves
    (k_j^2 - k_j^4/12 - lambda_j^2) f_j(x) sin(lambda_j t), k_j = j pi/n: zero only where Eq. 19's
    dispersion is the lattice's (theory.modes, lambda_j = 2 sin(k_j/2))."""
    p = initial_pulse(n)
    j = np.arange(1, n)
    k = j * np.pi / n
    x = np.linspace(1.0, n, 60 * n + 1)[:, None, None]
    t = np.linspace(0.0, p.t_star, 401)[None, :, None]
    f = p.amplitudes * np.sin(phase(n, j, x)) * np.sin(p.frequencies * t)
    u_xx, u_xxxx = (-(k**2) * f).sum(axis=-1), (k**4 * f).sum(axis=-1)
    u_tt = (-(p.frequencies**2) * f).sum(axis=-1)
    return _relative(u_tt - u_xx - u_xxxx / 12, u_xx, u_xxxx / 12)


def landmarks(n: int) -> np.ndarray:
    """x_f, x_b, x_max, g(x_max) and int g^2 of the g(x) built from the n-chain (Sec. VI)."""
    p = initial_pulse(n)
    return np.array([p.front, p.rear, *p.crest, p.integral(2)])


def profile_change(n: int, m: int, points: int = 4001) -> float:
    """The largest |g_m(x) - g_n(x)| of the g built from the m- and the n-chain (each zero outside
    its x_b..x_f, both in particle numbers from the struck end), in units of the n-chain's crest:
    what the amplitudes A_j change, summed.  (The A_j of two chains are not compared one by one:
    they are the coefficients of different modes, j pi/m against j pi/n.)"""
    p, q = initial_pulse(n), initial_pulse(m)
    x = np.linspace(min(p.rear, q.rear), max(p.front, q.front), points)

    def g(r):
        return np.where((x >= r.rear) & (x <= r.front), r.g(x), 0.0)

    return float(np.max(np.abs(g(q) - g(p))) / p.crest[1])


@model
def longer_chain_landmarks(n: int, longer: list[int]) -> float:
    """Sec. V: building g(x) from a longer chain "has little influence on the accuracy": the largest
    relative change of g's landmarks (landmarks) and of g itself (profile_change, what the A_j
    make of it) over the chains ``longer`` against the n-chain's."""
    ref = landmarks(n)
    return float(max(max(np.max(np.abs(landmarks(m) / ref - 1.0)), profile_change(n, m)) for m in longer))


# ------------------------------------------------------------------------- Sec. V: Eqs. 17-19


def dispersion_terms(n: int) -> np.ndarray:
    """The terms (-1)^(i+1) P_i (j pi/n)^(2i) of Eq. 18, rows j = 1..n-1, columns i = 1..n-1."""
    p = wave.wave_coefficients(n)
    q = np.arange(1, n)[:, None] * np.pi / n
    i = np.arange(1, n)[None, :]
    return (-1.0) ** (i + 1) * p[None, :] * q ** (2 * i)


@model
def wave_higher_share(n: int) -> float:
    """Sec. V: "except the first two terms P_1 and P_2, other terms have a very little contribution":
    the largest share of lambda_j^2 carried by P_3 onward in Eq. 18, over the modes of the n-chain."""
    terms = dispersion_terms(n)
    lam2 = eigenfrequencies(n)[1:] ** 2
    return float(np.max(np.abs(terms[:, 2:].sum(axis=1)) / lam2))


@model
def wave_coefficient_change(n: int, longer: list[int], terms: int) -> float:
    """Sec. V: "even if we take ... more particles than seven, the changes of the coefficient P_i are
    very little": the largest relative change of P_1..P_terms over the chains ``longer``."""
    ref = wave.wave_coefficients(n)[:terms]
    return float(max(np.max(np.abs(wave.wave_coefficients(m)[:terms] / ref - 1.0)) for m in longer))


# ------------------------------------------------------------------------- Sec. VI: Eqs. 22, 27


@model
def eq22_lattice_sum(n: int) -> float:
    """Eq. 22 takes the lattice sum sum_n g_n^2 for the integral of g^2: the sum over the particles
    inside the pulse at t* (x_b <= i <= x_f) less the integral (Eq. 23)."""
    p = initial_pulse(n)
    i = np.arange(np.ceil(p.rear), np.floor(p.front) + 1)
    return float(np.sum(p.g(i) ** 2) - p.integral(2))


def profile_derivative(p, y, order: int):
    """d^order g / dy^order of Eq. 20's trigonometric sum (exact: each term's derivative)."""
    j = np.arange(1, p.n)
    k = j * np.pi / p.n
    y = np.asarray(y, float)[..., None]
    c = p.amplitudes * p.frequencies * np.cos(p.frequencies * p.t_star)
    d = (c * k**order * np.sin(phase(p.n, j, y) + order * np.pi / 2)).sum(axis=-1)
    return d + (1.0 / p.n if order == 0 else 0.0)


@model
def eq32_compatibility(n: int, fraction: float) -> float:
    """Sec. VI after Eq. 32: -72 g a' = a^7 g^(4) is "compatible", a' a function of t alone, only where
    g^(4)/g is one constant over the pulse: the spread max - min of g^(4)/g over the core, where g
    exceeds ``fraction`` of its crest, in units of its largest |g^(4)/g| there (0 for a constant)."""
    p = initial_pulse(n)
    y = np.linspace(p.rear, p.front, 4001)
    g = profile_derivative(p, y, 0)
    core = g > fraction * p.crest[1]
    ratio = profile_derivative(p, y[core], 4) / g[core]
    return float((ratio.max() - ratio.min()) / np.max(np.abs(ratio)))


def moving_frame_residual(derivative, amplitude: float, t: float, s: float, y) -> float:
    """The residual of Eq. 19 in the frame moving at omega, V_tt - 2 V_tv - V_vvvv/12, for the
    self-similar pulse V = a g(a^2 v + s) with a = amplitude t^(-1/6) (Eq. 33), at its largest over
    the points ``y`` of g's argument, in units of the largest of the terms 2 V_tv and V_vvvv/12.
    ``derivative(y, k)`` is the k-th derivative of g.  Zero for a solution of Eq. 19: the
    similarity pulse (theory.similarity) leaves only V_tt, which falls as t^(-2/3) against the rest.

    With w = y - s and g_k the k-th derivative: V_tv = a' a^2 (3 g_1 + 2 w g_2), V_vvvv = a^9 g_4,
    V_tt = a'' (g + 2 w g_1) + 2 (a'^2 / a) w (3 g_1 + 2 w g_2), a' = -a/(6t), a'' = 7a/(36 t^2)."""
    a = amplitude * t ** (-1.0 / 6.0)
    a1, a2 = -a / (6 * t), 7 * a / (36 * t * t)
    g0, g1, g2, g4 = (derivative(y, k) for k in (0, 1, 2, 4))
    w = np.asarray(y, float) - s
    v_tv = a1 * a * a * (3 * g1 + 2 * w * g2)
    v_tt = a2 * (g0 + 2 * w * g1) + 2 * (a1 * a1 / a) * w * (3 * g1 + 2 * w * g2)
    dispersion = a**9 * g4 / 12
    scale = max(np.max(np.abs(2 * v_tv)), np.max(np.abs(dispersion)))
    return float(np.max(np.abs(v_tt - 2 * v_tv - dispersion)) / scale)


@model
def eq27_residual(n: int, t: float) -> float:
    """Sec. VI: Eq. 27 "also automatically satisfies" Eq. 19: moving_frame_residual of the paper's
    pulse V = A t^(-1/6) g(A^2 t^(-1/3) v + x_max + t*) (Eqs. 27 and 33, A of Eq. 33) over g's
    support [x_b, x_f]."""
    p = initial_pulse(n)
    y = np.linspace(p.rear, p.front, 2001)
    return moving_frame_residual(
        lambda y, k: profile_derivative(p, y, k), pulse.amplitude_coefficient(n), t, pulse.shift(n), y
    )


# -------------------------------------------------------------------- Sec. VII: Fig. 11


def first_particle_margin(errors) -> float:
    """Fig. 11: "the maximal relative error appears at the first particle": the error at n = 1 less
    the largest at n > 1 (positive when the first particle's is the largest)."""
    e = np.asarray(errors, float)
    return float(e[0] - np.max(e[1:]))


def largest_rise(errors) -> float:
    """Fig. 11: "the ratio eta(n)/v(n) ... approaches 1 with the increasing of n": the largest change
    of the error |1 - eta/v| (``errors`` at n = 1, 2, ...) from each doubling of n to the next, at
    n = 1, 2, 4, ... (negative when it falls all along).  Doublings, not neighbours: the trend the
    sentence states, above the lattice's ripple from one particle to the next."""
    e = np.asarray(errors, float)
    at = 2 ** np.arange(int(np.log2(e.size)) + 1) - 1
    return float(np.max(np.diff(e[at])))


@model
def rebound_ratio_trend(n: int, valid: int) -> float:
    """largest_rise of |1 - eta(i)/v(i)| over the first ``valid`` particles of the exact n-chain
    against Eq. 40 (the limit the ratio tends to is rebound.coefficient's)."""
    eta = exact_chain(n).final_velocities[:valid]
    return largest_rise(np.abs(1.0 - eta / pulse.rebound_velocity(np.arange(1, valid + 1))))


@model
def rebound_error_at_first(n: int, valid: int) -> float:
    """first_particle_margin of |1 - eta(i)/v(i)| over the first ``valid`` particles of the exact
    n-chain against Eq. 40."""
    eta = exact_chain(n).final_velocities[:valid]
    return first_particle_margin(np.abs(1.0 - eta / pulse.rebound_velocity(np.arange(1, valid + 1))))


# ------------------------------------------------------------------------- Sec. VI: Fig. 8


def collapse_deviation(velocities, times, n: int = 7) -> float:
    """Fig. 8: "numerical results agree well with our analytical form": the largest |v_i(t) - V(i, t)|
    over the particles inside the pulse of Eq. 27 (theory.pulse.pulse_velocity, its amplitude and
    width of Eq. 33), in units of its crest a(t) g(x_max), over the frames; ``velocities`` holds one
    row per time.  Each frame's offset along the chain is fitted (least squares, as Fig. 8 sets the
    crests side by side), so that the number judges the shape alone: Eq. 21's position of the
    crest is judged by the front and rear laws."""
    from scipy.optimize import minimize_scalar  # lazy: a job that fits no offset skips its import

    p = initial_pulse(n)
    worst = 0.0
    for v, t in zip(np.asarray(velocities, float), times):
        i = np.arange(1, v.size + 1, dtype=float)

        def residual(delta, v=v, t=t, i=i):
            y = (i - delta - p.crest[0] - t) / pulse.width(t, n) + pulse.shift(n)
            inside = (y >= p.rear) & (y <= p.front)
            return v[inside] - pulse.pulse_velocity(i[inside] - delta, t, n)

        # Eq. 27's crest (y = x_max) lies at x_max + t - t* lambda(t): start from the frame's own crest.
        guess = i[np.argmax(v)] - (p.crest[0] + t - p.t_star * pulse.width(t, n))
        best = minimize_scalar(
            lambda d: float(np.sum(residual(d) ** 2)), bounds=(guess - 3, guess + 3), method="bounded"
        )
        dev = np.max(np.abs(residual(best.x))) / (pulse.amplitude(t, n) * p.crest[1])
        worst = max(worst, float(dev))
    return worst


def collapse_times(times, window) -> list[float]:
    """The frame times inside Fig. 8's window [lo, hi] (its plotted range that a claim judges)."""
    lo, hi = window
    return [float(t) for t in times if lo - 1e-9 <= t <= hi + 1e-9]


@exact_solution
def fig8_collapse(times: list[float], window: list[float]) -> float:
    """collapse_deviation of the exact chain at the frame times inside ``window``, the chain long
    enough that its far end is still at rest then (the front lies 1.4 t^(1/3) ahead of t, Eq. 34)."""
    ts = collapse_times(times, window)
    if not ts:
        raise ValueError(f"no frame time of {list(times)} inside {list(window)}")
    n = max(200, int(np.ceil(ts[-1] + 3 * ts[-1] ** (1 / 3) + 20)))
    # Solved to the last frame only: the state at an instant is the same whatever follows it.
    return collapse_deviation(solve_chain(n, times=ts, max_time=ts[-1]).velocities, ts)


# ---------------------------------------------------------- Eq. 26 and Sec. VII: pairs of laws


@model
def eq26_a2_lambda(n: int = 7) -> float:
    """Eq. 26: a^2 lambda = 1, from Eq. 33's coefficients (an identity of the paper's model)."""
    return a2_lambda(pulse.amplitude_coefficient(n), pulse.width_coefficient(n))


def momentum_rate_less_rebound(momentum_coefficient: float, rebound_coefficient: float) -> float:
    """Sec. VII: "the changing rate of the forward momentum just equals the rebounding velocity":
    d/dt of K_f = c_K t^(1/6) is c_K/6 t^(-5/6), against the rebound v(n) = c_v n^(-5/6) at n = t,
    so c_K/6 + c_v is 0 when it holds (Eqs. 39 and 40)."""
    return momentum_coefficient / 6.0 + rebound_coefficient


@model
def eq39_momentum_rate(n: int = 7) -> float:
    """momentum_rate_less_rebound of the paper's model's coefficients (Eqs. 39 and 40)."""
    return momentum_rate_less_rebound(pulse.momentum_coefficient(n), pulse.rebound_coefficient(n))


def a2_lambda(amplitude_coefficient: float, width_coefficient: float) -> float:
    """Eq. 26's product a^2 lambda of the two coefficients of Eq. 33."""
    return amplitude_coefficient**2 * width_coefficient


#: The relations between two laws' limits that a claim combining them states (``derived.combine``).
COMBINATIONS = {"a2_lambda": a2_lambda, "momentum_rate_less_rebound": momentum_rate_less_rebound}


# ------------------------------------------------------------------ Sec. VI: Eqs. 30-32 dropped terms


def _pulse_terms(n: int):
    """g, g' and w = y - (x_max + t*) over g's support (Eqs. 29-32: y = a^2 v + x_max + t*)."""
    p = initial_pulse(n)
    y = np.linspace(p.rear, p.front, 2001)
    return profile_derivative(p, y, 0), profile_derivative(p, y, 1), y - pulse.shift(n)


@model
def eq31_dropped_terms(n: int, times: list[float]) -> float:
    """Eq. 31: "a(t) is a variable varying slowly with time, we can omit the terms involving a'":
    the largest of those terms of Eq. 30, a' (g + 2 a^2 v g'), over the pulse, against the largest of
    the term kept, 2 a^3 g' (Eq. 29 into Eq. 28 gives g' there, where Eq. 30 prints g), at each
    omega t of ``times``, with a = A t^(-1/6) of Eq. 33: the largest over them (the share, a'/(a^3) ~ t^(-2/3),
    falls with time, so the earliest decides)."""
    g, g1, w = _pulse_terms(n)
    shares = []
    for t in times:
        a = float(pulse.amplitude(t, n))
        da = -a / (6 * t)
        shares.append(np.max(np.abs(da * (g + 2 * w * g1))) / np.max(np.abs(2 * a**3 * g1)))
    return float(max(shares))


@model
def eq32_second_term(n: int) -> float:
    """Eq. 32: "the second term on the left-hand side has smaller value with higher order compared
    with the first term": the largest |2 a^2 v g'| = |2 (y - x_max - t*) g'| over the pulse against the
    largest |3 g| (the same at every t: a^2 v is g's own argument less its shift)."""
    g, g1, w = _pulse_terms(n)
    return float(np.max(np.abs(2 * w * g1)) / np.max(np.abs(3 * g)))


# -------------------------------------------------------------- Sec. VII: the fastest at the end


def fastest_at_end_margin(flying) -> float:
    """Sec. VII: "the fastest in the flying particles is at the end of the line": the last
    particle's velocity less the largest of the others that fly off (positive when it is the
    fastest); ``flying`` in chain order (theory.flyoff.flying_off)."""
    v = np.asarray(flying, float)
    if v.size < 2:
        raise ValueError(f"{v.size} particle flies off: no fastest to find")
    return float(v[-1] - np.max(v[:-1]))


@exact_solution
def flyoff_fastest_at_end(ns: list[int], exact: dict | None = None) -> float:
    """fastest_at_end_margin of the exact chains ``ns``, at its smallest over them (``exact``: their
    final velocities, {N: v}, where a job was handed them)."""
    return min(fastest_at_end_margin(flyoff.exact_flyoff(n, exact)) for n in ns)


@exact_solution
def flyoff_fewest(ns: list[int], exact: dict | None = None) -> float:
    """Sec. VII: "some particles at the end of the chain will fly off with positive velocity": how many
    fly off the exact chains ``ns`` (theory.flyoff.flying_off: the last ones, each moving forward), at
    its smallest over them (``exact``: their final velocities, {N: v}, where a job was handed them)."""
    return float(min(flyoff.exact_flyoff(n, exact).size for n in ns))


@model
def eq41_second_equality(ns: list[int], n: int = 7) -> float:
    """Eq. 41's second equality, v(n) = 2 V(n, N/omega) = 2 a(N) g((n - N)/lambda(N) + x_max + omega t*)
    as printed (theory.pulse.flyoff_velocity_eq41): the largest |printed form - 2 V(n, N)| N^(1/6) over
    the particles 1..N of the chains ``ns`` (V of Eqs. 21 and 27 at x = n, omega t = N); zero when the
    two forms agree."""
    gaps = []
    for chain in ns:
        particles = np.arange(1, chain + 1)
        printed = pulse.flyoff_velocity_eq41(particles, chain, n)
        twice_v = 2.0 * pulse.pulse_velocity(particles, float(chain), n)
        gaps.append(np.max(np.abs(printed - twice_v)) / float(chain) ** pulse.FLYOFF_VELOCITY_EXPONENT)
    return float(max(gaps))


def total_momentum(velocities) -> float:
    """Sec. VII: "the total momentum of the system is conservation": sum of m v over the chain, in
    units of m v0 (the striker's)."""
    return float(np.sum(np.asarray(velocities, float)))


@exact_solution
def final_total_momentum(n: int) -> float:
    """total_momentum of the exact n-chain's final velocities."""
    return total_momentum(exact_chain(n).final_velocities)


# ------------------------------------------------------------- Secs. VI-VII: the speed of the pulse


#: The terms of the drift law x = x0 + c t + b t^(1/3), in the order drift_law_fit gives them.
DRIFT_TERMS = ("offset", "speed", "coefficient")


def drift_law_fit(times, positions) -> tuple[np.ndarray, np.ndarray]:
    """Secs. VI-VII: a least-squares fit x = x0 + c t + b t^(1/3) to positions of the pulse (its
    crest, or an edge: Sec. VI's front and rear laws, before Eq. 34), every term free: (x0, c, b)
    and their one-sigma fit errors, in DRIFT_TERMS' order.  c is the speed of "the impulse wave
    propagates ... at constant speed omega"; the t^(1/3) term is the drift of Eqs. 21 and 33."""
    t = np.asarray(times, float)
    design = np.column_stack([np.ones_like(t), t, t ** (1.0 / 3.0)])
    coef, res, *_ = np.linalg.lstsq(design, np.asarray(positions, float), rcond=None)
    dof = max(t.size - 3, 1)
    s2 = float(res[0]) / dof if res.size else 0.0
    cov = s2 * np.linalg.inv(design.T @ design)
    return coef, np.sqrt(np.diag(cov))


@model
def pulse_speed(times: list[float], n: int = 7) -> float:
    """The speed c of drift_law_fit to the paper's pulse's crest (Eqs. 21 and 33: at x_max + t -
    t* lambda(t)) at the given times."""
    p = initial_pulse(n)
    t = np.asarray(times, float)
    return float(drift_law_fit(t, p.crest[0] + t - p.t_star * pulse.width(t, n))[0][1])


@model
def edge_law_term(times: list[float], edge: str, term: str, n: int = 7) -> float:
    """One term (DRIFT_TERMS) of drift_law_fit to the paper's front or rear (Sec. VI, Eq. 34:
    x_max + omega t + c (omega t)^(1/3), c = (x_f - x_max - t*) lambda_0 or its x_b form) at the
    given times: x_max of g and the unit speed, by construction of the model."""
    t = np.asarray(times, float)
    position = pulse.front_position(t, n) if edge == "front" else pulse.rear_position(t, n)
    return float(drift_law_fit(t, position)[0][DRIFT_TERMS.index(term)])


# ---------------------------------------------- Sec. VI-VII: the algebra of Eqs. 28-30 and of dg_n/dt

#: Central-difference stencils of fourth-order accuracy: derivative order -> (offsets, weights, divisor
#: power of h).  The algebra checks below differentiate closed forms numerically, independently of the
#: paper's algebra; their own error, h^4 times a sixth or eighth derivative, sits below 1e-8 of the
#: terms at the steps they use (tests/test_statements.py halves the steps).
STENCILS = {
    1: ((-2, -1, 1, 2), np.array([1.0, -8.0, 8.0, -1.0]) / 12.0),
    2: ((-2, -1, 0, 1, 2), np.array([-1.0, 16.0, -30.0, 16.0, -1.0]) / 12.0),
    4: ((-3, -2, -1, 0, 1, 2, 3), np.array([-1.0, 12.0, -39.0, 56.0, -39.0, 12.0, -1.0]) / 6.0),
}
#: The steps, in 1/omega and in particle spacings, of the differences at omega t ~ 100.
TIME_STEP, SPACE_STEP = 0.05, 0.05


def central_difference(f, x, order: int, h: float):
    """d^order f/dx^order at x by the stencil of STENCILS (f takes an array of x)."""
    offsets, weights = STENCILS[order]
    return sum(w * f(x + o * h) for o, w in zip(offsets, weights)) / h**order


def _relative(residual, *terms) -> float:
    """The largest |residual| in units of the largest of the terms, over the points given."""
    return float(np.max(np.abs(residual)) / max(np.max(np.abs(t)) for t in terms))


def _moving_pulse(n: int):
    """(w, v) of Eq. 27 in the frame of Eq. 28: w(v, t) = a(t) g(a^2(t) v + x_max + t*), with a(t) of
    Eq. 33, and the points v of the pulse's support at time t (x_b <= a^2 v + shift <= x_f)."""
    p = initial_pulse(n)
    s = pulse.shift(n)

    def w(v, t):
        a = pulse.amplitude(t, n)
        return a * p.g(a * a * v + s)

    def support(t, points: int = 401):
        a2 = float(pulse.amplitude(t, n)) ** 2
        return np.linspace((p.rear - s) / a2, (p.front - s) / a2, points)

    return w, support


@model
def eq28_frame_change(n: int, t: float, frame_speed: float = 1.0) -> float:
    """Eq. 28: with v = x - x_max - omega t, "the equation (19) becomes" u_tt - 2 u_tv = u_vvvv/12.
    One field, Eq. 27's pulse, is differentiated both ways: u(x, t) = w(x - x_max - t, t) in Eq. 19's
    variables (u_tt - u_xx - u_xxxx/12 at fixed x) and w(v, t) in Eq. 28's (w_tt - 2 w_tv - w_vvvv/12
    at fixed v).  Returns their largest difference over the pulse at omega t, in units of the largest
    term: zero, to the differences' error, when Eq. 28 is Eq. 19 in the moving frame.  ``frame_speed``
    (omega = 1) moves v = x - x_max - frame_speed t: Eq. 28 holds only at 1."""
    w, support = _moving_pulse(n)
    v = support(t)
    x_max = initial_pulse(n).crest[0]
    x = v + x_max + frame_speed * t

    def u(x_, t_):
        return w(x_ - x_max - frame_speed * t_, t_)

    u_tt = central_difference(lambda s: u(x, s), t, 2, TIME_STEP)
    u_xx = central_difference(lambda s: u(s, t), x, 2, SPACE_STEP)
    u_xxxx = central_difference(lambda s: u(s, t), x, 4, SPACE_STEP)
    w_tt = central_difference(lambda s: w(v, s), t, 2, TIME_STEP)
    w_tv = central_difference(lambda s: central_difference(lambda r: w(r, s), v, 1, SPACE_STEP), t, 1, TIME_STEP)
    w_vvvv = central_difference(lambda s: w(s, t), v, 4, SPACE_STEP)
    eq19 = u_tt - u_xx - u_xxxx / 12
    eq28 = w_tt - 2 * w_tv - w_vvvv / 12
    return _relative(eq19 - eq28, u_tt, u_xx, 2 * w_tv, w_vvvv / 12)


def eq30_left_side(n: int, t: float, printed: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 30's left-hand side over the pulse at omega t, a'g + 2a^2 v g' a' - 2a^3 g as printed
    (``printed``) or with the last term's g' that the substitution gives (-2a^3 g'), beside the left
    side of Eq. 28, u_tt - 2 u_tv, of Eq. 29's u (whose u_t at fixed v is w = a g(a^2 v + shift)),
    differentiated numerically."""
    w, support = _moving_pulse(n)
    p = initial_pulse(n)
    v = support(t)
    a = float(pulse.amplitude(t, n))
    da = float(central_difference(lambda s: pulse.amplitude(s, n), t, 1, TIME_STEP))
    y = a * a * v + pulse.shift(n)
    g, g1 = profile_derivative(p, y, 0), profile_derivative(p, y, 1)
    last = g if printed else g1
    side = da * g + 2 * a * a * v * g1 * da - 2 * a**3 * last
    u_tt = central_difference(lambda s: w(v, s), t, 1, TIME_STEP)
    u_tv = central_difference(lambda s: w(s, t), v, 1, SPACE_STEP)
    return side, u_tt - 2 * u_tv


@model
def eq30_from_eq29(n: int, t: float) -> float:
    """Eq. 30: "Taking (29) into (28) leads to" a'g + 2a^2 v g' a' - 2a^3 g = (1/12) int a^9 g'''' dt.
    The printed left side against u_tt - 2 u_tv of Eq. 29's u (eq30_left_side), their largest
    difference over the pulse at omega t in units of the largest: zero if the substitution gives it.
    (The right side, u_vvvv/12 = int a^9 g'''' dt / 12, follows by differentiating under the integral.)"""
    side, computed = eq30_left_side(n, t, printed=True)
    return _relative(side - computed, computed)


@model
def eq32_from_eq31(n: int, t: float) -> float:
    """Eq. 32: "Differentiating Eq. (31) with t": the printed -24 (3 g + 2 a^2 g' v) a' against the
    time derivative, at fixed v (the moving frame of Eq. 28), of Eq. 31's left side -24 a^3 g(a^2 v)
    divided by a^2 (the right side's derivative is a^9 g^(4), a^2 times Eq. 32's a^7 g^(4)), over
    the pulse at omega t, the largest difference in units of the largest: zero if the printed
    derivative is the derivative."""
    p = initial_pulse(n)
    s = pulse.shift(n)
    g, g1, w = _pulse_terms(n)
    a = float(pulse.amplitude(t, n))
    v = w / a**2  # the pulse's support in v at omega t (y = a^2 v + shift)

    def left(t_):
        a_ = pulse.amplitude(t_, n)
        return -24 * a_**3 * p.g(a_**2 * v + s)

    da = float(central_difference(lambda r: pulse.amplitude(r, n), t, 1, TIME_STEP))
    printed = -24 * (3 * g + 2 * a**2 * g1 * v) * da
    computed = central_difference(left, t, 1, TIME_STEP) / a**2
    return _relative(printed - computed, computed)


def particle_profile_rate(n: int, t: float, printed: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """dg_n/dt of Sec. VII at the particles x inside the pulse at omega t, where
    g_n = g(a^2 (x - x_max - t) + shift): as printed, g'[-a^2 + 2 a a' (x - x_max)], or with the chain
    rule's bracket -a^2 + 2 a a' (x - x_max - t) (``printed`` False), beside the time derivative of
    g_n at fixed x, differentiated numerically."""
    p = initial_pulse(n)
    w, support = _moving_pulse(n)
    x_max = p.crest[0]
    x = support(t) + x_max + t
    s = pulse.shift(n)

    def g_n(t_):
        return p.g(pulse.amplitude(t_, n) ** 2 * (x - x_max - t_) + s)

    a = float(pulse.amplitude(t, n))
    da = float(central_difference(lambda r: pulse.amplitude(r, n), t, 1, TIME_STEP))
    g1 = profile_derivative(p, a * a * (x - x_max - t) + s, 1)
    lever = x - x_max if printed else x - x_max - t
    return g1 * (-a * a + 2 * a * da * lever), central_difference(g_n, t, 1, TIME_STEP)


@model
def dg_dt_chain_rule(n: int, t: float) -> float:
    """Sec. VII, before Eq. 39: dg_n/dt = g_n' d[a^2 (x - x_max - omega t)]/dt = g_n'[-omega a^2 +
    2 a a' (x - x_max)]: the printed bracket against the numerical derivative of g_n over the pulse's
    particles at omega t, the largest difference in units of the largest rate (zero if it holds)."""
    side, computed = particle_profile_rate(n, t, printed=True)
    return _relative(side - computed, computed)


# ------------------------------------------------------------ Sec. VII: when particle n is ejected


@exact_solution
def ejection_lag(particle: int, chain: int) -> float:
    """Sec. VII: "the time of the particle n is ejected from the chain at t = n/omega": particle
    ``particle``'s detachment time in the exact ``chain``-chain less n/omega, units 1/omega (the chain
    long enough that its far end has not yet moved when the particle leaves)."""
    return float(exact_chain(chain).detach_times[particle - 1] - particle)


# ----------------------------------------------------- Fig. 7: the forward energy's transient


def forward_kinetic_energy(velocities) -> np.ndarray:
    """The kinetic energy of the particles moving forward (v > 0), units E0 = m v0^2/2, of each row
    of velocities (Fig. 7's quantity; LAMMPS reduces the same, lammps_inputs.chain)."""
    v = np.asarray(velocities, float)
    return np.sum(np.where(v > 0, v * v, 0.0), axis=-1)


def settling_time(times, energy, window: float, swing: float) -> float:
    """Fig. 7: "initially ... shakable ... rapidly stable": the last start time of a window of
    ``window`` (1/omega) whose swing (largest less smallest) reaches ``swing``; every later window
    stays below it.  ``times`` evenly spaced; 0 when no window swings that much."""
    t, e = np.asarray(times, float), np.asarray(energy, float)
    unsettled = [a for a in t if a + window <= t[-1] and np.ptp(e[(t >= a) & (t <= a + window)]) >= swing]
    return float(max(unsettled, default=0.0))


def energy_shed(times, energy, early: list[float], late: list[float]) -> float:
    """Sec. VI: "the initial impulse wave will ... shed some energy": the mean forward energy over the
    ``late`` window less that over the ``early`` one, units E0 (negative when it sheds)."""
    t, e = np.asarray(times, float), np.asarray(energy, float)

    def mean(w):
        return float(np.mean(e[(t >= w[0]) & (t <= w[1])]))

    return mean(late) - mean(early)


@cache
def exact_forward_energy(chain: int, t_end: float) -> tuple[np.ndarray, np.ndarray]:
    """(times, forward kinetic energy) of the exact ``chain``-chain every 1/omega up to t_end (as
    often as the pulse scene's thermo rows); the chain is long enough that its far end stays at rest."""
    times = np.arange(0.0, t_end + 0.5)
    return times, forward_kinetic_energy(solve_chain(chain, times=times, max_time=float(times[-1])).velocities)


@exact_solution
def fig7_settling_time(chain: int, t_end: float, window: float, swing: float) -> float:
    """settling_time of the exact chain's forward energy (Fig. 7)."""
    return settling_time(*exact_forward_energy(chain, t_end), window, swing)


@exact_solution
def forward_energy_shed(chain: int, t_end: float, early: list[float], late: list[float]) -> float:
    """energy_shed of the exact chain's forward energy (Sec. VI)."""
    return energy_shed(*exact_forward_energy(chain, t_end), early, late)


# ----------------------------------------------- Sec. III: omega scales out of speeds and times


def chain_in_physical_units(n: int, k: float, m: float = 1.0, v0: float = 1.0) -> tuple[np.ndarray, float]:
    """(final velocities in v0, omega t*) of Eqs. 1-2 integrated as printed, in physical units (the
    contact k delta, masses m, the striker at v0; scipy's DOP853 with an event at the first opening),
    independently of theory.exact's scaled solver.  Run until omega t = 1.5 n, past the last opening
    of a chain of n <= 20 (theory.exact: 21.5 for 20)."""
    from scipy.integrate import solve_ivp  # lazy: only the stiffness claims integrate this way

    from .hertz import power_chain_rhs

    omega = np.sqrt(k / m)

    def opening(t, y):
        return y[0] - y[1]

    opening.direction = -1
    y0 = np.zeros(2 * n)
    y0[n] = v0
    r = solve_ivp(
        power_chain_rhs(1.0, n, k, m),
        (0, 1.5 * n / omega),
        y0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-14 * v0 / omega,
        events=[opening],
    )
    return r.y[n:, -1] / v0, float(r.t_events[0][0] * omega)


@exact_solution
def stiffness_change(n: int, stiffness: float, quantity: str) -> float:
    """Sec. III: "the parameter omega cannot influence the final speed of all the particles" and
    "the material properties will influence the transferring time with proportion to inversion with
    omega": the largest change, between k = 1 and k = ``stiffness`` (m = 1), of the final velocities
    in v0 (``quantity`` "final_velocities") or of omega t* ("t_star"), from chain_in_physical_units."""
    index = {"final_velocities": 0, "t_star": 1}[quantity]
    soft, stiff = (np.atleast_1d(chain_in_physical_units(n, k)[index]) for k in (1.0, stiffness))
    return float(np.max(np.abs(stiff - soft)))
