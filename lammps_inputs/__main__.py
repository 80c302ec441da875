"""``python -m lammps_inputs META OUTDIR``: write scene.json, chain.in and chain.data for one run.

META is the resolved run as JSON text, or the path of a file holding it:
{"name": ..., "n": ..., "spacing": ..., "scene": {...}, "config_sha256": ...}, as the
workflow's ``lammps_input`` rule passes it.
"""
import json
import sys
from pathlib import Path

from .chain import write_run


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2:
        print("usage: python -m lammps_inputs META OUTDIR", file=sys.stderr)
        return 2
    text = args[0] if args[0].lstrip().startswith("{") else Path(args[0]).read_text()
    write_run(json.loads(text), Path(args[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
