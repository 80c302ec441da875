"""Stage 8, the report.

Enters: results/verdicts.json (stage 5), the figures (stage 6), the tradeoff tables (stage 7), the
window's series and the variants' verdicts.
Leaves: results/report.md, the HTML report's front page and every figure's caption (report.py).
The last stage: nothing imports it."""
