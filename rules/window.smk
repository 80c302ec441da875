# Long times with the moving window (lammps_inputs/window.py): one job per case and spacing,
# then the fits, verdicts and figures of the long-time laws.

rule window_run:
    output:
        "results/window/{case,pulse|flyoff_n[0-9]+}/{spacing}/window.h5",
    params:
        run=lambda wc: json.dumps(window_run(config, wc.case, wc.spacing), sort_keys=True),
    log:
        "results/window/{case}/{spacing}/logs/window.txt",
    benchmark:
        "results/window/{case}/{spacing}/benchmark.tsv"
    # The longest window job first: the others fill the remaining cores beside it.
    priority: lambda wc: window_job_atom_steps(config, wc.case, wc.spacing)
    resources:
        runtime=30,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis window {params.run:q} {output:q} > {log:q} 2>&1"


rule asymptotics:
    input:
        runs=expand("results/window/{case}/{spacing}/window.h5", case=WINDOW_CASES, spacing=SPACINGS),
        energy="results/similarity/energy.json",
    output:
        json="results/window/asymptotics.json",
        figures=[report(f"results/window/{f}", category="window") for f in WINDOW_FIGURES],
    params:
        expect=lambda wc: json.dumps(expected_windows(config)),
    log:
        "results/window/logs/asymptotics.txt",
    benchmark:
        "results/window/bench/asymptotics.tsv"
    resources:
        runtime=5,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis asymptotics {output.json:q} results/window {input.runs:q}"
        " --energy {input.energy:q} --expect {params.expect:q} > {log:q} 2>&1"
