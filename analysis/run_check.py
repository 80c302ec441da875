"""``python -m analysis.run_check RUN_DIR``: the simulate job's check of its own run before it ends.

LAMMPS can exit 0 having written less than its input asks for (a full disk, a killed writer, a
wrapper that lies).  The job then fails here, naming the dump or the log, and Snakemake removes
both, so that no later job believes them.  The check is light (numpy and the input generator,
no MDAnalysis): every frame step the input dumps (lammps_inputs.chain.frame_steps) and the log's
normal end.  The store job reads the dump in full again, through MDAnalysis.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from lammps_inputs.chain import frame_steps

from .binary_dump import BinaryDumpError, parse_binary_dump


def dump_steps(path: Path) -> list[int]:
    """The step of every frame of a dump: binary (analysis.binary_dump) or text (ITEM: TIMESTEP)."""
    if path.suffix == ".bin":
        return [int(s) for s in parse_binary_dump(path)["step"]]
    lines = path.read_text().splitlines()
    return [int(lines[i + 1]) for i, line in enumerate(lines[:-1]) if line.startswith("ITEM: TIMESTEP")]


def run_problem(run_dir: Path) -> str:
    """Why the run in ``run_dir`` is not whole, or "" when its dump and log are."""
    meta = json.loads((run_dir / "scene.json").read_text())
    log = run_dir / "lammps.log"
    if "Total wall time" not in (log.read_text(errors="replace") if log.exists() else ""):
        return f"{log}: LAMMPS's log has no normal end ('Total wall time'): the run did not finish"
    dump = next((p for p in (run_dir / "chain.bin", run_dir / "chain.dump") if p.exists()), None)
    if dump is None:
        return f"{run_dir}: no dump was written"
    try:
        got = dump_steps(dump)
    except (BinaryDumpError, ValueError, IndexError) as e:
        return str(e)
    expected = frame_steps(meta["scene"])
    if got != expected:
        return (
            f"{dump}: holds {len(got)} frames where the input asks for {len(expected)} "
            f"(steps {expected[0]}..{expected[-1]}): a cut or stale dump"
        )
    return ""


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    why = run_problem(Path(argv[0]))
    if why:
        print(f"python -m analysis.run_check: {why}; the job fails, so that its dump is made again", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
