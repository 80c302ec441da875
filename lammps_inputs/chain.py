"""Readable LAMMPS input for a 1-D chain with repulsive-only contacts, k*delta^alpha.

The input takes one scene description (a validated dict of the config, see
config.schema.yaml) and writes ``chain.in`` plus ``chain.data``.  Nothing else of the
project is imported.

Units are LAMMPS ``lj``: the scene gives k, m, d and v0 in those units, and
omega*dt, omega*t_end and the frame interval in units of 1/omega = sqrt(m/k).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

#: Float format of every dumped number: 17 significant digits round-trip a float64.
#: It is a %e format so that a 6-digit dump can be recognised by its mantissa.
FULL_PRECISION = "%.16e"

CONTACT_MODELS = ("bond", "pair")


def _num(x: float) -> str:
    """Shortest text that reads back as the same float64."""
    return repr(float(x))


def run_lengths(scene: dict) -> dict:
    """Steps of the run, of the frames and of the thermo rows, and the time step (lj units).

    Frames come every ``frame_interval`` (1/omega), or else at the listed ``frame_times``
    and the last step.
    """
    omega = math.sqrt(scene["k"] / scene["m"])
    odt = scene["omega_dt"]
    steps = math.ceil(scene["omega_t_end"] / odt - 1e-9)  # reach omega_t_end
    if "frame_interval" not in scene:  # listed instants, or only the final state
        marks = sorted({min(steps, max(1, round(t / odt))) for t in scene.get("frame_times", [])} | {steps})
        every = None
    else:
        marks, every = None, max(1, int(round(scene["frame_interval"] / odt)))
    thermo = max(1, int(round(scene["thermo_interval"] / odt))) if "thermo_interval" in scene else max(1, steps // 100)
    return {"omega": omega, "dt": odt / omega, "steps": steps, "every": every, "marks": marks, "thermo": thermo}


def unit_scene(n: int, omega_t_end: float, contact_model: str = "pair", omega_dt: float = 0.01, **extra) -> dict:
    """A scene in reduced units (k = m = d = 1, v0 = 0.01 d omega) for benchmarks and tests."""
    return {
        "n": n,
        "k": 1.0,
        "m": 1.0,
        "d": 1.0,
        "v0": 0.01,
        "omega_dt": omega_dt,
        "omega_t_end": omega_t_end,
        "contact_model": contact_model,
        **extra,
    }


def frame_steps(scene: dict) -> list[int]:
    """The step of every frame the generated input dumps: every ``every`` steps from step 0, or
    the listed marks only.  The store checks a dump against it, so a truncated dump is refused."""
    r = run_lengths(scene)
    if r["marks"] is None:
        return list(range(0, r["steps"] + 1, r["every"]))
    return list(r["marks"])


def _dump_cadence(r: dict) -> str:
    """dump_modify lines that set the frame steps."""
    if r["marks"] is None:
        return ""
    terms = []
    prev = 0
    for m in r["marks"]:
        terms.append(f"(step>={prev})*(step<{m})*{m}")
        prev = m
    formula = " + ".join(terms) + f" + (step>={prev})*{r['steps'] + 1}"
    return (
        f"# Frames only at the steps the scene's claims need: {', '.join(map(str, r['marks']))}\n"
        f'variable        next_frame equal "{formula}"\n'
        f"dump_modify     traj every v_next_frame\n"
    )


def ghost_cutoff(scene: dict) -> float:
    """Communication cutoff that covers the longest bond a run can make (lj units).

    Energy conservation bounds every speed by v0, so two neighbours separate at most at
    2 v0 and no bond stretches beyond 2 v0 t_end; 0.3 d more covers the neighbour skin.
    """
    stretch = 2.0 * scene["v0"] * scene["omega_t_end"] / math.sqrt(scene["k"] / scene["m"])
    return max(2.0, 1.3 + stretch / scene["d"]) * scene["d"]


#: The neighbour skin, in d: pairs closer than the cutoff plus this enter the list.
NEIGHBOUR_SKIN = 0.3


#: The longest rebuild clock written to LAMMPS, which reads it as a C int: a slow impactor's clock
#: may exceed one, and a rebuild sooner than the clock asks misses no contact and changes no force.
MAX_REBUILD_STEPS = 10**9


def neighbour_rebuild_steps(d: float, v0_dt: float) -> int:
    """Steps between neighbour-list rebuilds that cannot miss a contact.

    Energy conservation bounds every speed by v0 (the impactor's, Eq. 2), so in N steps two
    particles close by at most 2 N v0 dt; the list holds every pair within the cutoff plus the
    skin, so N v0 dt <= skin/2 misses none; the largest N with N v0 dt <= skin/4 leaves a factor 2
    for Verlet's energy error.  Rebuilding on this clock, instead of testing every atom's displacement at
    every step (LAMMPS's ``every 1 check yes``), gives the same forces to the bit: a particle
    has at most two contacts, and the sum of two forces does not depend on their order.
    """
    return max(1, min(MAX_REBUILD_STEPS, math.floor(NEIGHBOUR_SKIN * d / (4.0 * v0_dt))))


def pair_contact(k: float, d: float, v0_dt: float, binsize: float | None = None) -> str:
    """The one-sided pair contact, k*delta in compression and zero in tension: harmonic/cut
    with K = k/2 and rc = d (its force is 2K (rc - r)); the full chain and the window share it.
    ``v0_dt``: how far the impactor moves in one step, which sets the rebuild clock
    (``neighbour_rebuild_steps``).
    ``binsize``: neighbour bins wider than LAMMPS's default (half the cutoff), for the window,
    whose box is wide and nearly empty and whose neighbour lists are rebuilt at every chunk:
    the build clears every bin, so fewer bins build faster (nsq would cost N^2)."""
    bins = f"neigh_modify    binsize {_num(binsize * d)}\n" if binsize else ""
    every = neighbour_rebuild_steps(d, v0_dt)
    return f"""pair_style      harmonic/cut
pair_coeff      * * {_num(k / 2)} {_num(d)}
neighbor        {_num(NEIGHBOUR_SKIN * d)} bin
neigh_modify    every {every} delay 0 check no
{bins}"""


def power_contact(k: float, d: float, alpha: float, v0_dt: float) -> str:
    """The one-sided pair contact k*delta^alpha, delta = d - r: pair_style lepton with the energy
    k (d - r)^(alpha+1)/(alpha+1) inside the cutoff d, which vanishes with its force at r = d, so
    nothing acts in tension.  Lepton's cost is mostly per step, not per pair (bench/contact_power.py)."""
    a1 = _num(alpha + 1.0)
    every = neighbour_rebuild_steps(d, v0_dt)
    return f"""pair_style      lepton {_num(d)}
pair_coeff      * * "{_num(k)}/{a1}*({_num(d)}-r)^{a1}"
neighbor        {_num(NEIGHBOUR_SKIN * d)} bin
neigh_modify    every {every} delay 0 check no
"""


def contact_exponent(scene: dict) -> float:
    """alpha of the scene's contact law k*delta^alpha: its ``contact_exponent``, else the paper's 1."""
    return float(scene.get("contact_exponent", 1.0))


def contact_block(scene: dict) -> str:
    """The contact model: force k*delta^alpha in compression, exactly zero in tension."""
    k, d = scene["k"], scene["d"]
    model = scene["contact_model"]
    alpha = contact_exponent(scene)
    if alpha != 1.0 and scene["n"] > 1:
        if model != "pair":
            raise ValueError(f"contact_exponent = {alpha!r} needs contact_model 'pair', not {model!r}")
        return f"""# --- Contact model: pair lepton, F = k delta^alpha, alpha = {_num(alpha)} ----------------
# E = k (d - r)^(alpha+1) / (alpha+1) for r < d (the cutoff), so the force is k (d - r)^alpha
# in compression; energy and force vanish at r = d and nothing acts once the particles separate.
# The neighbour list is rebuilt every N steps, N v0 dt <= skin/4: no speed exceeds v0.
{power_contact(k, d, alpha, scene["v0"] * run_lengths(scene)["dt"])}"""
    if scene["n"] == 1:
        return """# --- Contact model: a single particle has no contact -------------------------
# (its shrink-wrapped box has no width, so neighbours are found without bins)
pair_style      zero 1.0
pair_coeff      * *
neighbor        0.3 nsq
"""
    if model == "bond":
        return f"""# --- Contact model: one-sided harmonic bond ---------------------------------
# Lepton's r is the stretch r - r0.  E = k r^2 / 2 for r < 0 (compression),
# E = 0 for r >= 0, so the force is k*delta in compression and zero in tension.
bond_style      lepton
bond_coeff      1 {_num(d)} "0.5*{_num(k)}*r^2*step(-r)"
pair_style      zero {_num(d)}
pair_coeff      * *
special_bonds   lj/coul 0.0 1.0 1.0
# Under MPI a bond longer than the ghost cutoff would be lost ("Bond atoms missing"):
# no speed exceeds v0, so no bond stretches beyond 2 v0 t_end; the cutoff covers that.
comm_modify     cutoff {_num(ghost_cutoff(scene))}
neighbor        {_num(0.3 * d)} bin
neigh_modify    every 1 delay 0 check yes
"""
    if model == "pair":
        return f"""# --- Contact model: pair harmonic/cut -------------------------------------
# E = K (rc - r)^2 for r < rc, so the force is 2K (rc - r).  With K = k/2 and
# rc = d this is k*delta in compression and zero once the particles separate.
# The neighbour list is rebuilt every N steps, N v0 dt <= skin/4: no speed exceeds v0.
{pair_contact(k, d, scene["v0"] * run_lengths(scene)["dt"])}"""
    raise ValueError(f"contact_model = {model!r}; allowed: {', '.join(CONTACT_MODELS)}")


#: The commands of an input that name a style, with the word that does (``fix ID group STYLE``),
#: and the list of ``lmp -h`` that holds their styles ("* Pair styles:").
STYLE_COMMANDS = {"atom_style": (1, "Atom"), "pair_style": (1, "Pair"), "bond_style": (1, "Bond")}
STYLE_COMMANDS |= {"fix": (3, "Fix"), "compute": (3, "Compute"), "dump": (3, "Dump")}


def styles_of(text: str) -> set[tuple[str, str]]:
    """The styles a LAMMPS input uses: (the list of ``lmp -h`` that holds it, the style), one for
    each command of STYLE_COMMANDS in ``text``, so that a LAMMPS can be checked for them before it runs."""
    found = set()
    for line in text.splitlines():
        words = line.split("#", 1)[0].split()
        if words and words[0] in STYLE_COMMANDS:
            at, kind = STYLE_COMMANDS[words[0]]
            if len(words) > at:
                found.add((kind, words[at]))
    return found


def input_styles(scene: dict) -> set[tuple[str, str]]:
    """The styles of the input of ``scene`` (a resolved run's scene with its chain length ``n``):
    styles_of its text, which its run length does not change (a run of ten steps stands for it)."""
    short = {**scene, "omega_t_end": 10 * scene["omega_dt"], "frame_times": []}
    short.pop("frame_interval", None)
    return styles_of(chain_input("check", short, ""))


#: A run directory's own files, one name each: the simulation writes them (scene.json, the run's
#: resolved scene; the input and its data file; LAMMPS's log and its dump), the store step reads them.
RUN_META, RUN_INPUT, RUN_DATA, RUN_LOG = "scene.json", "chain.in", "chain.data", "lammps.log"
DUMP_FILES = {"binary": "chain.bin", "text": "chain.dump"}


def dump_block(scene: dict, r: dict, dump_file: str) -> str:
    """The trajectory dump: binary float64 (exact, fast to read) or 17-digit text."""
    text = scene.get("dump_format", "binary") == "text"
    fmt = f" format float {FULL_PRECISION}" if text else ""
    how = "every float is printed with 17 digits" if text else "a binary dump stores every value as a float64"
    return f"""# ux is the displacement from the lattice site, kept small so that no digits are
# lost to the absolute position; {how}.
compute         u all displace/atom
dump            traj all custom {r["every"] or r["steps"]} {dump_file} id x y z vx c_u[1]
dump_modify     traj colname c_u[1] ux{fmt} sort id
{_dump_cadence(r)}"""


def chain_input(
    scene_name: str, scene: dict, inputs_hash: str, data_file: str = RUN_DATA, dump_file: str | None = None
) -> str:
    """Text of the LAMMPS input script for one scene."""
    r = run_lengths(scene)
    dump_file = dump_file or DUMP_FILES[scene.get("dump_format", "binary")]
    t_run = _num(r["steps"] * scene["omega_dt"])
    return f"""# Granular chain: scene '{scene_name}', inputs sha256 {inputs_hash}
# Generated by lammps_inputs.chain. {scene["n"]} equal masses touching at spacing d,
# at rest and unstressed; particle 1 hits the rest at v0 (Eqs. 1-2 of the paper).
# k = {_num(scene["k"])}, m = {_num(scene["m"])}, d = {_num(scene["d"])}, v0 = {_num(scene["v0"])}  (lj units)
# omega = sqrt(k/m) = {_num(r["omega"])};  omega*dt = {_num(scene["omega_dt"])};  run to omega*t = {t_run}

# --- Lattice ----------------------------------------------------------------
units           lj
dimension       3
boundary        s f f
atom_style      bond
atom_modify     map array
read_data       {data_file}
mass            1 {_num(scene["m"])}

{contact_block(scene)}
# --- Impact -----------------------------------------------------------------
group           impactor id 1
velocity        impactor set {_num(scene["v0"])} 0.0 0.0 units box

# --- Integrator: velocity Verlet; forces act along x only, so y = z = 0 ------
fix             integrate all nve
timestep        {_num(r["dt"])}

# --- Outputs ----------------------------------------------------------------
# Forward (vx > 0) momentum and kinetic energy are reduced here, not dumped (Figs. 7, 10).
variable        p_fwd atom "mass*vx*(vx>0)"
variable        ke_fwd atom "0.5*mass*vx*vx*(vx>0)"
compute         p_fwd all reduce sum v_p_fwd
compute         ke_fwd all reduce sum v_ke_fwd
# The total kinetic energy summed directly (thermo's ke comes from a temperature, which one
# atom, with no degrees of freedom, does not have).
compute         ke_all all ke
thermo_style    custom step time pe ke etotal c_p_fwd c_ke_fwd c_ke_all
thermo_modify   norm no format float {FULL_PRECISION}
thermo          {r["thermo"]}
{dump_block(scene, r, dump_file)}
run             {r["steps"]}
"""


def chain_data(scene: dict) -> str:
    """LAMMPS data file: the touching chain, with one bond per contact for the bond model."""
    n, d = scene["n"], scene["d"]
    bonds = scene["contact_model"] == "bond" and n > 1
    lines = [f"LAMMPS data file: {n} touching particles at spacing {_num(d)}", "", f"{n} atoms", "1 atom types"]
    if bonds:
        lines += [f"{n - 1} bonds", "1 bond types"]
    # The box holds the chain with room on both sides; boundary s (shrink-wrap) follows
    # the particles from there.
    lines += [
        "",
        f"{_num(-d)} {_num(n * d)} xlo xhi",
        f"{_num(-d / 2)} {_num(d / 2)} ylo yhi",
        f"{_num(-d / 2)} {_num(d / 2)} zlo zhi",
        "",
        "Atoms # bond",
        "",
    ]
    lines += [f"{i} 1 1 {_num((i - 1) * d)} 0.0 0.0" for i in range(1, n + 1)]
    if bonds:
        lines += ["", "Bonds", ""]
        lines += [f"{i} 1 {i} {i + 1}" for i in range(1, n)]
    return "\n".join(lines) + "\n"


def write_chain(scene_name: str, scene: dict, inputs_hash: str, input_path: Path, data_path: Path) -> None:
    """Write chain.in and chain.data; the input refers to the data file by its name."""
    input_path, data_path = Path(input_path), Path(data_path)
    data_path.write_text(chain_data(scene))
    input_path.write_text(chain_input(scene_name, scene, inputs_hash, data_file=data_path.name))


def write_input_files(meta: dict, outdir: Path) -> None:
    """Write scene.json (the resolved scene of one run), chain.in and chain.data into outdir."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    (outdir / RUN_META).write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    write_chain(meta["name"], meta["scene"], meta["inputs_sha256"], outdir / RUN_INPUT, outdir / RUN_DATA)
