# Speed against accuracy: every tradeoff case at every step of the sweep, one job per case
# (make tradeoff).

rule tradeoff_simulate:
    output:
        "results/tradeoff/{case}/records.h5",
    params:
        runs=lambda wc: json.dumps(tradeoff_run_list(wc.case), sort_keys=True),
        dirs=lambda wc: tradeoff_dirs(wc.case),
        main=lambda wc: f"results/tradeoff/logs/lammps_{wc.case}",
        lmp=lammps_launcher,
    log:
        "results/tradeoff/logs/simulate_{case}.txt",
    benchmark:
        "results/tradeoff/bench/simulate_{case}.tsv"
    resources:
        runtime=30,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        SIMULATE_SHELL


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
