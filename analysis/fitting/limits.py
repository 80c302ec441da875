"""The limit of an asymptotic law, measured: local coefficients, their extrapolation, crossings.

A law y = c x^p (Eqs. 33, 34, 38-41, Fig. 7's share) is a claim about x -> infinity.  The
local coefficient c(x) = y(x)/x^p (p the claimed exponent) or the local exponent
d ln|y| / d ln x is measured along the whole range the workflow reaches.  Its limit is
estimated by fitting

    c(x) = c_inf + b (x / x_s)^(-gamma)

to the tail x >= x_s, for several tail starts x_s.  The uncertainty of c_inf combines
the fit's own error, the spread over the tail starts, the tail model's form and the dt error
(the same estimate from the run at 2 dt, Richardson: |c_inf(2dt) - c_inf(dt)| / 3).  The
model form is the difference between this limit and the one of the lattice's own two
corrections, c_inf + b1 x^(-1/3) + b2 x^(-2/3) (theory.similarity.LATTICE_CORRECTION_EXPONENTS),
fitted to the same tails: a single free power is one reading of a tail that carries both.
A tail whose drift has stopped (no trend beyond its scatter) gives its mean instead.  Where
the tail does not determine a limit, the result says why and gives the last local value and
its trend; the drift itself is never counted as uncertainty.
"""

from __future__ import annotations

import warnings

import numpy as np

from analysis.fitting import COVERAGE
from analysis.records.steps import richardson_error

#: Tail starts, in decades below the end of the range.
TAIL_DECADES = (3.0, 2.5, 2.0, 1.5, 1.0)
#: Points a fit of c_inf + b x^-gamma needs (three parameters and three degrees of freedom).
MIN_TAIL_POINTS = 6
#: Accepted tail starts needed for a spread (the range's contribution to the uncertainty).
MIN_TAILS = 2
#: The correction exponent must lie inside (GAMMA_MIN, GAMMA_MAX) and be fixed to this
#: relative one-sigma error; a smaller gamma is a coefficient still moving at the end.
GAMMA_MIN, GAMMA_MAX, GAMMA_REL_ERROR = 0.05, 4.0, 0.5
#: Binning of long series (v(n) of 10^4 particles): bins per decade of x.
BINS_PER_DECADE = 8
#: Series longer than this are binned before the fits.
BIN_ABOVE = 200


def binned(x, y, per_decade: int = BINS_PER_DECADE):
    """(geometric-mean x, mean y, standard error of y) in log-spaced bins of x."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    edges = 10 ** np.arange(
        np.floor(np.log10(x.min()) * per_decade) / per_decade, np.log10(x.max()) + 1.0 / per_decade, 1.0 / per_decade
    )
    idx = np.digitize(x, edges)
    out = []
    for k in np.unique(idx):
        sel = idx == k
        if sel.sum() >= 2:
            out.append(
                (
                    float(np.exp(np.log(x[sel]).mean())),
                    float(y[sel].mean()),
                    float(y[sel].std(ddof=1) / np.sqrt(sel.sum())),
                )
            )
    xs, ys, es = (np.array(a) for a in zip(*out))
    return xs, ys, es


def local_coefficients(x, y, power: float, sigma_y=None):
    """(x, c(x) = y/x^power, one-sigma of c or None): binned for long series."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    c = y / x**power
    if sigma_y is not None:
        return x, c, np.asarray(sigma_y, float) / x**power
    if x.size > BIN_ABOVE:
        return binned(x, c)
    return x, c, None


