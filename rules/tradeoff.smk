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


rule tradeoff_store:
    input:
        lambda wc: [f"{d}/{f}" for d in tradeoff_dirs(wc.case) for f in ("scene.json", "chain.in", DUMP, "lammps.log")],
    output:
        "results/tradeoff/{case}/records.h5",
    params:
        dirs=lambda wc: tradeoff_dirs(wc.case),
    log:
        "results/tradeoff/logs/store_{case}.txt",
    benchmark:
        "results/tradeoff/bench/store_{case}.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis store {output:q} {params.dirs:q} > {log:q} 2>&1"


rule tradeoff:
    input:
        [tradeoff_records(c) for c in TR_CASES],
    output:
        json="results/tradeoff.json",
        png=report("results/tradeoff.png", category="tradeoff"),
    params:
        cases=[f"{c}={config['tradeoff']['cases'][c]['particles']}" for c in TR_CASES],
        expect=lambda wc: json.dumps({tradeoff_records(c): expected_tradeoff(config, c) for c in TR_CASES}),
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
        " --runs {input:q} --expect {params.expect:q} > {log:q} 2>&1"
