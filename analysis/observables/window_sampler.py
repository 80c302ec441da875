"""The moving window's reading of the pulse (lammps_inputs.window calls it at each sample): the
simulation side imports nothing of analysis, so the window job hands it this function."""

from __future__ import annotations

import numpy as np

from analysis.observables.measured import (
    ObservableError,
)
from analysis.observables.pulse_reading import pulse_shape


def window_sample(t: float, ids, u, v) -> dict:
    """The moving window's reading of the pulse at one instant (lammps_inputs.window's sampler):
    crest, peak, edges and KE/PE by pulse_shape, forward momentum and energy, in particle
    numbers, v0 and v0/omega (Eqs. 33-39)."""
    rec = {
        "time": t,
        "forward_momentum": float(v[v > 0].sum()),
        "forward_kinetic_energy": float(np.sum(v[v > 0] ** 2)),
        "first": int(ids[0]),
        "last": int(ids[-1]),
    }
    try:
        s = pulse_shape(t, u, v)
    except ObservableError as e:
        rec["error"] = str(e)
        return rec
    off = int(ids[0]) - 1
    rec.update(crest=s.crest + off, peak=s.peak, rear=s.rear + off, front=s.front + off, energy_ratio=s.energy_ratio)
    # The velocity profile over the pulse and a quarter of its length either side: what the
    # similarity pulse is compared with (theory.similarity.profile_deviation).
    margin = 0.25 * (s.front - s.rear) + 3.0
    lo, hi = max(0, int(np.floor(s.rear - 1 - margin))), min(v.size, int(np.ceil(s.front - 1 + margin)) + 1)
    rec.update(profile_first=int(ids[lo]), profile=np.asarray(v[lo:hi], float))
    return rec
