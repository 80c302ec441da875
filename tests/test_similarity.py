"""The similarity pulse (theory.similarity): the equation it solves, its normalisation, its
energy from the exact solver, and its profile against the exact solution of a long chain."""

import numpy as np
import pytest
from numpy.polynomial import chebyshev
from scipy.special import airy

from tests.conftest import exact_chains
from theory import similarity as sim
from theory.exact import exact_chain, solve_chain

pytestmark = exact_chains

#: The energy of these tests: the exact 600-chain's (a second; within 1e-5 of the 2000-chain's).
ENERGY_CHAIN = 600


@pytest.fixture(scope="module")
def energy():
    return sim.pulse_energy(ENERGY_CHAIN)


def test_the_profile_solves_the_similarity_equation():
    """G(xi) = Ai^2(2^(1/3) xi) satisfies G''' = 8 xi G' + 4 G (step 2), differentiated spectrally
    from the module's own profile, not from Airy's equation."""
    lo, hi = sim.edge(0.0, "rear") + 0.3, 4.0
    xi = np.cos(np.pi * (np.arange(400) + 0.5) / 400) * (hi - lo) / 2 + (hi + lo) / 2
    g = chebyshev.Chebyshev.fit(xi, sim.shape(sim.SCALE * xi), 60, domain=[lo, hi])
    x = np.linspace(lo + 0.1, hi - 0.1, 200)
    residual = g.deriv(3)(x) - 8 * x * g.deriv(1)(x) - 4 * g(x)
    assert np.max(np.abs(residual)) < 1e-8 * np.max(np.abs(4 * g(x)))
    # Bi^2, the other solution that grows ahead, fails it only by the finite-energy condition:
    # the test can tell a wrong profile (Ai instead of Ai^2 fails the equation).
    wrong = chebyshev.Chebyshev.fit(xi, airy(sim.SCALE * xi)[0], 60, domain=[lo, hi])
    bad = wrong.deriv(3)(x) - 8 * x * wrong.deriv(1)(x) - 4 * wrong(x)
    assert np.max(np.abs(bad)) > 1e-2


def test_the_pulse_solves_the_right_going_equation(energy):
    """V(x, t) satisfies V_t + V_x + V_xxx / 24 = 0 (step 1), by central differences."""
    t, h = 400.0, 0.05
    x = t + sim.edge(0.01, "front") * t ** (1 / 3) * np.linspace(-0.8, 0.9, 50) + 1.0
    V = lambda x, t: sim.velocity(x, t, energy["value"], 1.0)
    vt = (V(x, t + h) - V(x, t - h)) / (2 * h)
    vx = (V(x + h, t) - V(x - h, t)) / (2 * h)
    vxxx = (V(x + 2 * h, t) - 2 * V(x + h, t) + 2 * V(x - h, t) - V(x - 2 * h, t)) / (2 * h**3)
    dispersion = np.max(np.abs(vxxx / 24))
    assert np.max(np.abs(vt + vx + vxxx / 24)) < 1e-3 * dispersion
    # Without its dispersion the pulse would not change shape: the term is what V_t balances.
    assert np.max(np.abs(vt + vx)) > 0.5 * dispersion


def test_energy_normalisation_and_airy_integrals(energy):
    """int V^2 dx = eps (step 4) and int V dx = K_f (step 5), integrated over x; int Ai^2 = Ai'(a_1)^2."""
    from scipy.integrate import quad  # here, not at collection: every worker collects

    eps, t = energy["value"], 800.0
    rear = t + 1.0 + sim.edge(0.0, "rear") * t ** (1 / 3)
    e2, _ = quad(lambda x: sim.velocity(x, t, eps, 1.0) ** 2, rear, t + 60 * t ** (1 / 3), limit=400, epsabs=1e-13)
    assert e2 == pytest.approx(eps, rel=1e-9)
    k, _ = quad(lambda x: sim.velocity(x, t, eps, 1.0), rear, t + 60 * t ** (1 / 3), limit=400, epsabs=1e-13)
    assert k == pytest.approx(sim.momentum_coefficient(eps) * t ** (1 / 6), rel=1e-9)
    assert sim.ai_power_integral(2) == pytest.approx(sim.airy_landmarks().prime_at_rear ** 2, rel=1e-12)
    # The rebound law is the momentum balance: -dK_f/dt.
    dk = (sim.momentum_coefficient(eps) * (t + 1) ** (1 / 6) - sim.momentum_coefficient(eps) * (t - 1) ** (1 / 6)) / 2
    assert -dk == pytest.approx(sim.rebound_coefficient(eps) * t ** (-5 / 6), rel=1e-6)


