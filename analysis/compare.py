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

from .observables import OBSERVABLES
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

    ``error_bound``: the scene's dt^2 error bound; by default this claim's own estimate.
    """
    paper, th, s, sc = _num(entry["printed"]), _num(theory), _num(sim), _num(sim_coarse)
    rnd = registry.rounding(entry)
    own = richardson_error(s, sc)
    uncertainty = np.full(own.shape, float(own.max()) if error_bound is None else error_bound)
    tol = rnd + COVERAGE * uncertainty
    diff = s - paper
    ok = bool(np.all(np.abs(diff) <= tol))
    theory_ok = bool(np.all(np.abs(th - paper) <= rnd * (1 + 1e-9)))
    sim_theory = np.abs(s - th)
    sim_matches_theory = bool(np.all(sim_theory <= COVERAGE * uncertainty + 1e-9))
    note = _note(entry, paper, th, s, rnd, ok, theory_ok, sim_matches_theory, sim_theory, uncertainty)
    return {
        "claim": entry["id"], "scene": entry["scene"], "paper": _out(paper), "theory": _out(th),
        "simulation": _out(s), "simulation_2dt": _out(sc),
        "simulation_extrapolated": _out(s + (s - sc) / (2 ** VERLET_ORDER - 1)),
        "uncertainty": _out(uncertainty), "difference": _out(diff), "tolerance": _out(tol),
        "tolerance_reason": (f"printed rounding {rnd:g} plus {COVERAGE:g} x the scene's dt^2 error "
                             f"bound, its largest Richardson estimate |x(2dt) - x(dt)|/3"),
        "verdict": "pass" if ok else "fail", "note": note, "units": entry.get("units", ""),
        "cost": cost,
    }


def _fmt(a):
    return np.array2string(a, precision=6) if a.ndim else f"{float(a):.6g}"


def _note(entry, paper, th, s, rnd, ok, theory_ok, sim_matches_theory, sim_theory, unc) -> str:
    parts = []
    if sim_matches_theory:
        parts.append(f"simulation and theory agree (max |sim - theory| = {sim_theory.max():.2g}, "
                     f"within {COVERAGE:g} x the dt^2 error estimate {unc.max():.2g})")
    else:
        parts.append(f"simulation and theory differ by up to {sim_theory.max():.3g}, more than "
                     f"{COVERAGE:g} x the dt^2 error estimate {unc.max():.2g}: a finding")
    if theory_ok and ok:
        parts.append(f"both support the printed value within its rounding {rnd:g}")
    elif not theory_ok:
        bad = np.flatnonzero(np.atleast_1d(np.abs(th - paper) > rnd * (1 + 1e-9)))
        where = "" if paper.ndim == 0 else f" at element(s) {', '.join(str(i + 1) for i in bad)}"
        parts.append(f"theory gives {_fmt(th if paper.ndim == 0 else th[bad])} against the printed "
                     f"{_fmt(paper if paper.ndim == 0 else paper[bad])}{where}: the printed value is "
                     f"contradicted" + (" by both" if not ok else ""))
    else:
        parts.append("theory supports the printed value but the simulation does not")
    return "; ".join(parts) + "."


def compare_scene(scene: str, run_path: Path, coarse_path: Path, cost: dict | None = None) -> list[dict]:
    """Verdict records for every registry claim measured by ``scene``."""
    run, coarse = read_run(run_path), read_run(coarse_path)
    if cost is None:
        c1, c2 = run["attrs"]["cost"], coarse["attrs"]["cost"]
        cost = {"wall_s": c1["wall_s"] + c2["wall_s"], "atom_steps": c1["atom_steps"] + c2["atom_steps"]}
    entries = [e for e in registry.claims() if e.get("scene") == scene and "observable" in e]
    measured = [(OBSERVABLES[e["observable"]](run), OBSERVABLES[e["observable"]](coarse)) for e in entries]
    bound = max((float(richardson_error(a, b).max()) for a, b in measured), default=0.0)
    return [verdict(e, registry.compute(e), a, b, cost, error_bound=bound)
            for e, (a, b) in zip(entries, measured)]


def write_json(path: Path, obj) -> None:
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(obj, indent=2) + "\n")
    tmp.replace(path)
