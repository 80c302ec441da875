"""matplotlib as every figure of the workflow draws it: the Agg backend (no display), each figure
at the resolution it is saved at, and laid out by fixed margins (``save``).

Fixed margins, in inches, leave room for the tick labels, the axis labels and the title without
measuring them: ``tight_layout`` measures every text by drawing the figure once more before the
file is drawn.  The figures' labels are short (numbers, a variable, a unit) and the margins fit
them; what overflows them all the same, and a figure whose labels a config names (the glance's
claims, of scenes a user names), is laid out around its texts as drawn.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

#: Dots per inch of every figure, on screen and in its PNG file.
DPI = 110
matplotlib.rcParams["figure.dpi"] = DPI
matplotlib.rcParams["savefig.dpi"] = DPI

import matplotlib.pyplot as plt  # noqa: E402

#: Margins of a figure in inches: left of the axes (tick labels and the y label), right, below
#: (tick labels and the x label), above (the title), and between panels (a panel's y tick labels
#: and label; a row's title and x label).
MARGINS = {"left": 1.0, "right": 0.3, "bottom": 0.65, "top": 0.5, "wspace": 1.0, "hspace": 0.85}


def _adjusted(fig, margins: dict) -> dict:
    """subplots_adjust's fractions for ``margins`` in inches, on the figure's grid of panels."""
    width, height = fig.get_size_inches()
    rows, cols = fig.axes[0].get_subplotspec().get_gridspec().get_geometry() if fig.axes else (1, 1)
    panel_w = (width - margins["left"] - margins["right"] - (cols - 1) * margins["wspace"]) / cols
    panel_h = (height - margins["bottom"] - margins["top"] - (rows - 1) * margins["hspace"]) / rows
    return {
        "left": margins["left"] / width,
        "right": 1.0 - margins["right"] / width,
        "bottom": margins["bottom"] / height,
        "top": 1.0 - margins["top"] / height,
        "wspace": margins["wspace"] / panel_w,
        "hspace": margins["hspace"] / panel_h,
    }


def save(fig, path: Path, title: str | None = None, metadata: dict | None = None, measured: bool = False, **margins):
    """Title ``fig``, lay it out by MARGINS (inches; ``margins`` overrides some) or, ``measured``,
    around its texts as drawn (for labels of any length, such as names a config gives), write its
    PNG and close it."""
    if title is not None:
        fig.suptitle(title, fontsize=10)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    if not measured:
        fig.subplots_adjust(**_adjusted(fig, {**MARGINS, **margins}))
        fig.savefig(path, dpi=DPI, metadata=metadata)
        measured = _overflows(fig)  # a label the margins do not hold: measured after all
    if measured:
        fig.tight_layout()
        fig.savefig(path, dpi=DPI, metadata=metadata)
    plt.close(fig)


def _overflows(fig) -> bool:
    """Whether anything drawn on ``fig`` (a text, a legend) reaches beyond its edges, read from the
    draw that saved it."""
    drawn = fig.get_tightbbox(fig.canvas.get_renderer())
    inches = fig.bbox_inches
    tol = 0.5 / DPI  # half a pixel
    return bool(
        drawn.x0 < inches.x0 - tol
        or drawn.y0 < inches.y0 - tol
        or drawn.x1 > inches.x1 + tol
        or drawn.y1 > inches.y1 + tol
    )


__all__ = ["DPI", "MARGINS", "plt", "save"]
