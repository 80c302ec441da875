"""``python3 pipeline/under_locks.py LOCK [LOCK ...] -- COMMAND ...``: COMMAND run holding every
LOCK that exists (a run lock, .snakemake/gcv/run.lock, which make run's preflight holds for its
whole run), or, when another process holds one, not run at all: one line, status 75.

make clean runs its removal so, never beneath a run that works in the work directory.  Standard
library only, run by its path: make clean needs no .venv (a fresh clone has none), and the locks are
the same flock(2) locks pipeline.verify takes (portable where fcntl is: Linux, macOS, the BSDs).  A
lock that is a link is left alone and not followed."""

from __future__ import annotations

import fcntl
import os
import stat
import subprocess
import sys

#: The status when another process holds a lock (sysexits' EX_TEMPFAIL: try again later).
BUSY = 75


def lock_or_holder(fd: int) -> str | None:
    """The exclusive flock of ``fd`` taken without waiting (None), or, when another process holds
    it, the pid that process wrote in the lock ("?" where it wrote none): the one way the run lock
    is taken, here and by pipeline.verify."""
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return os.read(fd, 32).decode(errors="replace").strip() or "?"
    return None


def main(argv: list[str]) -> int:
    if "--" not in argv or argv.index("--") == len(argv) - 1:
        print("usage: python3 pipeline/under_locks.py LOCK [LOCK ...] -- COMMAND ...", file=sys.stderr)
        return 2
    split = argv.index("--")
    locks, command = argv[:split], argv[split + 1 :]
    held = []
    for lock in locks:
        try:
            if not stat.S_ISREG(os.lstat(lock).st_mode):
                continue  # missing, a link or no file: no run holds it
            fd = os.open(lock, os.O_RDONLY | os.O_NOFOLLOW)
        except OSError:
            continue
        pid = lock_or_holder(fd)
        if pid is not None:
            print(
                f"{lock}: held by pid {pid}, a run is working in its work directory; wait for it to end, or stop "
                f"it (kill {pid})",
                file=sys.stderr,
            )
            return BUSY
        held.append(fd)
    return subprocess.run(command).returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
