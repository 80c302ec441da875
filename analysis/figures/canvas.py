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

import re
from contextlib import contextmanager
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

#: Dots per inch of every figure, on screen and in its PNG file.
DPI = 110
matplotlib.rcParams["figure.dpi"] = DPI
matplotlib.rcParams["savefig.dpi"] = DPI

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import LogFormatterSciNotation  # noqa: E402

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


#: A line that ``save`` adds under every title while it is set (``titled``): which scene a figure
#: belongs to where several scenes draw the same figure.
_TITLE_NOTE: list[str] = []


@contextmanager
def titled(note: str | None):
    """Add ``note`` as a second line to the title of every figure saved inside the block."""
    _TITLE_NOTE.append(note or "")
    try:
        yield
    finally:
        _TITLE_NOTE.pop()


#: Inches between the axes and a legend beside them (``legend_beside``).
LEGEND_GAP = 0.15


def legend_beside(ax, **kwargs):
    """The axes' legend outside them, on their right, so that it covers no point, line or band of
    the data; ``save`` widens the figure by the legend's width, so the axes keep their size."""
    fig = ax.figure
    gap = LEGEND_GAP / (ax.get_position().width * fig.get_size_inches()[0])
    leg = ax.legend(loc="upper left", bbox_to_anchor=(1.0 + gap, 1.0), borderaxespad=0.0, **kwargs)
    leg.beside = True
    return leg


_SUPERSCRIPT = str.maketrans("0123456789-", "\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079\u207b")

#: matplotlib's log tick labels (LogFormatterSciNotation): $\mathdefault{[-][c\times]b[^{e}]}$.
_MATH_NUMBER = re.compile(r"\$\\mathdefault\{(-?)(?:([0-9.]+)\\times)?(\d+)(?:\^\{(-?\d+)\})?\}\$")


def power_label(mantissa, base, exponent=None, sign: str = "") -> str:
    """sign mantissa x base^exponent as plain text, the exponent in Unicode superscripts (2×10³),
    which DejaVu Sans draws: a log axis' tick labels without mathtext, whose parser (pyparsing, at
    every new label) is slower than drawing them."""
    head = ("\u2212" if sign else "") + (f"{mantissa}\u00d7" if mantissa else "")
    return head + str(base) + ("" if exponent is None else str(exponent).translate(_SUPERSCRIPT))


def plain_number(label: str) -> str:
    """A log tick label of matplotlib's (mathtext) as power_label's plain text; any other label as it is."""
    m = _MATH_NUMBER.fullmatch(label)
    if m is None:
        return label
    sign, coeff, base, exponent = m.groups()
    return power_label(coeff, base, exponent, sign)


class PlainLogFormatter(LogFormatterSciNotation):
    """matplotlib's log tick labels, the same ticks labelled, in plain text (``plain_number``)."""

    def __call__(self, x, pos=None):
        return plain_number(super().__call__(x, pos))


def plain_log_labels(fig) -> None:
    """Every log (and symlog) axis of ``fig`` whose labels matplotlib's own formatter makes: labelled in plain
    text by the same formatter (its class swapped, its state kept: which minor ticks it labels)."""
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            if axis.get_scale() not in ("log", "symlog"):
                continue
            for fmt in (axis.get_major_formatter(), axis.get_minor_formatter()):
                if type(fmt) is LogFormatterSciNotation:
                    fmt.__class__ = PlainLogFormatter


def sparse_minor_labels(axis) -> None:
    """A log axis with a decade or two in view: minor tick labels at 2 and 5 times a power of ten
    only.  matplotlib labels 2, 3, 4 and 6 where fewer than two powers of ten are in view, and they
    run into each other (``tick_label_overlaps``)."""
    import math

    from matplotlib.ticker import FuncFormatter

    def label(value, _pos):
        if value <= 0:
            return ""
        exponent = math.floor(math.log10(value) + 1e-9)
        mantissa = round(value / 10**exponent)
        return power_label(mantissa, 10, exponent) if mantissa in (2, 5) else ""

    axis.set_minor_formatter(FuncFormatter(label))


def legend_below(ax, **kwargs):
    """The axes' legend outside them, below their x label: for a panel with another beside it, where
    a legend on the right would cover its neighbour.  The figure is then laid out around what it
    draws (``save(..., measured=True)``), so that the legend clears the panel below."""
    leg = ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), borderaxespad=0.0, **kwargs)
    leg.below = True
    return leg


def _legend_room(fig) -> float:
    """Inches the legends beside the axes (``legend_beside``) take right of them: the widest one."""
    legends = [ax.get_legend() for ax in fig.axes]
    beside = [leg for leg in legends if leg is not None and getattr(leg, "beside", False)]
    if not beside:
        return 0.0
    renderer = fig.canvas.get_renderer()
    return LEGEND_GAP + max(leg.get_window_extent(renderer).width for leg in beside) / fig.dpi


