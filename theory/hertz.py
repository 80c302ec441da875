"""Contacts of any power F = k delta^alpha (Sec. II): the virial identity, the discrete solitary
wave and Nesterenko's long-wave compacton.

The paper writes every contact as F = k delta^alpha (alpha = 1 cylinders, 3/2 Hertz spheres, 2
conical asperities) and treats alpha = 1 only; Sec. VII, after Eq. 38, says of the Hertz chain that
"the part of the potential form is greater than the one of kinetic form in the impulse wave" and
that "the extent of the wave diffusion must be lower".  This module gives what each alpha predicts.

Units: k = m = d = 1 (the contact energy is V(delta) = delta^(alpha+1)/(alpha+1)); positions in
particle numbers.  A chain of other k, m, d scales onto these with the time unit
sqrt(m/k) d^((1-alpha)/2) and the velocity unit d over it (``velocity_unit``).

**The virial identity.**  With G = sum_n u_n p_n and the force on particle n
F(r_{n-1}) - F(r_n), r_n = u_n - u_{n+1} the compression of contact n,

    dG/dt = sum_n p_n^2/m + sum_n u_n (F(r_{n-1}) - F(r_n))
          = 2K + sum_n F(r_n) (u_{n+1} - u_n) = 2K - sum_n r_n V'(r_n) = 2K - (alpha+1) U,

since r V'(r) = (alpha+1) V(r) for a power law (an open contact has r V' = V = 0).  For a wave
that travels steadily, the chain at t + 1/c is the chain at t shifted by one particle, so G is
periodic and its average over a period vanishes: <K>/<U> = (alpha+1)/2 (``virial_ratio``).  For a
part of the chain the summation by parts leaves the terms of the two contacts just outside it
(``part_virial_rate``); at alpha = 1, where the pulse is not steady, they say how far its K/U is
from 1 at each time (``linear_pulse_virial``, from the exact solver).  docs/hertz.md has the
derivation and what it gives at alpha = 1.

**The discrete solitary wave.**  A wave r_n(t) = R(n - c t) of the chain
r_n'' = F(r_{n-1}) - 2 F(r_n) + F(r_{n+1}) obeys the advance-delay equation
c^2 R''(xi) = F(R(xi+1)) - 2 F(R(xi)) + F(R(xi-1)), which, integrated twice with R -> 0 at
infinity, is the fixed point c^2 R = Lambda * R^alpha with the hat kernel
Lambda(xi) = max(0, 1 - |xi|), whose Fourier transform is sinc^2(q/2) (English and Pego,
"On the solitary wave pulse in a chain of beads", Proc. AMS 133, 1763 (2005); G. Friesecke and
J. A. D. Wattis, Commun. Math. Phys. 161, 391 (1994), for its existence).  By
scaling (R -> s R, c^2 -> s^(alpha-1) c^2) there is one shape per alpha: it is computed at c = 1
by Petviashvili's iteration (V. I. Petviashvili, Sov. J. Plasma Phys. 2, 257 (1976);
the stabilising factor M^(alpha/(alpha-1)) of Pelinovsky and Stepanyants, SIAM J. Numer. Anal.
42, 1110 (2004)), spectrally on a periodic grid wide enough that the wave's doubly exponential
tail is below round-off at its edges.  The particle velocity follows from momentum balance,
c v(xi) = int_{xi-1}^{xi} F(R(s)) ds.

**Nesterenko's compacton.**  The long-wave equation c^2 r = F(r) + F(r)''/12 (V. F. Nesterenko,
J. Appl. Mech. Tech. Phys. 24, 733 (1983); "Dynamics of Heterogeneous Materials", Springer 2001,
Sec. 1.2) has r = r_max cos^(2/(alpha-1))(kappa xi), kappa = sqrt(12) (alpha-1)/(2 alpha), on
|kappa xi| <= pi/2, with c^2 = (alpha+1)/(2 alpha) r_max^(alpha-1) and v = c r: cos^4 of support
pi sqrt(3) = 5.44 particles for Hertz (``compacton``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .contact_law import ALPHA_RANGE  # the exponents the solitary wave is computed for (its one home)
from .registrar import model

#: Grid points per particle spacing: the wave is analytic, so the spectral error falls faster
#: than any power; 32 gives round-off (tested against 64).
POINTS_PER_SPACING = 32
#: Crest fractions at which the width is read: half the crest (the core) and 1 % (the extent).
WIDTH_FRACTIONS = (0.5, 0.01)


def virial_ratio(alpha: float) -> float:
    """<K>/<U> = (alpha+1)/2 of a steadily travelling wave (the identity dG/dt = 2K - (alpha+1) U,
    module docstring): 1 for the paper's alpha = 1 (Eq. 38), 5/4 for Hertz."""
    return (alpha + 1.0) / 2.0


