# The report: verdict table first, then a section per scene.

FIGURES = {
    "ten_particle": ["fig2_displacements.png", "fig3_velocities.png"],
}


def scene_figures(scenes):
    return [f"{s}/{f}" for s in scenes for f in FIGURES.get(s, [])]


rule report:
    input:
        verdicts=expand("results/{scene}/verdicts.json", scene=SCENES),
        scenes=expand("results/{scene}/dt/scene.json", scene=SCENES),
        figures=expand("results/{fig}", fig=scene_figures(SCENES)),
    output:
        json="results/verdicts.json",
        md="results/report.md",
    params:
        figures=scene_figures(SCENES),
    log:
        "results/logs/report.txt",
    resources:
        runtime=2,
        mem_mb=300,
    shell:
        "python -m analysis report {output.json} {output.md} --scenes {input.scenes}"
        " --verdicts {input.verdicts} --figures {params.figures} > {log} 2>&1"
