"""The HDF5 records of the runs (h5py): float64 time series with units and provenance.

A scene's runs at one spacing are one file, ``results/{scene}/records_{spacing}.h5``, and a
tradeoff case's runs at every step one file, ``results/tradeoff/{case}/records.h5``: one group
per run, named after its run directory (``n840_dt``, ``dt0.01``), each laid out as:

* ``time`` (frames,)            units 1/omega
* ``displacement`` (frames, N)  units v0/omega, from the lattice site
* ``velocity`` (frames, N)      units v0
* ``thermo/`` time, forward_momentum (m v0), forward_kinetic_energy (E0 = m v0^2/2),
  total_energy (E0): scalars LAMMPS reduced every thermo row
* attributes: the scene (JSON), its name and config hash, the physical k, m, d, v0 and
  omega in lj units, the LAMMPS version, the sha256 of the generated input, the cost
  (LAMMPS's loop seconds ``loop_s``; atom-steps; MPI
  ranks) and the energy drift of the run (analysis.reading.conversion makes the record), and
  ``datasets``: the paths of the group's datasets, so that one removed or added is named.

Every dataset carries the sha256 of its values and every group that of its attributes; a
reader checks both (a damaged record raises CorruptRecordError naming the file).
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
from pathlib import Path

import h5py
import numpy as np

from analysis.records.files import atomic, not_a_regular_file

UNITS = {"time": "1/omega", "displacement": "v0/omega", "velocity": "v0"}
THERMO_UNITS = {
    "time": "1/omega",
    "forward_momentum": "m v0",
    "forward_kinetic_energy": "E0 = m v0^2/2",
    "total_energy": "E0 = m v0^2/2",
}


class RejectedRunError(RuntimeError):
    """A run's dump and log were refused and removed, so that the next run simulates it again."""


class CorruptRecordError(RuntimeError):
    """An HDF5 record cannot be read or fails its checksums (a cut or damaged file): ``path``."""

    def __init__(self, path, why: str):
        self.path = Path(path)
        super().__init__(f"{path}: {why}")

    @property
    def errors(self) -> list[CorruptRecordError]:
        """The refused records: this one (CorruptRecordsError holds several)."""
        return [self]


class CorruptRecordsError(RuntimeError):
    """Several records of one job refused (each a CorruptRecordError): all of them are named and
    removed at once, so that one run rebuilds every one."""

    def __init__(self, errors: list[CorruptRecordError]):
        self.errors = errors
        super().__init__("\n".join(map(str, errors)))


def read_each(paths, read) -> list:
    """``read(path)`` of every path, in order; the ones refused are collected, not the first alone
    (CorruptRecordsError of them all)."""
    out, errors = [], []
    for p in paths:
        try:
            out.append(read(Path(p)))
        except CorruptRecordError as e:
            errors.append(e)
    if errors:
        raise CorruptRecordsError(errors)
    return out


def check_provenance(path, found: dict[str, str], expected: dict[str, str] | None) -> None:
    """Raise CorruptRecordError unless the file's runs are exactly those the current config gives:
    ``found`` and ``expected`` map each group (a run; "" a window file's root) to its inputs_sha256
    (pipeline.runs.inputs_hash).  A file copied from another place, spacing or config is named,
    and removed like a damaged one, instead of being believed."""
    if expected is None:
        return
    if set(found) != set(expected):
        raise CorruptRecordError(
            path,
            f"holds the runs {sorted(found)} where its place holds {sorted(expected)} "
            "(a file of another place, spacing or config)",
        )
    stale = [g for g in expected if found[g] != expected[g]]
    if stale:
        g = stale[0]
        if found[g] is None:
            raise CorruptRecordError(
                path, f"{'run ' + g if g else 'its run'} carries no inputs sha256 (a file of an older workflow)"
            )
        raise CorruptRecordError(
            path,
            f"{'run ' + g if g else 'its run'} was made from other inputs (inputs sha256 {str(found[g])[:12]}...) "
            f"than the current config gives ({expected[g][:12]}...): a file of another config or place",
        )


def array_digest(values: np.ndarray) -> str:
    """sha256 of an array's float64 bytes in C order, with its shape: what a stored array must match."""
    a = np.ascontiguousarray(values, dtype=np.float64)
    return hashlib.sha256(repr(a.shape).encode() + a.tobytes()).hexdigest()


