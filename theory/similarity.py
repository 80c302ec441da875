"""The similarity pulse: the paper's own Eq. 19 solved at long times (the project's theory).

This module is not the paper's model (theory.pulse is): it is the long-time solution of the
paper's continuum equation, derived here and judged by LAMMPS like every claim.  Units
m = k = v0 = 1 (omega = 1), positions in particle numbers.  The steps:

1. Eq. 19, u_tt = u_xx + u_xxxx/12, has the dispersion omega(q) = q - q^3/24, so a
   right-going wave obeys V_t + V_x + V_xxx/24 = 0.  For it the velocity V = u_t equals the
   compression -u_x, and the pulse's energy KE + PE is int V^2 dx.
2. V = t^(-1/6) G(xi), xi = (x - t - delta)/t^(1/3) (delta a constant lattice offset) keeps
   int V^2 constant and turns step 1 into G''' = 8 xi G' + 4 G.
3. With z = 2^(1/3) xi this is y''' - 4 z y' - 2 y = 0, solved by the products of Airy
   functions Ai^2, Ai Bi, Bi^2.  Finite energy ahead leaves Ai^2.  A contact cannot pull, so
   behind the rear the chain carries nothing: the rear is the first zero a_1 of Ai, where V
   and its slope both vanish, and V = A t^(-1/6) Ai^2(z) for z > a_1, 0 behind.
4. The amplitude comes from the pulse's energy eps (in units m v0^2; Fig. 7's quantity):
   A^2 int_{a_1}^inf Ai^4 dz / 2^(1/3) = eps.
5. Every law of Secs. VI-VII follows as a function of eps, by the definitions the
   observables use (analysis.observables.pulse_reading): LAWS below.
6. eps from theory alone: the exact solver's rebound velocities v_n of the particles left
   behind, eps = (1 - sum v_n^2)/2, with the tail c_inf^2 sum n^(-5/3) beyond the last
   computed n and c_inf = -K_f/6 of step 5 taken at the same eps (a self-consistent pair).

Corrections to the derivation as it was first written: none of the steps needed one.  The
fly-off count and its exponent are not limits of a pulse of fixed shape: the pulse at the free
end gives them at every finite N instead (theory.flyoff, the chord law).
"""

from __future__ import annotations

from functools import cache
from typing import NamedTuple

import numpy as np

from .exact import exact_chain
from .profile import initial_pulse

#: The exact chain of step 6 when the config does not set one (config.yaml: similarity.exact_chain).
DEFAULT_ENERGY_CHAIN = 2000
#: 2^(1/3): z = 2^(1/3) xi (step 3).
SCALE = 2.0 ** (1.0 / 3.0)


@cache
def _special():
    """scipy.special, loaded on first use: importing theory (the Snakefile's parse, a job that
    reads the registry) loads no scipy."""
    import scipy.special

    return scipy.special


class AiryLandmarks(NamedTuple):
    """The landmarks of Ai that place the pulse in z (step 3)."""

    #: a_1, the first zero of Ai: the pulse's rear.
    zero: float
    #: a_1', the first zero of Ai': the crest.
    prime_zero: float
    #: Ai(a_1'), the crest of Ai.
    at_crest: float
    #: Ai'(a_1), the slope at the rear.
    prime_at_rear: float


@cache
def airy_landmarks() -> AiryLandmarks:
    """a_1, a_1', Ai(a_1') and Ai'(a_1), from scipy.special.ai_zeros (step 3)."""
    return AiryLandmarks(*(float(column[0]) for column in _special().ai_zeros(1)))


