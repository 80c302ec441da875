# The similarity pulse (theory/similarity.py): the pulse's energy from the exact solver, the one
# number every law's predicted limit needs.  Computed from theory alone, never from LAMMPS.


rule similarity_energy:
    output:
        "results/similarity/energy.json",
    params:
        chain=SIMILARITY_CHAIN,
    log:
        "results/similarity/logs/energy.txt",
    benchmark:
        "results/similarity/bench/energy.tsv"
    resources:
        runtime=10,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m theory energy --n {params.chain:q} --json > {output:q} 2> {log:q}"
