"""The sha256 of every result a job of this work directory made, recorded when each run ends, so
that the preflight can name a result that no run recorded, or that changed since one did (a file
copied from another run or config, cut, or edited, whatever its time stamp), and remove it, for
the run to make it again.

A result is a job's output by its kind: a JSON file, a figure, the report's text, anywhere under
results/ but in a run directory's own files (each run's scene.json), the logs and benchmarks, and
a preset's work directory (which keeps its own manifest).  The records files (``.h5``) are left
out: each carries its own checksums, which their reader and the preflight verify.

Nothing is believed that no run recorded: a result without an entry (made by a run killed before
its end, or copied in), and every result where the manifest is missing or unreadable, is removed
and made again.  A result changed after its job ended, while the run went on (its time later than
the end Snakemake recorded for the job), is not recorded either.
"""

from __future__ import annotations

import fcntl
import json
import os
import stat
from contextlib import contextmanager
from pathlib import Path

from analysis.paths import PRESETS_DIR, RESULTS
from analysis.reading.conversion import sha256_of
from analysis.records.files import remove_stored, stored_path_problem, write_json, write_text
from lammps_inputs.chain import RUN_META

#: Where a work directory keeps its manifest: {results path: sha256}, beside Snakemake's own records.
MANIFEST = ".snakemake/gcv/manifest.json"

#: The kinds of file a job makes, as its output, besides the records.
RESULT_SUFFIXES = (".json", ".png", ".md", ".rst")
#: Files and folders under results/ that no job declares as its output: each run's description
#: (lammps_inputs writes it beside the run's dump), the logs, the benchmarks.
NOT_RESULTS = {RUN_META}
NOT_RESULT_DIRS = {"logs", "bench"}


def recorded(rel: str) -> bool:
    """Whether ``rel`` (a path relative to the work directory, as written: no ``..``, nothing to
    normalise) names a result the manifest keeps the sha256 of."""
    if not isinstance(rel, str) or os.path.isabs(rel) or os.path.normpath(rel) != rel:
        return False
    parts = Path(rel).parts
    if parts[:1] != (RESULTS,) or rel.startswith(PRESETS_DIR + "/") or len(parts) < 2:
        return False
    return rel.endswith(RESULT_SUFFIXES) and parts[-1] not in NOT_RESULTS and not NOT_RESULT_DIRS & set(parts[1:-1])


def result_files(workdir: Path) -> list[str]:
    """Every result under the work directory's results/ (``recorded``), found without following a
    link: a link or a pipe at a result's path is listed too, for the preflight's path checks to
    name (a directory there is walked into; the check of each stored path names it)."""
    workdir = Path(workdir)
    out = []
    top = workdir / RESULTS
    if top.is_symlink() or not top.is_dir():
        return out
    for root, dirs, files in os.walk(top):  # links to directories are listed in dirs, not entered
        here = Path(root).relative_to(workdir).as_posix()
        if here == PRESETS_DIR or Path(here).name in NOT_RESULT_DIRS:
            dirs[:] = []
            continue
        for name in dirs + files:
            rel = f"{here}/{name}"
            if recorded(rel) and (name in files or os.path.islink(workdir / rel)):
                out.append(rel)
    return sorted(out)


def _regular(path: Path) -> bool:
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except OSError:
        return False


def _load(workdir: Path) -> tuple[dict[str, str] | None, str]:
    """(the manifest's entries of results, "") where it reads as one, else (None, why not): missing,
    no regular file of the work directory (looked at by lstat alone, never opened: a pipe would
    block), or no JSON object of results to sha256s.  One read of the file either way."""
    offender, why = stored_path_problem(workdir, MANIFEST)
    if offender is not None:
        return None, f"{os.path.relpath(offender, workdir)}: {why}"
    path = Path(workdir) / MANIFEST
    if not path.exists():
        return None, f"{MANIFEST}: missing"
    try:
        content = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        return None, f"{MANIFEST}: not valid JSON ({e})"
    except RecursionError:  # the parser recurses once per level of nesting
        return None, f"{MANIFEST}: not valid JSON (nested too deep to be read)"
    if not (isinstance(content, dict) and all(isinstance(v, str) for v in content.values())):
        return None, f"{MANIFEST}: not a mapping of results to sha256s"
    return {rel: sha for rel, sha in content.items() if recorded(rel)}, ""


