# Speed against accuracy: every tradeoff case at every step of the sweep in one job, one LAMMPS
# process, a records file per case (make tradeoff).  The cases are one measurement, which the
# tradeoff job reads whole: a fault costs the tradeoff's runs, and nothing else.

if TR_CASES:

    rule tradeoff_simulate:
        output:
            [tradeoff_records_path(c) for c in TR_CASES],
        params:
            code=CODE["lammps"],  # its code's stamp: an edit of it makes the outputs again
            runs=json.dumps([run for c in TR_CASES for run in tradeoff_run_list(c)], sort_keys=True),
            store=["--runs", *(d for c in TR_CASES for d in tradeoff_dirs(c))],
            main=lammps_main(TRADEOFF_DIR, "tradeoff"),
            lmp=lammps_launcher,
        log:
            log_path("simulate", TRADEOFF_DIR),
        benchmark:
            bench_path("simulate", TRADEOFF_DIR)
        # Among the scenes' runs by its estimated atom-steps, as they are (rule simulate); the
        # tradeoff job after it has no priority: it fills the core the figures leave at the end.
        priority: tradeoff_atom_steps(config)
        resources:
            runtime=30,
            mem_mb=2000,
            cpus_per_task=1,
        shell:
            SIMULATE_SHELL


rule tradeoff:
    input:
        [tradeoff_records_path(c) for c in TR_CASES],
    output:
        json=TRADEOFF_JSON,
        png=report(TRADEOFF_FIGURE, category="tradeoff"),
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        cases=[f"{c}={config['tradeoff']['cases'][c]['particles']}" for c in TR_CASES],
        expect=lambda wc: json.dumps({tradeoff_records_path(c): expected_tradeoff(config, c) for c in TR_CASES}),
    log:
        log_path("tradeoff"),
    benchmark:
        bench_path("tradeoff")
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis tradeoff {output.json:q} {output.png:q} --cases {params.cases:q}"
        " --runs {input:q} --expect {params.expect:q} > {log:q} 2>&1"
