"""``python -m lammps_inputs.simulate RUNS --main PREFIX -- LAUNCHER...``: every LAMMPS run of
one job, in one LAMMPS process.

RUNS is JSON text (or the path of a file holding it): a list of {"dir": ..., "meta": ...}, each
meta the resolved run the workflow gives (pipeline.runs.run_scene or tradeoff_run), as
``python -m lammps_inputs`` takes it.  Every META is checked first.  Then each run's directory is
emptied of the files a run writes and its input written (chain.in, chain.data, scene.json), and
one LAMMPS process, started through LAUNCHER (``lmp``, or ``mpirun -np 2 lmp``), runs them all
from PREFIX.in (``main_input``): for each run it changes into the run's directory (``shell cd``),
opens the run's own lammps.log, reads chain.in, and clears the system.  PREFIX.log is the
process's own log, PREFIX.json its wall time.

One process instead of one per run: a LAMMPS process costs more to start (MPI and the styles'
set-up) than most of the short chains cost to run.  LAMMPS writes its version line once, at
start, into PREFIX.log; it is copied to the head of every run's log, which the records carry.
A run that fails stops the job with its log's last lines, the process's, and the free space
where it writes (a full disk cuts the log itself); the store step that follows in the same job
reads every dump in full and refuses a cut one.
"""

from __future__ import annotations

import functools
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

from .__main__ import check_meta
from .chain import DUMP_FILES, RUN_DATA, RUN_INPUT, RUN_LOG, RUN_META, write_input_files

#: What a run leaves in its directory: removed before it runs again, so that no file of an
#: earlier run can be taken for this one's.
RUN_FILES = (RUN_META, RUN_INPUT, RUN_DATA, *DUMP_FILES.values(), RUN_LOG)

#: How LAMMPS's log says that a run reached its end (one line per run command).
RUN_END = "Loop time"


def parse_runs(text: str) -> list[dict]:
    """The list of runs, each checked (ValueError naming the run and the key)."""
    runs = json.loads(text)
    if not isinstance(runs, list) or not runs:
        raise ValueError("RUNS must be a non-empty list of {'dir': ..., 'meta': ...}")
    for i, run in enumerate(runs):
        if not isinstance(run, dict) or not isinstance(run.get("dir"), str) or "meta" not in run:
            raise ValueError(f"RUNS[{i}]: needs 'dir' (a path) and 'meta'")
        if '"""' in str(Path(run["dir"]).resolve()):
            raise ValueError(f"RUNS[{i}].dir = {run['dir']!r}: a path with three double quotes cannot reach LAMMPS")
        try:
            check_meta(run["meta"])
        except ValueError as e:
            raise ValueError(f"RUNS[{i}] ({run['dir']}): {e}") from None
    return runs


def main_input(run_dirs: list[Path], home: Path) -> str:
    """The LAMMPS input that runs every run of ``run_dirs`` in turn, each in its directory with its
    own log, and comes back to ``home`` (the directory LAMMPS starts in) after each.  A run
    directory under ``home`` is named relative to it, on the resolved paths (so that ``..`` walks
    back the way it went in): LAMMPS rewrites the non-ASCII characters of its input lines, so a work
    directory's own path (``wd_ü``) never enters the input.  Paths are triple-quoted: LAMMPS then
    reads a space, a quote, '#' or '$' in them as part of the path."""
    home = home.resolve()
    lines = ["# Every run of one job, in one LAMMPS process (lammps_inputs.simulate)."]
    for d in run_dirs:
        d = d.resolve()
        if d.is_relative_to(home) and d != home:
            rel = d.relative_to(home)
            there, back = rel.as_posix(), "/".join([".."] * len(rel.parts))
        else:
            there, back = str(d), str(home)
        lines += [
            f'shell cd """{there}"""',
            f"log {RUN_LOG}",
            f"include {RUN_INPUT}",
            "clear",
            f'shell cd """{back}"""',
        ]
    return "\n".join(lines) + "\n"


