"""Stage 5, verdicts.

Enters: a scene's runs (stage 2), their observables (stage 3), the laws' series and limits
(stage 4), theory (theory.registry) and the exact chains.
Leaves: results/<scene>/verdicts.json (compare.py), results/verdicts.json with one record per
claim, built by one function (verdicts.verdict_record), and the laws' figure data
(results/limits/laws.json); decisions.py is the decision table (classes, the note's words),
chord.py the chord law beside the fly-off.  Imports stages 1-4 only.

``scene_given`` is here, not in compare.py, so that the Snakefile's parse, which gives the theory
job each scene's, loads none of the stage's libraries (h5py, through the records)."""

from lammps_inputs.chain import contact_exponent


def scene_given(chain_lengths, scene: dict) -> dict:
    """What a scene hands theory (a claim's ``scene_args`` name it), the exact chains aside: its
    chain lengths, sorted, its contact exponent and its frame times (``scene``: its resolved config,
    as its records carry it)."""
    return {
        "chain_lengths": sorted(int(n) for n in chain_lengths),
        "contact_exponent": contact_exponent(scene),
        "frame_times": scene.get("frame_times"),
    }
