"""Benchmark: the default workflow (make run), its LAMMPS time and store stage per scene, and
the dump-to-HDF5 throughput.

    .venv/bin/python bench/make_run.py [--configfile config.yaml] [--skip-workflow]

1. Runs Snakemake on the config in a fresh temporary directory (all cores) and prints,
   per scene, LAMMPS's loop seconds and ns per atom-step (its lammps.log), the store
   stage's seconds and atom-frames/s (rerun here on the scene's runs), and LAMMPS's share.
2. Writes one dump of 10^6 atom-frames (N = 1000, 1001 frames) both binary and as
   17-digit text, and reads each through MDAnalysis (analysis.reading.dump.read_dump), in the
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


def _timed(cmd: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    return time.perf_counter() - t0


def workflow(configfile: Path) -> None:
    """The workflow's wall time, then per scene LAMMPS's loop time and atom-steps (from each
    lammps.log) and the store stage timed here, by rerunning it on the scene's runs at dt."""
    from analysis.reading.lammps_log import parse_log

    work = Path(tempfile.mkdtemp(prefix="make-run-"))
    snakemake = [str(BIN / "snakemake"), "--cores", "2", "-q", "-s", str(ROOT / "Snakefile"), "-d", str(work)]
    total = _timed([*snakemake, "--configfile", str(configfile)])
    res = work / "results"
    lammps = defaultdict(lambda: [0.0, 0])
    frames = defaultdict(int)
    for log in res.glob("*/n*/*/lammps.log"):
        scene = log.parts[-4]
        info = parse_log(log)
        lammps[scene][0] += info["loop_s"]
        lammps[scene][1] += info["atom_steps"]
        if log.parts[-2] == "dt":
            with h5py.File(res / scene / "records_dt.h5") as f:
                frames[scene] += f[f"{log.parts[-3]}_dt/velocity"].size
    print(f"workflow on {configfile.name}: {total:.1f} s wall on 2 cores (including Snakemake start-up)")
    print(
        f"{'scene':14s} {'LAMMPS s':>9s} {'atom-steps':>11s} {'ns/atom-st':>10s} {'store s':>8s} {'atom-frames/s':>14s}"
    )
    loop_total = 0.0
    for scene in sorted(lammps):
        loop, steps = lammps[scene]
        loop_total += loop
        dirs = sorted(str(p.parent) for p in res.glob(f"{scene}/n*/dt/lammps.log"))
        store = _timed(
            [str(BIN / "python"), "-m", "analysis", "store", str(res / scene / "rerun_dt.h5"), "--runs", *dirs]
        )
        print(
            f"{scene:14s} {loop:9.2f} {steps:11.3g} {loop / steps * 1e9:10.1f} {store:8.2f} "
            f"{frames[scene] / store:14.3g}"
        )
    print(
        f"LAMMPS loops: {loop_total:.1f} s summed over runs = {loop_total / total:.0%} of the wall time "
        f"({loop_total / (2 * total):.0%} of the 2 cores' time)"
    )
    shutil.rmtree(work)


def dump_throughput() -> None:
    t0 = time.perf_counter()
    import MDAnalysis  # noqa: F401  (once per store job, whatever its size)

    print(f"MDAnalysis import: {time.perf_counter() - t0:.2f} s (paid once per store job)")
    from analysis.reading.dump import read_dump
    from lammps_inputs.chain import unit_scene, write_input_files

    work = Path(tempfile.mkdtemp(prefix="dumpread-"))
    base = unit_scene(1000, 100.0, frame_interval=0.1)
    rates = {}
    for fmt in ("binary", "text"):
        d = work / fmt
        write_input_files({"name": "bench", "scene": dict(base, dump_format=fmt), "inputs_sha256": "bench"}, d)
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
    if not a.configfile.is_file():
        ap.error(f"--configfile {a.configfile}: no such file")
    if not a.skip_workflow:
        workflow(a.configfile.resolve())
    dump_throughput()
