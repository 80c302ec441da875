"""Stage 6, figures.

Enters: a scene's runs at dt (stage 2), the window's series (stage 4), the verdicts and the laws'
figure data (stage 5).
Leaves: the figures under results/ but the tradeoff's two (stage 7): the scene figures (plot.py, one
function per figure named after its file, and those beside a kind's observables), the laws'
compensated figures and the window's, and the verdicts at a glance (glance.py), all drawn on
canvas.py (matplotlib, Agg, with the checks a figure is held to: legend_overlaps,
tick_label_overlaps).  Imports stages 1-5 only."""