def local_exponents(x, y, sigma_y=None):
    """(geometric midpoints, d ln|y| / d ln x between neighbouring points or bins, sigma or None)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ly, sig = np.log(np.abs(y)), None
    if sigma_y is not None:
        sig = np.asarray(sigma_y, float) / np.abs(y)
    elif x.size > BIN_ABOVE:
        x, ly, sig = binned(x, ly)
    lx = np.log(x)
    p = np.diff(ly) / np.diff(lx)
    if sig is not None:
        sig = np.hypot(sig[1:], sig[:-1]) / np.diff(lx)
    return np.exp(0.5 * (lx[1:] + lx[:-1])), p, sig


def noise_weights(x, c):
    """Relative one-sigma of each point of a series without its own errors, from the scatter of
    its second differences: |c_{i-1} - 2 c_i + c_{i+1}| / sqrt(6), fitted as a power of x.  The
    pulse's readings scatter (the crest and edges fall between lattice sites) by an amount that
    shrinks as the pulse widens; weighting by it keeps the early scatter from steering the tail."""
    d2 = np.abs(c[2:] - 2 * c[1:-1] + c[:-2]) / np.sqrt(6.0)
    if d2.size < 3 or not np.any(d2 > 0):
        return None
    floor = max(float(np.median(d2[d2 > 0])) * 1e-3, 1e-300)
    a, b = np.polyfit(np.log(x[1:-1]), np.log(np.maximum(d2, floor)), 1)
    return np.exp(b + a * np.log(x))


def _trend(x, c, sigma, absolute: bool):
    """Slope of c against log10 x and its one-sigma error (weighted least squares; the errors
    are the points' own when ``absolute``, else scaled by the scatter)."""
    lx = np.log10(x)
    w = None if sigma is None else 1.0 / np.maximum(sigma, 1e-300)
    (s, _), cov = np.polyfit(lx, c, 1, w=w, cov="unscaled" if absolute else True)
    return float(s), float(np.sqrt(max(cov[0, 0], 0.0)))


def _tail(x, xs):
    """The points of the tail that starts at ``xs`` (its first point included despite round-off)."""
    return x >= xs * (1 - 1e-9)


def tail_model(r, ci, b, g):
    """The tail's model c_inf + b r^-gamma, r = x / x_start."""
    return ci + b * r**-g


def tail_model_jacobian(r, ci, b, g):
    """d tail_model / d (c_inf, b, gamma), exact.  The fit's covariance is built from it: a
    difference quotient loses digits in the gamma column where b is small beside c_inf (its error
    reaches the one-sigma), and costs three more evaluations per iteration."""
    power = r**-g
    return np.column_stack([np.ones_like(r), power, -b * power * np.log(r)])


#: The correction exponents the tail fit may reach (its bounds), and the grid on which its start is
#: found: half the smallest exponent a limit accepts to twice the largest.
GAMMA_GRID = np.geomspace(GAMMA_MIN / 2, 2 * GAMMA_MAX, 81)


#: The fit runs to the least chi^2, not to where its default tolerances (1e-8) stop it: in a tail
#: that fixes gamma loosely, those stop along a flat valley at a point that depends on the start
#: (the equipartition's last tail: c_inf by 0.1 of its sigma, the sigma by 6 %).
FIT_TOLERANCES = {"ftol": 1e-13, "xtol": 1e-13, "gtol": 1e-13}


def profile_start(r, c, w) -> list[float]:
    """(c_inf, b, gamma) where the weighted chi^2 of tail_model is least over GAMMA_GRID, with
    c_inf and b, in which the model is linear, solved for each gamma (variable projection): the
    start from which the fit reaches the least chi^2 of the whole range of gamma, not of one
    basin."""
    power = r[None, :] ** -GAMMA_GRID[:, None]
    w2 = w * w
    s0, sy = w2.sum(), (w2 * c).sum()
    s1, s11, s1y = (w2 * power).sum(1), (w2 * power * power).sum(1), (w2 * power * c).sum(1)
    det = s0 * s11 - s1 * s1
    with np.errstate(divide="ignore", invalid="ignore"):
        b = (s0 * s1y - s1 * sy) / det
        ci = (sy - b * s1) / s0
        chi = (w2 * (c[None, :] - ci[:, None] - b[:, None] * power) ** 2).sum(1)
    k = int(np.argmin(np.where((det > 1e-12 * s0 * s11) & np.isfinite(chi), chi, np.inf)))
    return [float(ci[k]), float(b[k]), float(GAMMA_GRID[k])]


def _tail_fit(x, c, sigma, xs, absolute: bool):
    """c_inf, its one-sigma error and gamma of one tail, or the reason it does not fix them: one
    fit of tail_model from profile_start, run to the least chi^2 (FIT_TOLERANCES)."""
    from scipy.optimize import OptimizeWarning, curve_fit  # lazy: a job that loads no fit needs no scipy

    sel = _tail(x, xs)
    xt, ct = x[sel], c[sel]
    st = None if sigma is None else sigma[sel]
    drift = abs(ct[-1] - ct[0])
    model = lambda x, ci, b, g: tail_model(x / xs, ci, b, g)  # noqa: E731
    jacobian = lambda x, ci, b, g: tail_model_jacobian(x / xs, ci, b, g)  # noqa: E731
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", OptimizeWarning)
            p, cov = curve_fit(
                model,
                xt,
                ct,
                p0=profile_start(xt / xs, ct, np.ones(ct.size) if st is None else 1.0 / st),
                sigma=st,
                absolute_sigma=absolute,
                bounds=([-np.inf, -np.inf, GAMMA_GRID[0]], [np.inf, np.inf, GAMMA_GRID[-1]]),
                maxfev=20000,
                jac=jacobian,
                **FIT_TOLERANCES,
            )
    except (RuntimeError, ValueError):
        return None, "the fit of c_inf + b x^-gamma did not converge"
    err = np.sqrt(np.abs(np.diag(cov)))
    ci, b, g = (float(v) for v in p)
    if not np.all(np.isfinite(err)):
        return None, "the fit's covariance is singular (the tail does not fix c_inf, b and gamma)"
    if not GAMMA_MIN < g < GAMMA_MAX:
        return None, (
            f"the correction exponent gamma = {g:.3g} is outside ({GAMMA_MIN:g}, {GAMMA_MAX:g}): "
            + ("the coefficient is still moving at the end of the range" if g <= GAMMA_MIN else "no power-law approach")
        )
    if err[2] > GAMMA_REL_ERROR * g:
        return None, f"the data do not fix the decay exponent (gamma = {g:.3g} +- {err[2]:.2g})"
    if abs(ci - ct[-1]) > drift:
        return None, (
            f"c_inf = {ci:.5g} lies farther from the last local value {ct[-1]:.5g} than the "
            f"drift {drift:.2g} seen over the tail"
        )
    if COVERAGE * err[0] > drift:
        return None, (f"the interval {COVERAGE:g} x {err[0]:.2g} is wider than the drift {drift:.2g} it should explain")
    return {"c_inf": ci, "sigma": float(err[0]), "gamma": g, "start": float(xs), "points": int(sel.sum())}, ""


def lattice_tail_limit(x, c, sigma, xs) -> float:
    """c_inf of c_inf + b1 (x/xs)^(-1/3) + b2 (x/xs)^(-2/3) fitted to the tail x >= xs (weighted
    linear least squares, the weights those of the free fit): the limit when the tail carries
    the lattice's two corrections (theory.similarity.LATTICE_CORRECTION_EXPONENTS)."""
    from theory.similarity import LATTICE_CORRECTION_EXPONENTS  # lazy: a job that loads no fit needs no theory

    sel = _tail(x, xs)
    w = np.ones(int(sel.sum())) if sigma is None else 1.0 / np.maximum(sigma[sel], 1e-300)
    design = np.column_stack([np.ones(w.size)] + [(x[sel] / xs) ** -g for g in LATTICE_CORRECTION_EXPONENTS])
    p, *_ = np.linalg.lstsq(design * w[:, None], c[sel] * w, rcond=None)
    return float(p[0])


def tail_mean(x, c, sigma, absolute: bool) -> dict:
    """The last decade of a sorted local series (at least MIN_TAIL_POINTS points): its mean (weighted
    by the points' own errors when ``absolute``), the mean's one sigma, its range and its trend per
    decade.  What the series measures over its end, whether or not the drift has stopped."""
    k = max(int(np.sum(_tail(x, x[-1] / 10))), MIN_TAIL_POINTS)
    xt, ct, st = x[-k:], c[-k:], None if sigma is None else sigma[-k:]
    slope, s_slope = _trend(xt, ct, st, absolute)
    if absolute:
        value, scatter = np.average(ct, weights=st**-2.0), 1.0 / np.sqrt(np.sum(st**-2.0))
    else:
        value, scatter = ct.mean(), ct.std(ddof=1) / np.sqrt(ct.size)
    return {
        "value": float(value),
        "sigma": float(scatter),
        "range": f"{xt[0]:.3g}..{xt[-1]:.3g}",
        "trend_per_decade": [slope, s_slope],
    }


def _prepared(x, c, sigma):
    """A local series as extrapolate reads it: sorted by x, with its own errors (absolute) or, when
    it has none, the scatter of its second differences as weights."""
    x, c = np.asarray(x, float), np.asarray(c, float)
    sigma = None if sigma is None else np.asarray(sigma, float)
    order = np.argsort(x)
    x, c, sigma = x[order], c[order], None if sigma is None else sigma[order]
    absolute = sigma is not None
    if sigma is None and x.size >= MIN_TAIL_POINTS:
        sigma = noise_weights(x, c)
    return x, c, sigma, absolute


def series_tail_mean(x, c, sigma=None) -> dict:
    """tail_mean of a local series as extrapolate reads it (_prepared)."""
    return tail_mean(*_prepared(x, c, sigma))


def _theory_drift(approach: dict, x_end: float, tail: dict) -> str:
    """Why a tail's mean is no limit when theory's own approach says so, or "" when it may be one.
    ``approach``: {"at": theory's local value as a function of x, "limit": its limit (inf for none),
    "form": "logarithmic" or "power", "name": the theory's name}.  A mean is a limit only where the
    correction theory still puts beyond the range, |at(x_end) - limit|, is below 3 sigma of the mean."""
    at, limit = float(approach["at"](x_end)), float(approach["limit"])
    remaining = abs(at - limit)
    if remaining <= COVERAGE * tail["sigma"]:
        return ""
    log = approach["form"] == "logarithmic"
    if np.isinf(limit):
        how = "grows without a limit" + (", logarithmically" if log else "")
        where = f"at {x_end:.3g} it gives {at:.4g}"
    else:
        how = f"approaches its limit {limit:.4g}" + (" only logarithmically" if log else "")
        where = f"at {x_end:.3g} it gives {at:.4g}, {remaining:.2g} from it"
    return (
        f"{approach['name']} {how}: {where}, farther from the tail's mean {tail['value']:.4g} over "
        f"{tail['range']} than that mean's own {COVERAGE:g} sigma ({COVERAGE * tail['sigma']:.2g})"
        + ("; no power-law tail describes a logarithmic approach" if log else "")
    )


def extrapolate(x, c, sigma=None, approach: dict | None = None) -> dict:
    """The limit of a local series: {value, sigma_fit, sigma_range, sigma_model, method, range, fits} or
    {not_extrapolable: reason, last: [x, c], trend_per_decade: [slope, sigma]}.  ``approach`` (see
    _theory_drift) is theory's own finite-x value of the series: a tail's mean is called converged
    only where theory's correction beyond the range is below its 3 sigma, and a logarithmic
    approach is not read with power-law tails (the result keeps the mean as ``tail_mean``)."""
    x, c, sigma, absolute = _prepared(x, c, sigma)
    last = [float(x[-1]), float(c[-1])]
    rng = f"{x[0]:.3g}..{x[-1]:.3g}"
    if x.size < MIN_TAIL_POINTS:
        return {
            "not_extrapolable": f"{x.size} points over {rng}: a tail fit needs {MIN_TAIL_POINTS}",
            "last": last,
            "range": rng,
        }
    # The last decade (at least MIN_TAIL_POINTS points): a drift that has stopped.
    tail = tail_mean(x, c, sigma, absolute)
    slope, s_slope = trend = tail["trend_per_decade"]
    drift = _theory_drift(approach, float(x[-1]), tail) if approach else ""
    if abs(slope) <= 2.0 * s_slope and not drift:
        return {
            "value": tail["value"],
            "sigma_fit": tail["sigma"],
            "sigma_range": 0.0,
            "sigma_model": 0.0,
            "method": (
                f"converged: no trend over {tail['range']} (slope {slope:.2g} +- "
                f"{s_slope:.2g} per decade)"
                + (f", and {approach['name']}'s correction beyond it is below 3 sigma" if approach else "")
                + "; the mean of that tail"
            ),
            "range": tail["range"],
            "fits": [],
            "trend_per_decade": trend,
        }
    if drift and approach["form"] == "logarithmic":
        return {"not_extrapolable": drift, "last": last, "range": rng, "trend_per_decade": trend, "tail_mean": tail}
    fits, reasons = [], []
    for d in TAIL_DECADES:
        xs = x[-1] / 10**d
        if xs < x[0] * (1 - 1e-9) or np.sum(_tail(x, xs)) < MIN_TAIL_POINTS:
            continue
        xs = float(x[_tail(x, xs)][0])
        if any(abs(f["start"] - xs) < 1e-9 * xs for f in fits):
            continue
        fit, why = _tail_fit(x, c, sigma, xs, absolute)
        if fit:
            fits.append(fit)
        else:
            reasons.append(f"from {xs:.3g}: {why}")
    if len(fits) < MIN_TAILS:
        why = reasons[0] if reasons else "too few points for two tail starts"
        return {"not_extrapolable": why, "last": last, "range": rng, "trend_per_decade": trend, "fits": fits}
    vals = np.array([f["c_inf"] for f in fits])
    lattice = float(np.mean([lattice_tail_limit(x, c, sigma, f["start"]) for f in fits]))
    starts = ", ".join(f"{f['start']:.3g}" for f in fits)
    gammas = ", ".join(f"{f['gamma']:.2f}" for f in fits)
    return {
        "value": float(vals.mean()),
        "sigma_fit": float(max(f["sigma"] for f in fits)),
        "sigma_range": float((vals.max() - vals.min()) / 2),
        # The whole difference, not half of it: the value stays the free fit's, and the
        # lattice's limit is as plausible a reading of the same tail.
        "sigma_model": float(abs(lattice - vals.mean())),
        "lattice_value": lattice,
        "method": f"c_inf + b x^-gamma fitted from {len(fits)} tail starts ({starts}; gamma {gammas})",
        "range": f"{min(f['start'] for f in fits):.3g}..{x[-1]:.3g}",
        "fits": fits,
        "trend_per_decade": trend,
    }


def limit_with_dt(fine: dict, coarse: dict | None) -> dict:
    """Combine the limit at dt with the one at 2 dt: the dt error (Richardson) joins the
    fit, range and model-form errors in quadrature; ``three_sigma`` is 3 sigma (``sigma`` the one sigma)."""
    out = dict(fine)
    if "value" not in fine:
        return out
    if coarse is not None and "value" in coarse:
        dt_err = float(richardson_error(fine["value"], coarse["value"]))
    elif coarse is not None and "last" in coarse:
        dt_err = float(richardson_error(fine.get("last", [0, fine["value"]])[1], coarse["last"][1]))
    else:
        dt_err = 0.0
    out["sigma_dt"] = float(dt_err)
    sigma = float(np.sqrt(fine["sigma_fit"] ** 2 + fine["sigma_range"] ** 2 + fine["sigma_model"] ** 2 + dt_err**2))
    out["sigma"] = sigma
    out["three_sigma"] = COVERAGE * sigma
    return out


def crossing(x, c, value) -> float | None:
    """The largest x at which the local series c(x) passes through ``value`` (log-linear
    interpolation between neighbours), or None when it never does."""
    x, c = np.asarray(x, float), np.asarray(c, float) - value
    order = np.argsort(x)
    x, c = x[order], c[order]
    k = np.flatnonzero(np.sign(c[1:]) != np.sign(c[:-1]))
    if k.size == 0:
        exact = np.flatnonzero(c == 0)
        return float(x[exact[-1]]) if exact.size else None
    i = int(k[-1])
    f = c[i] / (c[i] - c[i + 1])
    return float(np.exp(np.log(x[i]) + f * (np.log(x[i + 1]) - np.log(x[i]))))
