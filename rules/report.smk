# The report: verdict table first, then a section per scene.


def scene_figures(scenes):
    return [f"{s}/{f}" for s in scenes for f in FIGURES[s]]


rule report:
    input:
        verdicts=expand("results/{scene}/verdicts.json", scene=SCENES),
        scenes=[f"results/{s}/n{chain_lengths(config['scenes'][s])[0]}/dt/scene.json" for s in SCENES],
        figures=expand("results/{fig}", fig=scene_figures(SCENES)),
        tradeoff=["results/tradeoff.json"] if TR_CASES else [],
        window=["results/window/asymptotics.json"] if WINDOW_CASES else [],
    output:
        json="results/verdicts.json",
        md="results/report.md",
    params:
        figures=scene_figures(SCENES),
        tradeoff=lambda wc, input: f"--tradeoff {input.tradeoff[0]} --presets {json.dumps(config['presets'])!r}"
        if TR_CASES else "",
        window=lambda wc, input: f"--window {input.window[0]}" if WINDOW_CASES else "",
    log:
        "results/logs/report.txt",
    resources:
        runtime=2,
        mem_mb=500,
        cpus_per_task=1,
    shell:
        "python -m analysis report {output.json} {output.md} --scenes {input.scenes}"
        " --verdicts {input.verdicts} --figures {params.figures} {params.tradeoff} {params.window} > {log} 2>&1"
