"""LAMMPS binary dumps (``dump custom`` to a ``.bin`` file), read exactly and fast.

A binary dump stores every per-atom value as a float64, so no digit is lost on the way
(a text dump keeps only what its format prints, 6 digits by default).  The layout is
the one of LAMMPS's tools/binary2txt.cpp (format revision 2, bigint = int64):

    [bigint -len, char magic[len] = "DUMPCUSTOM", int endian, int revision]   (new format)
    bigint ntimestep, bigint natoms, int triclinic, int boundary[6],
    double box[6] (+3 tilts if triclinic), int size_one,
    [int len, char units[len], char time_flag, (double time), int len, char columns[len]]
    int nchunk, then nchunk times: int n, double values[n]

:class:`BinaryDumpReader` makes it an MDAnalysis trajectory format (``LAMMPSBIN``), so
that MDAnalysis stays the trajectory interface: its float32 ``positions`` serve
selections and plots, while every column is in ``ts.data`` at float64.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

MAGIC = b"DUMPCUSTOM"


class BinaryDumpError(ValueError):
    """The file is not a LAMMPS binary dump this reader understands."""


def parse_binary_dump(path: Path) -> dict:
    """Every frame of a binary dump: steps (F,), columns (names), values (F, N, ncol), float64.

    Rows are sorted by atom id when the dump has an ``id`` column.
    """
    buf = Path(path).read_bytes()
    pos, steps, frames, columns = 0, [], [], None  # frames: views into buf, no copy
    u8, i4 = struct.Struct("<q"), struct.Struct("<i")
    while pos < len(buf):
        start = pos
        try:
            (step,) = u8.unpack_from(buf, pos)
            pos += 8
            revision = 1
            if step < 0:
                magic = buf[pos : pos - step]
                pos += -step
                if magic != MAGIC:
                    raise BinaryDumpError(f"{path}: magic string {magic!r}, expected {MAGIC!r}")
                _, revision = struct.unpack_from("<ii", buf, pos)
                pos += 8
                (step,) = u8.unpack_from(buf, pos)
                pos += 8
            natoms, triclinic = struct.unpack_from("<qi", buf, pos)
            pos += 12 + 24 + 8 * (9 if triclinic else 6)
            (size_one,) = i4.unpack_from(buf, pos)
            pos += 4
            if revision > 1:
                (n,) = i4.unpack_from(buf, pos)
                pos += 4 + n
                flag = buf[pos]
                pos += 1 + (8 if flag else 0)
                (n,) = i4.unpack_from(buf, pos)
                columns = buf[pos + 4 : pos + 4 + n].decode().split()
                pos += 4 + n
            (nchunk,) = i4.unpack_from(buf, pos)
            pos += 4
            chunks = []
            for _ in range(nchunk):
                (n,) = i4.unpack_from(buf, pos)
                chunks.append(np.frombuffer(buf, dtype="<f8", count=n, offset=pos + 4))
                pos += 4 + 8 * n
            values = np.concatenate(chunks).reshape(natoms, size_one) if chunks else np.zeros((0, size_one))
            steps.append(step)
            frames.append(values)
        except BinaryDumpError:
            raise
        except (struct.error, ValueError) as e:
            raise BinaryDumpError(
                f"{path}: cut inside frame {len(frames) + 1} (byte {start} of {len(buf)}): "
                f"{e}; the run did not finish writing it, delete the dump and rerun"
            ) from None
    if not frames:
        raise BinaryDumpError(f"{path}: no frame")
    columns = columns or [f"c{i}" for i in range(frames[0].shape[1])]
    data = np.stack(frames)
    if "id" in columns:
        ids = data[:, :, columns.index("id")]
        if not np.all(ids[:, 1:] > ids[:, :-1]):  # 'dump_modify sort id' makes this a no-op
            order = np.argsort(ids, axis=1, kind="stable")
            data = np.take_along_axis(data, order[:, :, None], axis=1)
    return {"step": np.array(steps, dtype=np.int64), "columns": columns, "values": data}


def _reader_class():
    """The MDAnalysis reader, built on first use so that importing this module stays cheap."""
    from MDAnalysis.coordinates import base

    class BinaryDumpReader(base.ReaderBase):
        """MDAnalysis reader for LAMMPS binary dumps (format ``LAMMPSBIN``)."""

        format = "LAMMPSBIN"
        units = {"time": None, "length": None, "velocity": None}

        def __init__(self, filename, parsed=None, **kwargs):
            super().__init__(filename, **kwargs)
            self._dump = parsed if parsed is not None else parse_binary_dump(filename)
            cols = self._dump["columns"]
            self.n_atoms = self._dump["values"].shape[1]
            self._xyz = [cols.index(c) for c in ("x", "y", "z")] if {"x", "y", "z"} <= set(cols) else None
            self.ts = self._Timestep(self.n_atoms, velocities="vx" in cols, **self._ts_kwargs)
            self._read_frame(0)

        @property
        def n_frames(self):
            return self._dump["values"].shape[0]

        def _read_frame(self, frame):
            if frame >= self.n_frames:
                raise OSError
            vals = self._dump["values"][frame]
            self.ts.frame = frame
            self.ts.data["step"] = int(self._dump["step"][frame])
            for i, c in enumerate(self._dump["columns"]):
                self.ts.data[c] = vals[:, i]
            if self._xyz:
                self.ts.positions = vals[:, self._xyz]
            return self.ts

        def _read_next_timestep(self, ts=None):
            return self._read_frame(self.ts.frame + 1)

        def _reopen(self):
            self.ts.frame = -1

        def close(self):
            pass

    return BinaryDumpReader


def binary_universe(path: Path):
    """An MDAnalysis Universe over a binary dump (one atom type, no bonds)."""
    import MDAnalysis as mda

    reader = _reader_class()(str(path), parsed=parse_binary_dump(path))
    uni = mda.Universe.empty(reader.n_atoms, trajectory=False)
    uni.trajectory = reader
    return uni
