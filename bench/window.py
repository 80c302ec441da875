"""Benchmark: the moving window to omega t = T, against the full chain.

    .venv/bin/python bench/window.py --omega-t T [--json] [--omega-dt 0.05] [--full]

With --json, prints one object: omega_t, omega_dt, wall_s, lammps_s (inside LAMMPS's
runs), atom_steps, atoms_max, rebound_velocities (retired particles 1, 2, ..., in v0),
peak_velocity and forward_momentum at the end.  Without it: the window's atom count over
time, its cost and throughput, where the time goes (LAMMPS's runs against the bookkeeping
between chunks), its ns per atom-step beside a plain chain of its largest size run in the
same process's session (the lmp binary, the workflow's input) and beside its own final atoms
run in one piece for one chunk (the median of five fresh instances, with and without the
contact sampling of the detachment brackets), and its cost against the
full chain (the smallest chain its precursor cannot cross by T,
pipeline.scenes.full_chain_length, for all T/dt steps).  --full also runs that full chain
in the same process (same driver, every particle present from the start, none retired)
and prints the measured wall-time and atom-step ratios and the largest differences of the
rebound velocities, the peak velocity and the forward momentum.
"""

import argparse
import json
import math
import time

import numpy as np


def plain_chain_ns(n: int, steps: int, omega_dt: float) -> float:
    """ns per atom-step of a plain pair-model chain of n particles over ``steps`` steps, run by
    the lmp binary with the workflow's input (LAMMPS's own loop time): the window's floor."""
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    from analysis.reading.lammps_log import parse_log
    from lammps_inputs.chain import unit_scene, write_input_files

    d = Path(tempfile.mkdtemp(prefix="plain-"))
    scene = unit_scene(n, steps * omega_dt, omega_dt=omega_dt, frame_times=[])
    write_input_files({"name": "plain", "spacing": "dt", "scene": scene, "inputs_sha256": "bench"}, d)
    lmp = str(Path(sys.executable).parent / "lmp")
    subprocess.run([lmp, "-in", "chain.in", "-log", "lammps.log", "-screen", "none"], cwd=d, check=True)
    info = parse_log(d / "lammps.log")
    return info["loop_s"] / info["atom_steps"] * 1e9


def own_atoms_ns(r, v0: float, steps: int, sampling: bool = True) -> float:
    """ns per atom-step of the window's own final atoms (same state, same LAMMPS settings and
    contact sampling), run for ``steps`` steps in one piece in a fresh instance: the window
    without its bookkeeping, chunk set-ups or changing atom set."""
    from lammps_inputs.lammps_api import lammps
    from lammps_inputs.window import RECENTRE_AT, contact_sampling, sampling_steps, window_box

    ids = np.asarray(r.final_ids)
    x = (ids - ids[0]) + np.asarray(r.final_displacement) * v0  # shifted by whole spacings
    n = ids.size
    xs, vs = np.zeros(3 * n), np.zeros(3 * n)
    xs[0::3], vs[0::3] = x, np.asarray(r.final_velocity) * v0
    times = []
    for _ in range(5):  # a fresh instance each time, the same start; the median counts, like the window's one long run
        lmp = lammps(cmdargs=["-screen", "none", "-log", "none"])
        lmp.commands_string(window_box(-RECENTRE_AT, 3 * RECENTRE_AT + n, r.omega_dt, v0))
        lmp.create_atoms(n, ids.tolist(), [1] * n, xs.tolist(), vs.tolist())
        if sampling:
            lmp.commands_string(contact_sampling(sampling_steps(1.0, r.omega_dt)))  # run_window's default
        lmp.command("run 0 post no")
        t0 = time.perf_counter()
        lmp.command(f"run {steps} pre no post no")
        times.append(time.perf_counter() - t0)
        lmp.close()
    return float(np.median(times)) / (steps * n) * 1e9


def _largest_horizon() -> float:
    """The largest horizon the workflow's config allows (config.schema.yaml): beyond it Verlet's
    scatter of the rebound velocities reaches the swap floor."""
    from pipeline.config import load_schema

    return load_schema()["definitions"]["window_omega_t"]["maximum"]


