# The LAMMPS runs: one job per scene writes every chain's input at both spacings, runs them all in
# one LAMMPS process (lammps_inputs.simulate) and stores the dumps in the scene's two records files
# (analysis store), one per spacing.  Both spacings in one job: a verdict needs the two (Richardson),
# and one job pays the LAMMPS and Python start-ups once.  A fault costs that scene's runs, and
# nothing else.


rule simulate:
    output:
        scene_runs("{scene}"),
    params:
        code=CODE["lammps"],  # its code's stamp: an edit of it makes the outputs again
        runs=lambda wc: json.dumps([r for sp in SPACINGS for r in scene_run_list(wc.scene, sp)], sort_keys=True),
        # the run directories of each records file, in the outputs' order
        store=lambda wc: [w for sp in SPACINGS for w in ("--runs", *run_dirs(wc.scene, sp))],
        main=lambda wc: lammps_main(scene_dir(wc.scene), "runs"),
        lmp=lammps_launcher,
    log:
        log_path("simulate", scene_dir("{scene}")),
    benchmark:
        bench_path("simulate", scene_dir("{scene}"))
    # The longest scene first (its estimated atom-steps): the others fill the remaining cores beside it.
    priority: lambda wc: scene_atom_steps(config, wc.scene)
    resources:
        runtime=30,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        SIMULATE_SHELL