def test_the_edges_are_where_the_profile_falls_to_the_fraction():
    crest = sim.airy_landmarks().at_crest ** 2
    for f in (0.1, 0.01, 0.001):
        for side in ("front", "rear"):
            assert sim.shape(sim.SCALE * sim.edge(f, side)) == pytest.approx(f * crest, rel=1e-10)
    assert sim.shape(sim.SCALE * sim.edge(0.0, "rear") - 1e-9) == 0.0
    with pytest.raises(ValueError):
        sim.edge(0.0, "front")


def test_the_tail_of_the_energy_sum_is_self_consistent():
    """Velocities that follow the law exactly, c_inf n^(-5/6) at the energy they imply, give that
    energy back however many of them are summed: the tail zeta(5/3, M+1) starts right after M."""
    kappa = sim.rebound_coefficient(1.0) ** 2
    from scipy.special import zeta

    eps = 1.0 / (2.0 + kappa * zeta(5 / 3))
    c = sim.rebound_coefficient(eps)
    for m in (10, 100, 1000):
        v = c * np.arange(1, m + 1) ** (-5 / 6)
        assert sim.energy_from_rebounds(v) == pytest.approx(eps, rel=1e-12)


def test_the_particles_summed_are_those_of_any_longer_chain():
    """Particles 1..N/2 leave before the far end's reflection can reach them (the chains of
    Fig. 12's claim, which this process solves anyway)."""
    short, long = exact_chain(400).final_velocities, exact_chain(600).final_velocities
    assert np.max(np.abs(short[:200] - long[:200])) < 1e-12
    assert np.max(np.abs(short[:395] - long[:395])) > 1e-9  # the far end does reach the last ones


def test_the_energy_from_the_exact_solver_converges(energy):
    small = sim.pulse_energy(200)
    assert abs(small["value"] - energy["value"]) < 3 * small["sigma"]
    assert energy["sigma"] < small["sigma"] < 1e-4
    assert energy["source"] == "theory.exact" and energy["left_behind"] == ENERGY_CHAIN // 2


@pytest.mark.parametrize("law", sorted(sim.LAWS))
def test_every_law_propagates_the_energy(law, energy):
    value, sigma = sim.law(law, energy["value"], energy["sigma"])
    hi, _ = sim.law(law, energy["value"] * (1 + 1e-6))
    power = sim.LAWS[law][1]
    assert (hi - value) == pytest.approx(power * value * 1e-6, rel=1e-3, abs=1e-15)
    assert sigma == pytest.approx(abs(power * value) * energy["sigma"] / energy["value"], abs=1e-300)


def test_the_exact_profile_converges_to_the_similarity_pulse(energy):
    """The exact 1100-chain at omega t = 200, 500 and 900 against V with only delta fitted:
    the largest deviation over the pulse falls with t and is below 0.5 % of the crest at 900."""
    times = (200.0, 500.0, 900.0)
    sol = solve_chain(1100, times=times, max_time=901.0)
    n = np.arange(1, 1101, dtype=float)
    dev = [sim.profile_deviation(n, sol.velocities[k], t, energy["value"])[0] for k, t in enumerate(times)]
    assert dev[0] > dev[1] > dev[2] and dev[2] < 0.005
    # With the paper's own energy share (Eq. 25, 0.4761 as theory recomputes it) the profile misses.
    from theory.pulse import pulse_energy_fraction

    wrong = sim.profile_deviation(n, sol.velocities[2], times[2], pulse_energy_fraction())[0]
    assert wrong > 2 * dev[2]


def test_the_crest_and_front_laws_are_the_profiles_own(energy):
    """The crest coefficient is the numerical maximum of V(x, t) t^(1/6), and V at the front edge
    is FRONT_FRACTION of that maximum: independent of the Airy constants the laws use."""
    from scipy.optimize import minimize_scalar

    from analysis.observables.pulse_reading import FRONT_FRACTION

    eps, t, delta = energy["value"], 700.0, 0.5
    best = minimize_scalar(lambda x: -sim.velocity(x, t, eps, delta), bounds=(t - 10.0, t + 10.0), method="bounded")
    peak = -best.fun
    assert sim.crest_coefficient(eps) == pytest.approx(peak * t ** (1 / 6), rel=1e-9)
    front = t + delta + sim.front_coefficient(eps, FRONT_FRACTION) * t ** (1 / 3)
    assert sim.velocity(front, t, eps, delta) == pytest.approx(FRONT_FRACTION * peak, rel=1e-8)
    assert sim.flyoff_end_velocity_coefficient(eps) == pytest.approx(2 * peak * t ** (1 / 6), rel=1e-9)