def main():
    lo, hi = 0.0, _largest_horizon()
    ap = argparse.ArgumentParser(description="The moving window to omega t = T, against the full chain.")
    ap.add_argument("--omega-t", type=float, required=True, help=f"the horizon T, in (0, {hi:g}]")
    ap.add_argument("--omega-dt", type=float, default=0.05, help="time step, 1/omega, in (0, 0.5)")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--full", action="store_true", help="also run the full chain and compare")
    a = ap.parse_args()
    if not 0 < a.omega_dt < 0.5:  # NaN fails every comparison, so it is refused too
        ap.error(f"--omega-dt = {a.omega_dt}: allowed range (0, 0.5) (velocity Verlet's limit, for the 2 dt rerun)")
    if not lo < a.omega_t <= hi:
        ap.error(f"--omega-t = {a.omega_t}: allowed range (0, {hi:g}] (the config's largest window.omega_t)")
    if a.omega_t / a.omega_dt > 2**31 - 1:  # LAMMPS counts steps in a C int
        ap.error(
            f"--omega-dt = {a.omega_dt}: {a.omega_t / a.omega_dt:.3g} steps to omega t = {a.omega_t:g}; "
            "allowed at most 2^31 - 1"
        )
    # After the checks: a refused horizon costs no LAMMPS import.
    from lammps_inputs.window import airy_length, run_window
    from pipeline.scenes import full_chain_length

    r = run_window(a.omega_t, a.omega_dt)
    if a.json:
        print(
            json.dumps(
                {
                    "omega_t": r.omega_t,
                    "omega_dt": r.omega_dt,
                    "wall_s": r.wall_s,
                    "lammps_s": r.lammps_s,
                    "atom_steps": r.atom_steps,
                    "atoms_max": r.atoms_max,
                    "rebound_velocities": r.rebound_velocities,
                    "peak_velocity": r.peak_velocity,
                    "forward_momentum": r.forward_momentum,
                }
            )
        )
        return
    full_n = full_chain_length(a.omega_t)
    full = full_n * math.ceil(a.omega_t / a.omega_dt)
    step = max(1, len(r.atoms_over_time) // 12)
    print("omega t   atoms")
    for t, n in r.atoms_over_time[::step]:
        print(f"{t:8.0f} {n:7d}")
    print(
        f"window: {r.atom_steps:.3g} atom-steps in {r.wall_s:.1f} s ({r.atom_steps / r.wall_s / 1e6:.2f} "
        f"Matom-steps/s), at most {r.atoms_max} atoms, {len(r.rebound_velocities)} particles retired, "
        f"{r.recontacts_neglected} re-contacts neglected, {r.approaching_retired} retired pairs still "
        f"closing, largest accepted closing/|v| {r.max_swap_ratio:.3g} = "
        f"{r.max_swap_ratio / a.omega_dt**2:.2f} (omega dt)^2"
    )
    print(f"full chain of {full_n} particles: {full:.3g} atom-steps; ratio {full / r.atom_steps:.0f}")
    steps = int(math.ceil(a.omega_t / a.omega_dt))
    window_ns = r.wall_s / r.atom_steps * 1e9
    in_runs = r.lammps_s / r.atom_steps * 1e9
    per_chunk = (r.wall_s - r.lammps_s) / r.chunks * 1e6
    print(
        f"where the time goes: {r.lammps_s:.3g} s in LAMMPS's runs ({in_runs:.3g} ns per atom-step, each chunk's "
        f"set-up included), {r.wall_s - r.lammps_s:.3g} s of bookkeeping over {r.chunks} chunks "
        f"({per_chunk:.0f} us per chunk: reading the chain, creating and retiring atoms, the checks)"
    )
    plain_ns = plain_chain_ns(r.atoms_max, min(steps, int(2e8 // max(r.atoms_max, 1))), a.omega_dt)
    chunk = max(1, round(airy_length(a.omega_t) / a.omega_dt))
    own_ns, bare_ns = (own_atoms_ns(r, 0.01, chunk, sampling) for sampling in (True, False))
    print(
        f"cost per atom-step, same run: window {window_ns:.3g} ns, a plain chain of its largest size "
        f"({r.atoms_max} particles) {plain_ns:.3g} ns; ratio {window_ns / plain_ns:.2f} "
        f"(LAMMPS's runs alone {in_runs / plain_ns:.2f})"
    )
    print(
        f"the window's own final atoms run in one piece for one chunk ({chunk} steps): {own_ns:.3g} ns, "
        f"{bare_ns:.3g} ns without the contact sampling (ratios to the plain chain {own_ns / plain_ns:.2f} and "
        f"{bare_ns / plain_ns:.2f}: the window keeps the contacts that are compressed); the window costs "
        f"{window_ns / own_ns:.2f} times its own atoms in one piece"
    )
    if a.full:
        f = run_window(a.omega_t, a.omega_dt, n_max=full_n, initial=full_n, retire=False)
        n = len(r.rebound_velocities)
        v = np.asarray(f.final_velocity)
        print(
            f"full chain run: {f.atom_steps:.3g} atom-steps in {f.wall_s:.1f} s; measured ratios: "
            f"atom-steps {f.atom_steps / r.atom_steps:.0f}, wall {f.wall_s / r.wall_s:.0f}"
        )
        w = np.asarray(r.rebound_velocities)
        d = np.abs(w - v[:n])
        print(
            f"window - full: rebound velocities of particles 1..{n} max {d.max():.2g} v0 "
            f"({(d / np.abs(w)).max():.2g} of the velocity; swap_tolerance {r.swap_tolerance:.2g}), the same "
            f"velocities sorted (neighbours that met in the full chain exchanged theirs) max "
            f"{np.abs(np.sort(w) - np.sort(v[:n])).max():.2g} v0, peak velocity {abs(r.peak_velocity - v.max()):.2g}"
            f" v0, forward momentum {abs(r.forward_momentum - v[v > 0].sum()):.2g} m v0"
        )


if __name__ == "__main__":
    main()
