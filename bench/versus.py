"""Benchmark: this tree against an earlier commit, like for like, in one run.

    .venv/bin/python bench/versus.py BASE [--configfile FILE] [--repeats 3] [--skip-tests | --skip-run]

BASE is a commit of this repository (e.g. the one an issue was filed at).  Its tree is checked
out in a temporary git worktree with a .venv of its own (``make venv`` there: the same pins, an
editable install of that tree), so that nothing of it runs this tree's code.  Then, alternating
the two trees on the same machine in the same run (the machine is noisy: only ratios measured
side by side mean anything):

1. ``make run`` from empty results, on FILE (default: BASE's own config.yaml, so that both trees
   run the same scenes; this tree's config.yaml may carry scenes BASE has not), each tree in a
   work directory of its own, ``--repeats`` times: the median wall time of each and their ratio.
2. ``make test``'s pytest (``-n`` cores, ``--dist loadgroup``) on the tests both trees have (the
   node ids they share, by name), ``--repeats`` times alternating: the wall time and the tests'
   own seconds (pytest's durations summed: setup, call and teardown; what the workers spent, which
   the order the workers take the tests in does not move) of each, their medians and ratios; then
   each tree's whole suite once, with its count of tests, so that what was added is seen apart.

Both trees' .venv must hold the same packages, by name (each at its own tree's pin): a .venv with
more (``make venv-slurm``'s SLURM executor, which imports pandas at every Snakemake start) would be
timed, not the code.  A difference is refused, naming the packages.

Figures, not a test.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORES = os.cpu_count() or 1


def _timed(cmd: list[str], cwd: Path) -> float:
    """Wall seconds of ``cmd``; a failure ends the bench."""
    t0 = time.perf_counter()
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    took = time.perf_counter() - t0
    if r.returncode != 0:
        sys.exit(f"bench/versus.py: {' '.join(cmd[:6])} ... in {cwd} failed:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    return took


def base_tree(commit: str, where: Path) -> Path:
    """A worktree of ``commit`` with its own .venv (its Makefile's ``make venv``)."""
    tree = where / "base"
    r = subprocess.run(
        ["git", "worktree", "add", "--detach", str(tree), commit], cwd=ROOT, capture_output=True, text=True
    )
    if r.returncode != 0:
        sys.exit(
            f"bench/versus.py: BASE = {commit!r}: no commit of this repository ({r.stderr.strip().splitlines()[-1]})"
        )
    _timed(["make", "venv"], tree)
    return tree


#: Packages of the set-up itself, not of either tree's code: make venv upgrades pip unpinned.
SET_UP = {"pip", "setuptools", "wheel"}


def venv_packages(tree: Path) -> set[str]:
    """The names of the distributions ``tree``'s .venv holds, the set-up's own (SET_UP) aside.  By
    name: a version is its tree's pin (requirements.lock), part of what is compared; a package one
    tree's .venv has and the other's has not (make venv-slurm's) is not."""
    code = (
        "import importlib.metadata as m\n"
        "for d in m.distributions():\n"
        "    print(d.metadata['Name'].lower().replace('_', '-'))"
    )
    r = subprocess.run([str(tree / ".venv/bin/python"), "-c", code], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"bench/versus.py: no .venv in {tree} to time ({r.stderr.strip()[-300:]}): make venv there")
    return set(r.stdout.split()) - SET_UP


def unlike_venvs(this: set[str], base: set[str]) -> str | None:
    """What makes two trees' packages differ, in one sentence, or None when they are the same."""
    more, fewer = sorted(this - base), sorted(base - this)
    if not more and not fewer:
        return None
    parts = [f"this tree's .venv has {', '.join(more)} that the base's has not"] if more else []
    parts += [f"the base's has {', '.join(fewer)} that this tree's has not"] if fewer else []
    return (
        "; ".join(parts) + ": the timings would not be like for like (make venv-slurm adds the SLURM executor); "
        "rebuild this tree's with rm -rf .venv && make venv"
    )


def node_ids(tree: Path) -> list[str]:
    """The suite's test ids as pytest collects them in ``tree``."""
    r = subprocess.run(
        [str(tree / ".venv/bin/python"), "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider"],
        cwd=tree,
        capture_output=True,
        text=True,
    )
    return [line for line in r.stdout.splitlines() if "::" in line]


def make_run(tree: Path, config: Path, work: Path) -> float:
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    return _timed(["make", "run", f"CONFIG={config}", f"WORKDIR={work}"], tree)


def test_seconds(report: str) -> float:
    """The tests' own seconds in a pytest report of ``--durations=0``: every setup, call and teardown."""
    return sum(float(x) for x in re.findall(r"^\s*([0-9.]+)s (?:setup|call|teardown)\s", report, re.M))


def pytest(tree: Path, ids: list[str] | None) -> tuple[float, float]:
    """make test's pytest in ``tree`` on the node ``ids`` (None: the whole suite): (wall seconds,
    the tests' own seconds)."""
    args = [str(tree / ".venv/bin/python"), "-m", "pytest", "-q", "-p", "no:cacheprovider", "-n", str(CORES)]
    args += ["--dist", "loadgroup", "--durations=0", "--durations-min=0"]
    t0 = time.perf_counter()
    r = subprocess.run([*args, *(ids or [])], cwd=tree, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if r.returncode != 0:  # a failing test costs what it costs: timed all the same, and said
        print(f"    ({tree.name}: {r.stdout.strip().splitlines()[-1] if r.stdout.strip() else 'failed'})")
    return wall, test_seconds(r.stdout)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="bench/versus.py", description=__doc__.split("\n\n")[0])
    p.add_argument("base", help="the commit to compare with (e.g. 4862d2b)")
    p.add_argument("--configfile", type=Path, help="the config both trees run (default: BASE's config.yaml)")
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--skip-tests", action="store_true", help="make run only")
    p.add_argument("--skip-run", action="store_true", help="the tests only")
    a = p.parse_args(argv)
    if a.repeats < 1:
        p.error(f"--repeats {a.repeats}: allowed range [1, inf)")
    scratch = Path(tempfile.mkdtemp(prefix="versus-"))
    try:
        base = base_tree(a.base, scratch)
        unlike = unlike_venvs(venv_packages(ROOT), venv_packages(base))
        if unlike:
            sys.exit(f"bench/versus.py: {unlike}")
        trees = {"this tree": ROOT, f"base {a.base}": base}
        config = (a.configfile or base / "config.yaml").resolve()
        times = {name: [] for name in trees}
        for i in range(0 if a.skip_run else a.repeats):  # alternating: a slow spell of the machine hits both
            for name, tree in trees.items():
                times[name].append(make_run(tree, config, scratch / f"work_{tree.name}_{i}"))
        if not a.skip_run:
            print(f"make run on {config} from empty results, {a.repeats} times each, alternating (median, all):")
            for name, ts in times.items():
                print(f"  {name:24s} {statistics.median(ts):7.2f} s   {', '.join(f'{t:.2f}' for t in ts)}")
            ratio = statistics.median(times["this tree"]) / statistics.median(times[f"base {a.base}"])
            print(f"  ratio this/base: {ratio:.3f}")
        if a.skip_tests:
            return 0
        ids = {name: node_ids(tree) for name, tree in trees.items()}
        common = sorted(set(ids["this tree"]) & set(ids[f"base {a.base}"]))
        if not common:
            sys.exit(f"bench/versus.py: this tree and {a.base} share no test by name: nothing to compare like for like")
        base_name = f"base {a.base}"
        print(f"\npytest -n {CORES} --dist loadgroup (make test's): wall seconds, and the tests' own seconds")
        print(f"  the {len(common)} tests both have, {a.repeats} times each, alternating (median, all):")
        runs = {name: [] for name in trees}
        for _ in range(a.repeats):
            for name, tree in trees.items():
                runs[name].append(pytest(tree, common))
        for what, k in (("wall", 0), ("tests' own", 1)):
            for name in trees:
                values = [r[k] for r in runs[name]]
                listed = ", ".join(f"{v:.1f}" for v in values)
                print(f"    {what:10s} {name:24s} {statistics.median(values):7.1f} s   {listed}")
            ratios = [t[k] / b[k] for t, b in zip(runs["this tree"], runs[base_name]) if b[k]]
            if ratios:
                listed = ", ".join(f"{r:.3f}" for r in ratios)
                print(f"    {what:10s} ratio this/base: median {statistics.median(ratios):.3f} of {listed}")
        print("  the whole suite, once each:")
        for name, tree in trees.items():
            wall, own = pytest(tree, None)
            print(f"    {name:24s} {wall:7.1f} s wall, {own:7.1f} s the tests' own   {len(ids[name])} tests")
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(scratch / "base")], cwd=ROOT, capture_output=True)
        shutil.rmtree(scratch, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
