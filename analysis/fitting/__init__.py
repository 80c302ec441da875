"""Stage 4, series and fits.

Enters: the runs of a scene (stage 2) read by the observables (stage 3), and the window records.
Leaves: each law's series (x, y, one sigma) along the full chains and the window (series.py),
the window's long-time series and free fits (asymptotics.py, results/window/asymptotics.json), and
the local coefficients, their limits and the crossings (limits.py).  Imports stages 1-3 only.

``COVERAGE`` lives here, in the package, so that the stages after it read it without loading a
fit: how many sigma every error bar, tolerance, band and "converged" test of the project spans."""

#: Coverage factor of an error bar: a verdict's tolerance is the printed rounding plus COVERAGE sigma.
COVERAGE = 3.0
