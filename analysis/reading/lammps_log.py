"""What a LAMMPS log says about a run: version, atoms, steps, loop time, thermo table."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

_VERSION = re.compile(r"^LAMMPS \((.+)\)")
_LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def parse_log(path: Path) -> dict:
    """Version string, MPI ranks, steps, atoms, loop seconds and the thermo columns."""
    text = Path(path).read_text().splitlines()
    out = {"version": None, "procs": None, "steps": 0, "atoms": 0, "loop_s": 0.0, "thermo": {}}
    header, names, rows = None, [], []
    for line in text:
        if out["version"] is None and (m := _VERSION.match(line)):
            out["version"] = m.group(1)
        if m := _LOOP.match(line):
            out["loop_s"] += float(m.group(1))
            out["procs"] = int(m.group(2))
            out["steps"] += int(m.group(3))
            out["atoms"] = int(m.group(4))
            header = None
            continue
        parts = line.split()
        if parts[:1] == ["Step"]:
            header = names = parts
            continue
        if header and len(parts) == len(header):
            try:
                rows.append([float(p) for p in parts])
            except ValueError:
                header = None
    if rows:
        arr = np.array(rows)
        out["thermo"] = {name: arr[:, i] for i, name in enumerate(names)}
    out["atom_steps"] = out["steps"] * out["atoms"]
    return out
