"""The sha256 of every result a job of this work directory made, recorded when each run ends, so
that the preflight can name a result that changed since (a file copied from another run or
config, cut, or edited, whatever its time stamp) and remove it, for the run to make it again.

The records files (``.h5``) are left out: each carries its own checksums, which their reader and
the preflight verify.  A run killed with ``kill -9`` records nothing: what its finished jobs
rewrote differs from the manifest, so the next preflight removes it and that run makes it again.
A result the manifest has no entry for (one that a killed run made first) is checked by its
content alone (JSON that parses, identities), as every result was before a run recorded it.
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
from pathlib import Path

from analysis.paths import RESULTS
from analysis.records.files import write_json

#: Where a work directory keeps its manifest: {results path: sha256}, beside Snakemake's own records.
MANIFEST = ".snakemake/gcv/manifest.json"

#: Results with checksums of their own (analysis.records.store): not hashed again.
SELF_CHECKED = (".h5",)


def sha256_of(path: Path) -> str:
    """The file's sha256, read in blocks."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def recorded(rel: str) -> bool:
    """Whether the manifest keeps the sha256 of the result at ``rel`` (a path relative to the work
    directory): a result under results/ without checksums of its own."""
    return Path(rel).parts[:1] == (RESULTS,) and not rel.endswith(SELF_CHECKED)


def read_manifest(workdir: Path) -> dict[str, str]:
    """The work directory's manifest ({} where there is none, or one that does not parse: then
    nothing is checked against it, and the next run that ends writes it anew)."""
    try:
        content = json.loads((Path(workdir) / MANIFEST).read_text())
    except (OSError, ValueError):
        return {}
    ok = isinstance(content, dict) and all(isinstance(k, str) and isinstance(v, str) for k, v in content.items())
    return content if ok else {}


def _regular(path: Path) -> bool:
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except OSError:
        return False


def record_made(workdir: Path, made) -> int:
    """Add to the manifest the sha256 of each result in ``made`` (paths relative to the work
    directory, the outputs of the jobs this run finished), and drop the entries of results that are
    gone; the entries of results this run did not make stay as they were.  Returns how many were
    hashed."""
    workdir = Path(workdir)
    manifest = read_manifest(workdir)
    hashed = 0
    for rel in sorted({os.path.normpath(str(p)) for p in made}):
        if recorded(rel) and _regular(workdir / rel):
            manifest[rel] = sha256_of(workdir / rel)
            hashed += 1
    manifest = {rel: sha for rel, sha in manifest.items() if _regular(workdir / rel)}
    (workdir / MANIFEST).parent.mkdir(parents=True, exist_ok=True)
    write_json(workdir / MANIFEST, dict(sorted(manifest.items())))
    return hashed


def changed_results(workdir: Path) -> list[tuple[str, str]]:
    """(path, why) of each result of the work directory whose sha256 is not the one recorded when
    a job of this work directory made it.  A missing one is no problem (it is made again); nor is a
    path that is no regular file (the preflight's path checks name those)."""
    workdir = Path(workdir)
    out = []
    for rel, sha in read_manifest(workdir).items():
        path = workdir / rel
        if not recorded(rel) or not _regular(path):
            continue
        if sha256_of(path) != sha:
            out.append(
                (
                    rel,
                    "changed since the job of this work directory that made it (its sha256 is not the one "
                    "recorded then: copied from another run or config, cut, or edited)",
                )
            )
    return out


def finished_outputs(workflow) -> list[str]:
    """The outputs of the jobs this Snakemake run finished (its DAG's jobs that needed to run and
    did), read in the Snakefile's onsuccess and onerror: with --keep-going, those that finished
    before or beside a failure count too."""
    dag = workflow.dag
    return [str(f) for job in dag.finished_jobs if dag.needrun(job) for f in job.output]
