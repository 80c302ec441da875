"""Benchmark: the default workflow, stage by stage, and the dump-to-HDF5 throughput.

    .venv/bin/python bench/pipeline.py [--configfile config.yaml] [--skip-workflow]

1. Runs Snakemake on the config in a fresh temporary directory (all cores) and prints,
   per scene, the wall seconds of each stage (Snakemake benchmark files), the LAMMPS
   throughput in atom-steps/s and ns per atom-step, and LAMMPS's share of the run.
2. Writes one dump of 10^6 atom-frames (N = 1000, 1001 frames) both binary and as
   17-digit text, and reads each through MDAnalysis (analysis.dump.read_dump), in the
   same run, so that the ratio is meaningful on a noisy machine.
Figures, not a test.
"""

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import h5py

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent


def _seconds(tsv: Path) -> float:
    head, row = tsv.read_text().splitlines()[:2]
    return float(row.split("\t")[head.split("\t").index("s")])


def workflow(configfile: Path) -> None:
    from analysis.lammps_log import parse_log

    work = Path(tempfile.mkdtemp(prefix="pipeline-"))
    t0 = time.perf_counter()
    subprocess.run(
        [
            str(BIN / "snakemake"),
            "--cores",
            "2",
            "-q",
            "-s",
            str(ROOT / "Snakefile"),
            "-d",
            str(work),
            "--configfile",
            str(configfile),
        ],
        check=True,
    )
    total = time.perf_counter() - t0
    res = work / "results"
    stages = defaultdict(lambda: defaultdict(float))
    lammps = defaultdict(lambda: [0.0, 0])
    frames = defaultdict(int)
    for tsv in res.glob("*/n*/*/benchmark.tsv"):
        scene = tsv.parts[-4]
        stages[scene]["simulate"] += _seconds(tsv)
        info = parse_log(tsv.parent / "lammps.log")
        lammps[scene][0] += info["loop_s"]
        lammps[scene][1] += info["atom_steps"]
        with h5py.File(tsv.parent / "run.h5") as f:
            frames[scene] += f["velocity"].size
    for tsv in res.glob("*/bench/*.tsv"):
        stages[tsv.parts[-3]][tsv.stem.split("_")[0]] += _seconds(tsv)
    print(f"workflow on {configfile.name}: {total:.1f} s wall on 2 cores (including Snakemake start-up)")
    print(
        f"{'scene':14s} {'simulate':>9s} {'store':>7s} {'compare':>8s} {'plot':>6s} "
        f"{'atom-steps':>11s} {'Matom-st/s':>10s} {'ns/atom-st':>10s} {'atom-frames/s':>14s}"
    )
    sim_total = 0.0
    for scene in sorted(stages):
        s = stages[scene]
        loop, steps = lammps[scene]
        sim_total += s["simulate"]
        print(
            f"{scene:14s} {s['simulate']:9.2f} {s['store']:7.2f} {s['compare']:8.2f} {s['plot']:6.2f} "
            f"{steps:11.3g} {steps / loop / 1e6:10.2f} {loop / steps * 1e9:10.1f} "
            f"{frames[scene] / max(s['store'], 1e-9):14.3g}"
        )
    print(
        f"LAMMPS runs: {sim_total:.1f} s summed over jobs = {sim_total / total:.0%} of the wall time "
        f"({sim_total / (2 * total):.0%} of the 2 cores' time)"
    )
    shutil.rmtree(work)


def dump_throughput() -> None:
    t0 = time.perf_counter()
    import MDAnalysis  # noqa: F401  (once per store job, whatever its size)

    print(f"MDAnalysis import: {time.perf_counter() - t0:.2f} s (paid once per store job)")
    from analysis.dump import read_dump
    from lammps_inputs.chain import write_input_files

    work = Path(tempfile.mkdtemp(prefix="dumpread-"))
    base = {
        "n": 1000,
        "k": 1.0,
        "m": 1.0,
        "d": 1.0,
        "v0": 0.01,
        "omega_dt": 0.01,
        "omega_t_end": 100.0,
        "frame_interval": 0.1,
        "contact_model": "pair",
    }
    rates = {}
    for fmt in ("binary", "text"):
        d = work / fmt
        write_input_files({"name": "bench", "scene": dict(base, dump_format=fmt), "config_sha256": "bench"}, d)
        t0 = time.perf_counter()
        subprocess.run(
            [str(BIN / "lmp"), "-in", "chain.in", "-log", "lammps.log", "-screen", "none"], cwd=d, check=True
        )
        t_lmp = time.perf_counter() - t0
        dump = d / ("chain.bin" if fmt == "binary" else "chain.dump")
        t0 = time.perf_counter()
        data = read_dump(dump)
        t_read = time.perf_counter() - t0
        af = data["vx"].size
        rates[fmt] = af / t_read
        print(
            f"{fmt:6s} dump: LAMMPS {t_lmp:5.2f} s, {dump.stat().st_size / 1e6:6.1f} MB, "
            f"read through MDAnalysis {t_read:5.2f} s = {af / t_read:.3g} atom-frames/s (float64)"
        )
    print(f"binary/text read-rate ratio: {rates['binary'] / rates['text']:.1f}")
    shutil.rmtree(work)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--configfile", type=Path, default=ROOT / "config.yaml")
    ap.add_argument("--skip-workflow", action="store_true")
    a = ap.parse_args()
    if not a.skip_workflow:
        workflow(a.configfile.resolve())
    dump_throughput()
