"""Benchmark: LAMMPS throughput of the contact models, all in one run (ratios are robust).

    .venv/bin/python bench/contact_models.py [N] [STEPS]

Runs the same N-chain (default 20000 particles, 2000 steps, no dump) with
* bond: bond_style lepton, one-sided (the workflow's bond model),
* pair: pair_style harmonic/cut, one-sided (the workflow's pair model),
* two-sided: bond_style harmonic, the ceiling (cannot open, so it is not our physics),
and a few tunings of each: the neighbor skin and check cadence, atom_modify map, and
the OPENMP suffix (-sf omp).  Prints ns per atom-step and the ratio to the two-sided ceiling.
"""

import re
import subprocess
import sys
import tempfile
from pathlib import Path

from lammps_inputs.chain import unit_scene, write_input_files

BIN = Path(sys.executable).parent


def variant(base: str, model: str, tuning: str) -> str:
    text = base
    if model == "two-sided":
        text = re.sub(r"bond_style\s+lepton\n", "bond_style      harmonic\n", text)
        text = re.sub(r'bond_coeff\s+1 (\S+) ".*"', r"bond_coeff      1 0.5 \1", text)
    if tuning == "skin 1.0, check every 10":
        text = re.sub(r"neighbor\s+\S+ bin", "neighbor        1.0 bin", text)
        text = re.sub(r"neigh_modify\s+every \d+ delay 0 check \w+", "neigh_modify    every 10 delay 0 check yes", text)
    if tuning == "map hash":
        text = text.replace("atom_modify     map array", "atom_modify     map hash")
    # no trajectory in a throughput run
    text = re.sub(r"\ndump .*", "", text)
    text = re.sub(r"\ndump_modify .*", "", text)
    text = re.sub(r"\nvariable\s+next_frame.*", "", text)
    return text


def run(d: Path, text: str, extra=()) -> float:
    (d / "bench.in").write_text(text)
    subprocess.run(
        [str(BIN / "lmp"), "-in", "bench.in", "-log", "bench.log", "-screen", "none", *extra], cwd=d, check=True
    )
    log = (d / "bench.log").read_text()
    m = re.search(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", log)
    return float(m.group(1)) / (int(m.group(2)) * int(m.group(3))) * 1e9


def main(n=20000, steps=2000):
    work = Path(tempfile.mkdtemp(prefix="contact-"))
    rows = []
    for model in ("bond", "pair", "two-sided"):
        d = work / model
        scene = unit_scene(n, steps * 0.01, "pair" if model == "pair" else "bond")
        write_input_files({"name": "bench", "scene": scene, "inputs_sha256": "bench"}, d)
        base = (d / "chain.in").read_text()
        for tuning in ("as generated", "skin 1.0, check every 10", "map hash"):
            rows.append((model, tuning, run(d, variant(base, model, tuning))))
        try:
            rows.append(
                (
                    model,
                    "-sf omp (1 thread)",
                    run(d, variant(base, model, "as generated"), ("-sf", "omp", "-pk", "omp", "1")),
                )
            )
        except subprocess.CalledProcessError:
            rows.append((model, "-sf omp (1 thread)", float("nan")))
    ceiling = min(ns for m, t, ns in rows if m == "two-sided")
    print(f"N = {n}, {steps} steps, serial; ceiling = fastest two-sided = {ceiling:.1f} ns/atom-step")
    print(f"{'model':10s} {'tuning':26s} {'ns/atom-step':>12s} {'x ceiling':>10s}")
    for m, t, ns in rows:
        print(f"{m:10s} {t:26s} {ns:12.1f} {ns / ceiling:10.2f}")


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("n", type=int, nargs="?", default=20000, help="particles, in [2, 10^6]")
    ap.add_argument("steps", type=int, nargs="?", default=2000, help="steps, in [1, 10^7]")
    a = ap.parse_args()
    if not (2 <= a.n <= 10**6 and 1 <= a.steps <= 10**7):
        ap.error(f"N = {a.n}, STEPS = {a.steps}: allowed N in [2, 10^6], STEPS in [1, 10^7]")
    main(a.n, a.steps)
