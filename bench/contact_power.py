"""Benchmark: the cost of the contact k delta^alpha (pair_style lepton) against harmonic/cut.

    .venv/bin/python bench/contact_power.py [STEPS]

Runs the impact on chains of 130 (the hertz scene's), 2000 and 20000 particles for STEPS steps
(default 2000, no dump) with the workflow's own inputs (lammps_inputs.chain): harmonic/cut at
alpha = 1 and pair lepton at alpha = 3/2 and 2, and prints the LAMMPS loop's ns per atom-step and
ms per step of each.  Lepton's cost is mostly a fixed time per step, whatever the chain, so its
cost per atom-step falls with N; the scenes' step count, not their atoms, sets their cost.
"""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
from pathlib import Path

from lammps_inputs.chain import unit_scene, write_input_files

BIN = Path(sys.executable).parent
LAWS = {"harmonic/cut": 1.0, "lepton, alpha = 3/2": 1.5, "lepton, alpha = 2": 2.0}
CHAINS = (130, 2000, 20000)


def loop_time(d: Path, n: int, steps: int, alpha: float) -> float:
    """LAMMPS's loop seconds for ``steps`` steps of the n-chain's impact, without its trajectory."""
    scene = unit_scene(n, steps * 0.05, omega_dt=0.05, contact_exponent=alpha)
    write_input_files({"name": "bench", "spacing": "dt", "scene": scene, "inputs_sha256": "bench"}, d)
    text = (d / "chain.in").read_text()
    text = re.sub(r"\n(dump|dump_modify|variable\s+next_frame) .*", "", text)  # no trajectory
    (d / "bench.in").write_text(text)
    cmd = [str(BIN / "lmp"), "-in", "bench.in", "-log", "bench.log", "-screen", "none"]
    subprocess.run(cmd, cwd=d, check=True)
    return float(re.search(r"Loop time of (\S+)", (d / "bench.log").read_text()).group(1))


def main(steps: int = 2000) -> None:
    work = Path(tempfile.mkdtemp(prefix="contact-power-"))
    print(f"{steps} steps each, serial; the LAMMPS loop only")
    print(f"{'contact':22s} {'N':>6s} {'ns/atom-step':>13s} {'ms/step':>8s}")
    for name, alpha in LAWS.items():
        for n in CHAINS:
            d = work / f"{alpha}-{n}"
            s = loop_time(d, n, steps, alpha)
            print(f"{name:22s} {n:6d} {s / (n * steps) * 1e9:13.1f} {s / steps * 1e3:8.3f}")


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("steps", type=int, nargs="?", default=2000, help="steps of each run, in [1, 10^6]")
    a = ap.parse_args()
    if not 1 <= a.steps <= 10**6:
        ap.error(f"STEPS = {a.steps}: allowed range [1, 10^6]")
    main(a.steps)