def _attrs_digest(attrs: dict) -> str:
    """sha256 of a record's attributes as stored (strings and numbers), in key order."""
    items = sorted((k, v if isinstance(v, str) else repr(v)) for k, v in attrs.items() if k != "attrs_sha256")
    return hashlib.sha256(json.dumps(items).encode()).hexdigest()


def _write_h5(out: Path, groups: dict) -> None:
    """Write groups {name: (datasets, attrs)} ("" the file's root), each of float64 datasets
    {name: (values, units)} and attributes, atomically: a failed write never replaces an existing
    file.  Every dataset carries the sha256 of its values and every group that of its attributes,
    verified on every read (_verified, _attrs): a flipped bit anywhere in a stored number is
    caught, not used."""
    # track_order: the runs read back in the order they were written (chain lengths ascending).
    with atomic(out) as tmp, h5py.File(tmp, "w", track_order=True) as f:
        for group_name, (datasets, attrs) in groups.items():
            g = f.require_group(group_name) if group_name else f
            for name, (values, units) in datasets.items():
                a = np.asarray(values, dtype=np.float64)
                ds = g.create_dataset(name, data=a)
                ds.attrs["units"] = units
                ds.attrs["sha256"] = array_digest(a)
            # The group's datasets by name, among its checksummed attributes: one gone is named on reading.
            attrs = {**attrs, DATASETS: sorted(datasets)}
            stored = {key: json.dumps(val) if isinstance(val, (dict, list)) else val for key, val in attrs.items()}
            for key, val in stored.items():
                g.attrs[key] = val
            g.attrs["attrs_sha256"] = _attrs_digest({k: _attr_value(g.attrs[k]) for k in stored})


#: The attribute that lists a group's datasets (each path below the group).
DATASETS = "datasets"


def _listed(attrs: dict, found, path: Path, where: str = "") -> dict:
    """``attrs`` without DATASETS, after checking that the datasets ``found`` are those it lists: a
    dataset removed from a record (or one added) is a damaged record, not a run without it."""
    listed = attrs.pop(DATASETS, None)
    if not isinstance(listed, list):
        raise CorruptRecordError(
            path, f"{where or '/'} lists none of its datasets (a damaged record or an earlier layout)"
        )
    missing, extra = sorted(set(listed) - set(found)), sorted(set(found) - set(listed))
    if missing or extra:
        what = "; ".join(
            x for x in (missing and f"{', '.join(missing)} missing", extra and f"{', '.join(extra)} not its own") if x
        )
        raise CorruptRecordError(path, f"{where or '/'}: {what} (an incomplete record)")
    return attrs


def _datasets_below(group) -> list[str]:
    """The path below ``group`` of every dataset stored in it (hard links only: a soft or external
    link is the readers' to refuse)."""
    found = []
    group.visititems(lambda name, obj: found.append(name) if isinstance(obj, h5py.Dataset) else None)
    return found


def _attr_value(val):
    return val.item() if hasattr(val, "item") else val


def _verified(ds, path: Path) -> np.ndarray:
    """A dataset's values, after checking them against the sha256 stored with them."""
    values = ds[()]
    if array_digest(values) != ds.attrs.get("sha256"):
        raise CorruptRecordError(path, f"dataset {ds.name} does not match its checksum (a damaged record)")
    return values


def _run_datasets(data: dict) -> dict:
    datasets = {name: (data[name], UNITS[name]) for name in ("time", "displacement", "velocity")}
    datasets.update({f"thermo/{name}": (values, THERMO_UNITS[name]) for name, values in data.get("thermo", {}).items()})
    return datasets


def write_run_records(out: Path, runs: dict) -> None:
    """Write the records of LAMMPS runs {group name: (data, attrs)} into one file (layout in the
    module docstring)."""
    _write_h5(out, {name: (_run_datasets(data), attrs) for name, (data, attrs) in runs.items()})


