"""Comparison plots: the paper's figures redrawn with theory as lines, LAMMPS as points."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from theory.exact import solve_chain  # noqa: E402

from .store import read_run  # noqa: E402


def short_chain_figures(run_path: Path, fig2: Path, fig3: Path, max_points: int = 60) -> None:
    """Figs. 2 and 3: displacement and velocity of every particle against omega t."""
    run = read_run(run_path)
    t, u, v = run["time"], run["displacement"], run["velocity"]
    n = u.shape[1]
    fine = np.linspace(0.0, t[-1], 1500)
    exact = solve_chain(n, times=fine)
    every = max(1, t.size // max_points)
    colors = plt.cm.viridis(np.linspace(0, 0.95, n))
    for path, sim, th, label, fig_no in ((fig2, u, exact.displacements, r"$u_i\,\omega/v_0$", 2),
                                          (fig3, v, exact.velocities, r"$\dot u_i/v_0$", 3)):
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for i in range(n):
            ax.plot(fine, th[:, i], color=colors[i], lw=1.2, label=f"{i + 1}" if i in (0, n - 1) else None)
            ax.plot(t[::every], sim[::every, i], "o", ms=2.5, color=colors[i])
        ax.set_xlabel(r"$\omega t$")
        ax.set_ylabel(label)
        ax.set_title(f"Fig. {fig_no}: {n}-particle chain — lines theory.exact, points LAMMPS")
        ax.legend(title="particle", fontsize=8)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
