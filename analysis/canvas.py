"""matplotlib as every figure of the workflow draws it: the Agg backend (no display), and each
figure laid out at the resolution it is saved at.

Laid out at the saved resolution, ``tight_layout`` measures the text it will draw, and each
mathtext label (the log axes' 10^k ticks) is parsed once, not once for the layout and again for
the file.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

#: Dots per inch of every figure, on screen (the layout) and in its PNG file.
DPI = 110
matplotlib.rcParams["figure.dpi"] = DPI
matplotlib.rcParams["savefig.dpi"] = DPI

import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["DPI", "plt"]
