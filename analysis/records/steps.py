"""The step's error: every run is made at omega*dt and again at 2*omega*dt, and velocity Verlet's
error falls as dt^2, so the pair gives the error of the fine run and a better value (Richardson).

One name for each spacing, one factor, one formula: the records, the limits, the tradeoff and the
presets all use these.
"""

from __future__ import annotations

import numpy as np

#: The two spacings of every run: the step itself and twice it (the error estimate).
FINE, COARSE = "dt", "2dt"
SPACINGS = {FINE: 1, COARSE: 2}
#: Velocity Verlet's order: the error of a run at dt is about C dt^2.
VERLET_ORDER = 2
_DENOMINATOR = 2**VERLET_ORDER - 1


def richardson_error(fine, coarse):
    """|coarse - fine| / (2^p - 1): the error of the run at dt estimated from the run at 2 dt."""
    return np.abs(np.asarray(coarse, float) - np.asarray(fine, float)) / _DENOMINATOR


def richardson(fine, coarse):
    """fine + (fine - coarse) / (2^p - 1) = (4 fine - coarse) / 3: the value extrapolated to dt -> 0."""
    fine = np.asarray(fine, float)
    return fine + (fine - np.asarray(coarse, float)) / _DENOMINATOR