#: The exponents of step 2: V ~ t^(-1/6), widths ~ t^(1/3), K_f = int V ~ t^(1/6), v(n) = -dK_f/dn.
AMPLITUDE_EXPONENT = -1.0 / 6.0
WIDTH_EXPONENT = 1.0 / 3.0
MOMENTUM_EXPONENT = AMPLITUDE_EXPONENT + WIDTH_EXPONENT
REBOUND_EXPONENT = MOMENTUM_EXPONENT - 1.0
#: How the chain approaches the pulse of step 3: one lattice spacing is t^(-1/3) in xi, so the
#: discrete chain's corrections to every coefficient come in powers of t^(-1/3).  The first two:
#: t^(-1/3) (a one-site shift of a front, a rear or an energy sum) and t^(-2/3) (the discrete
#: gradient, and the next term q^5 t of the lattice's dispersion, with q ~ t^(-1/3)).
LATTICE_CORRECTION_EXPONENTS = (WIDTH_EXPONENT, 2.0 * WIDTH_EXPONENT)


def ai(z):
    return _special().airy(z)[0]


def shape(z):
    """Ai^2(z) ahead of the rear z = a_1 and 0 behind (step 3): the pulse's profile in z."""
    z, rear = np.asarray(z, float), airy_landmarks().zero
    return np.where(z > rear, ai(np.maximum(z, rear)) ** 2, 0.0)


@cache
def ai_power_integral(power: int) -> float:
    """int_{a_1}^inf Ai^power dz; for power 2 it equals Ai'(a_1)^2 (step 5)."""
    from scipy.integrate import quad  # lazy: a job that integrates nothing skips its import

    val, _ = quad(lambda z: ai(z) ** power, airy_landmarks().zero, np.inf, epsabs=1e-15, epsrel=1e-13, limit=200)
    return float(val)


def amplitude(energy: float) -> float:
    """A of V = A t^(-1/6) Ai^2: A^2 int Ai^4 dz / 2^(1/3) = eps (step 4)."""
    return float(np.sqrt(energy * SCALE / ai_power_integral(4)))


def velocity(x, t, energy: float, delta: float = 0.0):
    """V(x, t) = A t^(-1/6) Ai^2(2^(1/3) (x - t - delta) / t^(1/3)) ahead of the rear, 0 behind (step 3)."""
    t = np.asarray(t, float)
    z = SCALE * (np.asarray(x, float) - t - delta) / t**WIDTH_EXPONENT
    return amplitude(energy) * t**AMPLITUDE_EXPONENT * shape(z)


def edge(fraction: float, side: str) -> float:
    """xi where Ai^2 falls to ``fraction`` of its crest ahead of (side "front") or behind ("rear")
    the crest; the rear at fraction 0 is a_1 / 2^(1/3), the front never reaches 0 (step 3)."""
    from scipy.optimize import brentq  # lazy: a job that solves for no root skips its import

    a = airy_landmarks()
    if side == "rear" and fraction == 0.0:
        return a.zero / SCALE
    if not 0.0 < fraction < 1.0:
        raise ValueError(f"an edge of Ai^2 is read at a fraction in (0, 1), got {fraction!r} for the {side}")
    level = np.sqrt(fraction) * a.at_crest
    lo, hi = (a.prime_zero, 20.0) if side == "front" else (a.zero, a.prime_zero)
    return float(brentq(lambda z: ai(z) - level, lo, hi, xtol=1e-14)) / SCALE


# ----------------------------------------------------------------- step 5: the laws from eps


def crest_coefficient(energy: float) -> float:
    """The crest velocity c (omega t)^(-1/6): c = A Ai(a_1')^2."""
    return amplitude(energy) * airy_landmarks().at_crest ** 2


def amplitude_coefficient(energy: float) -> float:
    """a(t)'s coefficient as the observable defines a: the crest over g(x_max) of Eq. 20."""
    return crest_coefficient(energy) / initial_pulse(7).crest[1]


def front_coefficient(energy: float, front_fraction: float) -> float:
    """The front, where V falls to ``front_fraction`` of the crest, in units of (omega t)^(1/3)."""
    return edge(front_fraction, "front")


def rear_coefficient(energy: float, front_fraction: float) -> float:
    """The rear, where V vanishes: a_1 / 2^(1/3) in units of (omega t)^(1/3)."""
    return edge(0.0, "rear")


