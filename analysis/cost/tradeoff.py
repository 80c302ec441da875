"""Speed against accuracy: the error of LAMMPS runs against the exact solver, per step.

Each case is a chain whose exact answer theory.exact gives: the 10-particle chain's
final velocities, and the rebound velocities of the first particles of a long chain.
For every omega*dt of the sweep the error (max and RMS over the case's numbers) and the
cost (LAMMPS's loop seconds, atom-steps) are recorded; Richardson extrapolation combines each dt
with dt/2 when both were run, (4 x(dt/2) - x(dt))/3, at the cost of both runs.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from analysis.records.files import write_json
from analysis.records.steps import richardson
from theory.exact import solve_chain

#: Fit the order p of error ~ dt^p over steps small enough to be asymptotic.
ORDER_FIT_MAX_DT = 0.1


def case_values(run: dict, particles: int) -> np.ndarray:
    """The case's numbers: final velocities of the first ``particles`` particles."""
    return run["velocity"][-1, :particles]


def reference_values(n: int, particles: int) -> np.ndarray:
    return solve_chain(n).final_velocities[:particles]


def _record(case, odt, method, err, ref_name, loop_s, steps):
    return {
        "scene": case,
        "omega_dt": odt,
        "method": method,
        "error_max": float(np.max(np.abs(err))),
        "error_rms": float(np.sqrt(np.mean(err**2))),
        "reference": ref_name,
        "loop_s": float(loop_s),
        "atom_steps": int(steps),
    }


def tradeoff_records(case: str, runs: list[dict], particles: int) -> list[dict]:
    """Verlet and Richardson records of one case; runs are the records of one chain (analysis.records.store)."""
    runs = sorted(runs, key=lambda r: r["attrs"]["scene"]["omega_dt"])
    n = int(runs[0]["attrs"]["scene"]["n"])
    ref = reference_values(n, particles)
    ref_name = f"theory.exact, N = {n}: final velocities of particles 1..{particles}"
    by_dt = {}
    out = []
    for r in runs:
        odt = float(r["attrs"]["scene"]["omega_dt"])
        vals = case_values(r, particles)
        cost = r["attrs"]["cost"]
        by_dt[round(odt, 12)] = (vals, cost)
        out.append(_record(case, odt, "verlet", vals - ref, ref_name, cost["loop_s"], cost["atom_steps"]))
    for odt, (vals, cost) in by_dt.items():
        half = by_dt.get(round(odt / 2, 12))
        if half is None:
            continue
        rich = richardson(half[0], vals)
        out.append(
            _record(
                case,
                odt,
                "richardson",
                rich - ref,
                ref_name,
                cost["loop_s"] + half[1]["loop_s"],
                cost["atom_steps"] + half[1]["atom_steps"],
            )
        )
    return out


def fitted_order(records: list[dict], case: str, method: str = "verlet") -> float:
    """p in error_max ~ dt^p over omega*dt <= ORDER_FIT_MAX_DT."""
    pts = [
        (r["omega_dt"], r["error_max"])
        for r in records
        if r["scene"] == case and r["method"] == method and r["omega_dt"] <= ORDER_FIT_MAX_DT
    ]
    x, y = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(np.polyfit(x, y, 1)[0])


def cost_at_accuracy(records: list[dict], case: str, method: str, target: float) -> float | None:
    """Atom-steps needed to reach error_max <= target, by log-log interpolation of the sweep."""
    pts = sorted((r["atom_steps"], r["error_max"]) for r in records if r["scene"] == case and r["method"] == method)
    for (c0, e0), (c1, e1) in zip(pts, pts[1:]):
        if e0 > target >= e1:
            f = (np.log(target) - np.log(e0)) / (np.log(e1) - np.log(e0))
            return float(np.exp(np.log(c0) + f * (np.log(c1) - np.log(c0))))
    return pts[0][0] if pts and pts[0][1] <= target else None


def plot_tradeoff(records: list[dict], path: Path) -> None:
    from analysis.figures.canvas import legend_beside, plt, save  # lazy: the tables need no matplotlib

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for (case, method), marker in zip(sorted({(r["scene"], r["method"]) for r in records}), "osd^vx"):
        pts = sorted(
            (r["atom_steps"], r["error_max"], r["omega_dt"])
            for r in records
            if r["scene"] == case and r["method"] == method
        )
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker + "-", label=f"{case}, {method}")
        for c, e, odt in pts:
            ax.annotate(f"{odt:g}", (c, e), fontsize=6, xytext=(2, 2), textcoords="offset points")
    ax.set_xlabel("cost (LAMMPS atom-steps)")
    ax.set_ylabel("max error against theory.exact (v0)")
    ax.set_title("Speed against accuracy (labels: omega*dt)", fontsize=10)
    legend_beside(ax, fontsize=7)
    save(fig, path, top=0.35)


def build_tradeoff(
    cases: dict[str, int], run_paths: list[Path], out_json: Path, out_png: Path, expect: dict | None = None
) -> list[dict]:
    """cases: case name -> number of particles compared; ``expect``: the records' provenance
    ({path: {group: inputs_sha256}}).  Writes tradeoff.json and .png."""
    runs: dict[str, list] = {c: [] for c in cases}
    from analysis.records.store import (
        records_of,  # h5py only here: the report reads this module's functions, not records
    )

    for rec in records_of(run_paths, expect):
        runs[rec["attrs"]["scene_name"]].append(rec)
    records = []
    for case, particles in cases.items():
        records += tradeoff_records(case, runs[case], particles)
    write_json(out_json, records)
    plot_tradeoff(records, out_png)
    return records
