"""Series of the asymptotic laws along a scene's runs or the window's samples (Eqs. 21, 33, 34,
38-41): what analysis.fitting.limits extrapolates.  The one home of every law's series, for the
full chains (law_series) and the moving window (window_pulse_series, window_flyoff_series)."""

from __future__ import annotations

import numpy as np

from analysis.observables.measured import (
    COUNT_ROUNDING_SIGMA,
    FIRST_PARTICLE,
    FIRST_TIME,
    single_run,
)
from analysis.observables.pulse_reading import (
    flyoff_velocities,
    pulse_series,
    pulse_shape,
    rebound_velocities,
    shape_samples,
)


def _flyoff_laws(fly: dict) -> dict:
    """The fly-off count and the last particle's velocity at each N (Eq. 41, Fig. 12), from
    N -> the fly-off velocities of an N-chain; an integer count carries its rounding's sigma."""
    ns = sorted(fly)
    x = np.array(ns, float)
    return {
        "flyoff_count": (x, np.array([fly[n].size for n in ns], float), np.full(len(ns), COUNT_ROUNDING_SIGMA)),
        "flyoff_end_velocity": (x, np.array([fly[n][-1] for n in ns], float), None),
    }


def _rebound_law(v) -> tuple:
    """(n, v(n), None) of the rebound velocities from particle FIRST_PARTICLE on (Eq. 40)."""
    v = np.asarray(v, float)
    n = np.arange(1, v.size + 1)
    sel = n >= FIRST_PARTICLE
    return n[sel].astype(float), v[sel], None


def law_series(series: str, runs: dict, scene: dict) -> tuple:
    """(x, y, one-sigma of y or None) of one law along a scene's full chains (omega t, n or N)."""
    if series in ("flyoff_count", "flyoff_end_velocity"):
        return _flyoff_laws({n: flyoff_velocities(runs[n]) for n in runs})[series]
    run = single_run(runs)
    if series == "rebound":
        return _rebound_law(rebound_velocities(run, scene["rebound_fit_range"][1]))
    if series in ("momentum", "forward_energy"):
        th = run["thermo"]
        key = "forward_momentum" if series == "momentum" else "forward_kinetic_energy"
        sel = th["time"] >= FIRST_TIME
        return th["time"][sel], th[key][sel], None
    shapes = [
        pulse_shape(t, run["displacement"][k], run["velocity"][k])
        for k, t in enumerate(run["time"])
        if t >= FIRST_TIME - 1e-9
    ]
    s = pulse_series(shape_samples(shapes))
    return s["time"], s[series], None


def _as_lists(series: tuple) -> list:
    return [None if a is None else np.asarray(a, float).tolist() for a in series]


def window_pulse_series(rec: dict) -> dict:
    """Every pulse law's series and the rebound's, [x, y, None] each, from one window record (the
    pulse's samples from omega t = FIRST_TIME on, and the retired particles' velocities)."""
    s = pulse_series(rec["samples"])
    k = s["time"] >= FIRST_TIME
    out = {key: _as_lists((s["time"][k], s[key][k], None)) for key in s if key != "time"}
    return out | {"rebound": _as_lists(_rebound_law(rec["rebound"]["velocity"]))}


def window_flyoff_series(runs: dict) -> dict:
    """The fly-off count's and end velocity's series from the window's fly-off records (N -> record,
    each run's final frame), as law_series gives them for the full chains."""
    fly = {}
    for n, rec in runs.items():
        fin = rec["final"]
        frame = {
            "velocity": fin["velocity"][None, :],
            "displacement": fin["displacement"][None, :],
            "time": np.array([rec["attrs"]["omega_t"]]),
        }
        fly[n] = flyoff_velocities(frame)
    return {key: _as_lists(series) for key, series in _flyoff_laws(fly).items()}
