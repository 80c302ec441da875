"""Reading a LAMMPS dump of the chain through MDAnalysis, at float64.

MDAnalysis holds coordinates and velocities as float32 (7 digits): absolute positions
near 10^3 d would keep only about 4 digits of a displacement of 0.01 d.  So the dump
carries the displacement ``ux`` from the lattice site (compute displace/atom) and the
velocity ``vx``; both are read as MDAnalysis *additional columns*, which it parses into
float64 arrays.  Its float32 ``positions`` are not used for any observable.
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import numpy as np

#: Significant digits every float of a dump must carry (lammps_inputs.chain.FULL_PRECISION).
FULL_DIGITS = 17
_FLOAT = re.compile(r"^[-+]?\d\.(\d+)e[-+]\d+$")


class DumpPrecisionError(ValueError):
    """The dump was written with fewer digits than a float64 needs."""


def check_full_precision(path: Path) -> None:
    """Refuse a dump whose floats were printed with fewer than FULL_DIGITS digits."""
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: ATOMS"):
                cols = line.split()[2:]
                row = f.readline().split()
                break
        else:
            raise DumpPrecisionError(f"{path}: no ATOMS section")
    for name, tok in zip(cols, row):
        if name == "id":
            continue
        m = _FLOAT.match(tok)
        if not m or len(m.group(1)) + 1 < FULL_DIGITS:
            raise DumpPrecisionError(
                f"{path}: column {name} holds {tok!r}, not a {FULL_DIGITS}-digit float; "
                f"write the dump with 'dump_modify format float %.16e'"
            )


def read_dump(path: Path) -> dict:
    """Steps, displacements ux and velocities vx (frames x atoms, sorted by id), float64.

    A ``.bin`` dump is read through analysis.reading.binary_dump's MDAnalysis reader (exact and
    fast); a text dump through MDAnalysis's LAMMPSDUMP reader, after its digits are checked.
    """
    import MDAnalysis as mda

    path = Path(path)
    if path.suffix == ".bin":
        from analysis.reading.binary_dump import binary_universe

        uni = binary_universe(path)
    else:
        check_full_precision(path)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # no masses/types/dt in a bare dump: none is used
            uni = mda.Universe(
                str(path), format="LAMMPSDUMP", topology_format="LAMMPSDUMP", additional_columns=["ux", "vx"]
            )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        nf, na = len(uni.trajectory), uni.atoms.n_atoms
        steps = np.empty(nf, dtype=np.int64)
        ux = np.empty((nf, na))
        vx = np.empty((nf, na))
        for i, ts in enumerate(uni.trajectory):
            steps[i] = ts.data["step"]
            ux[i] = ts.data["ux"]
            vx[i] = ts.data["vx"]
    return {"step": steps, "ux": ux, "vx": vx}
