# The similarity pulse (theory/similarity.py): the pulse's energy from the exact solver, the one
# number every law's predicted limit needs; and the exact chains the comparisons read.  Computed
# from theory alone, never from LAMMPS.


rule similarity_energy:
    output:
        ENERGY_JSON,
    params:
        code=CODE["theory"],  # its code's stamp: an edit of it makes the outputs again
        chain=SIMILARITY_CHAIN,
    log:
        log_path("energy", SIMILARITY_DIR),
    benchmark:
        bench_path("energy", SIMILARITY_DIR)
    # Among the first jobs, as the exact chains: the window's series and the verdicts wait for it.
    priority: 1e9
    resources:
        runtime=10,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m theory energy --n {params.chain:q} --json > {output:q} 2> {log:q}"


# The exact chains the fly-off comparison sets the chord law beside (its chain lengths up to
# analysis.judging.chord.EXACT_REACH): solved once, beside LAMMPS, instead of inside the compare job.
rule exact_chains:
    output:
        EXACT_CHAINS_JSON,
    params:
        code=CODE["theory"],  # its code's stamp: an edit of it makes the outputs again
        n=EXACT_CHAINS,
    log:
        log_path("exact_chains", SIMILARITY_DIR),
    benchmark:
        bench_path("exact_chains", SIMILARITY_DIR)
    # Among the first jobs to start (after a long run's window to the horizon, whose priority is
    # its estimated atom-steps): the comparison and everything after it wait for it.
    priority: 1e9
    resources:
        runtime=10,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m theory chains --n {params.n:q} > {output:q} 2> {log:q}"