def virial_rate(u: np.ndarray, v: np.ndarray, alpha: float, m: float = 1.0, k: float = 1.0) -> float:
    """dG/dt = 2K - (alpha+1) U of one state of the chain (displacements u, velocities v), which
    equals sum_n v_n^2 m + sum_n u_n f_n with f_n the contact force on particle n."""
    r = np.clip(u[:-1] - u[1:], 0.0, None)
    kinetic = 0.5 * m * np.sum(v**2)
    potential = k * np.sum(r ** (alpha + 1.0)) / (alpha + 1.0)
    return float(2.0 * kinetic - (alpha + 1.0) * potential)


def part_virial_rate(
    u: np.ndarray, v: np.ndarray, alpha: float, lo: int, hi: int, m: float = 1.0, k: float = 1.0
) -> float:
    """dG/dt of a part of the chain, the particles lo..hi (0-based, both included), G = sum u_n p_n
    over them: the summation by parts that gives virial_rate leaves two boundary terms,

        dG/dt = 2K - (alpha+1) U + u_lo F(r_(lo-1)) - u_hi F(r_hi),

    K the part's kinetic energy, U the energy of the contacts between its particles, F(r_(lo-1)) the
    contact behind the part pushing particle lo forward and F(r_hi) the one ahead pushing hi back
    (each absent at a free end: the whole chain has none)."""
    r = np.clip(u[:-1] - u[1:], 0.0, None)
    force = k * r**alpha
    kinetic = 0.5 * m * np.sum(v[lo : hi + 1] ** 2)
    potential = k * np.sum(r[lo:hi] ** (alpha + 1.0)) / (alpha + 1.0)
    behind = u[lo] * force[lo - 1] if lo > 0 else 0.0
    ahead = u[hi] * force[hi] if hi < u.size - 1 else 0.0
    return float(2.0 * kinetic - (alpha + 1.0) * potential + behind - ahead)


@dataclass(frozen=True)
class LinearPulseVirial:
    """The identity along the paper's linear chain (alpha = 1; ``linear_pulse_virial``), at each of
    ``times``: the pulse is the particles from its rear (the last one behind the crest still moving
    forward) to the chain's far end at rest."""

    times: np.ndarray
    ratio: np.ndarray  #: K/U of the pulse, from its two energies
    #: K/U of the pulse as the identity gives it, 1 + (dG_p/dt - B)/(2 U_p), from G_p differentiated in
    #: time over the same particles and B = u_a F(r_(a-1)), the rear contact's term
    identity: np.ndarray
    rear_term: np.ndarray  #: B/(2 U_p), the rear contact's part of it
    whole: np.ndarray  #: K/U of the whole chain, the particles left behind included


