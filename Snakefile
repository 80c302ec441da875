# Granular-chain pulse validation workflow.
# Loads the config, checks it before any job starts, includes the topic rule files and
# defines the default target.  See README.md.
import json
import os
import shlex
import sys
from pathlib import Path

from snakemake.utils import min_version

min_version("9.0")

# Tools of this environment (lmp, python) come first on PATH for every rule.  It stays at parse
# time: `make run` starts .venv/bin/snakemake without activating the venv, and every job (also on
# a SLURM node, where the job re-parses this file) must find the venv's python and lmp.
os.environ["PATH"] = str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", "")
# A job's `python -m analysis ...` runs in the work directory: it must import this project's code
# (the venv's install of it), never a package of that name that the work directory holds.
os.environ["PYTHONSAFEPATH"] = "1"
# Its text files are UTF-8 whatever the locale the jobs inherit (make run sets the same).
os.environ["PYTHONUTF8"] = "1"

# Every path a rule writes comes from analysis.paths (one home of each name).
from analysis.paths import (
    ASYMPTOTICS_JSON,
    CAPTIONS_DIR,
    ENERGY_JSON,
    EXACT_CHAINS_JSON,
    GLANCE_FIGURE,
    LAWS_JSON,
    LIMITS_DIR,
    PARETO_FIGURE,
    PRESETS_DIR,
    REPORT_FRONT,
    REPORT_MD,
    RESULTS,
    SCENE_THEORY_JSON,
    SIMILARITY_DIR,
    THEORY_VERDICTS_JSON,
    TRADEOFF_DIR,
    TRADEOFF_FIGURE,
    TRADEOFF_JSON,
    TRADEOFF_VERDICTS_JSON,
    VERDICTS_JSON,
    WINDOW_DIR,
    WINDOW_FIGURES,
    bench_path,
    caption_path,
    lammps_main,
    limit_figure,
    log_path,
    preset_dir,
    records_path,
    run_dir,
    scene_dir,
    scene_verdicts_path,
    tradeoff_dir,
    tradeoff_records_path,
    window_path,
)
from analysis.records.steps import FINE
from pipeline.config import (
    THEORY_PASSES,
    ConfigError,
    check_config,
    check_config_files,
    code_sha256,
    lammps_command,
    merge_overrides,
    override_problems,
    report_texts_sha256,
    scene_atom_steps,
    theory_code_sha256,
    tradeoff_atom_steps,
)
from pipeline.hooks import run_ended
from pipeline.runs import (
    energy_chain,
    exact_chains,
    expected_scene,
    expected_tradeoff,
    expected_windows,
    preset_runs,
    preset_targets,
    preset_workdir as preset_workdir_of,
    result_identities,
    inside_workdir,
    run_scene,
    scene_exact_chains,
    scene_theory_inputs,
    tradeoff_run,
    window_cases,
    window_job_atom_steps,
    window_run,
)
from pipeline.verify import results_problem
from pipeline.scenes import (
    SCENE_KINDS,
    SPACINGS,
    chain_lengths,
    complete_scenes,
    kind_of,
    primary_scenes,
    variant_differences,
)
from pipeline.scenes import scene_figures as pipeline_scene_figures
from theory.registry import law_claims

# config.yaml, unless --configfile names another (that one alone counts, instead of being
# merged into the default's scenes); --config key=value overrides either.
if not workflow.overwrite_configfiles:

    configfile: os.path.join(workflow.basedir, "config.yaml")  # also with --directory elsewhere


# A results/ that leaves the work directory (a symbolic link out of it) is refused in one line:
# nothing is written through it.
if _why := results_problem(Path.cwd()):
    print(_why, file=sys.stderr)
    sys.exit(1)

# A refused config is printed as its message alone (key, value and allowed range), without a
# Python traceback, and nothing runs.
try:
    check_config_files(workflow.configfiles)  # a key given twice (both lines named), YTE, not UTF-8
    overrides = override_problems(dict(workflow.config_settings.config))  # --config, before merging
    if overrides:
        raise ConfigError(overrides)
    # Nested --config values arrive as strings ('4.0'): read as a config file reads them.
    config.update(merge_overrides(config, dict(workflow.config_settings.config)))
    # A scene gives only what differs from its kind's defaults (its row in pipeline.scenes.SCENE_KINDS).
    config.update(complete_scenes(config))
    # The schema, then messages that name key, value and allowed range; the checks that solve
    # exact chains run in the main process only, not again in every job, and not again for a
    # config that passed them in this work directory with the same code (make run's preflight).
    check_config(config, with_theory=workflow.is_main_process, passes=THEORY_PASSES)
except ConfigError as e:
    print(e, file=sys.stderr)
    sys.exit(1)

SCENES = sorted(config["scenes"])

# The HTML report's first page: the Findings and verdict table the report rule writes, once
# there is one (snakemake --report reads it only then); the static description before.
_FRONT = Path(REPORT_FRONT).resolve()


report: str(_FRONT) if _FRONT.exists() else "report/workflow.rst"

wildcard_constraints:
    scene="|".join(SCENES),
    spacing="|".join(SPACINGS),
    case="|".join(sorted(config.get("tradeoff", {}).get("cases", {}))),


include: "rules/common.smk"
include: "rules/simulate.smk"
include: "rules/analyse.smk"
include: "rules/tradeoff.smk"
include: "rules/window.smk"
include: "rules/presets.smk"
include: "rules/similarity.smk"
include: "rules/report.smk"


# Everything the report stands on is a target of its own, the records files included: Snakemake
# does not rebuild a missing intermediate file while the files made from it are up to date, so a
# records file removed with its failed job (a refused dump) would otherwise stay missing.
rule all:
    input:
        REPORT_MD,
        REPORT_FRONT,
        VERDICTS_JSON,
        LAWS_JSON,
        f"{RESULTS}/{GLANCE_FIGURE}",
        [records_path(s, sp) for s in SCENES for sp in SPACINGS],
        [scene_verdicts_path(s) for s in SCENES],
        [f"{RESULTS}/{fig}" for fig in scene_figures(SCENES) + LIMIT_FIGURES],
        [tradeoff_records_path(c) for c in TR_CASES],
        [TRADEOFF_JSON, TRADEOFF_FIGURE] if TR_CASES else [],
        [window_path(c, sp) for c in WINDOW_CASES for sp in SPACINGS],
        [ASYMPTOTICS_JSON] + [f"{WINDOW_DIR}/{f}" for f in WINDOW_FIGURES] if WINDOW_CASES else [],
    default_target: True


# A run ends when its last job does, not a second later (Snakemake's scheduler leaves a timer
# behind that the interpreter would wait for), and records what its jobs made (pipeline.hooks).
onsuccess:
    run_ended(workflow)


onerror:
    run_ended(workflow)
