# What the topic rule files share: paths, the runs of a scene, the cases of the tradeoff and
# the window, the figures and their captions.  Included first by the Snakefile.

RUN = "results/{scene}/n{n}/{spacing}"
TR_RUN = "results/tradeoff/{case}/dt{odt}"


def lammps_launcher(wildcards, resources):
    """On a cluster the profile sets resources.mpi (srun): LAMMPS starts through it; locally
    the config's lammps.command (lmp, or mpirun -np 2 lmp from the MPICH wheel).  Its words, each
    quoted into the shell command: a command and its arguments, never shell syntax."""
    mpi = getattr(resources, "mpi", "")
    if mpi:
        return [*shlex.split(mpi), "-n", str(resources.tasks), "lmp"]
    return lammps_command(config)



# The two steps of every LAMMPS run (scenes and tradeoff alike): write its input from the
# run's JSON, then run it.  On failure LAMMPS's own message (in lammps.log, an output
# Snakemake deletes) goes to the rule's log and to the error Snakemake prints, with the free space
# where the run writes (a full disk cuts the log itself).  A run LAMMPS calls finished is checked
# before the job ends (analysis.run_check: every frame and the log's end), so a cut dump fails
# its own job.
LAMMPS_INPUT_SHELL = 'python -m lammps_inputs {params.meta:q} "$(dirname {output.inp:q})" > {log:q} 2>&1'
SIMULATE_SHELL = (
    'cd "$(dirname {input.inp:q})"'
    ' && {{ {params.lmp:q} -in chain.in -log lammps.log -screen none > "$OLDPWD"/{log:q} 2>&1'
    ' || {{ {{ tail -n 20 lammps.log 2>/dev/null; df -h . | tail -n 1; }} | tee -a "$OLDPWD"/{log:q} >&2; exit 1; }}; }}'
    ' && {{ python -m analysis.run_check . >> "$OLDPWD"/{log:q} 2>&1'
    ' || {{ tail -n 1 "$OLDPWD"/{log:q} >&2; exit 1; }}; }}'
)

DUMP = DUMP_FILES[config["lammps"].get("dump", "binary")]


def run_dirs(scene, spacing):
    """Run directories of a scene's chains at one spacing."""
    return [f"results/{scene}/n{n}/{spacing}" for n in chain_lengths(config["scenes"][scene])]


def store_inputs(scene, spacing):
    return [f"{d}/{f}" for d in run_dirs(scene, spacing) for f in ("scene.json", "chain.in", DUMP, "lammps.log")]


def records(scene, spacing):
    """The records file of a scene's runs at one spacing (analysis.store)."""
    return records_path(scene, spacing)


def scene_runs(scene, spacings=SPACINGS):
    """The records files of a scene at the given spacings: every chain length of each."""
    return [records(scene, sp) for sp in spacings]



TR_CASES = sorted(config["tradeoff"]["cases"]) if "tradeoff" in config else []


def tradeoff_dirs(case):
    return [f"results/tradeoff/{case}/dt{odt:g}" for odt in config["tradeoff"]["omega_dts"]]


def tradeoff_records(case):
    """The records file of a tradeoff case: its runs at every step of the sweep."""
    return f"results/tradeoff/{case}/records.h5"


WINDOW_CASES = window_cases(config)


def scene_figures(scenes):
    """Every figure of the given scenes, relative to results/ (their rows of SCENE_KINDS)."""
    return [f"{s}/{f}" for s in scenes for f in SCENE_KINDS[s].figures]


def similarity_energy_for(scene, figure):
    """The similarity pulse's energy, as an input of a figure that draws the pulse (its scene row's
    similarity_figures); nothing for the others."""
    return ["results/similarity/energy.json"] if figure in SCENE_KINDS[scene].similarity_figures else []


LAW_CLAIMS = law_claims(SCENES)
# The exact chain whose rebounds give the similarity pulse's energy (config similarity.exact_chain).
SIMILARITY_CHAIN = config.get("similarity", {}).get("exact_chain", DEFAULT_ENERGY_CHAIN)
LIMIT_FIGURES = [f"limits/{limit_figure(c)}" for c in LAW_CLAIMS]


def caption(fig):
    """A figure's caption in the HTML report (written by the report rule): its claims and verdicts."""
    return os.path.abspath(f"results/captions/{caption_name(fig)}")
