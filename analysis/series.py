"""Series of the asymptotic laws along a scene's runs or the window's samples (Eqs. 21, 33, 34,
38-41): what analysis.limits extrapolates."""

from __future__ import annotations

import numpy as np

from .measured import (
    COUNT_ROUNDING_SIGMA,
    FIRST_PARTICLE,
    FIRST_TIME,
    single_run,
)
from .pulse_reading import PulseShape, flyoff_velocities, pulse_shape, rebound_velocities, theory_profile


def pulse_series(samples: dict) -> dict:
    """Time series of the pulse laws (Eqs. 21, 33, 34, 38, 39; Fig. 7) from samples of the pulse:
    arrays ``time``, ``peak``, ``front``, ``rear``, ``energy_ratio`` and, where measured,
    ``forward_momentum`` and ``forward_kinetic_energy``."""
    p = theory_profile()
    t = np.asarray(samples["time"], float)
    out = {
        "time": t,
        "amplitude": samples["peak"] / p.crest[1],
        "crest": np.asarray(samples["peak"], float),
        "width": (samples["front"] - samples["rear"]) / (p.front - p.rear),
        "front_offset": samples["front"] - p.crest[0] - t,
        "rear_offset": samples["rear"] - p.crest[0] - t,
        "wavelength": samples["front"] - samples["rear"],
        "equipartition": samples["energy_ratio"],
    }
    if "forward_momentum" in samples:
        out["momentum"] = samples["forward_momentum"]
    if "forward_kinetic_energy" in samples:
        out["forward_energy"] = samples["forward_kinetic_energy"]
    return {k: np.asarray(v, float) for k, v in out.items()}


def _shape_samples(shapes: list[PulseShape]) -> dict:
    return {
        key: np.array([getattr(s, key) for s in shapes]) for key in ("time", "peak", "front", "rear", "energy_ratio")
    }


def law_series(series: str, runs: dict, scene: dict) -> tuple:
    """(x, y, one-sigma of y or None) of one law along a scene's full chains (omega t, n or N)."""
    if series in ("flyoff_count", "flyoff_end_velocity"):
        ns = sorted(runs)
        fly = [flyoff_velocities(runs[n]) for n in ns]
        if series == "flyoff_count":
            return np.array(ns, float), np.array([f.size for f in fly], float), np.full(len(ns), COUNT_ROUNDING_SIGMA)
        return np.array(ns, float), np.array([f[-1] for f in fly]), None
    run = single_run(runs)
    if series == "rebound":
        hi = scene["rebound_fit_range"][1]
        n = np.arange(1, hi + 1)
        return n[FIRST_PARTICLE - 1 :].astype(float), rebound_velocities(run, hi)[FIRST_PARTICLE - 1 :], None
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
    s = pulse_series(_shape_samples(shapes))
    return s["time"], s[series], None
