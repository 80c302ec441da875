"""Benchmark: where a workflow run spends its time, per rule, read from the run's own records.

    .venv/bin/python bench/jobs.py [WORKDIR] [--log SNAKEMAKE_LOG] [--json]

Reads the newest Snakemake log of WORKDIR (.snakemake/log/; a run made without -q, as make run
is) for every job it ran (rule, inputs, outputs, benchmark file), and each job's benchmark file
for its seconds.  Prints, per rule, the job count and the job-seconds; the critical path (the
longest chain of jobs by their seconds, through the files one makes and another reads); and the
fraction of the job-seconds spent in physics:

- LAMMPS: the loop time of every lammps.log under results/ (LAMMPS's own "Loop time");
- the moving window: the seconds inside LAMMPS's runs of every window record (its cost.lammps_s);
- the exact solver: the similarity_energy and exact_chains jobs.

Figures, not a test: compare the rows of one run, or two runs made back to back.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

#: The rules whose whole job is the exact solver.
EXACT_RULES = ("similarity_energy", "exact_chains")


def parse_jobs(log: Path) -> list[dict]:
    """Every job of a Snakemake log: {"rule", "jobid", "input", "output", "benchmark"}."""
    jobs, job = [], None
    for line in log.read_text(errors="replace").splitlines():
        m = re.match(r"^(?:local)?rule (\S+):$", line)
        if m:
            job = {"rule": m.group(1), "input": [], "output": [], "benchmark": None, "jobid": None}
            jobs.append(job)
            continue
        if job is None or not line.startswith("    "):
            if not line.startswith("    "):
                job = None if not line.startswith("[") else job
            continue
        key, _, val = line.strip().partition(": ")
        if key in ("input", "output"):
            job[key] = [v.strip() for v in val.split(",") if v.strip()]
        elif key == "benchmark":
            job["benchmark"] = val.strip()
        elif key == "jobid":
            job["jobid"] = int(val)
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


def physics_seconds(workdir: Path, jobs: list[dict]) -> dict[str, float]:
    """Seconds of physics: LAMMPS's loops, the window's LAMMPS runs, the exact solver's jobs."""
    from analysis.lammps_log import parse_log

    lammps = sum(parse_log(log)["loop_s"] for log in (workdir / "results").rglob("lammps.log"))
    window = 0.0
    for rec in (workdir / "results").rglob("window.h5"):
        import h5py

        with h5py.File(rec, "r") as f:
            cost = f.attrs.get("cost")
            if cost is not None:
                window += float(json.loads(cost).get("lammps_s", 0.0))
    exact = sum(j["seconds"] for j in jobs if j["rule"] in EXACT_RULES)
    return {"LAMMPS": lammps, "window": window, "exact solver": exact}


def summary(workdir: Path, log: Path) -> dict:
    jobs = [j for j in parse_jobs(log) if j["jobid"] is not None]
    for j in jobs:
        j["seconds"] = benchmark_seconds(workdir, j["benchmark"])
    per_rule = defaultdict(lambda: [0, 0.0])
    for j in jobs:
        per_rule[j["rule"]][0] += 1
        per_rule[j["rule"]][1] += j["seconds"]
    total = sum(s for _, s in per_rule.values())
    physics = physics_seconds(workdir, jobs)
    crit, path = critical_path(jobs)
    return {
        "log": str(log),
        "jobs": len(jobs),
        "job_seconds": total,
        "rules": {r: {"jobs": n, "seconds": s} for r, (n, s) in sorted(per_rule.items(), key=lambda x: -x[1][1])},
        "physics": physics,
        "physics_fraction": sum(physics.values()) / total if total else float("nan"),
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
    s = summary(a.workdir, a.log or newest_log(a.workdir))
    if a.json:
        print(json.dumps(s, indent=1))
        return 0
    print(f"{s['log']}: {s['jobs']} jobs, {s['job_seconds']:.1f} job-seconds")
    print(f"{'rule':22s} {'jobs':>5s} {'job-s':>8s} {'share':>6s}")
    for rule, r in s["rules"].items():
        print(f"{rule:22s} {r['jobs']:5d} {r['seconds']:8.1f} {r['seconds'] / s['job_seconds']:6.1%}")
    phys = ", ".join(f"{k} {v:.1f} s" for k, v in s["physics"].items())
    print(f"physics: {phys}; {s['physics_fraction']:.1%} of the job-seconds")
    print(f"critical path: {s['critical_path_seconds']:.1f} s: {' -> '.join(s['critical_path'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
