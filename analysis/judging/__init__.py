"""Stage 5, verdicts.

Enters: a scene's runs (stage 2), their observables (stage 3), the laws' series and limits
(stage 4), theory (theory.registry) and the exact chains.
Leaves: results/<scene>/verdicts.json (compare.py), results/verdicts.json with one record per
claim, built by one function (verdicts.verdict_record), and the laws' figure data
(results/limits/laws.json); decisions.py is the decision table (classes, the note's words),
chord.py the chord law beside the fly-off.  Imports stages 1-4 only."""
