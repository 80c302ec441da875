# Inputs and LAMMPS runs: one directory per scene and step spacing.

RUN = "results/{scene}/{spacing}"


rule lammps_input:
    output:
        meta=f"{RUN}/scene.json",
        inp=f"{RUN}/chain.in",
        data=f"{RUN}/chain.data",
    params:
        meta=lambda wc: run_scene(config, wc.scene, wc.spacing),
    log:
        f"{RUN}/logs/lammps_input.txt",
    resources:
        runtime=1,
        mem_mb=200,
    run:
        from lammps_inputs.chain import write_run

        write_run(params.meta, Path(output.inp).parent)


rule simulate:
    input:
        inp=f"{RUN}/chain.in",
        data=f"{RUN}/chain.data",
    output:
        dump=f"{RUN}/chain.dump",
        log=f"{RUN}/lammps.log",
    log:
        f"{RUN}/logs/simulate.txt",
    benchmark:
        f"{RUN}/benchmark.tsv"
    params:
        lmp=config["lammps"]["command"],
    resources:
        runtime=10,
        mem_mb=500,
    shell:
        "cd results/{wildcards.scene}/{wildcards.spacing}"
        " && {params.lmp} -in chain.in -log lammps.log -screen none > $OLDPWD/{log} 2>&1"
