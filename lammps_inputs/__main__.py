"""``python -m lammps_inputs SCENE_JSON OUTDIR``: write chain.in and chain.data for one run.

SCENE_JSON holds {"name": ..., "scene": {...}, "config_sha256": ...}, as the workflow's
``lammps_input`` rule writes it.
"""
import json
import sys
from pathlib import Path

from .chain import write_chain


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2:
        print("usage: python -m lammps_inputs SCENE_JSON OUTDIR", file=sys.stderr)
        return 2
    meta = json.loads(Path(args[0]).read_text())
    out = Path(args[1])
    write_chain(meta["name"], meta["scene"], meta["config_sha256"], out / "chain.in", out / "chain.data")
    return 0


if __name__ == "__main__":
    sys.exit(main())
