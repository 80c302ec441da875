# From dumps to HDF5 records, verdicts and figures.


# One store job per scene and spacing: MDAnalysis and h5py load once for all its chains, into
# one records file.


rule store:
    input:
        lambda wc: store_inputs(wc.scene, wc.spacing),
    output:
        "results/{scene}/records_{spacing}.h5",
    params:
        dirs=lambda wc: run_dirs(wc.scene, wc.spacing),
    log:
        "results/{scene}/logs/store_{spacing}.txt",
    benchmark:
        "results/{scene}/bench/store_{spacing}.tsv"
    resources:
        runtime=10,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        "python -m analysis store {output:q} {params.dirs:q} > {log:q} 2>&1"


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
    params:
        expect=lambda wc: json.dumps(expected_scene(config, wc.scene)),
    shell:
        "python -m analysis compare {wildcards.scene:q} {output:q} {input:q} --expect {params.expect:q} > {log:q} 2>&1"


# One plot job per figure: the function of analysis.plot named after the file draws it from the
# scene's runs at dt, with theory overlaid (and the similarity pulse, for the figures whose scene
# row names them).  Its caption in the HTML report is the file the report rule writes.


rule plot:
    input:
        runs=lambda wc: scene_runs(wc.scene, [FINE]),
        energy=lambda wc: similarity_energy_for(wc.scene, f"{wc.figure}.png"),
    output:
        report(
            "results/{scene}/{figure}.png",
            category="{scene}",
            caption=os.path.join(workflow.basedir, "report/figure.rst"),
        ),
    params:
        caption=lambda wc: f"results/captions/{caption_name(f'{wc.scene}/{wc.figure}.png')}",
        energy=lambda wc, input: ["--energy", input.energy] if input.energy else [],
        expect=lambda wc: json.dumps(expected_scene(config, wc.scene, [FINE])),
    log:
        "results/{scene}/logs/plot_{figure}.txt",
    benchmark:
        "results/{scene}/bench/plot_{figure}.tsv"
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis plot {output:q} --runs {input.runs:q} {params.energy:q} --expect {params.expect:q}"
        " > {log:q} 2>&1"
