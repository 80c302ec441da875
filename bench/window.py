"""Benchmark: the moving window to omega t = T, against the full chain's cost.

    .venv/bin/python bench/window.py --omega-t T [--json] [--omega-dt 0.01]

With --json, prints one object: omega_t, omega_dt, wall_s, atom_steps, atoms_max,
rebound_velocities (retired particles 1, 2, ..., in v0), peak_velocity and
forward_momentum at the end.  Without it: the window's atom count over time, its cost
against the full chain (which needs about T + 4 T^(1/3) particles for all T/dt steps),
and its throughput.
"""
import argparse
import json
import math

from analysis.window import run_window


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--omega-t", type=float, required=True)
    ap.add_argument("--omega-dt", type=float, default=0.01)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if not 0 < a.omega_dt < 1:
        ap.error(f"--omega-dt = {a.omega_dt}: allowed range (0, 1) (velocity Verlet's limit)")
    r = run_window(a.omega_t, a.omega_dt)
    if a.json:
        print(json.dumps({"omega_t": r.omega_t, "omega_dt": r.omega_dt, "wall_s": r.wall_s,
                          "atom_steps": r.atom_steps, "atoms_max": r.atoms_max,
                          "rebound_velocities": r.rebound_velocities, "peak_velocity": r.peak_velocity,
                          "forward_momentum": r.forward_momentum}))
        return
    full_n = a.omega_t + 4 * a.omega_t ** (1 / 3) + 20
    full = full_n * a.omega_t / a.omega_dt
    step = max(1, len(r.atoms_over_time) // 12)
    print("omega t   atoms")
    for t, n in r.atoms_over_time[::step]:
        print(f"{t:8.0f} {n:7d}")
    print(f"window: {r.atom_steps:.3g} atom-steps in {r.wall_s:.1f} s ({r.atom_steps / r.wall_s / 1e6:.2f} "
          f"Matom-steps/s), at most {r.atoms_max} atoms, {len(r.rebound_velocities)} particles retired")
    print(f"full chain of {math.ceil(full_n)} particles: {full:.3g} atom-steps; ratio {full / r.atom_steps:.0f}")


if __name__ == "__main__":
    main()
