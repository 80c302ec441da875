"""matplotlib as every figure of the workflow draws it: the Agg backend (no display), each figure
at the resolution it is saved at, and laid out by fixed margins (``save``).

Fixed margins, in inches, leave room for the tick labels, the axis labels and the title without
measuring them: ``tight_layout`` measures every text by drawing the figure once more before the
file is drawn.  The figures' labels are short (numbers, a variable, a unit) and the margins fit
them; what overflows them all the same (read from the texts the draw that saved the figure put on
it), and a figure whose labels a config names (the glance's claims, of scenes a user names), is
laid out around its texts as drawn.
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


#: The label of a figure that ``subplots`` keeps for the next figure of the same options.
KEPT = "kept "


def subplots(nrows: int = 1, ncols: int = 1, **kwargs):
    """``plt.subplots`` on a figure kept for its options (its size) and cleared for each use, which
    ``save`` leaves open: the canvas' renderer, and with it matplotlib's cache of text extents
    (the tick labels, axis labels and legend words that a job's figures share), carries over to the
    next figure of its size.  The file is the same, byte for byte, as a new figure's.  Keyed on
    every option, since matplotlib applies a figure's own (figsize) only when it makes it; the
    grid is made anew on the cleared figure."""
    return plt.subplots(nrows, ncols, num=f"{KEPT}{sorted(kwargs.items())!r}", clear=True, **kwargs)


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
    PNG and close it (a figure of ``subplots`` is kept for the next one of its size)."""
    if title is not None:
        fig.suptitle(title, fontsize=10)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    if not measured:
        fig.subplots_adjust(**_adjusted(fig, {**MARGINS, **margins}))
        drawn = _saved_with_its_texts(fig, path, metadata)
        # A label the margins do not hold: measured after all.
        measured = _overflows(fig) if drawn is None else _reaches_beyond(fig, drawn)
    if measured:
        fig.tight_layout()
        fig.savefig(path, dpi=DPI, metadata=metadata)
    if not str(fig.get_label()).startswith(KEPT):
        plt.close(fig)


def _saved_with_its_texts(fig, path: Path, metadata: dict | None) -> list | None:
    """Save ``fig`` and return the texts its draw put on the canvas (each Text artist once, with
    its extent then): what can reach beyond the edges, read from the draw itself.  Measuring the
    figure afterwards (``_overflows``) would run every axis' tick locator and formatter again.
    Texts reach the renderer through ``draw_text`` unless drawn by TeX or through path effects,
    which no figure of the workflow sets on a text.  None when no text was seen (every text drawn
    so, or the draw used a renderer other than the canvas' own)."""
    renderer = fig.canvas.get_renderer()
    seen: dict[int, object] = {}
    draw_text = renderer.draw_text

    def recording(gc, x, y, s, prop, angle, ismath=False, mtext=None):
        if mtext is not None:
            seen.setdefault(id(mtext), mtext)
        return draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)

    renderer.draw_text = recording
    try:
        fig.savefig(path, dpi=DPI, metadata=metadata)
    finally:
        del renderer.draw_text
    if fig.canvas.get_renderer() is not renderer or not seen:
        return None
    return [t.get_window_extent(renderer) for t in seen.values()]


def _reaches_beyond(fig, extents) -> bool:
    """Whether any of ``extents`` (display boxes of what was drawn) reaches beyond ``fig``'s edges."""
    width, height = fig.bbox.width, fig.bbox.height
    tol = 0.5  # half a pixel
    return any(bool(b.x0 < -tol or b.y0 < -tol or b.x1 > width + tol or b.y1 > height + tol) for b in extents)


def _overflows(fig) -> bool:
    """Whether anything drawn on ``fig`` (a text, a legend) reaches beyond its edges, measured on
    the figure as it stands (every artist's extent, in inches, taken to display pixels)."""
    drawn = fig.get_tightbbox(fig.canvas.get_renderer())
    return _reaches_beyond(fig, [drawn.transformed(fig.dpi_scale_trans)])


__all__ = ["DPI", "MARGINS", "plt", "save", "subplots"]
