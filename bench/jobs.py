"""Benchmark: where a workflow run spends its time, per rule, read from the run's own records.

    .venv/bin/python bench/jobs.py [WORKDIR] [--log SNAKEMAKE_LOG] [--json]

Reads the newest Snakemake log of WORKDIR (.snakemake/log/; a run made without -q, as make run
is) for every job it ran (rule, inputs, outputs, benchmark file), and each job's benchmark file
for its seconds.  Prints, per rule, the job count and the job-seconds (a job's wall seconds times
the cores it holds, its threads: what a cluster bills); the critical path (the longest chain of
jobs by their wall seconds, through the files one makes and another reads); and the fraction of
the job-seconds spent in physics, counted three ways:

- engine time (the share the workflow's target is judged by): the wall time of every LAMMPS
  process (its start-up, set-up, runs and dumps; lammps_inputs.simulate writes it beside the
  process's log), the moving window's runs (each record's cost.wall_s: LAMMPS and the window's
  own bookkeeping of atoms), the exact solver's jobs (similarity_energy, exact_chains), and the
  exact solver inside the other jobs (the theory curves of figures, comparisons), as each job's
  log reports it (theory.exact.spent_report);
- loops only: LAMMPS's "Loop time" of every run's lammps.log, the seconds inside the window's
  LAMMPS runs (cost.lammps_s), the exact solver's jobs and its time inside the others;
- physics jobs: the whole job-seconds of the rules that run LAMMPS, the window or the exact solver
  (PHYSICS_RULES), their input writing, start-ups and storing included: an upper bound.

The physics counted is that of the log's run: the LAMMPS logs and window records written while
it ran (a rerun in a work directory that holds an earlier run's counts only what it ran again).
Figures, not a test: compare the rows of one run, or two runs made back to back.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections import defaultdict
from datetime import datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

#: The rules whose whole job is the exact solver.
EXACT_RULES = ("similarity_energy", "exact_chains")
#: The rules whose jobs run LAMMPS, the moving window or the exact solver (and store what they made).
PHYSICS_RULES = ("simulate", "tradeoff_simulate", "window_horizon", "window_ends", *EXACT_RULES)


def parse_jobs(log: Path) -> list[dict]:
    """Every job of a Snakemake log: {"rule", "jobid", "input", "output", "log", "benchmark", "threads"}."""
    jobs, job = [], None
    for line in log.read_text(errors="replace").splitlines():
        m = re.match(r"^(?:local)?rule (\S+):$", line)
        if m:
            job = {"rule": m.group(1), "input": [], "output": [], "log": [], "benchmark": None, "jobid": None}
            job["threads"] = 1
            jobs.append(job)
            continue
        if job is None or not line.startswith("    "):
            if not line.startswith("    "):
                job = None if not line.startswith("[") else job
            continue
        key, _, val = line.strip().partition(": ")
        if key in ("input", "output", "log"):
            job[key] = [v.strip() for v in val.split(",") if v.strip()]
        elif key == "benchmark":
            job["benchmark"] = val.strip()
        elif key == "jobid":
            job["jobid"] = int(val)
        elif key == "threads":
            job["threads"] = int(val)
    return jobs


def benchmark_seconds(workdir: Path, path: str | None) -> float:
    """The seconds of one job's benchmark file (Snakemake's "s" column), 0 without one."""
    if not path or not (workdir / path).exists():
        return 0.0
    rows = (workdir / path).read_text().splitlines()
    return float(rows[1].split("\t")[0]) if len(rows) > 1 else 0.0


def critical_path(jobs: list[dict]) -> tuple[float, list[str]]:
    """The longest chain of jobs by seconds, each reading a file the one before it made."""
    maker = {out: i for i, job in enumerate(jobs) for out in job["output"]}
    best: dict[int, tuple[float, list[int]]] = {}

    def longest(i: int) -> tuple[float, list[int]]:
        if i not in best:
            before = [longest(maker[f]) for f in jobs[i]["input"] if f in maker and maker[f] != i]
            t, path = max(before, default=(0.0, []))
            best[i] = (t + jobs[i]["seconds"], [*path, i])
        return best[i]

    sys.setrecursionlimit(max(1000, 4 * len(jobs)))
    t, path = max((longest(i) for i in range(len(jobs))), default=(0.0, []))
    return t, [f"{jobs[i]['rule']} ({jobs[i]['seconds']:.1f} s)" for i in path]


def run_span(log: Path) -> tuple[float, float]:
    """(start, end) of the run a Snakemake log records, in seconds since the epoch: the time its
    name gives (Snakemake names a log by the local time its run starts) to the log's last write.
    Unbounded for a log named otherwise."""
    try:
        start = datetime.strptime(log.name.removesuffix(".snakemake.log"), "%Y-%m-%dT%H%M%S.%f").timestamp()
    except ValueError:
        return -math.inf, math.inf
    return start, log.stat().st_mtime


def physics_seconds(workdir: Path, jobs: list[dict], span=(-math.inf, math.inf)) -> dict[str, dict[str, float]]:
    """Seconds of physics, {"engine": {...}, "loops": {...}} (the module's docstring), of the
    LAMMPS logs and window records written within ``span`` (run_span): those of the log's run,
    not those an earlier run left in the work directory."""
    import h5py

    from analysis.reading.lammps_log import parse_log
    from theory.exact import spent_in_log

    results = workdir / "results"

    def made(pattern: str) -> list[Path]:
        return [p for p in results.rglob(pattern) if span[0] - 1.0 <= p.stat().st_mtime <= span[1] + 1.0]

    loops = sum(parse_log(log)["loop_s"] for log in made("lammps.log"))
    processes = sum(json.loads(p.read_text())["lammps_wall_s"] for p in made("logs/lammps_*.json"))
    window_wall = window_lammps = 0.0
    for rec in made("window.h5"):
        with h5py.File(rec, "r") as f:
            cost = json.loads(f.attrs.get("cost", "{}"))
        window_wall += float(cost.get("wall_s", 0.0))
        window_lammps += float(cost.get("lammps_s", 0.0))
    exact = sum(j["seconds"] * j["threads"] for j in jobs if j["rule"] in EXACT_RULES)
    inside = sum(
        spent_in_log((workdir / log).read_text(errors="replace"))
        for j in jobs
        if j["rule"] not in EXACT_RULES
        for log in j["log"]
        if (workdir / log).is_file()
    )
    jobs_s = {r: sum(j["seconds"] * j["threads"] for j in jobs if j["rule"] == r) for r in PHYSICS_RULES}
    return {
        "engine": {
            "LAMMPS processes": processes,
            "window runs": window_wall,
            "exact solver": exact,
            "exact solver in other jobs": inside,
        },
        "loops": {
            "LAMMPS loops": loops,
            "window's LAMMPS runs": window_lammps,
            "exact solver": exact,
            "exact solver in other jobs": inside,
        },
        "physics jobs": {r: s for r, s in jobs_s.items() if s},
    }


def summary(workdir: Path, log: Path) -> dict:
    jobs = [j for j in parse_jobs(log) if j["jobid"] is not None]
    for j in jobs:
        j["seconds"] = benchmark_seconds(workdir, j["benchmark"])
    per_rule = defaultdict(lambda: [0, 0.0])
    for j in jobs:
        per_rule[j["rule"]][0] += 1
        per_rule[j["rule"]][1] += j["seconds"] * j["threads"]
    total = sum(s for _, s in per_rule.values())
    physics = physics_seconds(workdir, jobs, run_span(log))
    crit, path = critical_path(jobs)
    return {
        "log": str(log),
        "jobs": len(jobs),
        "job_seconds": total,
        "rules": {r: {"jobs": n, "seconds": s} for r, (n, s) in sorted(per_rule.items(), key=lambda x: -x[1][1])},
        "physics": physics,
        "physics_fraction": {k: sum(v.values()) / total if total else float("nan") for k, v in physics.items()},
        "critical_path_seconds": crit,
        "critical_path": path,
    }


def newest_log(workdir: Path) -> Path:
    """The newest Snakemake log of ``workdir`` that ran a job."""
    logs = sorted((workdir / ".snakemake" / "log").glob("*.snakemake.log"), key=lambda p: p.stat().st_mtime)
    for log in reversed(logs):
        if parse_jobs(log):
            return log
    sys.exit(f"bench/jobs.py: no Snakemake log with jobs under {workdir}/.snakemake/log (run without -q)")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("workdir", type=Path, nargs="?", default=Path("."))
    p.add_argument("--log", type=Path, help="a Snakemake log (default: the work directory's newest with jobs)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    a = p.parse_args(argv)
    if a.log is not None and not a.log.is_file():
        p.error(f"--log {a.log}: no such file (a Snakemake log, .snakemake/log/*.snakemake.log)")
    s = summary(a.workdir, a.log or newest_log(a.workdir))
    if a.json:
        print(json.dumps(s, indent=1))
        return 0
    print(f"{s['log']}: {s['jobs']} jobs, {s['job_seconds']:.1f} job-seconds")
    print(f"{'rule':22s} {'jobs':>5s} {'job-s':>8s} {'share':>6s}")
    for rule, r in s["rules"].items():
        print(f"{rule:22s} {r['jobs']:5d} {r['seconds']:8.1f} {r['seconds'] / s['job_seconds']:6.1%}")
    for way, parts in s["physics"].items():
        phys = ", ".join(f"{k} {v:.1f} s" for k, v in parts.items())
        print(f"physics ({way}): {phys}; {s['physics_fraction'][way]:.1%} of the job-seconds")
    print(f"critical path: {s['critical_path_seconds']:.1f} s: {' -> '.join(s['critical_path'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
