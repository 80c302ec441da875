"""``python -m lammps_inputs.simulate RUNS -- LAUNCHER...``: every LAMMPS run of one job.

RUNS is JSON text (or the path of a file holding it): a list of {"dir": ..., "meta": ...}, each
meta the resolved run the workflow gives (pipeline.runs.run_scene or tradeoff_run), as
``python -m lammps_inputs`` takes it.  For each run, in order: its directory is emptied of the
files a run writes, its input written (chain.in, chain.data, scene.json), and LAMMPS started
through LAUNCHER (``lmp``, or ``mpirun -np 2 lmp``) with ``-in chain.in -log lammps.log``.

One job runs all the chains of a scene at one spacing (rule ``simulate``), or all the steps of a
tradeoff case (``tradeoff_simulate``): one process start instead of two per run.  A run that
LAMMPS fails stops the job with LAMMPS's own last lines and the free space where it writes (a
full disk cuts the log itself); the store step that follows in the same job reads every dump in
full and refuses a cut one.  Every META is checked before the first run starts.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

from .__main__ import check_meta
from .chain import write_input_files

#: What a run leaves in its directory: removed before it runs again, so that no file of an
#: earlier run can be taken for this one's.
RUN_FILES = ("scene.json", "chain.in", "chain.data", "chain.bin", "chain.dump", "lammps.log", "wall_s.txt")


def parse_runs(text: str) -> list[dict]:
    """The list of runs, each checked (ValueError naming the run and the key)."""
    runs = json.loads(text)
    if not isinstance(runs, list) or not runs:
        raise ValueError("RUNS must be a non-empty list of {'dir': ..., 'meta': ...}")
    for i, run in enumerate(runs):
        if not isinstance(run, dict) or not isinstance(run.get("dir"), str) or "meta" not in run:
            raise ValueError(f"RUNS[{i}]: needs 'dir' (a path) and 'meta'")
        try:
            check_meta(run["meta"])
        except ValueError as e:
            raise ValueError(f"RUNS[{i}] ({run['dir']}): {e}") from None
    return runs


def run_lammps(launcher: list[str], run_dir: Path) -> float:
    """One LAMMPS run in ``run_dir``: its wall seconds, or RuntimeError with LAMMPS's last lines."""
    t0 = time.perf_counter()
    done = subprocess.run(
        [*launcher, "-in", "chain.in", "-log", "lammps.log", "-screen", "none"],
        cwd=run_dir,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        errors="replace",
    )
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        log = run_dir / "lammps.log"
        tail = log.read_text(errors="replace").splitlines()[-20:] if log.exists() else []
        free = shutil.disk_usage(run_dir).free
        raise RuntimeError(
            "\n".join(
                [
                    f"{run_dir}: LAMMPS ({' '.join(launcher)}) exited {done.returncode}",
                    *done.stdout.splitlines()[-10:],
                    *tail,
                    f"free space in {run_dir}: {free / 2**20:.0f} MiB",
                ]
            )
        )
    return wall


def simulate(runs: list[dict], launcher: list[str]) -> None:
    """Write and run every run of ``runs`` in turn; each one's wall time goes to wall_s.txt."""
    for run in runs:
        d = Path(run["dir"])
        d.mkdir(parents=True, exist_ok=True)
        for name in RUN_FILES:
            (d / name).unlink(missing_ok=True)
        write_input_files(run["meta"], d)
        wall = run_lammps(launcher, d)
        (d / "wall_s.txt").write_text(f"{wall:.6f}\n")
        print(f"{d}: {wall:.2f} s")


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if "--" not in argv or argv.index("--") != 1 or len(argv) < 3:
        print("usage: python -m lammps_inputs.simulate RUNS -- LAUNCHER...", file=sys.stderr)
        return 2
    text, launcher = argv[0], argv[2:]
    try:
        runs = parse_runs(text if text.lstrip().startswith("[") else Path(text).read_text())
    except (OSError, ValueError) as e:  # json.JSONDecodeError is a ValueError
        print(f"python -m lammps_inputs.simulate: {e}", file=sys.stderr)
        return 2
    try:
        simulate(runs, launcher)
    except (RuntimeError, OSError) as e:
        print(f"python -m lammps_inputs.simulate: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
