"""Benchmark: energy over 10^7 steps, and one run of 10^5 particles with its memory.

    .venv/bin/python bench/stability.py [STEPS]

1. Long run: a ring of 100 particles (the chain of the workflow closed periodically, so
   that the pulse and its debris keep colliding for the whole run; an open chain flies
   apart after ~100/omega and then conserves energy trivially).  omega*dt = 0.01, pair
   model, 10^7 steps by default.  Prints the largest relative energy excursion and the
   fitted drift per 10^6 steps: Verlet's error is bounded, not growing.
2. Size: N = 10^5, 2000 steps, serial and under mpirun -np 2: ns per atom-step, the
   speed-up, LAMMPS's memory per rank and the peak resident memory of the process.
"""

import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from analysis.reading.lammps_log import parse_log
from lammps_inputs.chain import unit_scene, write_input_files

BIN = Path(sys.executable).parent


def ring(steps: int) -> None:
    d = Path(tempfile.mkdtemp(prefix="ring-"))
    n = 100
    scene = unit_scene(n, steps * 0.01, thermo_interval=steps * 0.01 / 200)
    write_input_files({"name": "ring", "scene": scene, "inputs_sha256": "bench"}, d)
    text = (d / "chain.in").read_text().replace("boundary        s f f", "boundary        p f f")
    text = re.sub(r"\ndump .*|\ndump_modify .*|\nvariable\s+next_frame.*", "", text)
    (d / "chain.in").write_text(text)
    data = (d / "chain.data").read_text().replace(f"-1.0 {float(n)!r} xlo xhi", f"-0.5 {n - 0.5!r} xlo xhi")
    (d / "chain.data").write_text(data)
    t0 = time.perf_counter()
    subprocess.run([str(BIN / "lmp"), "-in", "chain.in", "-log", "lammps.log", "-screen", "none"], cwd=d, check=True)
    wall = time.perf_counter() - t0
    th = parse_log(d / "lammps.log")["thermo"]
    e = th["TotEng"] / th["TotEng"][0] - 1.0
    drift = np.polyfit(th["Step"], e, 1)[0] * 1e6
    print(
        f"ring of {n}, {steps:.3g} steps (omega t = {steps * 0.01:.3g}) in {wall:.1f} s: "
        f"max |E/E0 - 1| = {np.abs(e).max():.3g}, drift {drift:.2g} per 10^6 steps, "
        f"last {e[-1]:.3g}; bound (omega dt)^2 + 1e-3 = {0.01**2 + 1e-3:.3g}"
    )


def large(n=100_000, steps=2000) -> None:
    d = Path(tempfile.mkdtemp(prefix="large-"))
    scene = unit_scene(n, steps * 0.01)
    write_input_files({"name": "large", "scene": scene, "inputs_sha256": "bench"}, d)
    out = {}
    for label, launcher in (("serial", []), ("mpirun -np 2", [str(BIN / "mpirun"), "-np", "2"])):
        before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
        subprocess.run(
            [*launcher, str(BIN / "lmp"), "-in", "chain.in", "-log", "lammps.log", "-screen", "none"], cwd=d, check=True
        )
        rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
        log = (d / "lammps.log").read_text()
        info = parse_log(d / "lammps.log")
        mem = re.search(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes", log)
        out[label] = info["loop_s"]
        print(
            f"N = {n}, {steps} steps, {label}: {info['loop_s']:.2f} s loop = "
            f"{info['loop_s'] / info['atom_steps'] * 1e9:.1f} ns/atom-step; LAMMPS memory per rank "
            f"{mem.group(3) if mem else '?'} MB; peak RSS of a child process {max(rss, before) / 1024:.0f} MB"
        )
    print(f"speed-up of 2 ranks: {out['serial'] / out['mpirun -np 2']:.2f}")


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("steps", type=float, nargs="?", default=1e7, help="steps of the energy record, in [1, 10^9]")
    a = ap.parse_args()
    if not (1 <= a.steps <= 1e9 and float(a.steps).is_integer()):  # NaN and inf fail both
        ap.error(f"STEPS = {a.steps!r}: allowed a whole number in [1, 10^9]")
    ring(int(a.steps))
    large()
