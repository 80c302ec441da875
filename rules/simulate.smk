# Inputs and LAMMPS runs: one directory per scene, chain length and step spacing.


rule lammps_input:
    output:
        meta=f"{RUN}/scene.json",
        inp=f"{RUN}/chain.in",
        data=f"{RUN}/chain.data",
    params:
        meta=lambda wc: json.dumps(run_scene(config, wc.scene, int(wc.n), wc.spacing), sort_keys=True),
    log:
        f"{RUN}/logs/lammps_input.txt",
    group:
        "lammps"
    resources:
        runtime=2,
        mem_mb=300,
        cpus_per_task=1,
    shell:
        "python -m lammps_inputs {params.meta:q} $(dirname {output.inp}) > {log} 2>&1"


rule simulate:
    input:
        inp=f"{RUN}/chain.in",
        data=f"{RUN}/chain.data",
    output:
        dump=f"{RUN}/{DUMP}",
        log=f"{RUN}/lammps.log",
    log:
        f"{RUN}/logs/simulate.txt",
    benchmark:
        f"{RUN}/benchmark.tsv"
    params:
        lmp=lammps_launcher,
    group:
        "lammps"
    resources:
        runtime=30,
        mem_mb=1000,
        cpus_per_task=1,
    # On failure LAMMPS's own message (in lammps.log, an output Snakemake deletes) goes to the
    # rule's log and to the error Snakemake prints.
    shell:
        "cd $(dirname {input.inp})"
        " && {{ {params.lmp} -in chain.in -log lammps.log -screen none > $OLDPWD/{log} 2>&1"
        " || {{ tail -n 20 lammps.log 2>/dev/null | tee -a $OLDPWD/{log} >&2; exit 1; }}; }}"
