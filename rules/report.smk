# One verdict record per claim, the laws' compensated figures, then the report:
# Findings and the verdict table first, then a section per scene.


rule verdicts:
    input:
        scenes=[scene_verdicts_path(s) for s in PRIMARY_SCENES],
        variants=[scene_verdicts_path(s) for s in VARIANT_SCENES],
        theory=THEORY_VERDICTS_JSON,
        scene_theory=SCENE_THEORY_JSON,
        window=[ASYMPTOTICS_JSON] if WINDOW_CASES else [],
        energy=[ENERGY_JSON] if LAW_CLAIMS else [],
    output:
        json=VERDICTS_JSON,
        laws=LAWS_JSON,
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        window=lambda wc, input: ["--window", input.window[0]] if WINDOW_CASES else [],
        energy=lambda wc, input: ["--energy", input.energy[0]] if LAW_CLAIMS else [],
        # Each scene's verdicts and the window's series checked to carry their runs' identity.
        identities=lambda wc, input: json.dumps(
            {p: RESULT_IDENTITIES[p] for p in [*input.scenes, *input.variants, *input.window]}
        ),
        # What each variant scene changes (claims across a key read it: analysis.judging.verdicts.across_records).
        variants=lambda wc, input: ["--variant-verdicts", *input.variants, "--variants", json.dumps(VARIANT_DIFFERENCES)]
        if VARIANT_SCENES else [],
        # Every record names the preset it was judged at: a preset's verdicts.json (make tradeoff)
        # cannot be read as the run's.
        preset=config["preset"],
    log:
        log_path("verdicts"),
    benchmark:
        bench_path("verdicts")
    # The run's last stretch is this job, the verdicts' figures and the report, one after the
    # other: ahead of the scene figures (rule plot) and the tradeoff, which fill the other cores.
    priority: 1
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis verdicts {output.json:q} {output.laws:q} --scene-verdicts {input.scenes:q}"
        " --theory-verdicts {input.theory:q} --scene-theory {input.scene_theory:q}"
        " {params.window:q} {params.energy:q} {params.variants:q}"
        " --identities {params.identities:q} --preset {params.preset:q}"
        " > {log:q} 2>&1"


# The verdicts' figures in one job (matplotlib loads once): each law's compensated figure and the
# verdicts at a glance, which opens the report (the window's figures: rule plot).
rule verdict_figures:
    input:
        laws=LAWS_JSON,
        verdicts=VERDICTS_JSON,
    output:
        limits=[report(f"{RESULTS}/{f}", category="Limits of the laws", subcategory=c, caption=caption(f))
                for c, f in zip(LAW_CLAIMS, LIMIT_FIGURES)],
        glance=report(f"{RESULTS}/{GLANCE_FIGURE}", category="Verdicts at a glance", caption=caption(GLANCE_FIGURE)),
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        outdir=LIMITS_DIR,
    log:
        log_path("verdict_figures"),
    benchmark:
        bench_path("verdict_figures")
    priority: 1  # as the verdicts (above)
    resources:
        runtime=5,
        mem_mb=1000,
        cpus_per_task=1,
    shell:
        "python -m analysis verdict-figures {input.laws:q} {params.outdir:q} {input.verdicts:q} {output.glance:q}"
        " > {log:q} 2>&1"


rule report:
    input:
        verdicts=VERDICTS_JSON,
        variants=[scene_verdicts_path(s) for s in VARIANT_SCENES],
        figures=[f"{RESULTS}/{fig}" for fig in scene_figures(SCENES)],
        limits=[f"{RESULTS}/{fig}" for fig in LIMIT_FIGURES],
        glance=f"{RESULTS}/{GLANCE_FIGURE}",
        tradeoff=[TRADEOFF_JSON] if TR_CASES else [],
        window=[ASYMPTOTICS_JSON] if WINDOW_CASES else [],
    output:
        md=REPORT_MD,
        rst=REPORT_FRONT,
        captions=[caption_path(f) for f in scene_figures(SCENES) + LIMIT_FIGURES + [GLANCE_FIGURE]],
    params:
        code=CODE["analysis"],  # its code's stamp: an edit of it makes the outputs again
        captions=CAPTIONS_DIR,
        scenes=SCENES,
        figures=scene_figures(SCENES),
        limits=LIMIT_FIGURES,
        tradeoff=lambda wc, input: ["--tradeoff", input.tradeoff[0], "--presets", json.dumps(config["presets"])]
        if TR_CASES else [],
        window=lambda wc, input: ["--window", input.window[0]] if WINDOW_CASES else [],
        # Each variant with what sets it apart from its kind's scene, values and all (k = 4.0).
        variants=lambda wc, input: [
            "--variants",
            *input.variants,
            "--variant-keys",
            json.dumps({s: {k: config["scenes"][s].get(k) for k in d["differs"]} for s, d in VARIANT_DIFFERENCES.items()}),
        ]
        if VARIANT_SCENES else [],
        # The verdicts at every preset once make tradeoff has made them: a parameter, not an
        # input, so that make run never starts the preset runs.
        presets=["--presets-table", TRADEOFF_VERDICTS_JSON] if os.path.exists(TRADEOFF_VERDICTS_JSON) else [],
        identities=json.dumps(RESULT_IDENTITIES),
        # The project's texts both pages quote, by content: the README's "What a verdict means"
        # and the glossary, which the HTML page holds.  An edit of either makes the report again;
        # a copy of the project elsewhere does not (as input paths they would be the project's).
        texts=REPORT_TEXTS,
    log:
        log_path("report"),
    benchmark:
        bench_path("report")
    resources:
        runtime=2,
        mem_mb=500,
        cpus_per_task=1,
    shell:
        "python -m analysis report {input.verdicts:q} {output.md:q} {output.rst:q} --captions {params.captions:q}"
        " --scenes {params.scenes:q} --figures {params.figures:q} --limit-figures {params.limits:q}"
        " {params.tradeoff:q} {params.window:q} {params.variants:q} {params.presets:q}"
        " --identities {params.identities:q} > {log:q} 2>&1"