def read_manifest(workdir: Path) -> dict[str, str] | None:
    """The work directory's manifest, its entries of results alone; None where it cannot be read
    (_load says why)."""
    return _load(workdir)[0]


def _clear_the_way(workdir: Path) -> None:
    """Remove what stands where the manifest goes and is no regular file of the work directory (a
    directory, a pipe, a link out of it), so that it is written as a file of its own."""
    offender, _ = stored_path_problem(workdir, MANIFEST)
    if offender is not None:
        remove_stored(offender)
    (Path(workdir) / MANIFEST).parent.mkdir(parents=True, exist_ok=True)


def clear_manifest(workdir: Path) -> None:
    """Remove the manifest (so that the next preflight believes no result), never through a link
    out of the work directory: a link there is removed itself."""
    offender, _ = stored_path_problem(workdir, MANIFEST)
    remove_stored(offender if offender is not None else Path(workdir) / MANIFEST)


@contextmanager
def _held(workdir: Path):
    """The manifest's own lock, held while it is read, merged and written again: two runs that
    share a work directory (Snakemake allows it where their outputs differ) and end together keep
    both their entries."""
    _clear_the_way(workdir)
    lock = Path(workdir) / (MANIFEST + ".lock")
    lock.parent.mkdir(parents=True, exist_ok=True)
    if lock.is_symlink():  # the lock is a file of the work directory's own: never one a link leads to
        lock.unlink()
    with os.fdopen(os.open(lock, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644), "r+") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def _write(workdir: Path, manifest: dict) -> None:
    write_json(Path(workdir) / MANIFEST, dict(sorted(manifest.items())))


#: How much later than its job's end a result's time may be and still be the job's (the file
#: system's and Snakemake's clocks are one: this is the float's round-off of a time stamp).
SAME_TIME_S = 1e-3


def record_made(workdir: Path, made) -> int:
    """Add to the manifest the sha256 of each result in ``made`` (paths relative to the work
    directory, the outputs of the jobs this run finished), and drop the entries of results that are
    gone; the entries of results this run did not make stay as they were (none where the manifest
    could not be read: those results are then made again).  ``made`` as ``finished_outputs`` gives
    it, {path: the time its job ended}: a result changed since then (an edit while the run went on)
    is not the job's, and gets no entry, so that the next preflight removes it.  Returns how many
    were hashed."""
    workdir = Path(workdir)
    ended = made if isinstance(made, dict) else {}
    with _held(workdir):
        manifest = read_manifest(workdir) or {}
        hashed = 0
        for rel in sorted({os.path.normpath(str(p)) for p in made}):
            if not recorded(rel) or not _regular(workdir / rel) or stored_path_problem(workdir, rel)[0]:
                continue
            end = ended.get(rel)
            if end is not None and os.stat(workdir / rel).st_mtime > end + SAME_TIME_S:
                manifest.pop(rel, None)  # changed after its job ended: no run made it as it is
                continue
            manifest[rel] = sha256_of(workdir / rel)
            hashed += 1
        _write(workdir, {rel: sha for rel, sha in manifest.items() if _regular(workdir / rel)})
    return hashed


def unverified_results(workdir: Path) -> list[tuple[str, str]]:
    """(path, why) of each result of the work directory that no run of it recorded as it is now: one
    without an entry (made by a run killed before its end, or copied in), one whose sha256 is not
    the one recorded (copied from another run or config, cut, or edited, or made again by a killed
    run), and every one where the manifest cannot be read.  A path that is no regular file is
    listed too, for the preflight's path checks to name."""
    workdir = Path(workdir)
    files = result_files(workdir)
    if not files:
        return []
    manifest, problem = _load(workdir)
    if manifest is None:
        why = f"no run of this work directory recorded it ({problem}: the results' manifest)"
        return [(rel, why) for rel in files]
    out = []
    for rel in files:
        if not _regular(workdir / rel):  # a link, a pipe, a directory: the preflight's path checks name it
            out.append((rel, "a link or no regular file where a result belongs"))
        elif rel not in manifest:
            out.append(
                (rel, "no run of this work directory recorded it (made by a run killed before its end, or copied in)")
            )
        elif sha256_of(workdir / rel) != manifest[rel]:
            out.append(
                (
                    rel,
                    "changed since the run of this work directory that made it recorded it (its sha256 is not the "
                    "one recorded: copied from another run or config, cut, edited, or made again by a killed run)",
                )
            )
    return out


