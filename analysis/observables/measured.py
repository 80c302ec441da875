"""What every observable shares: the registry OBSERVABLES its functions enter with
``@observable`` (and FIGURE_FUNCTIONS, which a scene figure enters with ``@scene_figure``), the
Measured value and its error with the two fits that make one (power_fit, mean_of: the fitting stage
reads them too), the scene's single run, and the instants and particles the laws' series start at.
analysis.observables is the complete table."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from theory.registrar import registrar

#: Every claim's observable by name (a claim's ``observable`` key), each registered where it is
#: defined with ``@observable``: (runs, scene, **obs_args) -> value or Measured.
OBSERVABLES: dict = {}
observable = registrar(OBSERVABLES)

#: Every scene figure's function by name (a file results/SCENE/NAME.png is drawn by NAME), each
#: registered where it is defined with ``@scene_figure``: in analysis.figures.plot, or beside its kind's
#: observables (analysis.observables.KIND_MODULES, drawing with the kit the figures stage hands it,
#: analysis.figures.plot.figure_kit, so that a compare job never loads matplotlib):
#: (runs, path[, energy][, scenes][, kit]) -> None.
FIGURE_FUNCTIONS: dict = {}
scene_figure = registrar(FIGURE_FUNCTIONS)


class ObservableError(ValueError):
    """The run does not contain what the observable needs."""


@dataclass
class Measured:
    """A fitted value with its one-sigma fit uncertainty and the range it was fitted over."""

    value: float
    sigma: float = 0.0
    fit_range: str = ""


def value_of(x):
    return x.value if isinstance(x, Measured) else x


def _fit_log(lx, ly, exponent):
    if exponent is not None:
        r = ly - exponent * lx
        sig = r.std(ddof=1) / np.sqrt(r.size) if r.size > 1 else 0.0
        return float(r.mean()), float(sig), float(exponent), 0.0
    if lx.size < 3:
        p, lc = np.polyfit(lx, ly, 1)
        return float(lc), 0.0, float(p), 0.0
    (p, lc), cov = np.polyfit(lx, ly, 1, cov=True)
    return float(lc), float(np.sqrt(cov[1, 1])), float(p), float(np.sqrt(cov[0, 0]))


def power_fit(x, y, exponent: float | None = None, fit_range: str | None = None) -> tuple[Measured, Measured]:
    """Fit y = c x^p in log-log; with ``exponent`` fixed, only c.  One-sigma fit errors; both
    carry ``fit_range`` (default: x's range and the points).

    The error is the fit's own: a law that still drifts over the range is a measurement of
    the drift (analysis.fitting.limits), never an error bar here.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    lx, ly = np.log(x), np.log(np.abs(y))
    sign = float(np.sign(y[0]))
    rng = fit_range or f"{x.min():g}..{x.max():g} ({x.size} points)"
    lc, s_lc, p, s_p = _fit_log(lx, ly, exponent)
    c = float(np.exp(lc))
    return Measured(sign * c, c * s_lc, rng), Measured(p, s_p, rng)


def mean_of(values, rng: str) -> Measured:
    """Mean with its standard error."""
    a = np.asarray(values, float)
    sig = a.std(ddof=1) / np.sqrt(a.size) if a.size > 1 else 0.0
    return Measured(float(a.mean()), float(sig), rng)


def single_run(runs: dict, n: int | None = None) -> dict:
    """The scene's run of chain length ``n``, or its only run (ObservableError naming what it has)."""
    if n is None:
        if len(runs) != 1:
            raise ObservableError(f"expected one chain length, got {sorted(runs)}")
        return next(iter(runs.values()))
    if n not in runs:
        raise ObservableError(f"the scene has no {n}-particle run (it has {sorted(runs)})")
    return runs[n]


#: The laws' series start at omega t = 10 and at particle 10, past the impact's transient.
FIRST_TIME = 10.0
FIRST_PARTICLE = 10
#: An integer count measures a continuous law c N^(1/3) to within its rounding: sd 1/sqrt(12).
COUNT_ROUNDING_SIGMA = 1.0 / np.sqrt(12.0)
