# From dumps to HDF5 records, verdicts and figures.


# One store job per scene and spacing: MDAnalysis and h5py load once for all its chains.


rule store_ten_particle:
    input:
        lambda wc: store_inputs("ten_particle", wc.spacing),
    output:
        store_outputs("ten_particle"),
    params:
        dirs=lambda wc: run_dirs("ten_particle", wc.spacing),
    log:
        "results/ten_particle/logs/store_{spacing}.txt",
    benchmark:
        "results/ten_particle/bench/store_{spacing}.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis store {params.dirs:q} > {log:q} 2>&1"


rule store_short_chains:
    input:
        lambda wc: store_inputs("short_chains", wc.spacing),
    output:
        store_outputs("short_chains"),
    params:
        dirs=lambda wc: run_dirs("short_chains", wc.spacing),
    log:
        "results/short_chains/logs/store_{spacing}.txt",
    benchmark:
        "results/short_chains/bench/store_{spacing}.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis store {params.dirs:q} > {log:q} 2>&1"


rule store_pulse:
    input:
        lambda wc: store_inputs("pulse", wc.spacing),
    output:
        store_outputs("pulse"),
    params:
        dirs=lambda wc: run_dirs("pulse", wc.spacing),
    log:
        "results/pulse/logs/store_{spacing}.txt",
    benchmark:
        "results/pulse/bench/store_{spacing}.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis store {params.dirs:q} > {log:q} 2>&1"


rule store_flyoff:
    input:
        lambda wc: store_inputs("flyoff", wc.spacing),
    output:
        store_outputs("flyoff"),
    params:
        dirs=lambda wc: run_dirs("flyoff", wc.spacing),
    log:
        "results/flyoff/logs/store_{spacing}.txt",
    benchmark:
        "results/flyoff/bench/store_{spacing}.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis store {params.dirs:q} > {log:q} 2>&1"


rule compare:
    input:
        lambda wc: scene_runs(wc.scene),
    output:
        "results/{scene}/verdicts.json",
    log:
        "results/{scene}/logs/compare.txt",
    benchmark:
        "results/{scene}/bench/compare.tsv"
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis compare {wildcards.scene:q} {output:q} {input:q} > {log:q} 2>&1"


# One plot rule per scene: each draws its row's figures (pipeline.scenes.SCENE_KINDS) with theory overlaid.


rule plot_ten_particle:
    input:
        lambda wc: scene_runs("ten_particle", [FINE]),
    output:
        scene_figure_outputs("ten_particle"),
    log:
        "results/ten_particle/logs/plot.txt",
    benchmark:
        "results/ten_particle/bench/plot.tsv"
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis plot {output:q} --runs {input:q} > {log:q} 2>&1"


rule plot_short_chains:
    input:
        lambda wc: scene_runs("short_chains", [FINE]),
    output:
        scene_figure_outputs("short_chains"),
    log:
        "results/short_chains/logs/plot.txt",
    benchmark:
        "results/short_chains/bench/plot.tsv"
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis plot {output:q} --runs {input:q} > {log:q} 2>&1"


rule plot_pulse:
    input:
        runs=lambda wc: scene_runs("pulse", [FINE]),
        energy="results/similarity/energy.json",
    output:
        scene_figure_outputs("pulse"),
    log:
        "results/pulse/logs/plot.txt",
    benchmark:
        "results/pulse/bench/plot.tsv"
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis plot {output:q} --runs {input.runs:q} --energy {input.energy:q} > {log:q} 2>&1"


rule plot_flyoff:
    input:
        lambda wc: scene_runs("flyoff", [FINE]),
    output:
        scene_figure_outputs("flyoff"),
    log:
        "results/flyoff/logs/plot.txt",
    benchmark:
        "results/flyoff/bench/plot.tsv"
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis plot {output:q} --runs {input:q} > {log:q} 2>&1"
