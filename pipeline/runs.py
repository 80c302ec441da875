"""The runs the workflow makes of a config: one resolved scene per chain length and spacing,
one moving-window run per case and spacing, one tradeoff run per case and step.  Each is
the JSON a rule hands to its job (lammps_inputs writes the input, the window runs it)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from analysis.paths import ASYMPTOTICS_JSON, VERDICTS_JSON, preset_dir, records_path, scene_verdicts_path, window_path
from analysis.records.identity import inputs_hash

from .scenes import SPACINGS, chain_lengths, kind_of, run_length


def with_identity(run: dict) -> dict:
    """The run with its identity, ``inputs_sha256``: the sha256 of its inputs alone
    (analysis.records.identity.inputs_hash).  A job's parameters are its run and nothing else of the
    config, so an edit reruns exactly the jobs whose inputs it changes, and a stored file is
    checked against the run it claims."""
    return {**run, "inputs_sha256": inputs_hash(run)}


def physics_of(section: dict) -> dict:
    """A config section without its words: a ``why`` and the ``x-`` keys (YAML anchors) change no
    run, so no run carries them."""
    return {k: v for k, v in section.items() if k != "why" and not str(k).startswith("x-")}


def resolved_scene(config: dict, name: str) -> dict:
    """A scene with the preset's step unless it sets its own omega_dt."""
    return {"omega_dt": config["presets"][config["preset"]]["omega_dt"], **config["scenes"][name]}


def resolved_window(config: dict) -> dict:
    """The window section with the preset's overrides (the long preset's horizon)."""
    return {**config["window"], **config["presets"][config["preset"]].get("window", {})}


def energy_chain(config: dict) -> int:
    """The exact chain whose rebounds give the similarity pulse's energy: the similarity section's,
    with the preset's override (the precise and long presets keep the longer chain)."""
    from theory.similarity import DEFAULT_ENERGY_CHAIN

    section = {**config.get("similarity", {}), **config["presets"][config["preset"]].get("similarity", {})}
    return int(section.get("exact_chain", DEFAULT_ENERGY_CHAIN))


def scene_exact_chains(config: dict, scene: str) -> list[int]:
    """The exact chains a scene's comparison reads: its chain lengths up to
    analysis.judging.chord.EXACT_REACH where one of its claims sets the chord law beside the exact chain
    (analysis.judging.chord.exact_chain_lengths); none for the other scenes."""
    from analysis.judging.chord import exact_chain_lengths
    from theory.registry import claims

    kind = kind_of(scene, config["scenes"][scene])
    entries = [c for c in claims() if c.get("scene") == kind]
    return exact_chain_lengths(entries, chain_lengths(config["scenes"][scene]))


def scene_theory_inputs(config: dict) -> list[dict]:
    """What the theory job computes each scene's theory values for, from the config: {"scene",
    "kind", "given" (analysis.judging.scene_given, of the scene's resolved runs), "exact"
    (whether its claims read the exact chains)} per scene.  pipeline.verify checks
    scene_theory.json against it, and the comparison against what the scene's records give."""
    from analysis.judging import scene_given
    from analysis.records.steps import FINE

    out = []
    for scene in sorted(config["scenes"]):
        n = chain_lengths(config["scenes"][scene])
        given = scene_given(n, run_scene(config, scene, n[0], FINE)["scene"])
        kind = kind_of(scene, config["scenes"][scene])
        out.append({"scene": scene, "kind": kind, "given": given, "exact": bool(scene_exact_chains(config, scene))})
    return out


def exact_chains(config: dict) -> list[int]:
    """Every exact chain the comparisons read (rule exact_chains, python -m theory chains)."""
    return sorted({n for scene in config["scenes"] for n in scene_exact_chains(config, scene)})


def window_cases(config: dict) -> list[str]:
    """The window runs: the pulse, and one fly-off run per chain length."""
    if "window" not in config:
        return []
    return ["pulse"] + [f"flyoff_n{n}" for n in sorted(resolved_window(config)["flyoff_n"])]


def run_scene(config: dict, name: str, n: int, spacing: str) -> dict:
    """The resolved scene of one run: chain length n, omega_dt scaled for ``spacing``."""
    scene = physics_of(resolved_scene(config, name))
    scene["n"] = int(n)
    scene["omega_t_end"] = run_length(kind_of(name, scene), scene, int(n))
    scene.pop("run_beyond", None)
    scene["omega_dt"] = scene["omega_dt"] * SPACINGS[spacing]
    scene["dump_format"] = config["lammps"].get("dump", "binary")
    if "frame_interval" in scene:
        scene["frame_interval"] = max(scene["frame_interval"], scene["omega_dt"])
    return with_identity({"name": name, "n": int(n), "spacing": spacing, "scene": scene})


#: The moving window's measured cost: 1.92e7 atom-steps to omega t = 10^4 at omega*dt = 0.05
#: (bench/window.py).
WINDOW_ATOM_STEPS_AT_1E4 = 1.92e7


def window_atom_steps(omega_t: float, omega_dt: float) -> float:
    """Estimated atom-steps of a window run to omega_t: its atoms grow as one Airy length,
    (omega t)^(1/3) (theory.pulse.airy_length), so its cost grows as (omega t)^(4/3)."""
    return WINDOW_ATOM_STEPS_AT_1E4 * (omega_t / 1e4) ** (4 / 3) * 0.05 / omega_dt


