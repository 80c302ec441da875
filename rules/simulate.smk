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
        LAMMPS_INPUT_SHELL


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
    shell:
        SIMULATE_SHELL
