"""Stage 7, cost and presets.

Enters: the tradeoff cases' records (stage 2) and each preset's results/verdicts.json (stage 5).
Leaves: results/tradeoff.json and tradeoff.png (tradeoff.py: the step sweep against exact
answers) and results/tradeoff_verdicts.json and tradeoff_pareto.png (presets.py: the verdicts at
every preset).  Before the report, which reads both.  Imports stages 1-6 only."""