def _open(path: Path):
    """Open an HDF5 record, or name the file that cannot be read: a path that is no regular file
    (a link, a directory, a pipe) is refused by lstat before HDF5 opens anything."""
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        # Its job made it and Snakemake found it: gone since, removed by another job that read it
        # at the same time and refused it (each names why in its own log), or by a hand.
        raise CorruptRecordError(
            path,
            "no such file when this job opened it (a job that read it at the same time may have refused it: "
            "see the logs)",
        ) from None
    except OSError as e:
        raise CorruptRecordError(path, f"not a readable HDF5 record ({e.strerror})") from None
    if not stat.S_ISREG(mode):
        what = "a symbolic link" if stat.S_ISLNK(mode) else not_a_regular_file(path)
        raise CorruptRecordError(path, f"{what} where a records file belongs")
    try:
        return h5py.File(path, "r")
    except OSError as e:
        raise CorruptRecordError(path, f"not a readable HDF5 record ({e})") from None


def _member(parent, name: str, kind, path: Path):
    """``parent[name]`` when it is what a record holds there, a group or a dataset (``kind``) stored
    in this file: a soft or external link is refused before it is followed (h5py would open the
    file it names, wherever it is), and so is a dataset whose values live in another file (external
    storage, a virtual dataset)."""
    where = f"{parent.name.rstrip('/')}/{name}"
    link = parent.get(name, getlink=True)
    if link is None:
        raise CorruptRecordError(path, f"{where} is missing (an incomplete record)")
    if isinstance(link, h5py.ExternalLink):
        raise CorruptRecordError(path, f"{where} is an external link to {link.filename}:{link.path}, not stored here")
    if not isinstance(link, h5py.HardLink):
        raise CorruptRecordError(path, f"{where} is a soft link to {link.path}, not stored here")
    obj = parent[name]
    if not isinstance(obj, kind):
        want = "group" if kind is h5py.Group else "dataset"
        raise CorruptRecordError(path, f"{where} is a {type(obj).__name__} where a {want} belongs")
    if kind is h5py.Dataset and (obj.is_virtual or obj.external):
        raise CorruptRecordError(path, f"{where} reads its values from another file, not stored here")
    return obj


def _members(group, kind, path: Path) -> dict:
    """Every member of a group, each checked by _member to be a ``kind`` stored in this file."""
    return {name: _member(group, name, kind, path) for name in group}


def read_runs(path: Path, expect: dict[str, str] | None = None) -> dict:
    """Every run of a records file, {group name: record}: datasets as float64 arrays, checked
    against their checksums, and attributes decoded (JSON ones into dicts); with ``expect``
    ({group: inputs_sha256}), checked to be exactly those runs (check_provenance)."""
    try:
        with _open(path) as f:
            runs = {name: _read_run_group(g, path) for name, g in _members(f, h5py.Group, path).items()}
    except CorruptRecordError:
        raise
    except Exception as e:  # a damaged file fails in h5py in many ways: each means the same
        raise CorruptRecordError(path, f"an incomplete record ({type(e).__name__}: {e})") from None
    check_provenance(path, {g: r["attrs"].get("inputs_sha256") for g, r in runs.items()}, expect)
    return runs


def _read_run_group(g, path: Path) -> dict:
    datasets = {name: _member(g, name, h5py.Dataset, path) for name in ("time", "displacement", "velocity")}
    run = {name: _verified(ds, path) for name, ds in datasets.items()}
    run["units"] = {name: ds.attrs["units"] for name, ds in datasets.items()}
    stored = g.get("thermo", getlink=True) is not None  # "in" would follow a link to see its target
    thermo = _members(_member(g, "thermo", h5py.Group, path), h5py.Dataset, path) if stored else {}
    run["thermo"] = {name: _verified(ds, path) for name, ds in thermo.items()}
    run["attrs"] = _listed(_attrs(g, path), _datasets_below(g), path, g.name)
    return run


def records_of(paths, expect: dict | None = None) -> list[dict]:
    """The run records of records files, file by file, in each file's group order; ``expect``
    ({path: {group: inputs_sha256}}) checks each file's provenance (check_provenance)."""
    files = read_each(paths, lambda p: read_runs(p, None if expect is None else expect[str(p)]))
    return [rec for runs in files for rec in runs.values()]