def linear_pulse_virial(times, h: float = 1e-3) -> LinearPulseVirial:
    """What the identity gives for the paper's unsteady pulse (alpha = 1), from the exact solver
    (theory.exact, a chain long enough that its far end is at rest): for the pulse, a part of the
    chain whose contact ahead is open, part_virial_rate gives K_p - U_p = (dG_p/dt - B)/2 with B the
    rear contact's term.  dG_p/dt is the five-point stencil of G_p at t +- h, t +- 2h over the
    pulse's particles at t (error h^4 G^(5) between contact events, h^2 across one: 1e-6 of U_p at
    h = 1e-3).  A steady wave would make the time average of dG_p/dt vanish and K/U = 1 = (alpha+1)/2;
    this one is not steady, and the function says how far from 1 the identity puts it at each t."""
    from .exact import solve_chain  # here: the registry's jobs that need no chain load no solver

    times = np.asarray(times, float)
    offsets = h * np.arange(-2, 3)
    wanted = (times[:, None] + offsets[None, :]).ravel()
    grid = np.unique(wanted)
    sol = solve_chain(int(math.ceil(grid[-1])) + 100, times=grid, max_time=float(grid[-1]))
    at = np.searchsorted(grid, wanted).reshape(times.size, 5)
    ratio, identity, rear, whole = (np.empty(times.size) for _ in range(4))
    for j, rows in enumerate(at):
        u, v = sol.displacements[rows[2]], sol.velocities[rows[2]]
        a = int(np.argmax(v))
        while a > 0 and v[a - 1] > 0:
            a -= 1
        force = np.clip(u[:-1] - u[1:], 0.0, None)
        kinetic, potential = 0.5 * np.sum(v[a:] ** 2), 0.5 * np.sum(force[a:] ** 2)
        g = np.sum(sol.displacements[rows, a:] * sol.velocities[rows, a:], axis=1)
        rate = (g[0] - 8 * g[1] + 8 * g[3] - g[4]) / (12 * h)
        b = u[a] * force[a - 1] if a > 0 else 0.0
        ratio[j] = kinetic / potential
        identity[j] = 1.0 + (rate - b) / (2 * potential)
        rear[j] = b / (2 * potential)
        whole[j] = np.sum(v**2) / np.sum(force**2)
    return LinearPulseVirial(times, ratio, identity, rear, whole)


def largest_compression(k: float, m: float, v0: float, alpha: float) -> float:
    """The bound energy conservation sets on any contact's compression after an impact at v0: no
    contact can hold more than the impact energy, k delta^(alpha+1)/(alpha+1) <= m v0^2/2, so
    delta <= ((alpha+1) m v0^2 / (2k))^(1/(alpha+1)); v0/omega for the paper's alpha = 1."""
    return ((alpha + 1.0) * m * v0**2 / (2.0 * k)) ** (1.0 / (alpha + 1.0))


def velocity_unit(k: float, m: float, d: float, alpha: float) -> float:
    """The velocity in which a chain of contact F = k delta^alpha, masses m and spacing d is the
    unit chain of this module (k = m = d = 1): d / T with T = sqrt(m/k) d^((1-alpha)/2)."""
    return d / (math.sqrt(m / k) * d ** ((1.0 - alpha) / 2.0))


def check_alpha(alpha: float) -> float:
    lo, hi = ALPHA_RANGE
    if not (isinstance(alpha, int | float) and lo <= alpha <= hi):
        raise ValueError(f"alpha = {alpha!r}: allowed range [{lo:g}, {hi:g}] for the solitary wave")
    return float(alpha)


