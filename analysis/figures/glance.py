"""The verdicts at a glance (results/verdicts_glance.png, rule verdict_figures): every claim on
one row, drawn from the verdict records alone.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from analysis.figures.canvas import plt, save, subplots
from analysis.fitting import COVERAGE

#: How a row whose printed value is 0 is named on the glance figure's axis (its x is absolute).
ZERO_MARK = " (printed 0)"


def _glance_row(r: dict) -> dict:
    """One claim's relative differences from the printed value: (value - printed)/|printed| for
    LAMMPS (3 sigma bar), theory and the similarity pulse, and its tolerance; for a list, the
    element farthest from the printed value in units of its tolerance.  A printed 0 has no relative
    scale: that row is the absolute difference, value - 0, and says so (``absolute``)."""
    p = np.atleast_1d(np.asarray(r["paper"], float))
    # A record judged by theory alone has no LAMMPS value: its row shows theory (NaN draws nothing).
    s = np.broadcast_to(np.atleast_1d(np.asarray(r.get("simulation", np.nan), float)), p.shape)
    tol = np.broadcast_to(np.atleast_1d(np.asarray(r.get("tolerance", 0.0), float)), p.shape)
    off = np.abs((s if np.all(np.isfinite(s)) else np.broadcast_to(np.asarray(r["theory"], float), p.shape)) - p)
    k = int(np.argmax(off / np.where(tol > 0, tol, 1.0)))
    scale = abs(p[k]) if p[k] != 0 else 1.0

    def rel(x):
        return (float(np.broadcast_to(np.atleast_1d(np.asarray(x, float)), p.shape)[k]) - p[k]) / scale

    sig = np.broadcast_to(np.atleast_1d(np.asarray(r.get("uncertainty", 0.0), float)), p.shape)[k]
    kinds = np.broadcast_to(np.atleast_1d(np.asarray(r.get("relation", {}).get("kind", "within"))), p.shape)
    row = {
        # what passes: within the tolerance of the printed value, or beyond it on one side
        # (an inequality, x > printed or x < printed, by more than its 3 sigma) or outside it
        "allows": str(kinds[k]),
        "claim": r["claim"],
        "lammps": rel(s),
        "lammps_bar": COVERAGE * float(sig) / scale,
        "theory": rel(r["theory"]),
        "tolerance": float(tol[k]) / scale,
        "verdict": r["verdict"],
        "absolute": bool(p[k] == 0),
    }
    if "similarity" in r:
        row["similarity"] = rel(r["similarity"]["value"])
        row["similarity_bar"] = r["similarity"]["three_sigma"] / scale
    return row


def verdicts_at_a_glance(records: list[dict], path: Path) -> list[str]:
    """Every claim on one row: its relative difference from the printed value for LAMMPS (3 sigma
    bars), theory and, for the laws, the similarity pulse; the tolerance shaded, the verdict
    marked.  Returns the rows' claims, top to bottom, also written into the PNG's metadata."""
    rows = [_glance_row(r) for r in records]
    n = len(rows)
    fig, ax = subplots(figsize=(9, 0.28 * n + 1.6))
    ypos = np.arange(n)[::-1]

    # One artist per kind of mark, every row at once: the same picture as a row at a time, drawn
    # in a fraction of its time.
    def column(key, which=rows):
        return np.array([row[key] for row in which], float)

    reach = [
        abs(row[k]) + row.get(k + "_bar", 0.0) for row in rows for k in ("lammps", "theory", "similarity") if k in row
    ]
    reach += [row["tolerance"] for row in rows]
    reach = [x for x in reach if np.isfinite(x)] or [1.0]
    edge = 2 * max(reach)
    # The region that passes, shaded: around the printed value, or for an inequality its side, from
    # the printed value past its 3 sigma to the edge (outside: both sides beyond the tolerance).
    tol = column("tolerance")
    allows = np.array([row["allows"] for row in rows])
    left = np.select([allows == "greater", allows == "less", allows == "outside"], [tol, -edge, tol], -tol)
    right = np.select([allows == "greater", allows == "less", allows == "outside"], [edge, -tol, edge], tol)
    ax.barh(ypos, right - left, left=left, height=0.8, color="0.85", lw=0)
    out = allows == "outside"
    ax.barh(ypos[out], edge - tol[out], left=-edge, height=0.8, color="0.85", lw=0)
    ax.errorbar(column("lammps"), ypos, xerr=column("lammps_bar"), fmt="o", color="C0", ms=4, capsize=2)
    ax.plot(column("theory"), ypos - 0.15, "D", color="C5", ms=3.5, ls="")
    with_sim = [i for i, row in enumerate(rows) if "similarity" in row]
    if with_sim:
        sim_rows = [rows[i] for i in with_sim]
        ax.errorbar(
            column("similarity", sim_rows),
            ypos[with_sim] + 0.2,
            xerr=column("similarity_bar", sim_rows),
            fmt="*",
            color="C2",
            ms=6,
        )
    for y, row in zip(ypos, rows):
        ok = row["verdict"] == "pass"
        ax.text(
            1.01,
            y,
            "pass" if ok else "FAIL",
            color="C2" if ok else "C3",
            fontsize=7,
            va="center",
            transform=ax.get_yaxis_transform(),
            fontweight="bold",
        )
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xscale("symlog", linthresh=1e-4)
    ax.set_xlim(-edge, edge)
    ax.set_yticks(ypos, [row["claim"] + (ZERO_MARK if row["absolute"] else "") for row in rows], fontsize=7)
    ax.set_ylim(-0.7, n - 0.3)
    ax.set_xlabel(
        "(value - printed) / |printed|   (symmetric log: linear within 1e-4)"
        + (
            f"\nrows{ZERO_MARK}: the printed value is 0, so the row is value - printed itself"
            if any(row["absolute"] for row in rows)
            else ""
        )
    )
    handles = [
        plt.Rectangle(
            (0, 0), 1, 1, color="0.85", label="passes: tolerance (rounding + 3 sigma), or an inequality's side"
        ),
        plt.Line2D([], [], marker="o", color="C0", ls="", label="LAMMPS, 3 sigma"),
        plt.Line2D([], [], marker="D", color="C5", ls="", label="theory (paper's model)"),
        plt.Line2D([], [], marker="*", color="C2", ls="", ms=8, label="similarity pulse, 3 sigma"),
    ]
    # Below the x label (0.8 inch under the axes, whatever their height): above them it would meet
    # the title.
    below = 0.8 / (ax.get_position().height * fig.get_size_inches()[1])
    ax.legend(handles=handles, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -below), ncol=2, frameon=False)
    claims = [row["claim"] for row in rows]
    # Laid out around the claims' names (a user's scenes name them), pass or FAIL on the right and
    # the legend below the axes.
    save(
        fig,
        path,
        "Verdicts at a glance: every claim against its printed value",
        metadata={"Description": "rows: " + ",".join(claims)},
        measured=True,
    )
    return claims
