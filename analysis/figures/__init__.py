"""Stage 6, figures.

Enters: a scene's runs at dt (stage 2), the window's series (stage 4), the verdicts and the laws'
figure data (stage 5).
Leaves: every .png under results/: the scene figures (plot.py, one function per figure named after
its file, and those beside a kind's observables), the laws' compensated figures and the window's,
and the verdicts at a glance (glance.py), all drawn on canvas.py (matplotlib, Agg).  Imports
stages 1-5 only."""