def wavelength_coefficient(energy: float, front_fraction: float) -> float:
    """Front (at ``front_fraction``) minus rear (at 0), in units of (omega t)^(1/3)."""
    return edge(front_fraction, "front") - edge(0.0, "rear")


def width_coefficient(energy: float, front_fraction: float) -> float:
    """lambda's coefficient as the observable defines lambda: the wavelength over x_f - x_b of g."""
    p = initial_pulse(7)
    return wavelength_coefficient(energy, front_fraction) / (p.front - p.rear)


def momentum_coefficient(energy: float) -> float:
    """K_f = int V dx = (A / 2^(1/3)) int Ai^2 dz (omega t)^(1/6), int Ai^2 = Ai'(a_1)^2."""
    return amplitude(energy) * airy_landmarks().prime_at_rear ** 2 / SCALE


def rebound_coefficient(energy: float) -> float:
    """v(n) = -dK_f/dn: what the particles left behind carry back, the pulse gains: -K_f/6."""
    return -MOMENTUM_EXPONENT * momentum_coefficient(energy)


def flyoff_end_velocity_coefficient(energy: float) -> float:
    """v(N) N^(1/6): a free end doubles the arriving velocity, so twice the crest."""
    return 2.0 * crest_coefficient(energy)


def posterior_half() -> float:
    """The posterior half of the pulse, crest to rear, (a_1' - a_1) / 2^(1/3) in units of N^(1/3):
    what "half the wavelength" of Sec. VII means for Ai^2, whose front has no end.  A pulse of
    fixed shape would give a count c N^(1/3) with this c; the chord law (theory.flyoff) is the
    count instead, and has no constant coefficient."""
    a = airy_landmarks()
    return (a.prime_zero - a.zero) / SCALE


def energy_share(energy: float) -> float:
    """The forward kinetic energy over E0 = 1/2: half of eps (equipartition) over 1/2, i.e. eps."""
    return energy


def equipartition(energy: float) -> float:
    """KE / PE = 1 for a right-going wave, V = compression (step 1)."""
    return 1.0


#: Each law of step 5: (function of eps [and the front fraction], d ln(value) / d ln(eps)),
#: under the name the registry's ``similarity`` key gives.  Exponents are constants.
LAWS = {
    "crest_coefficient": (crest_coefficient, 0.5),
    "amplitude_coefficient": (amplitude_coefficient, 0.5),
    "front_coefficient": (front_coefficient, 0.0),
    "rear_coefficient": (rear_coefficient, 0.0),
    "wavelength_coefficient": (wavelength_coefficient, 0.0),
    "width_coefficient": (width_coefficient, 0.0),
    "momentum_coefficient": (momentum_coefficient, 0.5),
    "rebound_coefficient": (rebound_coefficient, 0.5),
    "flyoff_end_velocity_coefficient": (flyoff_end_velocity_coefficient, 0.5),
    "energy_share": (energy_share, 1.0),
    "equipartition": (equipartition, 0.0),
    "amplitude_exponent": (lambda energy: AMPLITUDE_EXPONENT, 0.0),
    "width_exponent": (lambda energy: WIDTH_EXPONENT, 0.0),
    "momentum_exponent": (lambda energy: MOMENTUM_EXPONENT, 0.0),
    "rebound_exponent": (lambda energy: REBOUND_EXPONENT, 0.0),
}
#: The laws that take the front's threshold (the observable's FRONT_FRACTION).
_WITH_FRONT = {"front_coefficient", "rear_coefficient", "wavelength_coefficient", "width_coefficient"}


def law(name: str, energy: float, energy_sigma: float = 0.0, front_fraction: float = 0.01) -> tuple[float, float]:
    """(value, one sigma propagated from eps) of one law of step 5."""
    f, power = LAWS[name]
    value = f(energy, front_fraction) if name in _WITH_FRONT else f(energy)
    return float(value), float(abs(power * value * energy_sigma / energy))


