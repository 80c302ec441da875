"""The travelling pulse: amplitude, width, front, rear, momentum, rebound, fly-off (Secs. VI-VII).

Everything follows from the initial profile g(x) (theory.profile) and t* (theory.exact):

* Eq. 32 gives a' ~ -a^7, so a ~ t^(-1/(7-1)) = t^(-1/6); with a(t*) = 1 (Eq. 21),
  a(t) = (t/t*)^(-1/6), i.e. the coefficient of Eq. 33 is t*^(1/6).
* Energy conservation in the pulse (Eq. 26) gives lambda = a^-2 = (t/t*)^(1/3).
* The argument of g in Eq. 21 is (x - x_max - t)/lambda + x_max + t*; setting it to
  x_f or x_b gives the front and rear of Eq. 34.
* K_f = a lambda int g (Eq. 39); v(n) = -dK_f/dt at t = n (Eq. 40).
* A finite chain: half a wavelength flies off, at twice the pulse velocity (Eq. 41).

Units: omega = v0 = 1; positions in particle indices.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .profile import initial_pulse
from .registrar import model
from .wave import verlet_cubic_ratio

#: The power of a in Eq. 32's balance -72 g a' ~ a^7 g''''.
_A_POWER = 7
AMPLITUDE_EXPONENT = -1.0 / (_A_POWER - 1)
WIDTH_EXPONENT = -2.0 * AMPLITUDE_EXPONENT  # lambda = a^-2 (Eq. 26)
MOMENTUM_EXPONENT = AMPLITUDE_EXPONENT + WIDTH_EXPONENT  # K_f ~ a lambda (Eq. 39)
REBOUND_EXPONENT = MOMENTUM_EXPONENT - 1.0  # v(n) = -dK_f/dt (Eq. 40)
FLYOFF_EXPONENT = WIDTH_EXPONENT  # half a wavelength (Sec. VII)
FLYOFF_VELOCITY_EXPONENT = AMPLITUDE_EXPONENT  # twice the arriving crest (Eq. 41)


@model
def amplitude_coefficient(n: int = 7) -> float:
    """a(t) = c (omega t)^(-1/6) with a(t*) = 1: c = t*^(1/6) (Eq. 33)."""
    return initial_pulse(n).t_star ** -AMPLITUDE_EXPONENT


@model
def width_coefficient(n: int = 7) -> float:
    """lambda(t) = c (omega t)^(1/3) with a^2 lambda = 1: c = t*^(-1/3) (Eqs. 26, 33)."""
    return amplitude_coefficient(n) ** -2


def amplitude(t, n: int = 7):
    """a(t), Eq. 33."""
    return amplitude_coefficient(n) * np.asarray(t, float) ** AMPLITUDE_EXPONENT


def width(t, n: int = 7):
    """lambda(t), Eq. 33."""
    return width_coefficient(n) * np.asarray(t, float) ** WIDTH_EXPONENT


@model
def shift(n: int = 7) -> float:
    """x_max + omega t*, the constant added to the argument of g in Eq. 21."""
    p = initial_pulse(n)
    return p.crest[0] + p.t_star


def pulse_velocity(x, t, n: int = 7):
    """V(x, t) of Eqs. 21 and 27 inside x_b <= argument <= x_f, zero outside."""
    p = initial_pulse(n)
    y = (np.asarray(x, float) - p.crest[0] - t) / width(t, n) + shift(n)
    inside = (y >= p.rear) & (y <= p.front)
    return np.where(inside, amplitude(t, n) * p.g(y), 0.0)


@model
def front_coefficient(n: int = 7) -> float:
    """n_front = x_max + omega t + c (omega t)^(1/3): c = (x_f - x_max - t*) lambda_0 (Eq. 34)."""
    return edge_coefficient(0.0, "front", n)


@model
def rear_coefficient(n: int = 7) -> float:
    """n_rear = x_max + omega t + c (omega t)^(1/3), c < 0: c = (x_b - x_max - t*) lambda_0."""
    return edge_coefficient(0.0, "rear", n)


@model
def wavelength_coefficient(n: int = 7) -> float:
    """(x_f - x_b) lambda(t) = c (omega t)^(1/3) (Eq. 34)."""
    p = initial_pulse(n)
    return (p.front - p.rear) * width_coefficient(n)


@model
def crest_velocity_coefficient(n: int = 7) -> float:
    """The crest velocity a(t) g(x_max) = c (omega t)^(-1/6) (Eqs. 21 and 33, the peaks of Fig. 8)."""
    return amplitude_coefficient(n) * initial_pulse(n).crest[1]


@lru_cache(maxsize=256)
def profile_edge(fraction: float, side: str, n: int = 7) -> float:
    """Where g(x) falls to ``fraction`` of its crest ahead of (side "front") or behind ("rear")
    the crest (Sec. VI); fraction 0 gives x_f and x_b of the paper.  The MD pulse has a
    precursor ahead and a rebounding tail behind, so its edges are read at a fraction (a root,
    solved once per process for each edge)."""
    from scipy.optimize import brentq  # lazy: a job that solves for no root skips its import

    p = initial_pulse(n)
    if fraction == 0.0:
        return p.front if side == "front" else p.rear
    x_max, g_max = p.crest
    end = p.front if side == "front" else p.rear
    return float(brentq(lambda x: p.g(x) - fraction * g_max, x_max, end, xtol=1e-13))


def edge_coefficient(fraction: float, side: str, n: int = 7) -> float:
    """c in n_edge = x_max + omega t + c (omega t)^(1/3) for the edge at ``fraction`` of the
    crest (Eq. 34 with profile_edge in place of x_f or x_b)."""
    return (profile_edge(fraction, side, n) - shift(n)) * width_coefficient(n)


def edge_position(t, coefficient: float, n: int = 7):
    """x_max + omega t + c (omega t)^(1/3): where an edge of the pulse stands (Eq. 34), particle numbers."""
    t = np.asarray(t, float)
    return initial_pulse(n).crest[0] + t + coefficient * t**WIDTH_EXPONENT


def front_position(t, n: int = 7):
    """The front of Eq. 34 (g = 0 ahead of the crest) at omega t."""
    return edge_position(t, front_coefficient(n), n)


def rear_position(t, n: int = 7):
    """The rear of Eq. 34 (g = 0 behind the crest) at omega t."""
    return edge_position(t, rear_coefficient(n), n)


def airy_length(t) -> float:
    """(omega t / 8)^(1/3): the scale of the front's Airy precursor for the lattice dispersion
    omega(q) = q - q^3/24 + ... (Sec. V; theory.wave); at least that of omega t = 1."""
    return float((max(float(t), 1.0) / 8.0) ** (1.0 / 3.0))


@model
def pulse_energy_fraction(n: int = 7) -> float:
    """E/E0 of the pulse: int g^2 (Eqs. 23-25, with E0 = 1/2 and a^2 lambda = 1)."""
    return initial_pulse(n).integral(2)


@model
def momentum_coefficient(n: int = 7) -> float:
    """K_f = a lambda int g = c (omega t)^(1/6) (Eq. 39)."""
    return amplitude_coefficient(n) * width_coefficient(n) * initial_pulse(n).integral(1)


@model
def rebound_coefficient(n: int = 7) -> float:
    """v(n) = -dK_f/dt at t = n = c n^(-5/6), c < 0 (Eq. 40)."""
    return -MOMENTUM_EXPONENT * momentum_coefficient(n)


def rebound_velocity(n_particle, n: int = 7):
    """Eq. 40: v(n) = c n^(-5/6), the final velocity of the n-th particle left behind."""
    return rebound_coefficient(n) * np.asarray(n_particle, float) ** REBOUND_EXPONENT


@model
def flyoff_count_coefficient(n: int = 7) -> float:
    """Particles flying off the end of an N-chain: half a wavelength at t = N (Sec. VII)."""
    return 0.5 * wavelength_coefficient(n)


@model
def flyoff_prefactor(n: int = 7) -> float:
    """2 a(N) = c N^(-1/6): the prefactor of Eq. 41."""
    return 2.0 * amplitude_coefficient(n)


def flyoff_velocity_eq41(n_particle, chain_length, n: int = 7):
    """Eq. 41 as printed: v(n) = 2 a(N) g((n - N)/lambda(N) + x_max + t*), zero outside x_b <= argument
    <= x_f as V is (Eq. 21)."""
    p = initial_pulse(n)
    y = (np.asarray(n_particle, float) - chain_length) / width(chain_length, n) + shift(n)
    inside = (y >= p.rear) & (y <= p.front)
    return np.where(inside, flyoff_prefactor(n) * chain_length**FLYOFF_VELOCITY_EXPONENT * p.g(y), 0.0)


def flyoff_eq41_deviation(flying, chain_length: int, n: int = 7) -> float:
    """The largest |v - Eq. 41| N^(1/6) over the fly-off velocities ``flying`` of an N-chain (its
    last particles, in chain order): how far they lie from Fig. 12's line."""
    v = np.asarray(flying, float)
    particles = np.arange(chain_length - v.size + 1, chain_length + 1)
    if not v.size:
        return 0.0
    eq41 = flyoff_velocity_eq41(particles, chain_length, n)
    return float(np.max(np.abs(v - eq41)) / float(chain_length) ** FLYOFF_VELOCITY_EXPONENT)


