# Long times with the moving window (lammps_inputs/window.py): one job for the pulse and one for
# every fly-off chain, at each spacing,
# then the series and fits of the long-time laws (their figures: rule plot).

rule window_horizon:
    output:
        window_path("pulse", "{spacing}"),
    params:
        code=CODE["window"],  # its code's stamp: an edit of it makes the outputs again
        runs=lambda wc: json.dumps([window_run(config, "pulse", wc.spacing)], sort_keys=True),
    log:
        log_path("window", f"{WINDOW_DIR}/pulse/{{spacing}}"),
    benchmark:
        bench_path("window", f"{WINDOW_DIR}/pulse/{{spacing}}")
    # The longest window job first: the others fill the remaining cores beside it.
    priority: lambda wc: window_job_atom_steps(config, ["pulse"], wc.spacing)
    resources:
        runtime=30,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis window {params.runs:q} {output:q} > {log:q} 2>&1"


# Every fly-off chain at one spacing in one job: LAMMPS's library and the analysis load once.
rule window_ends:
    output:
        [window_path(c, "{spacing}") for c in FLYOFF_CASES],
    params:
        code=CODE["window"],  # its code's stamp: an edit of it makes the outputs again
        runs=lambda wc: json.dumps([window_run(config, c, wc.spacing) for c in FLYOFF_CASES], sort_keys=True),
    log:
        log_path("flyoff_{spacing}", WINDOW_DIR),
    benchmark:
        bench_path("flyoff_{spacing}", WINDOW_DIR)
    priority: lambda wc: window_job_atom_steps(config, FLYOFF_CASES, wc.spacing)
    resources:
        runtime=30,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis window {params.runs:q} {output:q} > {log:q} 2>&1"


rule asymptotics:
    input:
        runs=[window_path(c, sp) for c in WINDOW_CASES for sp in SPACINGS],
        energy=ENERGY_JSON,
    output:
        json=ASYMPTOTICS_JSON,
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        expect=lambda wc: json.dumps(expected_windows(config)),
    log:
        log_path("asymptotics", WINDOW_DIR),
    benchmark:
        bench_path("asymptotics", WINDOW_DIR)
    # As soon as the window's records are: the verdicts wait for it, the remaining runs do not.
    priority: 1e9
    resources:
        runtime=5,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis asymptotics {output.json:q} {input.runs:q}"
        " --energy {input.energy:q} --expect {params.expect:q} > {log:q} 2>&1"
