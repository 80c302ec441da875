"""The long-time fits (analysis.fitting.asymptotics) on synthetic laws with known answers."""

import numpy as np

from analysis.fitting.asymptotics import exponent_approach, sliding_fit_exponents
from analysis.observables.pulse_reading import pulse_series


def test_local_exponent_of_an_exact_power_law():
    x = np.logspace(1, 5, 33)
    loc = sliding_fit_exponents(x, 2.5 * x ** (-5 / 6))
    assert len(loc) >= 10
    assert max(abs(p + 5 / 6) for _, p, _ in loc) < 1e-12


def test_approach_recovers_the_correction_exponent():
    """y = x^(1/3) (1 + 0.5 x^-0.5): the local exponent is 1/3 - 0.25 x^-0.5 / (1 + ...)."""
    x = np.logspace(1, 6, 41)
    ap = exponent_approach(sliding_fit_exponents(x, x ** (1 / 3) * (1 + 0.5 * x**-0.5)), 1 / 3)
    assert ap["first"][1] < 0 and abs(ap["last"][1]) < abs(ap["first"][1]) / 10
    assert abs(ap["rate"] - 0.5) < 0.05


def test_no_rate_for_noise_around_the_exponent():
    x = np.logspace(1, 6, 41)
    rng = np.random.default_rng(1)
    ap = exponent_approach(sliding_fit_exponents(x, x ** (1 / 6) * (1 + 1e-4 * rng.standard_normal(x.size))), 1 / 6)
    assert "rate" not in ap


def test_pulse_series_reads_the_laws_of_eqs_33_and_34():
    """A sample that is exactly the theory's pulse gives back a(t), lambda(t) and the offsets."""
    from theory import pulse
    from theory.profile import initial_pulse

    p = initial_pulse(7)
    t = np.array([100.0, 1000.0])
    s = {
        "time": t,
        "peak": pulse.amplitude(t) * p.crest[1],
        "front": p.crest[0] + t + pulse.front_coefficient() * t ** (1 / 3),
        "rear": p.crest[0] + t + pulse.rear_coefficient() * t ** (1 / 3),
        "forward_momentum": pulse.momentum_coefficient() * t ** (1 / 6),
        "energy_ratio": np.ones(2),
    }
    out = pulse_series(s)
    assert np.allclose(out["amplitude"], pulse.amplitude(t))
    assert np.allclose(out["width"], pulse.width(t))
    assert np.allclose(out["front_offset"], pulse.front_coefficient() * t ** (1 / 3))
    assert np.allclose(out["wavelength"], pulse.wavelength_coefficient() * t ** (1 / 3))
