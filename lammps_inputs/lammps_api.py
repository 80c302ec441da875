"""The one place that makes ``from lammps import lammps`` work in this venv.

The PyPI lammps wheel links against libmpi.so.12, which the mpich wheel installs in
the venv's lib/ directory; the dynamic loader does not look there.  Loading it first,
with RTLD_GLOBAL, lets the lammps module find it.  The ``lmp`` console script needs
nothing: it sets its own library path.
"""

from __future__ import annotations

import ctypes
import sys
from pathlib import Path

_MPI = Path(sys.prefix) / "lib" / "libmpi.so.12"
if _MPI.exists():
    ctypes.CDLL(str(_MPI), mode=ctypes.RTLD_GLOBAL)

from lammps import lammps  # noqa: E402

__all__ = ["lammps"]