@model
def flyoff_end_velocity_eq41(n: int = 7) -> float:
    """Eq. 41 evaluated at the last particle n = N: coefficient of N^(-1/6)."""
    return float(flyoff_prefactor(n) * initial_pulse(n).g(shift(n)))


@model
def flyoff_end_velocity_crest(n: int = 7) -> float:
    """Twice the pulse crest, 2 a(N) g(x_max): the free end doubles the arriving velocity."""
    return flyoff_prefactor(n) * initial_pulse(n).crest[1]


def equipartition_ratio(t: float = 1000.0, n: int = 7) -> float:
    """Kinetic over potential energy of the pulse V(x, t) on the lattice (Eqs. 35-38).

    A pulse moving at unit speed has u_n - u_{n+1} = int_n^{n+1} V dx, so
    KE = sum V(n)^2 / 2 and PE = sum (int_n^{n+1} V dx)^2 / 2; the ratio tends to 1
    as lambda grows (Eq. 38 keeps only the first Taylor term).
    """
    lo = int(np.floor(rear_position(t, n))) - 2
    hi = int(np.ceil(front_position(t, n))) + 2
    sites = np.arange(lo, hi + 1, dtype=float)
    ke = 0.5 * np.sum(pulse_velocity(sites, t, n) ** 2)
    # Gauss-Legendre on each cell for the compressions.
    xg, wg = np.polynomial.legendre.leggauss(16)
    cells = sites[:-1, None] + 0.5 * (xg[None, :] + 1.0)
    comp = 0.5 * np.sum(wg[None, :] * pulse_velocity(cells, t, n), axis=1)
    pe = 0.5 * np.sum(comp**2)
    return float(ke / pe)


def verlet_dispersion_bias(omega_dt: float, power: float) -> float:
    """Relative change of a law c (beta t)^power when Verlet turns beta into beta (1 - (omega dt)^2).

    Far from the impact the pulse evolves by the dispersion alone, so a quantity that grows
    as t^power through beta t is off by (1 - h^2)^power - 1 at every time: about
    -h^2/3 for the width (power 1/3), +h^2/6 for the amplitude (-1/6), -h^2/6 for K_f
    and for v(n) (both scale as beta^(1/6)).  Exponents are unchanged.
    """
    return verlet_cubic_ratio(omega_dt) ** power - 1.0