def _tail(path: Path, lines: int = 20) -> list[str]:
    return path.read_text(errors="replace").splitlines()[-lines:] if path.exists() else []


#: The first line LAMMPS's help prints (``lmp -h``): what tells a LAMMPS from another program.
BANNER = "Large-scale Atomic/Molecular Massively Parallel Simulator"
#: Programs that start another: the LAMMPS of ``mpirun -np 2 lmp`` is the first later word that is
#: a program, and it alone is asked for its help (an MPI launch may not be allowed where the check
#: runs); so is that of a wrapper that runs the program after it (``nice -n 5 lmp``), under a
#: launcher or not.
LAUNCHERS = ("mpirun", "mpiexec", "srun")
WRAPPERS = ("nice", "ionice", "env", "time", "timeout", "taskset", "numactl", "chrt", "stdbuf", "nohup")
#: env's NAME=value (a program's path may hold a "=" anywhere else).
ASSIGNMENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*=")


def _after_starters(words: list[str], starters: tuple[str, ...], search: str | None) -> list[str]:
    """``words`` from the first one that is no program of ``starters``: past each starter, the first
    later word (no option, no env NAME=value) that names a program on the PATH ``search``; that
    program as found there, with the words after it."""
    start = 0
    while start < len(words) and Path(words[start]).name in starters:
        later = [
            i
            for i in range(start + 1, len(words))
            if not words[i].startswith("-") and not ASSIGNMENT.match(words[i]) and shutil.which(words[i], path=search)
        ]
        if not later:
            break
        start = later[0]
    words = words[start:]
    found = shutil.which(words[0], path=search) if words else None
    return [found, *words[1:]] if found else words


def lammps_program(words: list[str], search: str | None = None) -> list[str]:
    """The LAMMPS of a launcher's words, whose binary is part of the config checks' key:
    ``words`` itself, or, after an MPI launcher or a wrapper (LAUNCHERS, WRAPPERS), the first
    later word that names a program on the PATH ``search``, and so on through every wrapper."""
    return _after_starters(words, (*LAUNCHERS, *WRAPPERS), search)


def help_command(words: list[str], search: str | None = None) -> list[str]:
    """What is asked for the help: ``words`` as a job runs them, but an MPI launcher and its
    options (LAUNCHERS: a launch may not be allowed where the check runs), its first program as
    found on ``search``.  A wrapper stays, with its own arguments: they are checked with it."""
    return _after_starters(words, LAUNCHERS, search)


def installed_styles(words: list[str], search: str | None = None, timeout: float = 60.0) -> dict[str, set[str]] | str:
    """The styles a LAMMPS offers, by the lists of its help (``lmp -h``: "* Pair styles:" and the
    rest), as {"Pair": {...}, ...}; or, when ``words`` (lammps.command's) do not start a LAMMPS,
    why not, in a phrase.  Run once per config (pipeline.config's cached checks), never in a job."""
    return _styles_of_help(tuple(help_command(words, search)), search, timeout)


@functools.cache
def _styles_of_help(program: tuple[str, ...], search: str | None, timeout: float) -> dict[str, set[str]] | str:
    """installed_styles' work, once per program in a process (a test session checks many configs),
    on the jobs' PATH ``search``, where a wrapper looks for the program it runs as a job's would."""
    try:
        done = subprocess.run(
            [*program, "-h"],
            capture_output=True,
            text=True,
            errors="replace",
            timeout=timeout,
            stdin=subprocess.DEVNULL,
            env=None if search is None else {**os.environ, "PATH": search},
        )
    except subprocess.TimeoutExpired:
        return f"{' '.join(program)} -h did not end within {timeout:g} s"
    except OSError as e:
        return f"{' '.join(program)} -h could not start ({e.strerror})"
    if BANNER not in done.stdout:
        said = next((line.strip() for line in (done.stdout + done.stderr).splitlines() if "ERROR" in line), "")
        if said:  # a LAMMPS that refuses the command's own arguments
            return f"{' '.join(program)} -h exited {done.returncode}: {said}"
        if done.returncode == 127 and len(program) > 1:  # a wrapper's "command not found"
            first = next((line.strip() for line in done.stderr.splitlines() if line.strip()), "")
            return f"{' '.join(program)} -h exited 127 ({first}): a program it runs is not on the jobs' PATH"
        return f"{' '.join(program)} -h exited {done.returncode} without LAMMPS's banner ({BANNER!r}): it is no LAMMPS"
    styles: dict[str, set[str]] = {}
    current = None
    for line in done.stdout.splitlines():
        header = re.match(r"^\* (\w+) styles:?\s*$", line)
        if header:
            current = styles.setdefault(header.group(1), set())
        elif line.startswith("* ") or line.startswith("Installed"):
            current = None
        elif current is not None:
            current.update(line.split())
    return styles


