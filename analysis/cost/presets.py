"""The verdict table at every preset: which step gives the same verdicts, at what cost.

``make tradeoff`` runs the whole workflow at each preset (fast, standard, precise and one
step beyond fast) in its own directory, ``results/presets/{preset}/``.  This module reads
their verdicts.json and gives, per preset and claim, the value, its Richardson value from
the runs at dt and 2 dt, the uncertainty, the tolerance and the verdict, and per claim the
order of its dt error across the presets: |x(2 dt) - x(dt)| ~ dt^p.  An average over many
contact events (a fitted law) is smooth in dt (p near 2) and Richardson pays; a single event
(a detachment time) is not, and Richardson is not used there.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from analysis.paths import ASYMPTOTICS_JSON, VERDICTS_JSON
from analysis.records.files import read_json
from analysis.records.steps import richardson
from theory import registry

#: The preset every other one is compared with.
REFERENCE = "precise"
#: A claim's dt error follows Verlet's dt^2 when its fitted order is within this of 2.
ORDER_SMOOTH = 0.5
#: Groups of the Pareto figure: name -> test on a claim's registry entry.  The short chains are the
#: claims the exact solver answers (their reference); the others, by the family of their id; a
#: claim of none is in its scene kind's own group (``group_of``: a new kind needs no entry here).
GROUPS = {
    # The short chains' claims, whose reference is the exact solver (the pulse's and the fly-off's
    # exact-solver claims stay with their scenes' groups).
    "short chains": lambda e: e.get("scene") in ("ten_particle", "short_chains"),
    "pulse laws": lambda e: e["id"].startswith("pulse."),
    "rebound": lambda e: e["id"].startswith("rebound."),
    "fly-off": lambda e: e["id"].startswith("flyoff."),
}


def group_of(entry: dict) -> str:
    """A claim's group in the Pareto figure: the first of GROUPS it belongs to, else its scene's kind."""
    return next((g for g, member in GROUPS.items() if member(entry)), entry["scene"])


def _scalar(x):
    a = np.asarray(x, float)
    return float(a) if a.ndim == 0 else a.tolist()


def preset_records(records: list[dict]) -> list[dict]:
    """Each claim at one preset: value, Richardson value (where the 2 dt run exists), uncertainty,
    tolerance, verdict; a law's value is its limit and its Richardson value that of its fit over
    the paper's range (the limit comes from the window at its own step)."""
    out = []
    for r in records:
        if r.get("judged_by") == "theory":
            continue  # the same at every preset: no run measures it
        at = r.get("at_paper_range")
        fine = at["value"] if at else r["simulation"]
        coarse = at.get("value_2dt") if at else r.get("simulation_2dt")
        rich = None if coarse is None else _scalar(richardson(fine, coarse))
        out.append(
            {
                "claim": r["claim"],
                "scene": r["scene"],
                "simulation": r["simulation"],
                # theory's value at the scene's own arguments (the theory job's): the exact solver's
                # for a claim whose theory is the chain's exact solution, the reference of its error
                "theory": r.get("theory"),
                "at_paper_range": r.get("at_paper_range", {}).get("value"),
                # The pair Richardson combines: the paper-range fit for a law, else the value.
                "fine": fine,
                "coarse": coarse,
                "richardson": rich,
                "uncertainty": r["uncertainty"],
                "tolerance": r["tolerance"],
                "verdict": r["verdict"],
            }
        )
    return out


def run_cost(workdir: Path) -> dict:
    """Seconds in LAMMPS and atom-steps of one preset's runs: every scene's loop times, and the
    window's seconds inside its LAMMPS runs (each chunk's set-up included)."""
    lammps, steps = 0.0, 0
    seen = set()
    for r in read_json(workdir / VERDICTS_JSON):
        if r.get("judged_by") != "theory" and r["scene"] not in seen:
            seen.add(r["scene"])
            lammps += r["cost"]["loop_s"]
            steps += r["cost"]["atom_steps"]
    window = workdir / ASYMPTOTICS_JSON
    if window.exists():
        w = read_json(window)
        for c in [w["cost"]] + ([w["flyoff"]["cost"]] if w.get("flyoff") else []):
            lammps += c["lammps_s"]
            steps += c["atom_steps"]
    return {"lammps_s": lammps, "atom_steps": int(steps)}


def dt_order(steps: list[float], fine: list, coarse: list) -> dict | None:
    """p and its one-sigma of |x(2h) - x(h)| ~ h^p across the presets (None below 3 usable steps)."""
    pts = [
        (h, float(np.max(np.abs(np.asarray(c, float) - np.asarray(f, float)))))
        for h, f, c in zip(steps, fine, coarse)
        if f is not None and c is not None
    ]
    pts = [(h, d) for h, d in pts if d > 0]
    if len(pts) < 3 or np.ptp(np.log([p[1] for p in pts])) < 1e-9:
        return None  # too few steps, or a scene whose own step does not change with the preset
    lx, ly = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    (p, _), cov = np.polyfit(lx, ly, 1, cov=True) if len(pts) > 3 else (np.polyfit(lx, ly, 1), np.zeros((2, 2)))
    sigma = float(np.sqrt(max(cov[0, 0], 0.0)))
    # Smooth: the order is fixed by the presets and is Verlet's 2 (an undetermined order is not smooth).
    return {"order": float(p), "sigma": sigma, "smooth": bool(abs(p - 2.0) <= ORDER_SMOOTH and sigma <= ORDER_SMOOTH)}


