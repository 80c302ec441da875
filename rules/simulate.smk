# Inputs and LAMMPS runs: one directory per scene, chain length and step spacing.

RUN = "results/{scene}/n{n}/{spacing}"
DUMP = DUMP_FILES[config["lammps"].get("dump", "binary")]


def scene_runs(scene, spacings=SPACINGS):
    """run.h5 of every chain length of a scene, at the given spacings."""
    return [f"results/{scene}/n{n}/{sp}/run.h5"
            for n in chain_lengths(config["scenes"][scene]) for sp in spacings]


rule lammps_input:
    output:
        meta=f"{RUN}/scene.json",
        inp=f"{RUN}/chain.in",
        data=f"{RUN}/chain.data",
    params:
        meta=lambda wc: json.dumps(run_scene(config, wc.scene, int(wc.n), wc.spacing), sort_keys=True),
    log:
        f"{RUN}/logs/lammps_input.txt",
    resources:
        runtime=1,
        mem_mb=200,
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
        lmp=config["lammps"]["command"],
    resources:
        runtime=30,
        mem_mb=500,
    shell:
        "cd $(dirname {input.inp})"
        " && {params.lmp} -in chain.in -log lammps.log -screen none > $OLDPWD/{log} 2>&1"
