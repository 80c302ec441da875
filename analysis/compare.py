"""Verdicts: each claim's printed value against theory and against the simulation.

The simulation's error is estimated from the scene's two runs, at omega*dt and at
2*omega*dt: velocity Verlet's global error is C dt^2, so the fine run's error is
about (x_2dt - x_dt)/3 (Richardson).  At a contact event, though, C depends on where
the event falls between two steps, so the estimate of a single number can vanish by
accident (seen: 2e-7 for a velocity whose error is 2e-6).  The scene's largest
estimate over all its numbers (all O(1) in units of v0 and 1/omega) is therefore the
dt^2 error bound of each of them.  The tolerance of a verdict is the printed rounding
of the paper's number plus three times that bound.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from theory import registry

from .observables import OBSERVABLES, Measured, value_of
from .store import read_run

#: Coverage factor on the Richardson estimate of the discretisation error.
COVERAGE = 3.0
#: Order of velocity Verlet's global error.
VERLET_ORDER = 2


def _num(x):
    return np.asarray(x, dtype=float)


def _out(x):
    a = np.asarray(x, dtype=float)
    return a.tolist() if a.ndim else float(a)


def richardson_error(sim, sim_coarse) -> np.ndarray:
    """Estimated error of the run at dt from the run at 2 dt, for a dt^p method."""
    return np.abs(_num(sim_coarse) - _num(sim)) / (2 ** VERLET_ORDER - 1)


def verdict(entry: dict, theory, sim, sim_coarse, cost: dict, error_bound: float | None = None) -> dict:
    """One verdict record (the fields DESIGN.md names).

    ``sim`` and ``sim_coarse`` are values or Measured fits.  ``error_bound``: the scene's
    dt^2 error bound for unfitted numbers; a fitted value uses its own Richardson
    estimate combined in quadrature with the fit's one-sigma error.
    """
    fit = sim if isinstance(sim, Measured) else None
    paper, th = _num(entry["printed"]), _num(theory)
    s, sc = _num(value_of(sim)), _num(value_of(sim_coarse))
    rnd = np.asarray(registry.rounding(entry), dtype=float)
    own = richardson_error(s, sc)
    if fit is not None or error_bound is None:
        dt_err = float(own.max())
    else:
        dt_err = error_bound
    sigma = fit.sigma if fit is not None else 0.0
    uncertainty = np.full(own.shape, float(np.hypot(dt_err, sigma)))
    tol = rnd + COVERAGE * uncertainty
    diff = s - paper
    ok = bool(np.all(np.abs(diff) <= tol))
    theory_ok = bool(np.all(np.abs(th - paper) <= rnd * (1 + 1e-9)))
    sim_theory = np.abs(s - th)
    sim_matches_theory = bool(np.all(sim_theory <= COVERAGE * uncertainty + 1e-9))
    note = _note(entry, paper, th, s, rnd, ok, theory_ok, sim_matches_theory, sim_theory, uncertainty)
    record = {
        "claim": entry["id"], "scene": entry["scene"], "paper": _out(paper), "theory": _out(th),
        "simulation": _out(s), "simulation_2dt": _out(sc),
        "uncertainty": _out(uncertainty), "difference": _out(diff), "tolerance": _out(tol),
        "tolerance_reason": (f"printed rounding plus {COVERAGE:g} x the uncertainty: the dt^2 error "
                             f"(Richardson, |x(2dt) - x(dt)|/3" +
                             (", the scene's largest" if fit is None and error_bound is not None else "") +
                             ")" + (f" with the fit's one-sigma error {sigma:.2g} in quadrature" if fit else "")),
        "verdict": "pass" if ok else "fail", "note": note, "units": entry.get("units", ""),
        "cost": cost,
    }
    if fit is None:
        record["simulation_extrapolated"] = _out(s + (s - sc) / (2 ** VERLET_ORDER - 1))
    else:
        record["fit_range"] = fit.fit_range
    if "hsj" in entry:
        record["hsj"] = entry["hsj"]
        record["hsj_inside"] = bool(abs(float(s) - entry["hsj"]) <= float(tol))
        record["note"] += (f" Hinch and Saint-Jean's {entry['hsj']:g} is "
                           f"{'inside' if record['hsj_inside'] else 'outside'} the tolerance.")
    return record


def _fmt(a):
    return np.array2string(a, precision=6) if a.ndim else f"{float(a):.6g}"


def _note(entry, paper, th, s, rnd, ok, theory_ok, sim_matches_theory, sim_theory, unc) -> str:
    parts = []
    if sim_matches_theory:
        parts.append(f"simulation and theory agree (max |sim - theory| = {sim_theory.max():.2g}, "
                     f"within {COVERAGE:g} x the uncertainty {unc.max():.2g})")
    else:
        parts.append(f"simulation and theory differ by up to {sim_theory.max():.3g}, more than "
                     f"{COVERAGE:g} x the uncertainty {unc.max():.2g}: a finding")
    if theory_ok and ok:
        parts.append(f"both support the printed value within its rounding {float(np.max(rnd)):g}")
    elif not theory_ok:
        bad = np.flatnonzero(np.atleast_1d(np.abs(th - paper) > rnd * (1 + 1e-9)))
        where = "" if paper.ndim == 0 else f" at element(s) {', '.join(str(i + 1) for i in bad)}"
        parts.append(f"theory gives {_fmt(th if paper.ndim == 0 else th[bad])} against the printed "
                     f"{_fmt(paper if paper.ndim == 0 else paper[bad])}{where}: the printed value is "
                     f"contradicted" + (" by both" if not ok else ""))
    else:
        parts.append("theory supports the printed value but the simulation does not")
    return "; ".join(parts) + "."


def compare_scene(scene: str, run_paths: list[Path], cost: dict | None = None) -> list[dict]:
    """Verdict records for every registry claim measured by ``scene``.

    ``run_paths``: the run.h5 of every chain length, at both spacings (dt and 2dt).
    """
    runs = {"dt": {}, "2dt": {}}
    cost = cost or {"wall_s": 0.0, "atom_steps": 0}
    config = None
    for path in run_paths:
        rec = read_run(path)
        meta = rec["attrs"]
        runs[meta["spacing"]][int(meta["scene"]["n"])] = rec
        cost["wall_s"] += meta["cost"]["wall_s"]
        cost["atom_steps"] += meta["cost"]["atom_steps"]
        if meta["spacing"] == "dt":
            config = meta["scene"]
    entries = [e for e in registry.claims() if e.get("scene") == scene and "observable" in e]
    measured = []
    for e in entries:
        measure = OBSERVABLES[e["observable"]]
        args = e.get("obs_args", {})
        measured.append((measure(runs["dt"], config, **args), measure(runs["2dt"], config, **args)))
    plain = [richardson_error(value_of(a), value_of(b)).max() for a, b in measured
             if not isinstance(a, Measured)]
    bound = float(max(plain)) if plain else None
    return [verdict(e, registry.compute(e), a, b, dict(cost), error_bound=bound)
            for e, (a, b) in zip(entries, measured)]


def write_json(path: Path, obj) -> None:
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(obj, indent=2) + "\n")
    tmp.replace(path)
