"""Long-time series from moving-window runs (lammps_inputs.window): Eqs. 33, 34, 38-41, Fig. 7.

Inputs are window records (analysis.records.store.read_window) at omega*dt and 2*omega*dt: one
for the pulse to omega t = T and one per fly-off chain length N.  The output
(asymptotics.json) holds each law's series at both steps, which analysis.judging.verdicts turns
into limits and verdicts, and figure data: a free power-law fit over the whole range, the
last decade's coefficient and the local exponent (a free fit over one decade sliding
along the range), which shows whether and how fast a law approaches its exponent.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from analysis.fitting.series import window_flyoff_series, window_pulse_series
from analysis.observables.measured import FIRST_TIME, power_fit
from analysis.observables.pulse_reading import FRONT_FRACTION
from analysis.records.steps import COARSE, FINE
from analysis.records.store import read_each, read_window, sample_profiles
from theory import pulse, similarity

#: name -> (series key, theory exponent) of the free power-law fits and local exponents.
PULSE_LAWS = {
    "amplitude a(t)": ("amplitude", pulse.AMPLITUDE_EXPONENT),
    "width lambda(t)": ("width", pulse.WIDTH_EXPONENT),
    "forward momentum K_f(t)": ("momentum", pulse.MOMENTUM_EXPONENT),
    # Eq. 34: the edges stand at x_max + omega t + c (omega t)^(1/3).
    "front n_f - x_max - omega t": ("front_offset", pulse.WIDTH_EXPONENT),
    "rear n_b - x_max - omega t": ("rear_offset", pulse.WIDTH_EXPONENT),
    "wavelength n_f - n_b": ("wavelength", pulse.WIDTH_EXPONENT),
}


def _decades(x, decade: float):
    """(geometric centre, selection) of windows one ``decade`` wide sliding by a quarter of it."""
    lx = np.log10(x)
    for s in np.arange(lx.min(), lx.max() - decade + 1e-9, decade / 4):
        sel = (lx >= s - 1e-9) & (lx <= s + decade + 1e-9)
        if sel.sum() >= 3:
            yield float(10 ** (s + decade / 2)), sel


def sliding_fit_exponents(x, y, decade: float = 1.0) -> list[tuple[float, float, float]]:
    """(geometric centre, exponent, one-sigma) of free fits over ``decade`` sliding along x: the
    figure's local exponents, smoothed over a decade.  The verdicts' local exponents are
    analysis.fitting.limits.local_exponents, neighbour to neighbour, so that the extrapolation sees
    independent points."""
    x, y = np.asarray(x, float), np.log10(np.abs(np.asarray(y, float)))
    out = []
    for centre, sel in _decades(x, decade):
        lx = np.log10(x[sel])
        if sel.sum() > 3:
            (p, _), cov = np.polyfit(lx, y[sel], 1, cov=True)
            sigma = float(np.sqrt(max(cov[0, 0], 0.0)))
        else:
            p, sigma = np.polyfit(lx, y[sel], 1)[0], 0.0
        out.append((centre, float(p), sigma))
    return out


def exponent_approach(local: list, exponent: float) -> dict:
    """How the local exponent approaches the theory's: its deviation at the first and last
    windows and the rate gamma of |deviation| ~ x^-gamma over the last two decades (only
    when the deviation keeps one sign there; otherwise it is noise around the exponent)."""
    xs = np.array([c for c, _, _ in local])
    dev = np.array([p - exponent for _, p, _ in local])
    res = {"first": [float(xs[0]), float(dev[0])], "last": [float(xs[-1]), float(dev[-1])]}
    sel = xs >= xs[-1] / 100
    if sel.sum() >= 3 and (np.all(dev[sel] > 0) or np.all(dev[sel] < 0)):
        res["rate"] = float(-np.polyfit(np.log(xs[sel]), np.log(np.abs(dev[sel])), 1)[0])
    return res


def _last_decade(x, y, exponent):
    x, y = np.asarray(x, float), np.asarray(y, float)
    sel = x >= x.max() / 10 * (1 - 1e-9)
    c, _ = power_fit(x[sel], y[sel], exponent)
    return c


def free_law(name: str, x, y, exponent: float, what: str) -> dict:
    """A free power-law fit over the whole range, the last decade's coefficient with the
    theory's exponent, and the local exponents (figure data; the verdicts are analysis.fitting.limits')."""
    c_free, p_free = power_fit(x, y)
    coef = _last_decade(x, y, exponent)
    loc = sliding_fit_exponents(x, y)
    return {
        "law": name,
        "variable": what,
        "range": p_free.fit_range,
        "theory_exponent": exponent,
        "exponent": [p_free.value, p_free.sigma],
        "coefficient_free": [c_free.value, c_free.sigma],
        "coefficient": [coef.value, coef.sigma],
        "coefficient_range": coef.fit_range,
        "local_exponents": loc,
        "approach": exponent_approach(loc, exponent) if loc else {},
    }


def _cost(*recs) -> dict:
    return {
        "wall_s": float(sum(r["attrs"]["cost"]["wall_s"] for r in recs)),
        "lammps_s": float(sum(r["attrs"]["cost"]["lammps_s"] for r in recs)),
        "atom_steps": int(sum(r["attrs"]["cost"]["atom_steps"] for r in recs)),
    }


def profile_convergence(rec: dict, energy: float) -> list:
    """[omega t, largest deviation over the pulse / crest, fitted delta] of each pulse sample
    against the similarity pulse of energy ``energy`` (theory.similarity.profile_deviation)."""
    rows = [(t, *similarity.profile_deviation(n, v, t, energy, FRONT_FRACTION)) for t, n, v in sample_profiles(rec)]
    rows = [r for r in rows if r[0] >= FIRST_TIME]
    return [list(col) for col in zip(*rows)] if rows else [[], [], []]


def analyse(pulse_runs: dict, flyoff_runs: dict, energy: dict | None = None) -> dict:
    """pulse_runs: spacing -> window record; flyoff_runs: spacing -> {N: record}; energy: the
    similarity pulse's (theory.similarity.pulse_energy), for the profile's convergence to it.

    Returns the laws' series at dt and 2 dt (``law_series``, read by analysis.judging.verdicts),
    free fits and local exponents for the figures, and the window's own accounting."""
    fine, coarse = pulse_runs[FINE], pulse_runs[COARSE]
    series = {sp: window_pulse_series(pulse_runs[sp]) for sp in (FINE, COARSE)}
    cost = _cost(fine, coarse)
    flyoff = {}
    if flyoff_runs.get(FINE):
        for sp in (FINE, COARSE):
            series[sp] |= window_flyoff_series(flyoff_runs[sp])
        flyoff = {"cost": _cost(*flyoff_runs[FINE].values(), *flyoff_runs[COARSE].values())}
    laws = []
    s = series[FINE]
    for name, (key, e) in PULSE_LAWS.items():
        laws.append(free_law(name, s[key][0], s[key][1], e, "omega t"))
    laws.append(free_law("rebound velocity v(n)", s["rebound"][0], s["rebound"][1], pulse.REBOUND_EXPONENT, "n"))
    for name, key, e in (
        ("fly-off count", "flyoff_count", pulse.FLYOFF_EXPONENT),
        ("end velocity v(N)", "flyoff_end_velocity", pulse.FLYOFF_VELOCITY_EXPONENT),
    ):
        if key in s:
            laws.append(free_law(name, s[key][0], s[key][1], e, "N") | {"series": s[key][:2]})
    v = np.asarray(fine["rebound"]["velocity"], float)
    convergence = {}
    if energy is not None:
        convergence = {sp: profile_convergence(pulse_runs[sp], energy["value"]) for sp in (FINE, COARSE)}
        convergence["energy"] = energy["value"]
        convergence["omega_dt"] = {sp: pulse_runs[sp]["attrs"]["args"]["omega_dt"] for sp in (FINE, COARSE)}
    return {
        "profile_convergence": convergence,
        "law_series": series,
        "laws": laws,
        "cost": cost,
        "flyoff": flyoff,
        "series": {key: val[1] for key, val in s.items() if key not in ("rebound",) and not key.startswith("flyoff")}
        | {"time": s["amplitude"][0]},
        "rebound": v.tolist(),
        "window": {
            key: fine["attrs"].get(key)
            for key in ("atoms_max", "max_swap_ratio", "approaching_retired", "swap_tolerance", "recontacts_neglected")
        }
        | {
            "tolerance": fine["attrs"]["args"]["tolerance"],
            "omega_dt": fine["attrs"]["args"]["omega_dt"],
            "omega_t": fine["attrs"]["omega_t"],
            "retired": int(v.size),
        },
    }


def read_window_runs(paths: list[Path], expect: dict | None = None) -> tuple[dict, dict]:
    """The window records of ``paths``: (spacing -> pulse record, spacing -> {N: fly-off record});
    ``expect`` ({path: {"": inputs_sha256}}) checks each file's provenance."""
    pulse_runs, flyoff_runs = {}, {FINE: {}, COARSE: {}}
    for rec in read_each(paths, lambda p: read_window(p, None if expect is None else expect[str(p)])):
        a = rec["attrs"]
        if a["case"] == "pulse":
            pulse_runs[a["spacing"]] = rec
        else:
            flyoff_runs[a["spacing"]][int(a["n_max"])] = rec
    return pulse_runs, flyoff_runs
