"""``python -m lammps_inputs META OUTDIR``: write scene.json, chain.in and chain.data for one run.

META is the resolved run as JSON text, or the path of a file holding it:
{"name": ..., "n": ..., "spacing": ..., "scene": {...}, "inputs_sha256": ...}, as the
workflow's ``lammps_input`` rule passes it.  A META that cannot make a sensible input
(bad JSON, a missing key, a non-positive or non-finite number) is refused with one line
and exit code 2.
"""

import argparse
import json
import math
import sys
from pathlib import Path

from theory.contact_law import exponent_allowed, exponent_range_words

from .chain import write_input_files

#: Keys of META["scene"] every input needs, and whether each must be a positive number.
REQUIRED = {
    "n": True,
    "k": True,
    "m": True,
    "d": True,
    "v0": True,
    "omega_dt": True,
    "omega_t_end": True,
    "contact_model": False,
}


def check_meta(meta) -> None:
    """Raise ValueError naming the key and value that cannot make an input."""
    if not isinstance(meta, dict) or not isinstance(meta.get("scene"), dict):
        raise ValueError('META must be an object with a "scene" object')
    for key in ("name", "spacing", "inputs_sha256"):
        if key not in meta:
            raise ValueError(f"META.{key}: missing key")
    sc = meta["scene"]
    for key, positive in REQUIRED.items():
        if key not in sc:
            raise ValueError(f"scene.{key}: missing key")
        v = sc[key]
        if positive and (isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0):
            raise ValueError(f"scene.{key} = {v!r}: allowed range (0, inf), a finite number")
    if not isinstance(sc["n"], int):
        raise ValueError(f"scene.n = {sc['n']!r}: allowed: a whole number >= 1")
    if sc["contact_model"] not in ("bond", "pair"):
        raise ValueError(f"scene.contact_model = {sc['contact_model']!r}: allowed values 'bond', 'pair'")
    alpha = sc.get("contact_exponent", 1.0)
    if not exponent_allowed(alpha):  # the config's range (theory.contact_law); NaN fails too
        raise ValueError(f"scene.contact_exponent = {alpha!r}: allowed {exponent_range_words()}")
    if alpha != 1.0 and sc["contact_model"] != "pair":
        raise ValueError(f"scene.contact_exponent = {alpha!r}: needs contact_model 'pair', not {sc['contact_model']!r}")
    for key in ("frame_interval", "thermo_interval"):
        v = sc.get(key)
        if v is not None and (not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0):
            raise ValueError(f"scene.{key} = {v!r}: allowed range (0, inf), a finite number")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m lammps_inputs", description="Write scene.json, chain.in and chain.data for one LAMMPS run."
    )
    p.add_argument("meta", help="the resolved run as JSON text, or a file holding it")
    p.add_argument("outdir", type=Path, help="directory to write the three files into")
    a = p.parse_args(argv)
    try:
        text = a.meta if a.meta.lstrip().startswith("{") else Path(a.meta).read_text()
        meta = json.loads(text)
        check_meta(meta)
    except (OSError, ValueError) as e:  # json.JSONDecodeError is a ValueError
        print(f"python -m lammps_inputs: {e}", file=sys.stderr)
        return 2
    write_input_files(meta, a.outdir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