def _error(r: dict, reference, scale: float = 0.0) -> float | None:
    """Relative error of a value against the reference (exact solver or precise + Richardson), or
    its error in units of ``scale`` where that is larger: a relation's x (a deviation, a difference
    of two times) vanishes in exact arithmetic, so its size is its unit's, 1 (v0, 1/omega, the crest)."""
    if r is None or reference is None:
        return None
    a, b = np.asarray(r, float), np.asarray(reference, float)
    return float(np.max(np.abs(a - b) / np.maximum(np.maximum(np.abs(b), scale), 1e-300)))


def tradeoff_verdicts(runs: dict[str, Path], presets: dict, default: str) -> dict:
    """The file results/tradeoff_verdicts.json: {"default", "measured_default", "presets": {name:
    {"omega_dt", "cost", "records"}}, "orders": {claim: order}, "differs": {name: [claims]}}."""
    out = {"default": default, "presets": {}}
    for name, workdir in runs.items():
        records = preset_records(read_json(Path(workdir) / VERDICTS_JSON))
        out["presets"][name] = {
            "omega_dt": presets[name]["omega_dt"],
            "cost": run_cost(Path(workdir)),
            "records": records,
        }
    names = sorted(out["presets"], key=lambda n: out["presets"][n]["omega_dt"])
    by = {n: {r["claim"]: r for r in out["presets"][n]["records"]} for n in names}
    claims = list(by[names[0]])
    out["orders"] = {}
    for c in claims:
        out["orders"][c] = dt_order(
            [out["presets"][n]["omega_dt"] for n in names],
            [by[n][c]["fine"] for n in names],
            [by[n][c]["coarse"] for n in names],
        )
    ref = REFERENCE if REFERENCE in by else names[0]
    out["reference"] = ref
    out["differs"] = {n: [c for c in claims if by[n][c]["verdict"] != by[ref][c]["verdict"]] for n in names}
    same = [n for n in names if not out["differs"][n]]
    out["measured_default"] = min(same, key=lambda n: out["presets"][n]["cost"]["atom_steps"]) if same else ref
    out["errors"] = pareto_points(out, by, names, ref)
    return out


def pareto_points(out: dict, by: dict, names: list, ref: str) -> list[dict]:
    """Each group's largest relative error at each preset, plain Verlet and Richardson, against
    the exact solver (short chains: the record's theory value, at the scene's own chains and
    instants) or the precise preset's Richardson value (everything else)."""
    rows = []
    groups = dict.fromkeys(group_of(registry.claim(c)) for c in by[ref])
    for group in sorted(groups, key=lambda g: (g not in GROUPS, list(GROUPS).index(g) if g in GROUPS else g)):
        claims = [c for c in by[ref] if group_of(registry.claim(c)) == group]
        for n in names:
            for method in ("verlet", "richardson"):
                errs = []
                for c in claims:
                    entry = registry.claim(c)
                    exact = by[ref][c]["theory"] if registry.is_exact_solution(entry) else None
                    reference = exact if exact is not None else by[ref][c]["richardson"]
                    r = by[n][c]
                    value = (
                        r["richardson"]
                        if method == "richardson"
                        else (r["at_paper_range"] if r["at_paper_range"] is not None else r["simulation"])
                    )
                    if method == "richardson" and r["richardson"] is None:
                        continue
                    if n == ref and exact is None and method == "richardson":
                        continue  # the reference itself
                    e = _error(value, reference, 1.0 if "relation" in entry else 0.0)
                    if e is not None:
                        errs.append(e)
                if errs:
                    rows.append(
                        {
                            "group": group,
                            "preset": n,
                            "method": method,
                            "error": max(errs),
                            "atom_steps": out["presets"][n]["cost"]["atom_steps"],
                        }
                    )
    return rows


def plot_pareto(result: dict, path: Path) -> None:
    """Error against cost, one panel per group, plain Verlet and Richardson (labels: presets)."""
    from analysis.figures.canvas import legend_below, plt, save  # lazy: the tables need no matplotlib

    groups = list(dict.fromkeys(r["group"] for r in result["errors"]))  # pareto_points's order
    fig, axes = plt.subplots(1, max(1, len(groups)), figsize=(4 * max(1, len(groups)), 3.8), squeeze=False)
    for ax, g in zip(axes[0], groups):
        for method, mark in (("verlet", "o-"), ("richardson", "s--")):
            pts = sorted(
                (r["atom_steps"], max(r["error"], 1e-16), r["preset"])
                for r in result["errors"]
                if r["group"] == g and r["method"] == method
            )
            if pts:
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], mark, label=method)
                for c, e, name in pts:
                    ax.annotate(name, (c, e), fontsize=6, xytext=(2, 2), textcoords="offset points")
        ax.set_title(g, fontsize=9)
        ax.set_xlabel("atom-steps (dt and 2 dt runs)")
        legend_below(ax, fontsize=7)
    axes[0][0].set_ylabel("largest relative error of the group")
    save(fig, path, "Verdicts' numbers against cost, per preset (make tradeoff)", top=0.7)  # and each panel's title