def finished_outputs(workflow) -> dict[str, float | None]:
    """{output: when its job ended} of the jobs this Snakemake run finished (a DAG marks finished
    only the jobs it ran), read in the Snakefile's onsuccess and onerror, which a run with nothing
    to do never reaches: with --keep-going, those that finished before or beside a failure count
    too.  The end is Snakemake's metadata of the output (the time it stamps it with when the job
    finishes), read by Snakemake's own file object (``job.output``'s, not a path); None without one."""
    out = {}
    for job in workflow.dag.finished_jobs:
        for f in job.output:
            try:
                end = workflow.persistence.metadata(f).get("endtime")
            except Exception:  # noqa: BLE001 (a record Snakemake cannot read: the result is hashed as it is)
                end = None
            out[os.path.normpath(str(f))] = float(end) if isinstance(end, (int, float)) else None
    return out


def adopt(workdir: Path, shared) -> list[str]:
    """A preset's run starts from this run's results that it would make again from the same inputs
    (rules/presets.smk, shared_results): each copied into the preset's work directory ``workdir``
    with its time where the copy there differs (an equal one is left as it is, so that nothing
    downstream of it looks stale), and recorded in that directory's manifest (a records file
    carries its own checksums), so that its preflight believes it as a result of its own.  Returns
    the paths copied."""
    workdir = Path(workdir)
    with _held(workdir):
        return _adopt(workdir, shared)


def _adopt(workdir: Path, shared) -> list[str]:
    import shutil

    manifest = read_manifest(workdir) or {}
    copied = []
    for rel in shared:
        rel = os.path.normpath(str(rel))
        if os.path.isabs(rel) or Path(rel).parts[:1] != (RESULTS,):
            raise ValueError(f"{rel}: not a file of results/ a preset's run can start from")
        dest = workdir / rel
        offender, _ = stored_path_problem(workdir, rel)
        if offender is not None:
            remove_stored(offender)
        sha = sha256_of(rel)
        if not (_regular(dest) and sha256_of(dest) == sha):
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(rel, dest)
            copied.append(rel)
        if recorded(rel):  # a records file carries its own checksums
            manifest[rel] = sha
    _write(workdir, manifest)
    return copied


def write_preset_config(workdir: Path, text: str) -> Path:
    """A preset's config, ``text`` (JSON), as ``workdir``/config.json, written atomically: a link,
    a pipe or a directory at its path is removed first (never written through, never waited on)."""
    path = Path(workdir) / "config.json"
    if os.path.lexists(path) and not _regular(path):
        remove_stored(path)
    json.loads(text)  # the rule hands JSON: refuse anything else here, not in the preset's run
    write_text(path, text)
    return path


def main(argv=None) -> int:
    """``python -m pipeline.manifest adopt WORKDIR [--config JSON] RESULT...``: a preset's work
    directory made ready: its config written (``write_preset_config``), and the results shared
    with it adopted, from the current directory (the run's work directory)."""
    import sys

    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2 or argv[0] != "adopt":
        print("usage: python -m pipeline.manifest adopt WORKDIR [--config JSON] RESULT...", file=sys.stderr)
        return 2
    try:
        if argv[2:3] == ["--config"] and len(argv) > 3:
            write_preset_config(Path(argv[1]), argv[3])
            argv = argv[:2] + argv[4:]
        copied = adopt(Path(argv[1]), argv[2:])
    except (OSError, ValueError) as e:
        print(f"python -m pipeline.manifest: {e}", file=sys.stderr)
        return 1
    print(f"python -m pipeline.manifest: {len(argv) - 2} shared results, {len(copied)} copied", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
