"""Every path the workflow writes, relative to the work directory: the one home of each name.

The rules (rules/*.smk, through the Snakefile), the pipeline (pipeline.runs, pipeline.verify) and
the figures and the report (analysis.figures.plot, analysis.reporting.report) read these; none of them spells a path
of results/ itself.  A rule's pattern is the same function called with its wildcards
(``records_path("{scene}", "{spacing}")``).  Plain strings, no I/O: the Snakefile imports this at
parse time."""

from __future__ import annotations

from pathlib import PurePosixPath

RESULTS = "results"

# ---------------------------------------------------------------- one file each
VERDICTS_JSON = "results/verdicts.json"  #: one record per claim (analysis.judging.verdicts.VerdictRecord)
THEORY_VERDICTS_JSON = "results/theory_verdicts.json"  #: the claims no scene measures
SCENE_THEORY_JSON = "results/scene_theory.json"  #: each scene's theory values (the theory job's)
LAWS_JSON = "results/limits/laws.json"  #: the laws' figure data
LIMITS_DIR = "results/limits"  #: each law's compensated figure (limit_figure)
ASYMPTOTICS_JSON = "results/window/asymptotics.json"  #: the window's series and fits
WINDOW_DIR = "results/window"
SIMILARITY_DIR = "results/similarity"  #: theory beside the runs
ENERGY_JSON = f"{SIMILARITY_DIR}/energy.json"  #: the similarity pulse's energy
EXACT_CHAINS_JSON = f"{SIMILARITY_DIR}/exact_chains.json"  #: the exact chains' final velocities
TRADEOFF_JSON = "results/tradeoff.json"
TRADEOFF_FIGURE = "results/tradeoff.png"
TRADEOFF_VERDICTS_JSON = "results/tradeoff_verdicts.json"
PARETO_FIGURE = "results/tradeoff_pareto.png"
REPORT_MD = "results/report.md"
#: The HTML report's first page, written by the report rule (report/workflow.rst before it exists).
REPORT_FRONT = "results/report_front.rst"
CAPTIONS_DIR = "results/captions"

#: Figures of the long-time section (the window), relative to WINDOW_DIR.
WINDOW_FIGURES = ["window_laws.png", "window_local_exponents.png", "similarity_convergence.png"]
#: Verdicts at a glance (every claim on one row), relative to results/: it opens the report.
GLANCE_FIGURE = "verdicts_glance.png"


# ---------------------------------------------------------------- a scene's, a case's, a job's
def scene_dir(scene: str) -> str:
    """Where a scene's records, verdicts, figures and runs live."""
    return f"results/{scene}"


def run_dir(scene: str, n: int, spacing: str) -> str:
    """The run directory of one chain of a scene at one spacing (its chain.in, dump and log)."""
    return f"{scene_dir(scene)}/n{n}/{spacing}"


def records_path(scene: str, spacing: str) -> str:
    """The HDF5 records of a scene's chains at one spacing (analysis.records.store)."""
    return f"{scene_dir(scene)}/records_{spacing}.h5"


def scene_verdicts_path(scene: str) -> str:
    """The verdict records of one scene (its compare job's); for a law, the fit over the paper's
    range (the claim's own verdict is in VERDICTS_JSON)."""
    return f"{scene_dir(scene)}/verdicts.json"


def lammps_main(where: str, name: str) -> str:
    """The LAMMPS process's own input and log of a simulate job, without suffix."""
    return f"{where}/logs/lammps_{name}"


TRADEOFF_DIR = "results/tradeoff"


def tradeoff_dir(case: str, omega_dt: float) -> str:
    """The run directory of a tradeoff case at one step of the sweep (its chain.in, dump and
    log; the case's records are one file for every step)."""
    return f"{TRADEOFF_DIR}/{case}/dt{omega_dt:g}"


def tradeoff_records_path(case: str) -> str:
    """The HDF5 records of a tradeoff case at every step."""
    return f"{TRADEOFF_DIR}/{case}/records.h5"


def window_path(case: str, spacing: str) -> str:
    """The record of one moving-window run at one spacing: ``case`` is the pulse, or a fly-off
    chain (flyoff_n<N>)."""
    return f"{WINDOW_DIR}/{case}/{spacing}/window.h5"


PRESETS_DIR = "results/presets"


def preset_dir(preset: str) -> str:
    """The work directory of a preset other than the selected one (its own results/ inside)."""
    return f"{PRESETS_DIR}/{preset}"


def log_path(job: str, where: str = RESULTS) -> str:
    """The log of a job, under ``where`` (results/, a scene's or a section's directory)."""
    return f"{where}/logs/{job}.txt"


def bench_path(job: str, where: str = RESULTS) -> str:
    """The benchmark file of a job (Snakemake's ``benchmark``), beside its log."""
    return f"{where}/bench/{job}.tsv"


def workflow_dirs() -> frozenset[str]:
    """The directories of results/ that are the workflow's own (the laws, the window, theory beside
    the runs, the tradeoff, the captions, the presets, the logs and benchmarks): no scene may take
    one's name, since a scene's files go to results/<scene>/."""
    own = (LIMITS_DIR, WINDOW_DIR, SIMILARITY_DIR, TRADEOFF_DIR, CAPTIONS_DIR, PRESETS_DIR)
    own += (log_path("x"), bench_path("x"))
    return frozenset(PurePosixPath(p).relative_to(RESULTS).parts[0] for p in own)


# ---------------------------------------------------------------- figures and captions
def limit_figure(claim_id: str) -> str:
    """File name of a law's compensated figure, relative to LIMITS_DIR."""
    return claim_id.replace(".", "_") + ".png"


def caption_name(figure: str) -> str:
    """The caption file of a figure path relative to results/ (one file per figure)."""
    return figure.replace("/", "__").rsplit(".", 1)[0] + ".rst"


def caption_path(figure: str) -> str:
    """The caption file of a figure path relative to results/, relative to the work directory."""
    return f"{CAPTIONS_DIR}/{caption_name(figure)}"
