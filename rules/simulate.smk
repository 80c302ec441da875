# The LAMMPS runs: one job per scene and spacing writes every chain's input, runs them all in one
# LAMMPS process (lammps_inputs.simulate) and stores the dumps in the scene's records file (analysis store).
# A fault costs that scene's runs at that spacing, and nothing else.


rule simulate:
    output:
        records_path("{scene}", "{spacing}"),
    params:
        runs=lambda wc: json.dumps(scene_run_list(wc.scene, wc.spacing), sort_keys=True),
        dirs=lambda wc: run_dirs(wc.scene, wc.spacing),
        main=lambda wc: lammps_main(scene_dir(wc.scene), wc.spacing),
        lmp=lammps_launcher,
    log:
        log_path("simulate_{spacing}", scene_dir("{scene}")),
    benchmark:
        bench_path("simulate_{spacing}", scene_dir("{scene}"))
    resources:
        runtime=30,
        mem_mb=2000,
        cpus_per_task=1,
    shell:
        SIMULATE_SHELL