def window_job_atom_steps(config: dict, cases: list[str], spacing: str) -> float:
    """Estimated atom-steps of one window job (its cases at one spacing): the cost guard's figure,
    and the job's Snakemake priority, so that the longest job of a long run starts first and the
    others fill the remaining cores beside it."""
    return sum(
        window_atom_steps(args["omega_t"], args["omega_dt"])
        for args in (window_run(config, case, spacing)["args"] for case in cases)
    )


def window_run(config: dict, case: str, spacing: str) -> dict:
    """Arguments of lammps_inputs.window.run_window for one case and spacing, plus provenance."""
    w = resolved_window(config)
    odt = w["omega_dt"] * SPACINGS[spacing]
    args = {"omega_dt": odt, "v0": w["v0"], "tolerance": w["tolerance"], "ahead": w["ahead"], "behind": w["behind"]}
    if case == "pulse":
        top = math.log10(w["omega_t"])
        k = np.arange(w["samples_per_decade"], int(round(top * w["samples_per_decade"])) + 1)  # from 10
        args.update(omega_t=w["omega_t"], samples=sorted({float(x) for x in 10 ** (k / w["samples_per_decade"])}))
    else:
        n = int(case.removeprefix("flyoff_n"))
        args.update(omega_t=n + w["run_beyond"] * n ** (1.0 / 3.0), n_max=n)
    return with_identity({"case": case, "spacing": spacing, "args": args})


def tradeoff_run(config: dict, case: str, omega_dt: float) -> dict:
    """The resolved run of one tradeoff case at one step: only the final frame is dumped."""
    tr = config["tradeoff"]
    c = tr["cases"][case]
    scene = {key: tr[key] for key in ("k", "m", "d", "v0", "contact_model")}
    scene.update(
        n=c["n"],
        omega_t_end=c["omega_t_end"],
        omega_dt=float(omega_dt),
        dump_format=config["lammps"].get("dump", "binary"),
    )
    return with_identity({"name": case, "n": c["n"], "spacing": f"dt{omega_dt:g}", "scene": scene})


def expected_records(config: dict, scene: str, spacing: str) -> dict[str, str]:
    """{group: inputs_sha256} of a scene's records file at one spacing (analysis.records.store): one group per
    chain, named after its run directory n{N}_{spacing}, made from the run the config gives."""
    lengths = chain_lengths(config["scenes"][scene])
    return {f"n{n}_{spacing}": run_scene(config, scene, n, spacing)["inputs_sha256"] for n in lengths}


def expected_tradeoff(config: dict, case: str) -> dict[str, str]:
    """{group: inputs_sha256} of a tradeoff case's records file: one group per step, dt{omega_dt}."""
    return {f"dt{odt:g}": tradeoff_run(config, case, odt)["inputs_sha256"] for odt in config["tradeoff"]["omega_dts"]}


def expected_scene(config: dict, scene: str, spacings=SPACINGS) -> dict[str, dict[str, str]]:
    """The provenance of a scene's records files, {path: {group: inputs_sha256}}: what a job that
    reads them checks (analysis.records.store.check_provenance); its inputs_hash is the identity of what the
    job writes from them.  Only the scene's own runs enter it."""
    return {records_path(scene, sp): expected_records(config, scene, sp) for sp in spacings}


def expected_windows(config: dict) -> dict[str, dict[str, str]]:
    """The provenance of every window record, {path: {"": inputs_sha256}}."""
    return {
        window_path(case, sp): {"": window_run(config, case, sp)["inputs_sha256"]}
        for case in window_cases(config)
        for sp in SPACINGS
    }


def inside_workdir(path: str, workdir: Path | None = None) -> str:
    """``path`` when it resolves inside the work directory (the current one by default); a
    ValueError naming both otherwise: no name from a config may place a result elsewhere."""
    root = Path(workdir or Path.cwd()).resolve()
    if not (root / path).resolve().is_relative_to(root):
        raise ValueError(f"{path} resolves outside the work directory {root}: refused")
    return path


def result_identities(config: dict) -> dict[str, str | dict[str, str]]:
    """The identity each JSON result carries, by path (analysis.records.identity.identity_problem): a
    scene's verdicts its scene's (the inputs_hash of expected_scene), verdicts.json {scene: that},
    the window's series the inputs_hash of every window record.  What pipeline.verify checks and
    every job that reads one of them checks again (their --identities)."""
    scenes = {scene: inputs_hash(expected_scene(config, scene)) for scene in sorted(config["scenes"])}
    out = {scene_verdicts_path(scene): identity for scene, identity in scenes.items()}
    out[VERDICTS_JSON] = scenes
    if window_cases(config):
        out[ASYMPTOTICS_JSON] = inputs_hash(expected_windows(config))
    return out


def preset_runs(config: dict) -> list[str]:
    """The presets whose verdicts make tradeoff tables: every one without a window override of
    its own (the long preset's horizon is make run-long's)."""
    return sorted(p for p, v in config["presets"].items() if "window" not in v)


def preset_workdir(config: dict, preset: str) -> str:
    """The work directory holding a preset's results/, relative to this one: this one for the
    selected preset, else the preset's own under results/presets/."""
    return "." if preset == config["preset"] else preset_dir(preset)


def preset_targets(config: dict, preset: str) -> list[str]:
    """What a preset's run of make tradeoff makes: its verdicts, and each records file and window
    record they stand on, named as targets, so that one removed by its preflight is rebuilt
    (Snakemake rebuilds no missing intermediate file while what was made from it is up to date)."""
    other = {**config, "preset": preset}
    paths = [records_path(scene, sp) for scene in sorted(other["scenes"]) for sp in SPACINGS]
    return [VERDICTS_JSON, *paths, *expected_windows(other)]
