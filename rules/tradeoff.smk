# Speed against accuracy: every tradeoff case at every step of the sweep (make tradeoff).

rule tradeoff_input:
    output:
        meta=f"{TR_RUN}/scene.json",
        inp=f"{TR_RUN}/chain.in",
        data=f"{TR_RUN}/chain.data",
    params:
        meta=lambda wc: json.dumps(tradeoff_run(config, wc.case, float(wc.odt)), sort_keys=True),
    log:
        f"{TR_RUN}/logs/lammps_input.txt",
    group:
        "lammps"
    resources:
        runtime=2,
        mem_mb=300,
        cpus_per_task=1,
    shell:
        LAMMPS_INPUT_SHELL


rule tradeoff_simulate:
    input:
        inp=f"{TR_RUN}/chain.in",
        data=f"{TR_RUN}/chain.data",
    output:
        dump=f"{TR_RUN}/{DUMP}",
        log=f"{TR_RUN}/lammps.log",
    log:
        f"{TR_RUN}/logs/simulate.txt",
    benchmark:
        f"{TR_RUN}/benchmark.tsv"
    params:
        lmp=lammps_launcher,
    group:
        "lammps"
    resources:
        runtime=30,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        SIMULATE_SHELL


rule tradeoff_store_ten_particle:
    input:
        lambda wc: [f"{d}/{f}" for d in tradeoff_dirs("ten_particle") for f in ("scene.json", "chain.in", DUMP, "lammps.log")],
    output:
        tradeoff_outputs("ten_particle"),
    params:
        dirs=lambda wc: tradeoff_dirs("ten_particle"),
    log:
        "results/tradeoff/logs/store_ten_particle.txt",
    benchmark:
        "results/tradeoff/bench/store_ten_particle.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis store {params.dirs:q} > {log:q} 2>&1"


rule tradeoff_store_rebound:
    input:
        lambda wc: [f"{d}/{f}" for d in tradeoff_dirs("rebound") for f in ("scene.json", "chain.in", DUMP, "lammps.log")],
    output:
        tradeoff_outputs("rebound"),
    params:
        dirs=lambda wc: tradeoff_dirs("rebound"),
    log:
        "results/tradeoff/logs/store_rebound.txt",
    benchmark:
        "results/tradeoff/bench/store_rebound.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis store {params.dirs:q} > {log:q} 2>&1"


rule tradeoff:
    input:
        [f"{d}/run.h5" for c in TR_CASES for d in tradeoff_dirs(c)],
    output:
        json="results/tradeoff.json",
        png=report("results/tradeoff.png", category="tradeoff"),
    params:
        cases=[f"{c}={config['tradeoff']['cases'][c]['particles']}" for c in TR_CASES],
    log:
        "results/logs/tradeoff.txt",
    benchmark:
        "results/bench/tradeoff.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis tradeoff {output.json:q} {output.png:q} --cases {params.cases:q}"
        " --runs {input:q} > {log:q} 2>&1"