def _grid(alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """A symmetric periodic grid (xi = 0 on it) and its angular wavenumbers: 16 compacton
    supports wide, at least 32 spacings."""
    support = math.pi / compacton_kappa(alpha)
    half = max(16, math.ceil(8 * support))
    n = 2 * half * POINTS_PER_SPACING
    xi = (np.arange(n) - n // 2) / POINTS_PER_SPACING
    q = 2 * np.pi * np.fft.fftfreq(n, d=1.0 / POINTS_PER_SPACING)
    return xi, q


def _sinc_half(q: np.ndarray) -> np.ndarray:
    """sinc(q/2) = sin(q/2)/(q/2), the Fourier transform of the unit box."""
    return np.sinc(q / (2 * np.pi))


@dataclass(frozen=True)
class SolitaryWave:
    """The discrete solitary wave of unit speed (c = 1) for one alpha, on a grid.

    Both profiles are functions of the distance xi from the crest: ``velocity`` V(xi) is the
    velocity of the particle at xi, ``strain`` R(xi) the compression of the contact whose centre is
    at xi (contact n joins particles n and n+1, its centre at n + 1/2).  Every other speed is the
    same shape scaled (``scaled``)."""

    alpha: float
    xi: np.ndarray
    strain: np.ndarray
    velocity: np.ndarray
    iterations: int
    residual: float


def _hat(values: np.ndarray, q: np.ndarray) -> np.ndarray:
    return np.real(np.fft.ifft(np.fft.fft(values) * _sinc_half(q) ** 2))


@lru_cache(maxsize=16)
def unit_wave(alpha: float, tol: float = 1e-14, max_iterations: int = 2000) -> SolitaryWave:
    """The solitary wave at c = 1: the fixed point R = Lambda * R^alpha (English and Pego 2005) by
    Petviashvili's iteration R <- M^(alpha/(alpha-1)) Lambda * R^alpha,
    M = <R, R> / <R, Lambda * R^alpha>, from Nesterenko's compacton; converged when the update
    changes R by less than ``tol`` of its crest.  ValueError if it does not converge."""
    alpha = check_alpha(alpha)
    xi, q = _grid(alpha)
    gamma = alpha / (alpha - 1.0)
    # The compacton at c = 1 (r_max from c^2 = (alpha+1)/(2 alpha) r_max^(alpha-1)) is the start.
    r = compacton_strain(xi, alpha, (2 * alpha / (alpha + 1)) ** (1 / (alpha - 1)))
    change = np.inf
    for it in range(1, max_iterations + 1):  # noqa: B007 (the count is returned)
        lr = _hat(np.clip(r, 0.0, None) ** alpha, q)
        stab = np.dot(r, r) / np.dot(r, lr)
        new = stab**gamma * lr
        change = float(np.max(np.abs(new - r)) / np.max(new))
        r = new
        if change < tol:
            break
    else:
        raise ValueError(f"alpha = {alpha}: Petviashvili's iteration stalled at a change of {change:.2g}")
    r = np.clip(r, 0.0, None)
    residual = float(np.max(np.abs(r - _hat(r**alpha, q))) / r.max())
    # c v(xi) = int_{xi-1}^{xi} F(R): the box convolution, centred by dropping its phase e^(-iq/2).
    v = np.real(np.fft.ifft(np.fft.fft(r**alpha) * _sinc_half(q)))
    return SolitaryWave(alpha, xi, r, v, it, residual)


#: The trigonometric interpolant of a profile is sampled this many times finer, and a cubic spline
#: through those samples is the profile between them: its error, h^4/384 times the fourth
#: derivative at h = 1/256, is below 1e-10 of the crest (tested against the interpolant itself).
UPSAMPLING = 8


@lru_cache(maxsize=32)
def _spline(alpha: float, which: str):
    """A cubic spline of one profile of the unit wave on its grid refined UPSAMPLING times by
    zero-padding its spectrum (exact for the band-limited profile)."""
    from scipy.interpolate import CubicSpline  # here: the jobs that import the registry load no scipy

    wave = unit_wave(alpha)
    values = getattr(wave, which)
    n = values.size
    spec = np.fft.fftshift(np.fft.fft(values))
    pad = (UPSAMPLING - 1) * n // 2
    fine = np.real(np.fft.ifft(np.fft.ifftshift(np.pad(spec, (pad, pad))))) * UPSAMPLING
    x = wave.xi[0] + np.arange(fine.size) / (POINTS_PER_SPACING * UPSAMPLING)
    return CubicSpline(x, fine), (x[0], x[-1])


def _interp(wave: SolitaryWave, which: str, x) -> np.ndarray:
    """A profile (``which``: "velocity" or "strain") of the unit wave at any x, zero beyond its grid."""
    x = np.atleast_1d(np.asarray(x, float))
    spline, (lo, hi) = _spline(wave.alpha, which)
    inside = (x >= lo) & (x <= hi)
    out = np.zeros_like(x)
    out[inside] = spline(x[inside])
    return out


@dataclass(frozen=True)
class WaveState:
    """The chain carrying one solitary wave: the crest particle's velocity ``v_max`` and the
    wave's speed ``c`` (particles per unit time), with the strain and velocity profiles as
    functions of the distance from the crest particle (``strain_at``: of a contact's centre)."""

    alpha: float
    v_max: float
    c: float
    scale: float  # R = scale * R_1

    def velocity_at(self, x) -> np.ndarray:
        w = unit_wave(self.alpha)
        return self.scale ** ((self.alpha + 1) / 2) * _interp(w, "velocity", x)

    def strain_at(self, x) -> np.ndarray:
        w = unit_wave(self.alpha)
        return self.scale * _interp(w, "strain", x)


def scaled(alpha: float, v_max: float) -> WaveState:
    """The solitary wave whose crest particle moves at ``v_max``: R = s R_1, c = s^((alpha-1)/2),
    v = s^((alpha+1)/2) v_1, so s = (v_max / v_1max)^(2/(alpha+1))."""
    w = unit_wave(alpha)
    s = (v_max / w.velocity.max()) ** (2.0 / (alpha + 1.0))
    return WaveState(w.alpha, float(v_max), float(s ** ((w.alpha - 1.0) / 2.0)), float(s))


def speed_exponent(alpha: float) -> float:
    """c ~ v_max^((alpha-1)/(alpha+1)): 1/5 for Hertz."""
    return (alpha - 1.0) / (alpha + 1.0)


def speed_coefficient(alpha: float) -> float:
    """C in c = C v_max^((alpha-1)/(alpha+1)) of the discrete solitary wave (k = m = d = 1)."""
    return float(unit_wave(alpha).velocity.max() ** -speed_exponent(alpha))


def _width(wave: SolitaryWave, fraction: float) -> float:
    """Length of {xi: V >= fraction max V}: the two crossings bracketed on the grid and found by
    Brent on the interpolated profile (a linear interpolation would miss them by 1e-4)."""
    from scipy.optimize import brentq  # here: the jobs that import the registry load no scipy

    v = wave.velocity
    level = fraction * v.max()
    above = np.flatnonzero(v >= level)
    i, j = above[0], above[-1]
    f = lambda x: float(_interp(wave, "velocity", x)[0]) - level
    left = brentq(f, wave.xi[i - 1], wave.xi[i], xtol=1e-14)
    right = brentq(f, wave.xi[j], wave.xi[j + 1], xtol=1e-14)
    return float(right - left)


def solitary_width(alpha: float, fraction: float = 0.5) -> float:
    """The wave's width in particles: the length over which the particle velocity stays above
    ``fraction`` of the crest (the number of particles above it, averaged over the wave's phase);
    the same at every amplitude (one shape per alpha)."""
    w = unit_wave(alpha)
    return _width(w, fraction)


def energy_partition(alpha: float) -> float:
    """<K>/<U> of the discrete wave, averaged over its phase: int v^2/2 / int R^(alpha+1)/(alpha+1),
    computed from the profile (the virial identity says (alpha+1)/2; a test checks that it does)."""
    w = unit_wave(alpha)
    kinetic = 0.5 * np.sum(w.velocity**2)
    potential = np.sum(w.strain ** (alpha + 1)) / (alpha + 1)
    return float(kinetic / potential)


def compacton_kappa(alpha: float) -> float:
    """kappa of Nesterenko's r = r_max cos^(2/(alpha-1))(kappa xi): sqrt(12) (alpha-1)/(2 alpha)."""
    return math.sqrt(12.0) * (alpha - 1.0) / (2.0 * alpha)


def compacton_strain(xi, alpha: float, r_max: float) -> np.ndarray:
    """Nesterenko's long-wave wave, zero outside |kappa xi| <= pi/2."""
    arg = compacton_kappa(alpha) * np.asarray(xi, float)
    return np.where(
        np.abs(arg) <= np.pi / 2, r_max * np.cos(np.clip(arg, -np.pi / 2, np.pi / 2)) ** (2 / (alpha - 1)), 0.0
    )


@model
def compacton_speed_coefficient(alpha: float) -> float:
    """C of the compacton: c^2 = (alpha+1)/(2 alpha) r_max^(alpha-1) and v = c r give
    c = ((alpha+1)/(2 alpha))^(1/(alpha+1)) v_max^((alpha-1)/(alpha+1)): 0.9297 for Hertz."""
    return ((alpha + 1.0) / (2.0 * alpha)) ** (1.0 / (alpha + 1.0))


def compacton_velocity(x, alpha: float, v_max: float) -> np.ndarray:
    """The compacton's particle velocity v = c r, crest v_max at x = 0."""
    c = compacton_speed_coefficient(alpha) * v_max ** speed_exponent(alpha)
    return c * compacton_strain(x, alpha, v_max / c)


def compacton_width(alpha: float, fraction: float = 0.5) -> float:
    """The compacton's length above ``fraction`` of its crest: 2 arccos(f^((alpha-1)/2))/kappa."""
    return 2.0 * math.acos(fraction ** ((alpha - 1.0) / 2.0)) / compacton_kappa(alpha)


def compacton_energy_partition(alpha: float) -> float:
    """<K>/<U> of Nesterenko's compacton, the continuum's value beside the discrete wave's (alpha+1)/2:
    int v^2/2 over int r^(alpha+1)/(alpha+1) along the wave, from its profile (compacton_strain,
    compacton_velocity: v = c r) by scipy's adaptive quadrature on its support (whose ends are
    algebraic for alpha > 2), the same at every amplitude.  The long-wave wave solves the long-wave
    equation, not the chain, so the identity does not hold for it; Wallis's integrals give
    (alpha+1)^3 / (2 alpha (alpha+3)), 1.157 at alpha = 3/2 (a test checks the quadrature against them)."""
    from scipy.integrate import quad  # here: the jobs that import the registry load no scipy

    edge = (math.pi / 2) / compacton_kappa(alpha)  # the support |kappa xi| <= pi/2
    r_max = 1.0 / compacton_speed_coefficient(alpha)  # at v_max = 1
    kinetic = quad(lambda x: 0.5 * compacton_velocity(x, alpha, 1.0)[()] ** 2, 0.0, edge, epsabs=0, epsrel=1e-13)[0]
    potential = quad(
        lambda x: compacton_strain(x, alpha, r_max)[()] ** (alpha + 1) / (alpha + 1), 0.0, edge, epsabs=0, epsrel=1e-13
    )[0]
    return float(kinetic / potential)


def summary(alpha: float) -> dict:
    """Everything ``python -m theory solitary`` prints: the discrete wave and the compacton."""
    w = unit_wave(alpha)
    return {
        "alpha": w.alpha,
        "units": "k = m = d = 1; F = delta^alpha; speeds in particles per unit time",
        "virial_ratio": virial_ratio(alpha),
        "speed_exponent": speed_exponent(alpha),
        "discrete": {
            "speed_coefficient": speed_coefficient(alpha),
            "widths": {f"{f:g}": solitary_width(alpha, f) for f in WIDTH_FRACTIONS},
            "energy_partition": energy_partition(alpha),
            "crest_strain_over_velocity": float(w.strain.max() / w.velocity.max()),
            "method": "Petviashvili iteration on R = Lambda * R^alpha (English and Pego 2005)",
            "iterations": w.iterations,
            "residual": w.residual,
        },
        "compacton": {
            "speed_coefficient": compacton_speed_coefficient(alpha),
            "widths": {f"{f:g}": compacton_width(alpha, f) for f in WIDTH_FRACTIONS},
            "energy_partition": compacton_energy_partition(alpha),
            "support": math.pi / compacton_kappa(alpha),
            "source": "Nesterenko 1983, long-wave approximation",
        },
    }


# ----------------------------------------------------------------- the striker's impact

#: Particles on either side of the crest whose energy is the travelling wave's: the discrete wave
#: falls below 1e-3 of its crest within 2.5 particles at alpha = 3/2 and doubly exponentially beyond,
#: so 8 leave nothing of it outside and keep the impact's slow tail out.
WAVE_HALF_WINDOW = 8
#: The impact is read on the particles IMPACT_READ (1-based) that the formed wave passes, in a chain
#: long enough that its far end stays at rest until the wave has passed the last of them.
IMPACT_READ = (21, 60)
IMPACT_CHAIN = 110
#: The particles left behind whose final velocities are given: the striker and the next three.
IMPACT_BEHIND = 4


def power_chain_rhs(alpha: float, n: int, k: float = 1.0, m: float = 1.0):
    """(u, v)' of an n-chain with one-sided contacts F = k delta^alpha and masses m (for solve_ivp;
    k = m = d = 1 are this module's units)."""

    def rhs(_t, y):
        u, v = y[:n], y[n:]
        f = k * np.clip(u[:-1] - u[1:], 0.0, None) ** alpha / m
        acc = np.zeros(n)
        acc[:-1] -= f
        acc[1:] += f
        return np.r_[v, acc]

    return rhs


@dataclass(frozen=True)
class Impact:
    """A striker of the chain's mass at v0 on the chain at rest (k = m = d = 1, v0 = 1: the power
    law's scaling u -> s u, t -> s^((1-alpha)/2) t makes every v0 give the same numbers in v0 and
    E0 = m v0^2/2), integrated by DOP853: each read particle's largest velocity, the energy within
    WAVE_HALF_WINDOW of the fastest particle when the crest has passed the last read particle, and
    the velocities of the first IMPACT_BEHIND particles then."""

    crests: np.ndarray
    wave_energy: float
    behind: np.ndarray


@lru_cache(maxsize=8)
def impact(alpha: float) -> Impact:
    """The striker's impact (``Impact``), integrated by scipy's DOP853 at rtol 1e-9, the crest to
    about 1e-8 (the same model LAMMPS runs, independent of it): no theory of the impact's numbers is
    used, the chain is solved."""
    from scipy.integrate import solve_ivp

    alpha = check_alpha(alpha)
    lo, hi = IMPACT_READ
    # The wave moves at C v_max^((alpha-1)/(alpha+1)) particles per unit time, v_max between v0/2
    # and v0 = 1: at the slowest its crest is WAVE_HALF_WINDOW past hi by t_end.  The far end must
    # stay WAVE_HALF_WINDOW beyond it (checked below): where a stiff law's wave has run closer, the
    # chain is doubled, which changes the read particles' solution only within the integration's
    # tolerance (the far end is at rest until the wave comes near it).
    t_end = (hi + 2 * WAVE_HALF_WINDOW) / (speed_coefficient(alpha) * 0.5 ** speed_exponent(alpha))
    n = IMPACT_CHAIN
    while True:
        y0 = np.zeros(2 * n)
        y0[n] = 1.0
        sol = solve_ivp(
            power_chain_rhs(alpha, n), (0.0, t_end), y0, method="DOP853", rtol=1e-9, atol=1e-12, dense_output=True
        )
        u_end, v_end = sol.y[:n, -1], sol.y[n:, -1]
        i = int(np.argmax(v_end))
        if i < n - 2 * WAVE_HALF_WINDOW or n >= 8 * IMPACT_CHAIN:
            break
        n *= 2
    if not hi + WAVE_HALF_WINDOW <= i < n - 2 * WAVE_HALF_WINDOW:
        raise RuntimeError(f"the crest is at particle {i + 1} of {n} at t = {t_end:g}, not well past {hi}")
    t = np.linspace(0.0, t_end, int(t_end / 0.01) + 1)
    v = sol.sol(t)[n:]
    crests = []
    for p in range(lo - 1, hi):
        j = int(np.argmax(v[p]))
        a, b, c = v[p, j - 1 : j + 2]
        crests.append(b - 0.125 * (a - c) ** 2 / (a - 2 * b + c))  # the parabola's top
    lo, hi = i - WAVE_HALF_WINDOW, i + WAVE_HALF_WINDOW  # the particles lo..hi, the contacts between them
    r = np.clip(u_end[lo:hi] - u_end[lo + 1 : hi + 1], 0.0, None)
    energy = 0.5 * np.sum(v_end[lo : hi + 1] ** 2) + np.sum(r ** (alpha + 1)) / (alpha + 1)
    return Impact(np.array(crests), float(energy / 0.5), v_end[:IMPACT_BEHIND].copy())


# ------------------------------------------------ the claims' theory functions (theory/claims.toml)
#
# Each registered where it is defined, as theory.statements' are: the kind's theory is this module
# alone (the registry imports it).  compacton_speed_coefficient above is one of them.


@model
def virial_energy_ratio(alpha: float) -> float:
    """<K>/<U> = (alpha+1)/2 of a steadily travelling wave of contacts k delta^alpha (the identity
    dG/dt = 2K - (alpha+1) U; docs/hertz.md)."""
    return virial_ratio(alpha)


@model
def compacton_energy_ratio(alpha: float) -> float:
    """<K>/<U> of Nesterenko's long-wave compacton (``compacton_energy_partition``), the
    continuum value set beside the identity's (alpha+1)/2, in the place ``hsj`` holds for the linear chain."""
    return compacton_energy_partition(alpha)


@model
def solitary_wave_exponents(alpha: float) -> list[float]:
    """The exponents of the crest and of the width in time of the discrete solitary wave of contacts
    k delta^alpha (``unit_wave``; tests propagate it unchanged): a travelling wave of fixed
    shape, so both are 0 for every alpha > 1 (the linear chain's are -1/6 and 1/3, Eq. 33)."""
    unit_wave(alpha)  # the wave exists at this alpha (ValueError outside ALPHA_RANGE)
    return [0.0, 0.0]


@model
def solitary_speed_coefficient(alpha: float) -> float:
    """C in c = C v_max^((alpha-1)/(alpha+1)) of the discrete solitary wave, k = m = d = 1."""
    return speed_coefficient(alpha)


@model
def solitary_widths(alpha: float, fractions: list[float]) -> list[float]:
    """The discrete solitary wave's width in particles at each of ``fractions`` of its crest
    (``solitary_width``): its profile, one shape per alpha."""
    return [solitary_width(alpha, f) for f in fractions]


@model
def compacton_widths(alpha: float, fractions: list[float]) -> list[float]:
    """The same widths of Nesterenko's compacton (``compacton_width``), set beside them."""
    return [compacton_width(alpha, f) for f in fractions]


@model
def impact_crest(alpha: float) -> float:
    """The crest velocity in v0 of the wave a striker of the chain's mass launches, the mean over the
    particles IMPACT_READ (the chain integrated by DOP853: ``impact``)."""
    return float(np.mean(impact(alpha).crests))


@model
def impact_energy_share(alpha: float) -> float:
    """The share of the impact energy m v0^2/2 the formed wave carries (``impact``)."""
    return impact(alpha).wave_energy


@model
def impact_left_behind(alpha: float) -> list[float]:
    """The final velocities in v0 of the striker and the next particles (IMPACT_BEHIND)
    that the wave leaves behind (``impact``)."""
    return impact(alpha).behind.tolist()
