"""From a LAMMPS run to a run record (rules simulate and tradeoff_simulate, their store step):
the dump read through MDAnalysis, the log parsed, every frame and step the input asks for
checked, the values scaled to v0 and 1/omega, and the energy drift checked against what a stable
Verlet run can show.  analysis.records.store writes the record; this module only converts and checks.
"""

from __future__ import annotations

import datetime
import hashlib
import math
from pathlib import Path

import numpy as np

from analysis.reading.dump import read_dump
from analysis.reading.lammps_log import parse_log
from lammps_inputs.chain import frame_steps, run_lengths


class DivergedRunError(RuntimeError):
    """The run's energy drifted beyond what a stable Verlet run can show."""


class IncompleteRunError(RuntimeError):
    """A dump or log holds fewer frames or steps than the input asked for (a cut or killed run)."""


def energy_drift_limit(omega_dt: float) -> float:
    """Largest relative energy excursion of a stable run.

    Velocity Verlet's energy error oscillates with relative amplitude about
    (omega_max dt)^2 / 8 = (omega dt)^2 / 2 on this chain (omega_max = 2 omega); twice
    that, plus 1e-3 for the contact kinks, separates a stable run from a diverging one.
    """
    return omega_dt**2 + 1e-3


def sha256_of(path) -> str:
    """A file's sha256, read in blocks (a file of 10^8 bytes is never held whole): a run's input
    in its record, each result in the work directory's manifest (pipeline.manifest)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def run_record(
    dump: Path,
    log: Path,
    lammps_input: Path,
    scene_name: str,
    scene: dict,
    inputs_sha256: str,
    spacing: str = "dt",
) -> tuple[dict, dict]:
    """Read the dump through MDAnalysis, scale to v0 and 1/omega, check the run is whole and its
    energy kept: the run's (data, attrs), for write_run_records."""
    raw = read_dump(dump)
    info = parse_log(log)
    expected = frame_steps(scene)
    got = [int(x) for x in raw["step"]]
    if got != expected:
        raise IncompleteRunError(
            f"{dump}: holds {len(got)} frames (steps {got[:1]}..{got[-1:]}) where {lammps_input} asks for "
            f"{len(expected)} (steps {expected[0]}..{expected[-1]}): a cut or stale dump; delete it and rerun"
        )
    if info["steps"] != run_lengths(scene)["steps"]:
        raise IncompleteRunError(
            f"{log}: {info['steps']} steps run where {lammps_input} asks for "
            f"{run_lengths(scene)['steps']}: the run did not finish; delete it and rerun"
        )
    omega = math.sqrt(scene["k"] / scene["m"])
    dt = scene["omega_dt"] / omega
    data = {
        "time": raw["step"] * dt * omega,
        "displacement": raw["ux"] * omega / scene["v0"],
        "velocity": raw["vx"] / scene["v0"],
    }
    th = info["thermo"]
    e0 = 0.5 * scene["m"] * scene["v0"] ** 2
    if "c_p_fwd" in th:
        data["thermo"] = {
            "time": th["Step"] * dt * omega,
            "forward_momentum": th["c_p_fwd"] / (scene["m"] * scene["v0"]),
            "forward_kinetic_energy": th["c_ke_fwd"] / e0,
        }
    # Total energy from the directly summed kinetic energy (thermo's ke is 0 for one atom).
    etot = th["PotEng"] + th["c_ke_all"] if "c_ke_all" in th else th.get("TotEng")
    if "thermo" in data and etot is not None:
        data["thermo"]["total_energy"] = etot / e0
    drift = float(np.max(np.abs(etot / etot[0] - 1.0))) if etot is not None and etot.size else float("nan")
    limit = energy_drift_limit(scene["omega_dt"])
    if not np.isfinite(drift) or drift > limit or not np.all(np.isfinite(data["velocity"])):
        raise DivergedRunError(
            f"scene {scene_name}: relative energy drift {drift:.3g} exceeds {limit:.3g} at "
            f"omega*dt = {scene['omega_dt']}: the run diverged; no result is written"
        )
    attrs = {
        "scene_name": scene_name,
        "scene": scene,
        "spacing": spacing,
        "inputs_sha256": inputs_sha256,
        "input_sha256": sha256_of(lammps_input),
        "lammps_version": info["version"] or "unknown",
        "physical": {
            "k": scene["k"],
            "m": scene["m"],
            "d": scene["d"],
            "v0": scene["v0"],
            "omega": omega,
            "dt": dt,
            "units": "lj",
        },
        "cost": {
            # LAMMPS's loop time: one LAMMPS process runs all of a job's chains, so no chain has
            # a wall time of its own, and the loop is the physics' cost, not the Snakemake job's.
            "loop_s": info["loop_s"],
            "atom_steps": info["atom_steps"],
            "procs": info["procs"],
        },
        "energy_drift": drift,
        "created": datetime.datetime.now(datetime.UTC).isoformat(),
    }
    return data, attrs
