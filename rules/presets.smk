# The verdict table at every preset (make tradeoff): the whole workflow once per preset, each in
# its own directory (nothing of the default run is touched or trusted), then one table.

PRESET_RUNS = sorted(p for p, v in config["presets"].items() if "window" not in v)


def preset_workdir(preset):
    return f"results/presets/{preset}"


rule preset_verdicts:
    output:
        "results/presets/{preset}/results/verdicts.json",
    params:
        config=lambda wc: json.dumps({**config, "preset": wc.preset}, sort_keys=True),
        snakefile=workflow.main_snakefile,
    log:
        "results/presets/logs/{preset}.txt",
    benchmark:
        "results/presets/bench/{preset}.tsv"
    threads: 1
    resources:
        runtime=60,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "mkdir -p results/presets/{wildcards.preset}"
        " && printf '%s' {params.config:q} > results/presets/{wildcards.preset}/config.json"
        " && snakemake -s {params.snakefile} -d results/presets/{wildcards.preset} --cores {threads}"
        " --rerun-incomplete results/verdicts.json --configfile results/presets/{wildcards.preset}/config.json"
        " > {log} 2>&1"


rule tradeoff_verdicts:
    input:
        [f"{preset_workdir(p)}/results/verdicts.json" for p in PRESET_RUNS],
    output:
        json="results/tradeoff_verdicts.json",
        png=report("results/tradeoff_pareto.png", category="tradeoff"),
    params:
        runs=" ".join(f"{p}={preset_workdir(p)}" for p in PRESET_RUNS),
        presets=json.dumps(config["presets"]),
    log:
        "results/logs/tradeoff_verdicts.txt",
    benchmark:
        "results/bench/tradeoff_verdicts.tsv"
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis tradeoff-verdicts {output.json} {output.png} --runs {params.runs}"
        " --presets {params.presets:q} --default {config[preset]} > {log} 2>&1"
