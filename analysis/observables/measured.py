"""What every observable shares: the registry OBSERVABLES its functions enter with
``@observable`` (and FIGURE_FUNCTIONS, which a scene figure enters with ``@scene_figure``), the
Measured value and its error, the scene's single run, and the instants and particles the laws'
series start at.  analysis.observables is the complete table."""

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
#: observables (analysis.observables.KIND_MODULES, loading matplotlib from analysis.figures.canvas inside
#: the function, so that a compare job never loads it): (runs, path[, energy][, scenes]) -> None.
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
