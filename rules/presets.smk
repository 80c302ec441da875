# The verdict table at every preset (make tradeoff): the whole workflow once per preset that the
# run does not select, each in its own directory (nothing of the default run is touched), then one
# table.  The selected preset's verdicts are this run's own results/verdicts.json: the same config,
# so running it again would only repeat every job.
# The nested snakemake stays: a preset is the whole workflow under another config, and one DAG
# has one config; a `module` with its own config would still share this work directory's paths.
# Each preset's run starts as make run does, with the preflight (pipeline.verify): a damaged or
# stale file of its directory is named in its log, removed and rebuilt by the same run.

PRESET_RUNS = preset_runs(config)


def preset_workdir(preset):
    """The work directory holding a preset's results/ (pipeline.runs.preset_workdir); its name is
    an identifier (the schema), checked here again so that no name can place a run outside the
    work directory."""
    return inside_workdir(preset_workdir_of(config, preset))


def shared_results(preset):
    """This run's results that a preset's run would make again from the same inputs: the exact
    chains and the theory-alone verdicts always, the scenes' theory values unless the preset hands
    a scene other arguments; the similarity pulse's energy unless the preset asks for another chain
    (precise); each records file and window record whose runs are the same under the preset (a
    scene with a step of its own, and the window, whose step no preset of make tradeoff changes);
    and the window's series when every window record and the energy are shared.  The preset's run
    starts from a copy of each, which its preflight checks as it checks a file of its own (each
    holds the identities of its runs or its chains)."""
    other = {**config, "preset": preset}
    shared = [EXACT_CHAINS_JSON] if EXACT_CHAINS else []
    shared.append(THEORY_VERDICTS_JSON)
    if scene_theory_inputs(other) == SCENE_THEORY_INPUTS:
        shared.append(SCENE_THEORY_JSON)
    energy = energy_chain(other) == SIMILARITY_CHAIN
    shared += [ENERGY_JSON] if energy else []
    for scene in SCENES:
        mine = expected_scene(config, scene)
        shared += [path for path, runs in expected_scene(other, scene).items() if mine[path] == runs]
    windows = expected_windows(config)
    same = [path for path, run in expected_windows(other).items() if windows.get(path) == run]
    shared += same
    if WINDOW_CASES and energy and len(same) == len(windows):
        shared.append(ASYMPTOTICS_JSON)
    return shared


rule preset_verdicts:
    input:
        shared=lambda wc: shared_results(wc.preset),
    output:
        f"{preset_dir('{preset}')}/{VERDICTS_JSON}",
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        target=VERDICTS_JSON,
        config=lambda wc: json.dumps({**config, "preset": wc.preset}, sort_keys=True),
        snakefile=workflow.main_snakefile,
        workdir=lambda wc: preset_workdir(wc.preset),
        targets=lambda wc: preset_targets(config, wc.preset),
    log:
        log_path("{preset}", PRESETS_DIR),
    benchmark:
        bench_path("{preset}", PRESETS_DIR)
    # Two cores for each nested run, whose jobs are single-threaded and mostly independent
    # (Snakemake gives a job no more threads than --cores).
    threads: 2
    resources:
        runtime=60,
        mem_mb=2000,
        cpus_per_task=2,
    # Its config is written as a file of its own (a link or a pipe at its path is removed, never
    # written through).  A shared file is copied only where the preset's differs, with its time (an
    # equal one is left as it is, so that nothing downstream of it in the preset's run looks
    # stale), and recorded in the preset's manifest, so that its preflight believes it
    # (pipeline.manifest.adopt).  A lock that a killed make tradeoff left in the preset's directory
    # is cleared (pipeline.locks) as make run clears its own.
    shell:
        "mkdir -p {params.workdir:q}"
        " && python -m pipeline.manifest adopt {params.workdir:q} --config {params.config:q} {input.shared:q}"
        " > {log:q} 2>&1"
        " && python -m pipeline.verify {params.workdir:q}/config.json {params.workdir:q} >> {log:q} 2>&1"
        " && python -m pipeline.locks {params.workdir:q} >> {log:q} 2>&1"
        " && snakemake -s {params.snakefile:q} -d {params.workdir:q} --cores {threads:q}"
        " --rerun-incomplete {params.targets:q} --configfile {params.workdir:q}/config.json"
        " >> {log:q} 2>&1"


rule tradeoff_verdicts:
    input:
        [os.path.normpath(f"{preset_workdir(p)}/{VERDICTS_JSON}") for p in PRESET_RUNS],
    output:
        json=TRADEOFF_VERDICTS_JSON,
        png=report(PARETO_FIGURE, category="tradeoff"),
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        runs=[f"{p}={preset_workdir(p)}" for p in PRESET_RUNS],
        presets=json.dumps(config["presets"]),
        default=config["preset"],
    log:
        log_path("tradeoff_verdicts"),
    benchmark:
        bench_path("tradeoff_verdicts")
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis tradeoff-verdicts {output.json:q} {output.png:q} --runs {params.runs:q}"
        " --presets {params.presets:q} --default {params.default:q} > {log:q} 2>&1"


# make tradeoff's target: the verdicts at every preset, and each preset's verdicts named, so that a
# missing one is rebuilt (and the table after it) even while tradeoff_verdicts.json looks up to date.
# Its log lists the files the table stands on.
rule tradeoff_presets:
    input:
        table=rules.tradeoff_verdicts.output,
        presets=[os.path.normpath(f"{preset_workdir(p)}/{VERDICTS_JSON}") for p in PRESET_RUNS],
    log:
        log_path("tradeoff_presets"),
    shell:
        "printf '%s\\n' {input.presets:q} > {log:q}"
