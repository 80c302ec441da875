"""The workflow through snakemake-executor-plugin-slurm on a real single-node SLURM cluster.

Run by ``make test-slurm`` (which installs SLURM from Debian's packages); skipped by
plain ``make test`` unless GCV_SLURM=1.  The fixture starts munged, slurmctld and slurmd
by hand and stops every daemon it started, by PID, whatever the outcome.
"""

import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
CLUSTER = ROOT / "tests/slurm/cluster.sh"

pytestmark = [
    pytest.mark.slurm,
    pytest.mark.skipif(os.environ.get("GCV_SLURM") != "1", reason="make test-slurm runs these"),
]


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    d = tmp_path_factory.mktemp("slurm")
    subprocess.run(["bash", str(CLUSTER), "start", str(d)], check=True)
    os.environ["SLURM_CONF"] = str(d / "slurm.conf")
    try:
        yield d
    finally:
        subprocess.run(["scancel", "--user", "root"], capture_output=True)
        subprocess.run(["bash", str(CLUSTER), "stop", str(d)], check=True)


def reduced_config(**lammps) -> dict:
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["scenes"] = {
        "ten_particle": dict(cfg["scenes"]["ten_particle"], frame_interval=0.1, omega_t_end=12.5),
        "short_chains": dict(
            cfg["scenes"]["short_chains"], n=[6, 7, 10, 11, 12, 13, 14, 22, 24], omega_t_end=26.7, frame_interval=0.1
        ),
    }
    cfg.pop("tradeoff")
    cfg.pop("window")  # plain rules like the others; tests/test_workflow.py runs them locally
    cfg["lammps"].update(lammps)
    return cfg


def fake_lammps(where: Path, then: str) -> str:
    """A lammps.command that answers the config check's ``-h`` as the pinned LAMMPS does and runs
    ``then`` (shell) in its jobs: a LAMMPS that is slow to start, or one that fails."""
    where.mkdir(parents=True, exist_ok=True)
    fake = where / "fake_lmp"
    fake.write_text(f'#!/bin/sh\n[ "$1" = -h ] && exec "{BIN / "lmp"}" -h\n{then}\n')
    fake.chmod(0o755)
    return str(fake)


def snakemake(work: Path, cfg: dict, *extra, slurm=True, background=False, profile="slurm"):
    work.mkdir(parents=True, exist_ok=True)
    (work / "cfg.yaml").write_text(yaml.safe_dump(cfg))
    args = [
        str(BIN / "snakemake"),
        "-s",
        str(ROOT / "Snakefile"),
        "-d",
        str(work),
        "--configfile",
        str(work / "cfg.yaml"),
        *extra,
    ]
    # Test-only: poll every 2 s (the defaults suit a busy site, not a unit test).
    args += (
        [
            "--profile",
            str(ROOT / "profiles" / profile),
            "--seconds-between-status-checks",
            "2",
            "--slurm-init-seconds-before-status-checks",
            "2",
        ]
        if slurm
        else ["--cores", "2"]
    )
    env = dict(os.environ, PATH=f"{BIN}:{os.environ['PATH']}")
    if background:
        return subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    return subprocess.run(args, capture_output=True, text=True, env=env, timeout=600)


def verdicts(work: Path) -> list:
    recs = json.loads((work / "results/verdicts.json").read_text())
    return [{k: r[k] for k in ("claim", "verdict", "paper", "theory", "simulation", "tolerance")} for r in recs]


def test_slurm_run_gives_the_local_verdicts(cluster, tmp_path):
    cfg = reduced_config()
    t0 = time.time()
    local = snakemake(tmp_path / "local", cfg, slurm=False)
    t_local = time.time() - t0
    assert local.returncode == 0, local.stderr[-2000:]
    t0 = time.time()
    remote = snakemake(tmp_path / "slurm", cfg)
    t_slurm = time.time() - t0
    assert remote.returncode == 0, remote.stdout[-3000:] + remote.stderr[-3000:]
    batch = len(list((tmp_path / "slurm/.snakemake/slurm_logs").rglob("*.log")))
    # Submission overhead, printed for the README (pytest -s): per batch job.
    print(
        f"\nlocal {t_local:.1f} s; SLURM {t_slurm:.1f} s in {batch} batch jobs "
        f"({(t_slurm - t_local) / max(batch, 1):.1f} s overhead per batch job)"
    )
    assert verdicts(tmp_path / "slurm") == verdicts(tmp_path / "local")
    # The LAMMPS runs went through batch jobs: one per job of the local run's plan (rule all,
    # which has no command, runs in Snakemake itself); a scene's chains at both spacings share one.
    log = (tmp_path / "slurm/results/ten_particle/n10/dt/lammps.log").read_text()
    assert "Loop time" in log
    planned = re.findall(r"^(?:local)?rule (\w+):$", local.stdout + local.stderr, re.M)
    assert planned.count("simulate") == 2, planned
    assert batch == len(planned) - planned.count("all"), (batch, planned)


def test_mpi_profile_runs_lammps_through_srun(cluster, tmp_path):
    cfg = reduced_config()
    cfg["scenes"] = {"ten_particle": cfg["scenes"]["ten_particle"]}
    local = snakemake(tmp_path / "local", cfg, slurm=False)
    assert local.returncode == 0
    remote = snakemake(tmp_path / "mpi", cfg, profile="slurm-mpi")
    assert remote.returncode == 0, remote.stdout[-3000:] + remote.stderr[-3000:]
    assert "on 2 procs" in (tmp_path / "mpi/results/ten_particle/n10/dt/lammps.log").read_text()
    assert verdicts(tmp_path / "mpi") == verdicts(tmp_path / "local")


def _running_simulate_job(deadline):
    while time.time() < deadline:
        q = subprocess.run(["squeue", "-h", "-o", "%i %j %T"], capture_output=True, text=True).stdout
        for line in q.splitlines():
            jid, name, state = line.split()[:3]
            if state == "RUNNING":
                return jid
        time.sleep(1)
    return None


def test_cancelled_job_fails_and_rerun_completes_only_what_is_missing(cluster, tmp_path):
    work = tmp_path / "cancel"
    slow = fake_lammps(tmp_path, f'sleep 25\nexec "{BIN / "lmp"}" "$@"')
    cfg = reduced_config(command=slow)
    proc = snakemake(work, cfg, background=True)
    jid = _running_simulate_job(time.time() + 120)
    assert jid, "no job started"
    time.sleep(3)
    subprocess.run(["scancel", jid], check=True)
    out, _ = proc.communicate(timeout=300)
    assert proc.returncode != 0
    assert "error" in out.lower()
    # No records file of a cancelled job survives: every one left reads back whole and verified.
    from analysis.records.store import read_runs

    for records in work.glob("results/*/records_*.h5"):
        assert read_runs(records), records
    done = snakemake(work, reduced_config(command=slow), "--dry-run")
    assert done.returncode == 0
    rerun = snakemake(work, reduced_config())  # the same config but a fast command: params changed
    assert rerun.returncode == 0, rerun.stdout[-3000:]
    assert (work / "results/verdicts.json").exists()


def test_a_failing_rule_surfaces_its_log_path(cluster, tmp_path):
    work = tmp_path / "fail"
    r = snakemake(work, reduced_config(command=fake_lammps(tmp_path, "exit 1")))
    assert r.returncode != 0
    out = r.stdout + r.stderr
    assert "logs/simulate.txt" in out
