"""Observable extraction on small synthetic trajectories with known answers."""

import numpy as np
import pytest

from analysis import observables
from analysis.observables import measured, pulse_reading, short_chain
from theory.exact import solve_chain


def record(time, u, v, thermo=None):
    return {
        "time": np.asarray(time, float),
        "displacement": np.asarray(u, float),
        "velocity": np.asarray(v, float),
        "thermo": thermo or {},
    }


def test_t_star_of_the_exact_two_particle_chain():
    t = np.arange(0, 4.0, 0.05)
    sol = solve_chain(2, times=t)
    runs = {2: record(t, sol.displacements, sol.velocities)}
    # Hermite interpolation across the frame that holds the opening (its third derivative
    # jumps there): 1.2e-6 at frames every 0.05, 30 times below the dt^2 error of the run.
    assert abs(short_chain.t_star(runs, {}) - np.pi / np.sqrt(2)) < 2e-6


def test_final_velocities_refuse_a_run_that_is_not_over():
    t = np.arange(0, 2.0, 0.05)  # the contact opens at 2.22
    sol = solve_chain(2, times=t)
    with pytest.raises(observables.ObservableError, match="run too short"):
        short_chain.final_velocities({2: record(t, sol.displacements, sol.velocities)}, {})


@pytest.mark.parametrize("exponent", [None, -1 / 6])
def test_power_fit_recovers_a_known_law(exponent):
    x = np.array([10.0, 30, 100, 300, 1000])
    c, p = measured.power_fit(x, 1.25 * x ** (-1 / 6), exponent)
    assert abs(c.value - 1.25) < 1e-12 and abs(p.value + 1 / 6) < 1e-12
    assert c.sigma < 1e-10 and "5 points" in c.fit_range
    c_neg, _ = measured.power_fit(x, -0.16 * x ** (-5 / 6), None)
    assert abs(c_neg.value + 0.16) < 1e-12


def triangle_frame(n=200, crest=120, half=20, rear_at=108, peak=0.5):
    k = np.arange(1, n + 1, dtype=float)
    v = peak * np.clip(1 - np.abs(k - crest) / half, 0, None)
    v[k < rear_at] = -0.01
    # Compressions u_i - u_{i+1} equal to the velocities: kinetic and potential energy are equal.
    u = np.concatenate([[0.0], -np.cumsum(v[:-1])])
    return k, u, v


def test_pulse_shape_of_a_triangle():
    k, u, v = triangle_frame()
    s = pulse_reading.pulse_shape(100.0, u, v)
    assert abs(s.crest - 120) < 1e-12 and abs(s.peak - 0.5) < 1e-12
    v_rear = 0.5 * (1 - 12 / 20)
    assert abs(s.rear - (107 + 0.01 / (0.01 + v_rear))) < 1e-12
    assert abs(s.front - (120 + (1 - pulse_reading.FRONT_FRACTION) * 20)) < 1e-9
    assert abs(s.energy_ratio - 1.0) < 0.02


def test_pulse_observables_follow_a_scaled_triangle():
    """A triangle that widens as t^(1/3) and falls as t^(-1/6): the fits return the laws."""
    times = [50.0, 100.0, 200.0, 400.0]
    n = 600
    us, vs, wl_expected = [], [], []
    for t in times:
        k = np.arange(1, n + 1, dtype=float)
        half = 2.0 * t ** (1 / 3)
        crest = t
        v = 0.7 * t ** (-1 / 6) * (1 - np.abs(k - crest) / half)  # linear through the 1 % level
        v[k < crest - 0.9 * half] = -1e-3
        first = int(np.ceil(crest - 0.9 * half))  # first particle inside the pulse
        rear = (first - 1) + 1e-3 / (1e-3 + v[first - 1])
        wl_expected.append((crest + (1 - pulse_reading.FRONT_FRACTION) * half - rear) / t ** (1 / 3))
        us.append(np.concatenate([[0.0], -np.cumsum(v[:-1])]))
        vs.append(v)
    runs = {n: record(times, us, vs)}
    scene = {"fit_range": [50, 400]}
    a = pulse_reading.amplitude_coefficient(runs, scene)
    g_max = pulse_reading.theory_profile().crest[1]
    assert abs(a.value - 0.7 / g_max) < 1e-3 * a.value
    assert abs(pulse_reading.amplitude_exponent(runs, scene).value + 1 / 6) < 1e-3
    assert abs(pulse_reading.width_exponent(runs, scene).value - 1 / 3) < 2e-2
    wl = pulse_reading.wavelength_coefficient(runs, scene)
    assert abs(wl.value - np.mean(wl_expected)) < 1e-9


def test_momentum_and_energy_from_thermo():
    t = np.arange(1.0, 801.0)
    thermo = {"time": t, "forward_momentum": 0.95 * t ** (1 / 6), "forward_kinetic_energy": 0.48 + 0 * t}
    runs = {900: record([0.0], [[0.0]], [[0.0]], thermo)}
    scene = {"fit_range": [50, 800]}
    assert abs(pulse_reading.momentum_coefficient(runs, scene).value - 0.95) < 1e-12
    assert abs(pulse_reading.momentum_exponent(runs, scene).value - 1 / 6) < 1e-12
    assert abs(pulse_reading.forward_energy(runs, scene).value - 0.48) < 1e-15


def test_rebound_fit_of_known_final_velocities():
    n = 100
    k = np.arange(1, n + 1, dtype=float)
    v = -0.158 * k ** (-5 / 6)
    v[80:] = 0.3  # the pulse, still ahead
    u = -np.arange(n)[::-1] * 0.01  # every contact open: u_i < u_{i+1}
    runs = {n: record([10.0], [u], [v])}
    scene = {"rebound_fit_range": [5, 60]}
    c = pulse_reading.rebound_coefficient(runs, scene)
    assert abs(c.value + 0.158) < 1e-12 and c.fit_range == "n = 5..60"
    assert abs(pulse_reading.rebound_exponent(runs, scene).value + 5 / 6) < 1e-12


def test_a_rebound_fit_over_a_closed_contact_names_it_and_the_step():
    """A gap closed again in the wake (as a coarse step's oscillation does) is named by its
    particles, with the two remedies: a smaller omega_dt or a smaller range."""
    n = 100
    v = -0.158 * np.arange(1, n + 1, dtype=float) ** (-5 / 6)
    u = -np.arange(n)[::-1] * 0.01
    u[41] = u[40]  # particles 41 and 42 touch
    runs = {n: record([10.0], [u], [v])}
    with pytest.raises(observables.ObservableError) as e:
        pulse_reading.rebound_coefficient(runs, {"rebound_fit_range": [5, 60]})
    assert "1 of them, the first between particles 41 and 42" in str(e.value)
    assert "smaller omega_dt" in str(e.value) and "smaller rebound_fit_range" in str(e.value)


def test_flyoff_count_and_end_velocity():
    runs = {}
    for n in (100, 200, 400):
        m = int(round(1.8 * n ** (1 / 3)))
        v = np.full(n, -0.01)
        v[-m:] = np.linspace(0.05, 1.4 * n ** (-1 / 6), m)
        u = np.cumsum(np.full(n, 1e-3))  # every contact open
        runs[n] = record([1.0], [u], [v])
    c = pulse_reading.flyoff_count_coefficient(runs, {})
    assert abs(c.value - 1.8) < 0.05
    assert abs(pulse_reading.flyoff_end_velocity(runs, {}).value - 1.4) < 1e-12
