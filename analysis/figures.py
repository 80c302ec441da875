"""The file names of the figures that are not a scene's: the long-time section's, each law's
compensated figure and the verdicts at a glance, and the caption file of any figure.  A scene's
figures are its row of the scene table (pipeline.scenes.SCENE_KINDS), handed to the plot job by
name; the captions themselves are written by analysis.report."""

from __future__ import annotations

from theory.registry import claims

#: Figures of the long-time section (the window), relative to results/window/.
WINDOW_FIGURES = ["window_laws.png", "window_local_exponents.png", "similarity_convergence.png"]


#: Verdicts at a glance (every claim on one row), relative to results/: it opens the report.
GLANCE_FIGURE = "verdicts_glance.png"


def limit_figure(claim_id: str) -> str:
    """File name of a law's compensated figure, relative to results/limits/."""
    return claim_id.replace(".", "_") + ".png"


def law_claims(scenes) -> list[str]:
    """The law claims measured by scenes of the given kinds (registry entries with ``limit``)."""
    kinds = set(scenes)
    return [c["id"] for c in claims() if "limit" in c and c.get("scene") in kinds and "observable" in c]


def caption_name(figure: str) -> str:
    """The caption file of a figure path relative to results/ (one file per figure)."""
    return figure.replace("/", "__").rsplit(".", 1)[0] + ".rst"
