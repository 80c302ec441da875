"""Benchmark: the seconds of `python -m pipeline.config` on the largest short_chains scene the schema allows.

    .venv/bin/python bench/config_check.py [--monotone]

Writes config.yaml with its short_chains scene at N = 1..Nmax (Nmax the schema's largest chain)
and a run just long enough, then times the check in a fresh process, as a user meets it, beside
the shipped config's.  The check solves one exact chain for the run length, the longest
(theory.exact.latest_detachment); ``--monotone`` solves every chain 1..Nmax and prints the
smallest increase of the last detachment from one chain to the next, which that relies on being
positive (it exits 1 where it is not).  Figures, not a test.
"""

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def largest_chain() -> int:
    """The largest chain a short_chains scene may hold (config.schema.yaml)."""
    schema = yaml.safe_load((ROOT / "config.schema.yaml").read_text())
    return int(schema["definitions"]["short_chains"]["properties"]["n"]["items"]["maximum"])


def timed_check(path: Path) -> tuple[float, str]:
    """Wall seconds of `python -m pipeline.config PATH` in a fresh process, and its last line."""
    start = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "pipeline.config", str(path)], cwd=ROOT, capture_output=True, text=True)
    return time.perf_counter() - start, (r.stdout + r.stderr).strip().splitlines()[-1]


def main(argv: list[str]) -> int:
    from theory.exact import exact_chain

    nmax = largest_chain()
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    need = exact_chain(nmax).last_detachment + 1.0
    cfg["scenes"]["short_chains"].update(n=list(range(1, nmax + 1)), omega_t_end=float(int(need) + 1))
    with tempfile.TemporaryDirectory() as tmp:
        big = Path(tmp) / "short_chains.yaml"
        big.write_text(yaml.safe_dump(cfg))
        for label, path in ((f"short_chains N = 1..{nmax}", big), ("config.yaml", ROOT / "config.yaml")):
            seconds, last = timed_check(path)
            print(f"{label:>26}: {seconds:6.2f} s  ({last[:80]})")
    if "--monotone" not in argv:
        return 0
    start = time.perf_counter()
    last = [exact_chain(n).last_detachment for n in range(1, nmax + 1)]
    steps = [b - a for a, b in zip(last, last[1:])]
    i = min(range(len(steps)), key=steps.__getitem__)
    print(
        f"last detachment, N = 1..{nmax} ({time.perf_counter() - start:.1f} s): smallest increase "
        f"{steps[i]:.4f}/omega (N = {i + 1} to {i + 2}), largest {max(steps):.4f}"
    )
    return 0 if steps[i] > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