def simulate(runs: list[dict], launcher: list[str], prefix: Path) -> None:
    """Write every run's input, then run them all in one LAMMPS process (RuntimeError naming the
    first run that did not finish, with LAMMPS's last lines)."""
    dirs = [Path(run["dir"]) for run in runs]
    for d, run in zip(dirs, runs):
        d.mkdir(parents=True, exist_ok=True)
        for name in RUN_FILES:
            (d / name).unlink(missing_ok=True)
        write_input_files(run["meta"], d)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    main_in, main_log = prefix.with_name(prefix.name + ".in"), prefix.with_name(prefix.name + ".log")
    main_log.unlink(missing_ok=True)
    main_in.write_text(main_input(dirs, Path.cwd()))
    started = time.perf_counter()
    done = subprocess.run(
        [*launcher, "-in", str(main_in), "-log", str(main_log), "-screen", "none"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        errors="replace",
    )
    # The LAMMPS process's wall time (start-up, set-up, runs and dumps) beside its log, for
    # bench/jobs.py: the records carry each run's loop time, which leaves the rest out.
    prefix.with_name(prefix.name + ".json").write_text(
        json.dumps({"lammps_wall_s": time.perf_counter() - started, "runs": len(runs), "launcher": launcher})
    )
    logs = [d / RUN_LOG for d in dirs]
    unfinished = [log for log in logs if RUN_END not in (log.read_text(errors="replace") if log.exists() else "")]
    if done.returncode != 0 or unfinished:
        failed = unfinished[0] if unfinished else logs[-1]
        free = shutil.disk_usage(failed.parent).free
        raise RuntimeError(
            "\n".join(
                [
                    f"{failed.parent}: LAMMPS ({' '.join(launcher)}) exited {done.returncode}"
                    + ("" if unfinished else " after every run"),
                    *done.stdout.splitlines()[-10:],
                    *_tail(failed),
                    *_tail(main_log, 5),
                    f"free space in {failed.parent}: {free / 2**20:.0f} MiB",
                ]
            )
        )
    with main_log.open(errors="replace") as f:  # LAMMPS's first line: its version
        header = next((line.rstrip("\n") for line in f if line.startswith("LAMMPS (")), None)
    for log in logs:
        text = log.read_text(errors="replace")
        if header and not text.startswith("LAMMPS ("):
            log.write_text(header + "\n" + text)
    print(f"{len(runs)} runs in one LAMMPS process: {main_log}")


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if len(argv) < 5 or argv[1] != "--main" or argv[3] != "--":
        print("usage: python -m lammps_inputs.simulate RUNS --main PREFIX -- LAUNCHER...", file=sys.stderr)
        return 2
    text, prefix, launcher = argv[0], Path(argv[2]), argv[4:]
    try:
        runs = parse_runs(text if text.lstrip().startswith("[") else Path(text).read_text())
    except (OSError, ValueError) as e:  # json.JSONDecodeError is a ValueError
        print(f"python -m lammps_inputs.simulate: {e}", file=sys.stderr)
        return 2
    try:
        simulate(runs, launcher, prefix)
    except (RuntimeError, OSError) as e:
        print(f"python -m lammps_inputs.simulate: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
