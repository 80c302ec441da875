# From dumps to HDF5 records, verdicts and figures.


# One store job per scene and spacing: MDAnalysis and h5py load once for all its chains.
for _scene in SCENES:
    for _spacing in SPACINGS:
        _dirs = [f"results/{_scene}/n{n}/{_spacing}" for n in chain_lengths(config["scenes"][_scene])]

        rule:
            name:
                f"store_{_scene}_{_spacing}"
            input:
                [f"{d}/{f}" for d in _dirs for f in ("scene.json", "chain.in", DUMP, "lammps.log")],
            output:
                [f"{d}/run.h5" for d in _dirs],
            params:
                dirs=_dirs,
            log:
                f"results/{_scene}/logs/store_{_spacing}.txt",
            benchmark:
                f"results/{_scene}/bench/store_{_spacing}.tsv"
            resources:
                runtime=10,
                mem_mb=2000,
                cpus_per_task=1,
            shell:
                "python -m analysis store {params.dirs} > {log} 2>&1"


rule compare:
    input:
        lambda wc: scene_runs(wc.scene),
    output:
        "results/{scene}/verdicts.json",
    log:
        "results/{scene}/logs/compare.txt",
    benchmark:
        "results/{scene}/bench/compare.tsv"
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis compare {wildcards.scene} {output} {input} > {log} 2>&1"


# One plot rule per scene: each draws its paper figures with theory overlaid.
for _scene in SCENES:

    rule:
        name:
            f"plot_{_scene}"
        input:
            scene_runs(_scene, ["dt"]),
        output:
            [report(f"results/{_scene}/{fig}", category=_scene, caption=caption(f"{_scene}/{fig}"))
             for fig in FIGURES[_scene]],
        params:
            scene=_scene,
        log:
            f"results/{_scene}/logs/plot.txt",
        benchmark:
            f"results/{_scene}/bench/plot.tsv"
        resources:
            runtime=5,
            mem_mb=1000,
            cpus_per_task=1,
        shell:
            "python -m analysis plot {params.scene} results/{params.scene} {input} > {log} 2>&1"
