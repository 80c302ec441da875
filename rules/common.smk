# What the topic rule files share: paths, the runs of a scene, the cases of the tradeoff and
# the window, the figures and their captions.  Included first by the Snakefile.


def lammps_launcher(wildcards, resources):
    """On a cluster the profile sets resources.mpi (srun): LAMMPS starts through it; locally
    the config's lammps.command (lmp, or mpirun -np 2 lmp from the MPICH wheel).  Its words, each
    quoted into the shell command: a command and its arguments, never shell syntax."""
    mpi = getattr(resources, "mpi", "")
    if mpi:
        return [*shlex.split(mpi), "-n", str(resources.tasks), "lmp"]
    return lammps_command(config)


# Every LAMMPS job (scenes and tradeoff alike): write each run's input and run them all in one
# LAMMPS process (lammps_inputs.simulate; its own input and log at params.main), then store the
# dumps in its records files (analysis store), which reads every dump in full and refuses a cut
# one.  On failure the log's last lines go to the error Snakemake prints (LAMMPS's own message and
# the free space where the run writes).  The records files are the job's only outputs: Snakemake
# removes them with a failed job, and the next run repeats the job whole; the run directories are
# its by-products, rewritten by every run.
SIMULATE_SHELL = (
    "{{ python -m lammps_inputs.simulate {params.runs:q} --main {params.main:q} -- {params.lmp:q}"
    " && python -m analysis store {output:q} {params.store:q}; }} > {log:q} 2>&1"
    " || {{ tail -n 25 {log:q} >&2; exit 1; }}"
)


def run_dirs(scene, spacing):
    """Run directories of a scene's chains at one spacing."""
    return [run_dir(scene, n, spacing) for n in chain_lengths(config["scenes"][scene])]


def scene_run_list(scene, spacing):
    """The runs of one simulate job: each chain of the scene at one spacing, with its directory."""
    n_list = chain_lengths(config["scenes"][scene])
    return [{"dir": d, "meta": run_scene(config, scene, n, spacing)} for n, d in zip(n_list, run_dirs(scene, spacing))]


def scene_runs(scene, spacings=SPACINGS):
    """The records files of a scene at the given spacings: every chain length of each."""
    return [records_path(scene, sp) for sp in spacings]



TR_CASES = sorted(config["tradeoff"]["cases"]) if "tradeoff" in config else []


def tradeoff_dirs(case):
    return [tradeoff_dir(case, odt) for odt in config["tradeoff"]["omega_dts"]]


def tradeoff_run_list(case):
    """The runs of a tradeoff case: the case at every step of the sweep."""
    odts = config["tradeoff"]["omega_dts"]
    return [{"dir": d, "meta": tradeoff_run(config, case, float(odt))} for odt, d in zip(odts, tradeoff_dirs(case))]


WINDOW_CASES = window_cases(config)
FLYOFF_CASES = [c for c in WINDOW_CASES if c != "pulse"]


def scene_kind(scene):
    """A scene's kind (pipeline.scenes.kind_of: its kind key, else its name)."""
    return kind_of(scene, config["scenes"][scene])


# The scene of each kind whose records verdicts.json holds (one record per claim): the one
# named after the kind, else the first of that kind; the others are variants, whose verdicts the
# report sets beside it (results/{scene}/verdicts.json each).
PRIMARY_SCENES = primary_scenes({s: scene_kind(s) for s in SCENES})
VARIANT_SCENES = [s for s in SCENES if s not in PRIMARY_SCENES]
VARIANT_DIFFERENCES = variant_differences({s: config["scenes"][s] for s in SCENES})
# The identity of each JSON result (pipeline.runs.result_identities): every job that reads one checks it.
RESULT_IDENTITIES = result_identities(config)


def scene_figures(scenes):
    """Every figure of the given scenes, relative to results/ (pipeline.scenes.scene_figures: their
    kinds' rows of SCENE_KINDS, a joint figure in its kind's primary scene only)."""
    return pipeline_scene_figures({s: scene_kind(s) for s in scenes})


def similarity_energy_for(scenes):
    """The similarity pulse's energy, as an input of the plot job when one of the scenes' figures
    draws the pulse (its scene row's similarity_figures); nothing otherwise."""
    draws = any(set(SCENE_KINDS[scene_kind(s)].figures) & set(SCENE_KINDS[scene_kind(s)].similarity_figures) for s in scenes)
    return [ENERGY_JSON] if draws else []


LAW_CLAIMS = law_claims([scene_kind(s) for s in PRIMARY_SCENES])
# The exact chain whose rebounds give the similarity pulse's energy (config similarity.exact_chain,
# or the preset's).
SIMILARITY_CHAIN = energy_chain(config)
EXACT_CHAINS = exact_chains(config)


# The stamp of theory's code and claims (pipeline.config.theory_code_sha256): the theory job's.
THEORY_CODE = theory_code_sha256()
# The stamps of the code each kind of job runs (pipeline.config.code_sha256), each a param of those
# jobs: an edit of it makes their outputs again.
CODE = {jobs: code_sha256(jobs) for jobs in ("lammps", "window", "theory", "analysis")}
# The stamp of the project's texts the report quotes (pipeline.config.report_texts_sha256): the report job's.
REPORT_TEXTS = report_texts_sha256()
# What the theory job computes each scene's theory values for (pipeline.runs.scene_theory_inputs),
# and whether any reads the exact chains (the job's input then).
SCENE_THEORY_INPUTS = scene_theory_inputs(config)
THEORY_INPUTS_EXACT = any(s["exact"] for s in SCENE_THEORY_INPUTS)


def exact_chains_for(scene):
    """The exact chains' file, as an input of a scene's compare job that reads it; nothing else."""
    return [EXACT_CHAINS_JSON] if scene_exact_chains(config, scene) else []
LIMIT_FIGURES = [f"limits/{limit_figure(c)}" for c in LAW_CLAIMS]


def caption(fig):
    """A figure's caption in the HTML report (written by the report rule): its claims and verdicts."""
    return os.path.abspath(caption_path(fig))
