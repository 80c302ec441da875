# From HDF5 records to verdicts and figures.


rule compare:
    input:
        runs=lambda wc: scene_runs(wc.scene),
        exact=lambda wc: exact_chains_for(wc.scene),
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
        exact=lambda wc, input: ["--exact", input.exact] if input.exact else [],
        kind=lambda wc: scene_kind(wc.scene),
    shell:
        "python -m analysis compare {wildcards.scene:q} {output:q} {input.runs:q} --kind {params.kind:q}"
        " --expect {params.expect:q} {params.exact:q} > {log:q} 2>&1"


# One plot job draws every scene figure: each by the function of analysis.plot named after its
# file, from its scene's runs at dt with theory overlaid (and the similarity pulse, for the figures
# a scene row names).  matplotlib loads once.  The figures' captions in the HTML report are the
# files the report rule writes.


rule plot:
    input:
        runs=[records(s, FINE) for s in SCENES],
        energy=similarity_energy_for(SCENES),
    output:
        [report(f"results/{fig}", category=fig.split("/")[0], caption=caption(fig)) for fig in scene_figures(SCENES)],
    params:
        energy=lambda wc, input: ["--energy", input.energy] if input.energy else [],
        expect=json.dumps({p: e for s in SCENES for p, e in expected_scene(config, s, [FINE]).items()}),
    log:
        "results/logs/plot.txt",
    benchmark:
        "results/bench/plot.tsv"
    resources:
        runtime=10,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis plot {output:q} --runs {input.runs:q} {params.energy:q} --expect {params.expect:q}"
        " > {log:q} 2>&1"