# ----------------------------------------------------------------- step 6: eps from the exact solver


def _tail_factor() -> float:
    """kappa in c_inf^2 = kappa eps (steps 4 and 5: c_inf = -K_f/6 is proportional to sqrt(eps))."""
    return rebound_coefficient(1.0) ** 2


def energy_from_rebounds(rebound_velocities) -> float:
    """eps = (1 - sum v_n^2 - c_inf^2 zeta(5/3, M+1)) / 2 over the M velocities given, with
    c_inf^2 = kappa eps solved with it: eps = (1 - sum v_n^2) / (2 + kappa zeta(5/3, M+1)) (step 6)."""
    v = np.asarray(rebound_velocities, float)
    return float((1.0 - np.sum(v**2)) / (2.0 + _tail_factor() * _special().zeta(5.0 / 3.0, v.size + 1)))


#: The shortest chain whose rebounds give the pulse's energy: particles 1..N/2 are summed, and at
#: least 8 of them (the truncation's estimate halves them).
MIN_ENERGY_CHAIN = 16


@cache
def pulse_energy(chain: int) -> dict:
    """eps from the exact solution of a ``chain``-particle chain (step 6).

    Particles 1..M, M = chain // 2, are left behind long before the far end's reflection could
    reach them (their velocities are those of any longer chain to round-off; tested).  The
    truncation uncertainty is the change of eps when M is halved: the tail model c_inf n^(-5/6)
    is exact only in the limit, and halving M doubles what it has to carry.
    """
    v = exact_chain(chain).final_velocities
    m = chain // 2
    if chain < MIN_ENERGY_CHAIN or np.any(v[:m] >= 0):
        raise ValueError(f"a {chain}-particle chain leaves too few particles behind to give the pulse's energy")
    eps = energy_from_rebounds(v[:m])
    half = energy_from_rebounds(v[: m // 2])
    return {
        "value": eps,
        "sigma": abs(eps - half),
        "source": "theory.exact",
        "chain": int(chain),
        "left_behind": int(m),
        "method": (
            f"(1 - sum v_n^2) / 2 over particles 1..{m} of the exact {chain}-particle chain, with the "
            f"tail c_inf^2 zeta(5/3, {m + 1}) and c_inf = -K_f(eps)/6; one sigma is the change when "
            f"only particles 1..{m // 2} are summed"
        ),
    }


# ----------------------------------------------------------------- the measured profile against the pulse


def profile_deviation(n, v, t: float, energy: float, front_fraction: float = 0.01) -> tuple[float, float]:
    """(largest |v_n - V(n, t)| over the pulse, relative to V's crest; delta): the velocities ``v``
    of particles ``n`` at time ``t`` against the similarity pulse of energy ``energy`` with only
    the offset delta fitted (least squares).  The pulse is the stretch from the rear to where V
    falls to ``front_fraction`` of its crest; behind it lie the particles left behind."""
    n, v = np.asarray(n, float), np.asarray(v, float)
    scale = float(t) ** WIDTH_EXPONENT
    rear, front = edge(0.0, "rear") * scale, edge(front_fraction, "front") * scale
    guess = n[int(np.argmax(v))] - t - airy_landmarks().prime_zero / SCALE * scale

    def inside(delta):
        y = n - t - delta
        return (y >= rear) & (y <= front)

    def squares(delta):
        sel = inside(delta)
        return float(np.sum((v[sel] - velocity(n[sel], t, energy, delta)) ** 2))

    from scipy.optimize import minimize_scalar  # lazy: a job that solves for no root skips its import

    delta = float(minimize_scalar(squares, bounds=(guess - 3.0, guess + 3.0), method="bounded").x)
    sel = inside(delta)
    crest = crest_coefficient(energy) * float(t) ** AMPLITUDE_EXPONENT
    return float(np.max(np.abs(v[sel] - velocity(n[sel], t, energy, delta))) / crest), delta
