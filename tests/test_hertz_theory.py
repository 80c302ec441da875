"""theory.hertz: the virial identity, the discrete solitary wave and Nesterenko's compacton,
each against a computation that does not use it (scipy's integrator, finite differences)."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from theory import hertz


def launched_chain(alpha: float, v_max: float, n: int, crest: float):
    """Displacements and velocities of an n-chain carrying the computed wave with its crest at
    ``crest``: v_n = V(n - crest), r_n = R(n + 1/2 - crest), u = 0 ahead of the wave."""
    wave = hertz.scaled(alpha, v_max)
    idx = np.arange(n)
    v = wave.velocity_at(idx - crest)
    r = wave.strain_at(idx[:-1] + 0.5 - crest)
    u = np.r_[np.cumsum(r[::-1])[::-1], 0.0]
    return wave, u, v


@pytest.mark.parametrize("alpha", [1.5, 2.0])
def test_the_discrete_wave_propagates_unchanged_under_an_independent_integration(alpha):
    """scipy's DOP853 carries the chain launched with the wave 25 particles on: the velocity
    profile is the launched one moved by c t, to 1e-9 of the crest (the wave's own residual is
    1e-14; the integrator's tolerance sets the rest)."""
    n, crest = 60, 15.0
    wave, u, v = launched_chain(alpha, 0.3, n, crest)
    t_end = 25.0 / wave.c
    sol = solve_ivp(hertz.power_chain_rhs(alpha, n), (0.0, t_end), np.r_[u, v], method="DOP853", rtol=1e-12, atol=1e-15)
    moved = wave.velocity_at(np.arange(n) - crest - wave.c * t_end)
    assert np.max(np.abs(sol.y[n:, -1] - moved)) < 1e-9 * wave.v_max


def test_a_wrong_speed_does_not_propagate_unchanged():
    """The same check fails for the compacton's speed: it can tell the discrete wave's apart."""
    n, crest, alpha = 60, 15.0, 1.5
    wave, u, v = launched_chain(alpha, 1.0, n, crest)
    c_wrong = hertz.compacton_speed_coefficient(alpha)
    t_end = 25.0 / wave.c
    sol = solve_ivp(hertz.power_chain_rhs(alpha, n), (0.0, t_end), np.r_[u, v], method="DOP853", rtol=1e-10, atol=1e-13)
    moved = wave.velocity_at(np.arange(n) - crest - c_wrong * t_end)
    assert np.max(np.abs(sol.y[n:, -1] - moved)) > 1e-2


@pytest.mark.parametrize("alpha", [1.5, 2.0, 3.0])
def test_the_virial_identity_holds_along_a_trajectory(alpha):
    """dG/dt = 2K - (alpha+1) U: G = sum u p along an impact integrated by scipy, differentiated by
    the five-point stencil (error h^4 G^(5), 1e-8 here), against virial_rate of the same states."""
    n = 30
    y0 = np.zeros(2 * n)
    y0[n] = 1.0  # particle 1 hits the chain at v0 = 1
    t = np.linspace(0.0, 20.0, 2001)
    sol = solve_ivp(hertz.power_chain_rhs(alpha, n), (0.0, 20.0), y0, t_eval=t, method="DOP853", rtol=1e-12, atol=1e-14)
    u, v = sol.y[:n], sol.y[n:]
    g = np.sum(u * v, axis=0)
    h = t[1] - t[0]
    dg = (g[:-4] - 8 * g[1:-3] + 8 * g[3:-1] - g[4:]) / (12 * h)
    rate = np.array([hertz.virial_rate(u[:, k], v[:, k], alpha) for k in range(2, t.size - 2)])
    assert np.max(np.abs(dg - rate)) < 1e-6 * np.max(np.abs(rate))
    # and the stencil can tell: twice the potential's weight misses by far more
    wrong = rate - (alpha + 1.0) * np.array(
        [np.sum(np.clip(u[:-1, k] - u[1:, k], 0, None) ** (alpha + 1)) / (alpha + 1) for k in range(2, t.size - 2)]
    )
    assert np.max(np.abs(dg - wrong)) > 1e-2


@pytest.mark.parametrize("alpha", [1.5, 2.0, 3.0])
def test_the_identity_of_a_part_of_the_chain_has_its_two_boundary_terms(alpha):
    """dG_ab/dt = 2K_ab - (alpha+1) U_ab + u_a F(r_(a-1)) - u_b F(r_b) for the particles a..b inside
    an impact integrated by scipy: G over them differentiated by the five-point stencil against
    part_virial_rate, both ends' contacts compressed at some of the times; without the boundary
    terms (the part's own 2K - (alpha+1) U) it misses by far.  (At alpha = 1 the force's slope
    jumps where a contact opens, so the stencil's error there is h^2: the next test's exact chain
    checks alpha = 1.)"""
    n, lo, hi = 30, 6, 14
    y0 = np.zeros(2 * n)
    y0[n] = 1.0
    t = np.linspace(0.0, 20.0, 2001)
    sol = solve_ivp(hertz.power_chain_rhs(alpha, n), (0.0, 20.0), y0, t_eval=t, method="DOP853", rtol=1e-12, atol=1e-14)
    u, v = sol.y[:n], sol.y[n:]
    g = np.sum(u[lo : hi + 1] * v[lo : hi + 1], axis=0)
    h = t[1] - t[0]
    dg = (g[:-4] - 8 * g[1:-3] + 8 * g[3:-1] - g[4:]) / (12 * h)
    states = range(2, t.size - 2)
    rate = np.array([hertz.part_virial_rate(u[:, k], v[:, k], alpha, lo, hi) for k in states])
    scale = np.max(np.abs(rate))
    assert np.max(np.abs(dg - rate)) < 1e-6 * scale
    r = np.clip(u[:-1] - u[1:], 0, None)
    assert np.max(r[lo - 1]) > 0.1 and np.max(r[hi]) > 0.1  # both boundary contacts act
    inside = np.array(
        [np.sum(v[lo : hi + 1, k] ** 2) - np.sum(r[lo:hi, k] ** (alpha + 1)) for k in states]
    )  # 2K - (alpha+1) U of the part alone
    assert np.max(np.abs(dg - inside)) > 1e-2 * scale
    # the whole chain has no boundary term: virial_rate
    k = t.size // 2
    assert hertz.part_virial_rate(u[:, k], v[:, k], alpha, 0, n - 1) == pytest.approx(
        hertz.virial_rate(u[:, k], v[:, k], alpha), rel=1e-12
    )


#: The windows [t, 1.25 t] over which linear_pulse_virial's numbers are read (docs/hertz.md).
LINEAR_WINDOWS = (10.0, 20.0, 40.0, 80.0, 160.0)


@pytest.fixture(scope="module")
def linear_pulse():
    """theory.hertz.linear_pulse_virial every 0.25/omega over the windows (the exact solver, 1 s)."""
    return hertz.linear_pulse_virial(np.arange(LINEAR_WINDOWS[0], 1.25 * LINEAR_WINDOWS[-1], 0.25))


def _windows(r, values, reduce):
    return np.array([reduce(values[(r.times >= lo) & (r.times < 1.25 * lo)]) for lo in LINEAR_WINDOWS])


def _rms(x):
    return float(np.sqrt(np.mean(x**2)))


def test_the_identity_takes_the_linear_pulse_to_equipartition(linear_pulse):
    """At alpha = 1 (the exact solver): the identity's K/U of the pulse, 1 + (dG_p/dt - B)/(2 U_p),
    is the pulse's own K/U to the stencil's 1e-5, and without the rear contact's term B it misses by
    more than a tenth; its distance from 1 falls about as t^(-5/3) (the rear term as t^(-2/3)), and
    over the last window it lies within the printed rounding of pulse.equipartition, whose statement
    is K/U = 1 = (alpha+1)/2 in the limit of a wide pulse."""
    from theory import registry

    r = linear_pulse
    assert np.max(np.abs(r.identity - r.ratio)) < 1e-5
    assert np.max(np.abs((r.identity + r.rear_term) - r.ratio)) > 0.1  # "K_p - U_p = dG_p/dt / 2" is wrong
    closed = np.mean(r.rear_term > 0)
    assert 0.3 < closed < 0.7  # the rear contact is closed about half the time
    spread = _windows(r, r.identity - 1.0, _rms)
    rear = _windows(r, r.rear_term, np.mean)
    assert np.all(np.diff(spread) < 0) and np.all(np.diff(rear) < 0)
    slope = np.polyfit(np.log(LINEAR_WINDOWS), np.log(spread), 1)[0]
    assert slope == pytest.approx(-5 / 3, abs=0.15), slope
    slope = np.polyfit(np.log(LINEAR_WINDOWS), np.log(rear), 1)[0]
    assert slope == pytest.approx(-2 / 3, abs=0.1), slope
    entry = registry.claim("pulse.equipartition")
    assert entry["printed"] == hertz.virial_ratio(1.0)
    last = r.times >= 1.25 * LINEAR_WINDOWS[-2]
    assert np.max(np.abs(r.identity[last] - entry["printed"])) < registry.rounding(entry)
    assert np.all(r.whole > 1.0)  # the particles left behind: the whole chain stays above 1


def test_hertz_md_quotes_the_identity_at_alpha_1(linear_pulse):
    """docs/hertz.md's numbers of the identity at alpha = 1, each as linear_pulse_virial computes it."""
    from tests.test_readme_commands import _quoted, _shows

    r = linear_pulse
    rear, spread = _windows(r, r.rear_term, np.mean), _windows(r, r.identity - 1.0, _rms)
    (whole,) = _quoted("docs/hertz.md", r"the whole chain's K/U stays above 1 \(([\d.]+) at ω t = 150\)")
    _shows(whole, r.whole[np.argmin(np.abs(r.times - 150.0))], "the whole chain's K/U at 150")
    shown = _quoted(
        "docs/hertz.md",
        r"averages ([\d.]+ %) over ω t = 10-12.5 and ([\d.]+ %) over 160-200, .* K_p/U_p − 1 is "
        r"([\d.]+ %) \(rms\) over ω t = 10-12.5 and (\S+) over 160-200",
    )
    for text, value, what in zip(shown, (rear[0], rear[-1], spread[0], spread[-1]), ("rear", "rear", "K/U", "K/U")):
        _shows(text, value, what)


@pytest.mark.parametrize("alpha", [1.1, 1.5, 2.0, 4.0])
def test_the_waves_energy_partition_is_the_virial_ratio(alpha):
    """<K>/<U> from the profile equals (alpha+1)/2, which the identity predicts for any steady wave."""
    assert hertz.energy_partition(alpha) == pytest.approx(hertz.virial_ratio(alpha), rel=1e-12)


def striker_crest_speed(alpha: float, v0: float, n: int = 60, read: tuple[int, int] = (25, 45)):
    """The wave a striker at v0 launches on an n-chain at rest, integrated by DOP853 (rtol 1e-10):
    its speed, the inverse slope of the crest's times at particles ``read`` (1-based) against their
    number, and its crest velocity there, the mean of theirs; each particle's crest from the
    parabola through its three highest samples on a grid of 500 per unit of the chain's own time."""
    y0 = np.zeros(2 * n)
    y0[n] = v0
    p = hertz.speed_exponent(alpha)
    t_end = (read[1] + 8) / (hertz.speed_coefficient(alpha) * (0.5 * v0) ** p)  # past the last read particle
    sol = solve_ivp(
        hertz.power_chain_rhs(alpha, n), (0, t_end), y0, method="DOP853", rtol=1e-10, atol=1e-14 * v0, dense_output=True
    )
    h = 0.002 * v0**-p
    t = np.arange(0.0, t_end, h)
    particles = np.arange(read[0] - 1, read[1])
    velocity = sol.sol(t)[n:][particles]
    j = np.argmax(velocity, axis=1)
    a, b, c = (velocity[particles - particles[0], j + k] for k in (-1, 0, 1))
    shift = 0.5 * (a - c) / (a - 2 * b + c)
    times, crests = t[j] + shift * h, b - 0.25 * (a - c) * shift
    return 1.0 / np.polyfit(particles, times, 1)[0], float(np.mean(crests))


@pytest.mark.parametrize("alpha", [1.5, 2.0])
def test_the_speed_scales_as_the_power_of_the_crest(alpha):
    """c = C v_max^((alpha-1)/(alpha+1)), measured: the striker's impact integrated at v0 = 1 and
    0.01 (power_chain_rhs, no theory of the wave), each wave's speed read from its crest times.  The
    exponent between the two is the power law's scaling (exact for the equations, so to the
    integrator's tolerance here), and each speed is the discrete wave's C v_max^p to 1e-7, where
    Nesterenko's compacton's C is 2.4 % (alpha = 3/2) and 6 % (alpha = 2) off.  One LAMMPS run
    cannot measure the exponent: along it the crest's exponent in time is 3e-7 (docs/hertz.md), no
    lever arm for speed against crest."""
    (ca, va), (cb, vb) = striker_crest_speed(alpha, 1.0), striker_crest_speed(alpha, 0.01)
    assert vb / va == pytest.approx(0.01, rel=1e-6)  # the crest is a fixed share of v0
    assert np.log(cb / ca) / np.log(vb / va) == pytest.approx(hertz.speed_exponent(alpha), abs=1e-8)
    for c, v in ((ca, va), (cb, vb)):
        measured = c / v ** hertz.speed_exponent(alpha)
        assert measured == pytest.approx(hertz.speed_coefficient(alpha), rel=1e-7)
        assert abs(measured / hertz.compacton_speed_coefficient(alpha) - 1) > 2e-2


def test_the_grid_is_converged():
    """Twice the points per spacing changes the speed coefficient and the width by round-off."""
    coarse = (hertz.speed_coefficient(1.5), hertz.solitary_width(1.5, 0.01))
    try:
        hertz.POINTS_PER_SPACING = 64
        hertz.unit_wave.cache_clear()
        hertz._spline.cache_clear()
        fine = (hertz.speed_coefficient(1.5), hertz.solitary_width(1.5, 0.01))
    finally:
        hertz.POINTS_PER_SPACING = 32
        hertz.unit_wave.cache_clear()
        hertz._spline.cache_clear()
    assert fine[0] == pytest.approx(coarse[0], rel=1e-12)
    assert fine[1] == pytest.approx(coarse[1], rel=1e-12)


def test_the_profiles_between_grid_points_are_the_band_limited_interpolant():
    """The spline on the refined grid (theory.hertz.UPSAMPLING) against the trigonometric
    interpolant of the grid, summed directly: 1e-10 of the crest."""
    w = hertz.unit_wave(1.5)
    x = np.linspace(-3.0, 3.0, 301) + 1 / 97
    n = w.xi.size
    q = 2 * np.pi * np.fft.fftfreq(n, d=1.0 / hertz.POINTS_PER_SPACING)
    direct = np.real(np.exp(1j * np.outer(x - w.xi[0], q)) @ (np.fft.fft(w.velocity) / n))
    assert np.max(np.abs(hertz.scaled(1.5, w.velocity.max()).velocity_at(x) - direct)) < 1e-10 * w.velocity.max()


@pytest.mark.parametrize("alpha", [1.1, 1.5, 2.0, 4.0])
def test_the_compactons_energy_partition_is_wallis_s(alpha):
    """K/U of the compacton, integrated from its profile, against Wallis's integrals of its cos powers:
    v = c r and c^2 = (alpha+1)/(2 alpha) r_max^(alpha-1) make it (alpha+1)^2/(4 alpha) I_p / I_q,
    I_p = int cos^p over (-pi/2, pi/2), p = 4/(alpha-1) and q = 2(alpha+1)/(alpha-1).  It is not the
    identity's (alpha+1)/2 (the continuum's wave does not solve the chain) and tends to it as alpha -> 1."""

    def wallis(p: float) -> float:
        return math.sqrt(math.pi) * math.gamma((p + 1) / 2) / math.gamma(p / 2 + 1)

    expected = (alpha + 1) ** 2 / (4 * alpha) * wallis(4 / (alpha - 1)) / wallis(2 * (alpha + 1) / (alpha - 1))
    got = hertz.compacton_energy_partition(alpha)
    assert got == pytest.approx(expected, rel=1e-12)
    assert abs(got - hertz.virial_ratio(alpha)) > 1e-3 * (alpha - 1)
    if alpha == 1.5:
        assert got == pytest.approx(1.157, abs=5e-4)  # Nesterenko's value the issue quotes


def test_hertz_md_quotes_the_compactons_energy_partition():
    """docs/hertz.md's K/U of the compacton at alpha = 3/2 and 2, in its text and its table."""
    from tests.test_readme_commands import _quoted, _shows

    for pattern in (
        r"is K/U = \(α\+1\)³/\(2α\(α\+3\)\) \(Wallis's integrals of its cosine powers\): ([\d.]+) at α = 3/2 and "
        r"([\d.]+) at α = 2",
        r"\| `hertz.energy_partition` \| K/U < 1; Nesterenko ([\d.]+) \(([\d.]+) at α = 2, `continuum`\)",
    ):
        for text, alpha in zip(_quoted("docs/hertz.md", pattern), (1.5, 2.0)):
            _shows(text, hertz.compacton_energy_partition(alpha), f"the compacton's K/U at {alpha}")


def test_the_compacton_solves_nesterenkos_long_wave_equation():
    """c^2 r = F(r) + F(r)''/12 inside its support, F'' by finite differences."""
    alpha, v_max = 1.5, 0.5
    c = hertz.compacton_speed_coefficient(alpha) * v_max ** hertz.speed_exponent(alpha)
    x = np.linspace(-2.0, 2.0, 4001)
    r = hertz.compacton_velocity(x, alpha, v_max) / c
    f = r**alpha
    h = x[1] - x[0]
    f2 = (f[2:] - 2 * f[1:-1] + f[:-2]) / h**2
    assert np.max(np.abs(c**2 * r[1:-1] - f[1:-1] - f2 / 12)) < 1e-5 * c**2 * r.max()
    assert hertz.compacton_width(alpha, 0.0) == pytest.approx(np.pi * np.sqrt(3.0))  # 5.44 particles


def test_the_discrete_wave_approaches_the_compacton_as_it_widens():
    """As alpha -> 1 the wave widens and the long-wave approximation becomes exact: the speed
    coefficients differ by 2.4 % at Hertz and by 0.15 % at alpha = 1.1."""
    gap = {a: abs(hertz.speed_coefficient(a) / hertz.compacton_speed_coefficient(a) - 1) for a in (1.1, 1.5, 2.0)}
    assert gap[1.1] < gap[1.5] < gap[2.0]
    assert gap[1.1] < 2e-3


def test_alpha_outside_its_range_is_refused():
    with pytest.raises(ValueError, match=r"alpha = 1.0: allowed range \[1.1, 4\]"):
        hertz.unit_wave(1.0)


def test_the_solitary_command():
    out = subprocess.run(
        [sys.executable, "-m", "theory", "solitary", "--alpha", "1.5", "--json"], capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    assert got["discrete"]["speed_coefficient"] == hertz.speed_coefficient(1.5)
    assert got["virial_ratio"] == 1.25
    bad = subprocess.run([sys.executable, "-m", "theory", "solitary", "--alpha", "nan"], capture_output=True, text=True)
    assert bad.returncode == 2
    assert bad.stderr.count("\n") == 1 and "--alpha = 'nan': allowed range [1.1, 4]" in bad.stderr


@pytest.mark.parametrize("alpha", [1.5, 2.0])
def test_the_impact_is_the_same_in_v0_at_any_v0_and_conserves_its_energy(alpha):
    """theory.hertz.impact at v0 = 1 stands for every v0 (the power law's scaling): the chain
    integrated again at v0 = 0.01 gives the same crest over v0 at the same particle, to the
    integrator's tolerance; and the wave's energy and the left-behind particles' make up the impact's."""
    im = hertz.impact(alpha)
    n, v0, p = hertz.IMPACT_CHAIN, 0.01, hertz.IMPACT_READ[0]
    y0 = np.zeros(2 * n)
    y0[n] = v0
    t_end = 40.0 * v0 ** (-(alpha - 1) / (alpha + 1))  # the scaled time of 40 at v0 = 1: past particle 21
    sol = solve_ivp(
        hertz.power_chain_rhs(alpha, n), (0, t_end), y0, method="DOP853", rtol=1e-10, atol=1e-16, dense_output=True
    )
    t = np.linspace(0, t_end, 40001)
    v = sol.sol(t)[n + p - 1]
    assert abs(v.max() / v0 - im.crests[0]) < 1e-5 * im.crests[0]
    behind = 0.5 * np.sum(im.behind**2) / 0.5
    assert 0.98 < im.wave_energy < 1.0 and im.wave_energy + behind <= 1.0 + 1e-9
    assert np.all(im.behind < 0) and np.all(np.diff(im.behind) > 0)  # each slower than the next: apart


@pytest.mark.parametrize("alpha", [2.4, 3.0, 4.0])
def test_every_exponent_the_config_allows_gives_the_theory_jobs_numbers(config, alpha):
    """A hertz scene at a stiff exponent the check accepts (up to ALPHA_RANGE's 4, v0 low enough for
    the compression bound): the theory job's values for it are computed (the impact's chain had been
    too short for a wave that fast, and the job had crashed after every LAMMPS run)."""
    from analysis.judging.compare import scene_theory
    from pipeline.config import check_config, complete_scenes
    from pipeline.runs import scene_theory_inputs
    from theory.contact_law import ALPHA_RANGE

    assert ALPHA_RANGE[0] <= alpha <= ALPHA_RANGE[1]
    config["scenes"] = {"hertz": {"why": "x", "contact_exponent": alpha, "v0": 0.001}}
    check_config(config, with_theory=False)
    (entry,) = scene_theory_inputs(complete_scenes(config))
    values = scene_theory(entry["kind"], entry["given"])
    assert values and all(v is not None for v in values.values()), values


@pytest.mark.parametrize("alpha", [1.1, 1.5, 2.0, 3.0, 4.0])
def test_the_checks_slowest_crest_lies_below_the_impacts_crest(alpha):
    """The config check's bound of the formed wave's crest (pipeline.scenes.slowest_crest, which
    sets the fewest particles a fit range sees) lies below the impact's own integration."""
    from pipeline.scenes import slowest_crest

    assert slowest_crest(alpha) < hertz.impact(alpha).crests[-1]


@pytest.mark.parametrize(
    "scene", [{"fit_range": [290.0, 300.0]}, {"contact_exponent": 4.0, "v0": 0.0001}], ids=["narrow", "slow"]
)
def test_a_fit_range_the_crest_crosses_too_few_particles_in_is_refused(config, scene):
    """A hertz scene whose fit range the wave's crest crosses too few particles in for its fits (a
    narrow range, or a slow wave): refused by fit_range before any run (it had failed in compare)."""
    from tests.conftest import refused

    config["scenes"] = {"hertz": {"why": "x", **scene}}
    refused(config, "scenes.hertz.fit_range", "where its fits need", key="scenes.hertz.fit_range")
