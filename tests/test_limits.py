"""analysis.fitting.limits: the limit of a law from its local coefficients, on series with known answers."""

import numpy as np
import pytest

from analysis.fitting import COVERAGE, limits

X = np.geomspace(10, 1e4, 25)


def test_synthetic_limits_are_recovered_within_the_stated_interval_in_95_of_100_seeds():
    """c_inf + b x^-gamma with noise: the 3-sigma interval holds the true c_inf."""
    hits = 0
    for seed in range(100):
        rng = np.random.default_rng(seed)
        c = 1.2 + 0.3 * X**-0.5 + 2e-4 * rng.standard_normal(X.size)
        r = limits.limit_with_dt(limits.extrapolate(X, c), None)
        assert "value" in r, r
        hits += abs(r["value"] - 1.2) <= r["three_sigma"]
    assert hits >= 95


@pytest.mark.parametrize("b1, b2", [(0.05, -1.0), (0.02, -0.5)])
def test_a_tail_with_both_lattice_corrections_is_covered_by_the_model_form(b1, b2):
    """c = 1 + b1 x^(-1/3) + b2 x^(-2/3), the lattice's two corrections of opposite signs, read by a
    single free power: its limit misses 1 by several times its fit and tail-start errors, and the
    model form (the two-power fit of the same tails) brings 1 inside the 3 sigma."""
    x = np.geomspace(10, 1e6, 41)
    sigma = np.full(x.size, 1e-6)
    c = 1 + b1 * x ** (-1 / 3) + b2 * x ** (-2 / 3) + sigma * np.random.default_rng(1).standard_normal(x.size)
    r = limits.extrapolate(x, c, sigma)
    assert "value" in r, r
    assert abs(r["value"] - 1) > COVERAGE * np.hypot(r["sigma_fit"], r["sigma_range"])
    assert r["lattice_value"] == pytest.approx(1, abs=1e-5)
    assert abs(r["value"] - 1) <= limits.limit_with_dt(r, None)["three_sigma"]


def test_a_growing_coefficient_is_not_extrapolable():
    """count / N^(1/3) growing as N^0.037 (the fly-off count): no limit, and the reason says so."""
    r = limits.extrapolate(X, 1.7 * X**0.037)
    assert "value" not in r and "still moving" in r["not_extrapolable"]
    assert r["last"] == [X[-1], pytest.approx(1.7 * X[-1] ** 0.037)]
    assert r["trend_per_decade"][0] > 0


def test_an_ill_conditioned_fit_is_refused():
    """A drift that bends the wrong way over too short a tail does not fix gamma: refused, no number."""
    x = np.geomspace(30, 3000, 9)
    c = 1.2 + 0.05 * np.log10(x) ** 2 * np.sin(np.log10(x))  # no power-law approach
    r = limits.extrapolate(x, c)
    assert "value" not in r and r["not_extrapolable"]


def test_a_converged_series_gives_its_mean():
    rng = np.random.default_rng(3)
    c = 1.0 + 1e-4 * rng.standard_normal(X.size)
    r = limits.extrapolate(X, c)
    assert r["method"].startswith("converged") and abs(r["value"] - 1.0) < 1e-4


def test_dt_error_enters_the_uncertainty():
    fine = limits.extrapolate(X, 1.2 + 0.3 * X**-0.5)
    coarse = limits.extrapolate(X, 1.203 + 0.3 * X**-0.5)
    r = limits.limit_with_dt(fine, coarse)
    assert r["sigma_dt"] == pytest.approx(0.001, rel=1e-3) and r["three_sigma"] >= 3 * 0.001


def test_too_few_points_are_not_extrapolable():
    r = limits.extrapolate(X[:5], 1.2 + 0.3 * X[:5] ** -0.5)
    assert "needs 6" in r["not_extrapolable"]


def test_crossing_finds_where_the_local_value_equals_the_printed_one():
    c = 1.41 - 0.3 * X**-0.5
    x0 = limits.crossing(X, c, 1.39)
    assert x0 == pytest.approx((0.3 / 0.02) ** 2, rel=0.02)
    assert limits.crossing(X, c, 2.0) is None


def test_local_exponents_of_a_power_law_and_binning():
    n = np.arange(10, 10001, dtype=float)
    x, p, s = limits.local_exponents(n, -0.16 * n ** (-5 / 6))
    assert np.allclose(p, -5 / 6, atol=1e-6) and s is not None
    x, c, s = limits.local_coefficients(n, -0.16 * n ** (-5 / 6), -5 / 6)
    assert np.allclose(c, -0.16) and x.size < 40


def test_the_tail_models_jacobian_is_its_derivative():
    """The fit's Jacobian (analysis.fitting.limits.tail_model_jacobian) against central differences of the
    model, column by column, at a decaying and a growing correction."""
    r = np.geomspace(1, 300, 12)
    for p in ([1.2, 0.3, 0.5], [0.9, -0.05, 1.7]):
        jac = limits.tail_model_jacobian(r, *p)
        for k in range(3):
            h = 1e-6 * max(1.0, abs(p[k]))
            up, down = list(p), list(p)
            up[k] += h
            down[k] -= h
            numeric = (limits.tail_model(r, *up) - limits.tail_model(r, *down)) / (2 * h)
            np.testing.assert_allclose(jac[:, k], numeric, rtol=1e-7, atol=1e-9)


def test_the_fit_starts_at_the_least_chi2_over_every_gamma():
    """profile_start on a noise-free tail whose gamma is a grid point: that gamma, and the c_inf and
    b it implies, whatever the weights; the fit from there returns them."""
    r = np.geomspace(1, 1000, 20)
    for k in (3, 40, 60, 77):
        g = limits.GAMMA_GRID[k]
        c = limits.tail_model(r, 1.25, -0.4, g)
        for w in (np.ones(r.size), 1 + r / 100):
            ci, b, gamma = limits.profile_start(r, c, w)
            assert gamma == g and ci == pytest.approx(1.25, abs=1e-9) and b == pytest.approx(-0.4, rel=1e-8)
        fit, why = limits._tail_fit(r, c, None, 1.0, False)
        if limits.GAMMA_MIN < g < limits.GAMMA_MAX:
            assert fit["c_inf"] == pytest.approx(1.25, abs=1e-10) and fit["gamma"] == pytest.approx(g, rel=1e-8), why
