"""Clear a Snakemake lock that no running Snakemake holds (``python -m pipeline.locks WORKDIR``).

Every make target that runs Snakemake (run, report, tradeoff, run-long) starts with it: after a
kill the lock stays behind, and every later run would refuse to start on it.  A lock of a
Snakemake still running in the same directory is kept, so two runs never write the same results
(the preflight, pipeline.verify, has already named that run's pid and stopped).

The lock is Snakemake's files in ``.snakemake/locks`` (its filesystem persistence, the one
``snakemake --unlock`` deletes); removing them here spares a make target a second Snakemake,
which would build the whole DAG to delete them.
"""

import os
import sys
from pathlib import Path


def running_here(workdir: Path) -> bool:
    """Whether a Snakemake process (not this one) has ``workdir`` as its working directory."""
    return running_pid(workdir) is not None


def running_pid(workdir: Path) -> int | None:
    """The pid of a Snakemake process (not this one) whose working directory is ``workdir``."""
    me = os.getpid()
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit() or int(proc.name) in (me, os.getppid()):
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().split(b"\0")
            cwd = Path(os.readlink(proc / "cwd")).resolve()
        except OSError:
            continue
        # snakemake, a path to it, or python -m snakemake: the program is among the first three words
        if any(part.endswith(b"snakemake") for part in cmd[:3]) and "--unlock" not in str(cmd) and cwd == workdir:
            return int(proc.name)
    return None


class LockError(Exception):
    """A stale lock that cannot be cleared safely: the text says where and why."""


def lock_files(workdir: Path) -> list[Path]:
    """The lock files of ``workdir``'s Snakemake (none where it has no lock).  A lock directory
    that is a link is refused: its files may lie outside the work directory."""
    for d in (workdir / ".snakemake", workdir / ".snakemake" / "locks"):
        if d.is_symlink():
            raise LockError(f"{d} is a link; remove it (the work directory's own files only are cleared)")
    locks = workdir / ".snakemake" / "locks"
    return sorted(locks.iterdir()) if locks.is_dir() else []


def clear_stale_lock(workdir: Path) -> str | None:
    """Remove ``workdir``'s lock when no Snakemake runs there; returns what was done (None: no
    lock, or one a running Snakemake holds, which stays)."""
    files = lock_files(workdir)
    if not files:
        return None
    if running_here(workdir):
        return None
    for f in files:
        if f.is_dir() and not f.is_symlink():
            raise LockError(f"{f} is a directory where Snakemake keeps a lock file; remove it")
        f.unlink(missing_ok=True)
    return f"{workdir}: cleared the lock left by a Snakemake that no longer runs"


def main(argv) -> int:
    workdir = Path(argv[1] if len(argv) > 1 else ".").resolve()
    try:
        done = clear_stale_lock(workdir)
    except (LockError, OSError) as e:
        print(f"python -m pipeline.locks: {e}", file=sys.stderr)
        return 1
    if done:
        print(done, file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