def save(fig, path: Path, title: str | None = None, metadata: dict | None = None, measured: bool = False, **margins):
    """Title ``fig``, lay it out by MARGINS (inches; ``margins`` overrides some) or, ``measured``,
    around its texts as drawn (for labels of any length, such as names a config gives), write its
    PNG and close it (a figure of ``subplots`` is kept for the next one of its size).  A legend
    beside the axes (``legend_beside``) widens the figure by its room, for this file only."""
    note = _TITLE_NOTE[-1] if _TITLE_NOTE else ""
    if title is not None or note:
        fig.suptitle("\n".join(t for t in (title, note) if t), fontsize=10)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    plain_log_labels(fig)
    size = fig.get_size_inches().copy()
    room = _legend_room(fig)
    if room:
        fig.set_size_inches(size[0] + room, size[1])
        margins["right"] = margins.get("right", MARGINS["right"]) + room
    try:
        _layout_and_save(fig, path, metadata, measured, margins)
    finally:
        fig.set_size_inches(size)  # a kept figure is the next one's of its size
    if not str(fig.get_label()).startswith(KEPT):
        plt.close(fig)


def _layout_and_save(fig, path: Path, metadata: dict | None, measured: bool, margins: dict) -> None:
    measured = measured or any(getattr(ax.get_legend(), "below", False) for ax in fig.axes)
    if not measured:
        fig.subplots_adjust(**_adjusted(fig, {**MARGINS, **margins}))
        drawn = _saved_with_its_texts(fig, path, metadata)
        # A label the margins do not hold: measured after all.
        measured = _overflows(fig) if drawn is None else _reaches_beyond(fig, drawn)
    if measured:
        # tight_layout leaves the suptitle out of its room here: keep a band on top for it.
        top = 1.0
        if fig._suptitle is not None:
            tall = fig._suptitle.get_window_extent(fig.canvas.get_renderer()).height / fig.dpi
            top = 1.0 - (tall + 0.15) / fig.get_size_inches()[1]
        fig.tight_layout(rect=(0, 0, 1, top))
        fig.savefig(path, dpi=DPI, metadata=metadata)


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


def legend_overlaps(fig) -> list[str]:
    """What each legend inside a figure covers: the plotted points (markers and line vertices),
    bands (axhspan, fill_between, bars) and errorbars of its own axes whose display position lies
    inside the legend's box.  Returns one description per covered artist (empty: none covered).
    Drawn first, so that every box is the file's."""
    import numpy as np

    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    found = []
    for ax in fig.axes:
        leg = ax.get_legend()
        if leg is None:
            continue
        box = leg.get_window_extent(renderer)
        for artist in [*ax.lines, *ax.collections, *ax.patches]:
            label = artist.get_label() or type(artist).__name__
            if artist is ax.patch or not artist.get_visible():
                continue
            if hasattr(artist, "get_xydata"):  # a line: its markers, and its segments where drawn
                xy = artist.get_transform().transform(artist.get_xydata())
                drawn = artist.get_linestyle() not in ("None", "", " ", "none")
                if _covers(xy, box, segments=drawn):
                    found.append(f"{ax.get_title() or fig.get_suptitle()}: legend covers {label}")
            elif hasattr(artist, "get_segments"):  # error bars: each bar's ends and the bar between
                to_display = artist.get_transform().transform
                if any(_covers(to_display(seg), box, segments=True) for seg in artist.get_segments() if len(seg)):
                    found.append(f"{ax.get_title() or fig.get_suptitle()}: legend covers {label}")
            else:  # a band or a bar: its box (an empty one has none)
                extent = artist.get_window_extent(renderer)
                if np.all(np.isfinite(extent.extents)) and extent.width >= 0 and extent.overlaps(box):
                    found.append(f"{ax.get_title() or fig.get_suptitle()}: legend covers {label}")
    return found


def tick_label_overlaps(fig, drawn: bool = False) -> list[str]:
    """Tick labels that run into each other on an axis of ``fig`` (major and minor labels of one axis,
    as drawn): one description per pair.  Drawn first, so that every box is the file's, unless
    ``drawn`` (legend_overlaps has just drawn it)."""
    if not drawn:
        fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    found = []
    for ax in fig.axes:
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            ticks = [*axis.get_major_ticks(), *axis.get_minor_ticks()]
            lo, hi = sorted(axis.get_view_interval())
            labels = [
                t.label1 for t in ticks if t.label1.get_visible() and t.label1.get_text() and lo <= t.get_loc() <= hi
            ]
            boxes = [(lab.get_text(), lab.get_window_extent(renderer)) for lab in labels]
            for i, (a, box_a) in enumerate(boxes):
                for b, box_b in boxes[i + 1 :]:
                    if box_a.overlaps(box_b):
                        found.append(
                            f"{ax.get_title() or fig.get_suptitle()}: {name} tick labels {a!r} and {b!r} overlap"
                        )
    return found


def _covers(xy, box, segments: bool) -> bool:
    """Whether ``box`` holds a vertex of ``xy`` (display pixels) or, with ``segments``, a point of
    the polyline between two of them."""
    import numpy as np

    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if segments and len(xy) >= 2:
        t = np.linspace(0.0, 1.0, 33)[:, None, None]
        xy = (xy[:-1][None] + t * (xy[1:] - xy[:-1])[None]).reshape(-1, 2)
    x, y = xy[:, 0], xy[:, 1]
    return bool(np.any((x >= box.x0) & (x <= box.x1) & (y >= box.y0) & (y <= box.y1)))


__all__ = [
    "DPI",
    "MARGINS",
    "legend_below",
    "legend_beside",
    "legend_overlaps",
    "plt",
    "save",
    "sparse_minor_labels",
    "subplots",
    "tick_label_overlaps",
    "titled",
]
