# From dumps to HDF5 records, verdicts and figures.


rule store:
    input:
        meta=f"{RUN}/scene.json",
        inp=f"{RUN}/chain.in",
        dump=f"{RUN}/chain.dump",
        log=f"{RUN}/lammps.log",
        bench=f"{RUN}/benchmark.tsv",
    output:
        f"{RUN}/run.h5",
    log:
        f"{RUN}/logs/store.txt",
    resources:
        runtime=5,
        mem_mb=1000,
    shell:
        "python -m analysis store $(dirname {output}) > {log} 2>&1"


rule compare:
    input:
        run="results/{scene}/dt/run.h5",
        coarse="results/{scene}/2dt/run.h5",
    output:
        "results/{scene}/verdicts.json",
    log:
        "results/{scene}/logs/compare.txt",
    resources:
        runtime=5,
        mem_mb=500,
    shell:
        "python -m analysis compare {wildcards.scene} {input.run} {input.coarse} {output} > {log} 2>&1"


rule plot_short_chain:
    input:
        "results/{scene}/dt/run.h5",
    output:
        fig2="results/{scene}/fig2_displacements.png",
        fig3="results/{scene}/fig3_velocities.png",
    log:
        "results/{scene}/logs/plot.txt",
    wildcard_constraints:
        scene="ten_particle",
    resources:
        runtime=5,
        mem_mb=500,
    shell:
        "python -m analysis plot-short-chain {input} {output.fig2} {output.fig3} > {log} 2>&1"
