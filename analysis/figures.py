"""The figures of each scene and of the long-time laws: their file names, the one list that the
plots (analysis.plot), the report and its captions (analysis.report) and the workflow's targets
read.  The captions themselves are written by analysis.report."""

from __future__ import annotations

from theory.registry import claims

#: Figures of each scene kind, relative to results/{scene}/.
FIGURES = {
    "ten_particle": ["fig2_displacements.png", "fig3_velocities.png"],
    "short_chains": ["fig4_tenth_particle.png", "fig5_coefficients.png", "fig6_profile.png"],
    "pulse": [
        "fig7_forward_energy.png",
        "fig8_collapse.png",
        "fig9_front_rear.png",
        "fig10_momentum.png",
        "fig11_rebound.png",
    ],
    "flyoff": ["fig12_flyoff.png"],
}

#: Figures of the long-time section (the window), relative to results/window/.
WINDOW_FIGURES = ["window_laws.png", "window_local_exponents.png", "similarity_convergence.png"]


#: Verdicts at a glance (every claim on one row), relative to results/: it opens the report.
GLANCE_FIGURE = "verdicts_glance.png"


def limit_figure(claim_id: str) -> str:
    """File name of a law's compensated figure, relative to results/limits/."""
    return claim_id.replace(".", "_") + ".png"


def law_claims(scenes) -> list[str]:
    """The law claims measured by the given scenes (registry entries with ``limit``)."""
    return [c["id"] for c in claims() if "limit" in c and c.get("scene") in set(scenes) and "observable" in c]


def caption_name(figure: str) -> str:
    """The caption file of a figure path relative to results/ (one file per figure)."""
    return figure.replace("/", "__").rsplit(".", 1)[0] + ".rst"