def _attrs(f, path: Path) -> dict:
    """A group's attributes, checked against their sha256, JSON ones decoded into dicts and lists."""
    raw = {key: _attr_value(val) for key, val in f.attrs.items() if key != "attrs_sha256"}
    if _attrs_digest(raw) != f.attrs.get("attrs_sha256"):
        raise CorruptRecordError(path, "its attributes do not match their checksum (a damaged record)")
    attrs = {}
    for key, val in raw.items():
        if isinstance(val, str) and val[:1] in "{[":
            try:
                val = json.loads(val)
            except json.JSONDecodeError as e:
                raise CorruptRecordError(path, f"attribute {key} is not valid JSON ({e})") from None
        attrs[key] = val
    return attrs


#: Datasets of a window record (lammps_inputs.window.WindowResult) and their units.
WINDOW_UNITS = {
    "rebound/velocity": "v0",
    "rebound/retire_time": "1/omega",
    "rebound/displacement": "v0/omega",
    "rebound/detach_lo": "1/omega",
    "rebound/detach_hi": "1/omega",
    "samples/time": "1/omega",
    "samples/peak": "v0",
    "samples/crest": "particle number",
    "samples/rear": "particle number",
    "samples/front": "particle number",
    "samples/energy_ratio": "1 (kinetic over potential)",
    "samples/forward_momentum": "m v0",
    "samples/forward_kinetic_energy": "E0 = m v0^2/2",
    "profile/first": "particle number",
    "profile/count": "particles",
    "profile/velocity": "v0",
    "final/id": "particle number",
    "final/displacement": "v0/omega",
    "final/velocity": "v0",
    "atoms/time": "1/omega",
    "atoms/count": "atoms",
}


def write_window(out: Path, result, attrs: dict) -> None:
    """The HDF5 record of one moving-window run (lammps_inputs.window), written atomically."""
    samples = [s for s in result.samples if "peak" in s]
    br = np.asarray(result.detach_brackets, float).reshape(-1, 2)
    data = {
        "rebound/velocity": result.rebound_velocities,
        "rebound/retire_time": result.retire_times,
        "rebound/displacement": result.retire_positions,
        "rebound/detach_lo": br[:, 0],
        "rebound/detach_hi": br[:, 1],
        "final/id": result.final_ids,
        "final/displacement": result.final_displacement,
        "final/velocity": result.final_velocity,
        "atoms/time": [a[0] for a in result.atoms_over_time],
        "atoms/count": [a[1] for a in result.atoms_over_time],
    }
    for name in (
        "time",
        "peak",
        "crest",
        "rear",
        "front",
        "energy_ratio",
        "forward_momentum",
        "forward_kinetic_energy",
    ):
        data[f"samples/{name}"] = [s[name] for s in samples]
    # Each sample's velocity profile, one after the other: its first particle and its length.
    data["profile/first"] = [s["profile_first"] for s in samples]
    data["profile/count"] = [len(s["profile"]) for s in samples]
    data["profile/velocity"] = np.concatenate([s["profile"] for s in samples]) if samples else []
    _write_h5(out, {"": ({name: (values, WINDOW_UNITS[name]) for name, values in data.items()}, attrs)})


def read_window(path: Path, expect: dict[str, str] | None = None) -> dict:
    """A window record: {"rebound": {...}, "samples": {...}, "profile": {...}, "final": {...},
    "atoms": {...}, "attrs"}; ``expect`` ({"": inputs_sha256}) checks its provenance."""
    rec = {}
    try:
        with _open(path) as f:
            for group in ("rebound", "samples", "profile", "final", "atoms"):
                members = _members(_member(f, group, h5py.Group, path), h5py.Dataset, path)
                rec[group] = {name: _verified(ds, path) for name, ds in members.items()}
            rec["attrs"] = _listed(_attrs(f, path), _datasets_below(f), path)
    except CorruptRecordError:
        raise
    except Exception as e:  # as in read_runs
        raise CorruptRecordError(path, f"an incomplete record ({type(e).__name__}: {e})") from None
    check_provenance(path, {"": rec["attrs"].get("inputs_sha256")}, expect)
    return rec


def sample_profiles(rec: dict) -> list[tuple[float, np.ndarray, np.ndarray]]:
    """(omega t, particle numbers, velocities) of each pulse sample of a window record."""
    s, p = rec["samples"], rec["profile"]
    ends = np.cumsum(p["count"]).astype(int)
    out = []
    for t, first, count, end in zip(s["time"], p["first"], p["count"], ends):
        count = int(count)
        out.append((float(t), first + np.arange(count, dtype=float), p["velocity"][end - count : end]))
    return out
