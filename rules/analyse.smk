# From HDF5 records to verdicts and figures.


# Theory's numbers, which depend on the config alone, in one job beside the runs: the claims no scene
# measures, judged by theory alone (analysis.judging.verdicts.theory_records), and each scene's theory
# values (analysis.judging.compare.scene_theory: the exact solver's chains, the solitary wave, ...), so
# that the comparison after the runs costs only the measurements.  make run's preflight rebuilds
# them when a scene's arguments, the registry's claims or theory's code change (params.code).
rule theory:
    input:
        exact=[EXACT_CHAINS_JSON] if THEORY_INPUTS_EXACT else [],
    output:
        verdicts=THEORY_VERDICTS_JSON,
        scenes=SCENE_THEORY_JSON,
    params:
        scenes=json.dumps(SCENE_THEORY_INPUTS),
        exact=lambda wc, input: ["--exact", *input.exact] if input.exact else [],
        # theory's code and claims: an edit of them makes these numbers again, and what reads them
        code=THEORY_CODE,
    log:
        log_path("theory"),
    benchmark:
        bench_path("theory")
    # Right after the exact chains, which it reads: the comparison waits for it.
    priority: 1e9
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis theory {output.verdicts:q} {output.scenes:q} {params.scenes:q} {params.exact:q}"
        " --code {params.code:q} > {log:q} 2>&1"


# One compare job for every scene (each a file results/{scene}/verdicts.json): a comparison costs
# a fraction of a second, its imports half a second.  A damaged record of any scene is named and
# removed with the others, and the next run rebuilds it.
rule compare:
    input:
        runs=[path for s in SCENES for path in scene_runs(s)],
        exact=sorted({path for s in SCENES for path in exact_chains_for(s)}),
        theory=SCENE_THEORY_JSON,
    output:
        [scene_verdicts_path(s) for s in SCENES],
    log:
        log_path("compare"),
    benchmark:
        bench_path("compare")
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        scenes=json.dumps(
            [
                {"scene": s, "kind": scene_kind(s), "out": scene_verdicts_path(s), "runs": scene_runs(s),
                 "exact": bool(exact_chains_for(s)), "primary": VARIANT_DIFFERENCES.get(s, {}).get("primary")}
                for s in SCENES
            ]
        ),
        expect=json.dumps({p: e for s in SCENES for p, e in expected_scene(config, s).items()}),
        exact=lambda wc, input: ["--exact", *input.exact] if input.exact else [],
    shell:
        "python -m analysis compare {params.scenes:q} --expect {params.expect:q} {params.exact:q}"
        " --theory {input.theory:q} > {log:q} 2>&1"


# One plot job draws every scene figure: each by the function of analysis.figures.plot named after its
# file, from its scene's runs at dt with theory overlaid (and the similarity pulse, for the figures
# a scene row names; every scene's runs, for its joint figures); and the window's figures from its series, which are ready before the
# verdicts: the verdicts' figures, which end the run with nothing beside them, draw less.
# matplotlib loads once.  The figures' captions in the HTML report are the files the report rule
# writes.


rule plot:
    input:
        runs=[records_path(s, FINE) for s in SCENES],
        energy=similarity_energy_for(SCENES),
        window=[ASYMPTOTICS_JSON] if WINDOW_CASES else [],
    output:
        scenes=[report(f"{RESULTS}/{fig}", category=fig.split("/")[0], caption=caption(fig)) for fig in scene_figures(SCENES)],
        window=[report(f"{WINDOW_DIR}/{f}", category="window") for f in WINDOW_FIGURES] if WINDOW_CASES else [],
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        energy=lambda wc, input: ["--energy", input.energy] if input.energy else [],
        window=lambda wc, input: ["--window", input.window[0]] if WINDOW_CASES else [],
        expect=json.dumps({p: e for s in SCENES for p, e in expected_scene(config, s, [FINE]).items()}),
        # The kind of each scene, for a joint figure (a kind's scenes beside every other scene's).
        kinds=json.dumps({s: scene_kind(s) for s in SCENES}),
    log:
        log_path("plot"),
    benchmark:
        bench_path("plot")
    resources:
        runtime=10,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis plot {output.scenes:q} --runs {input.runs:q} {params.energy:q} --expect {params.expect:q}"
        " {params.window:q} --kinds {params.kinds:q} > {log:q} 2>&1"
