"""Shared fixtures: running a small LAMMPS chain in a temporary directory."""
from __future__ import annotations

import copy
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent


@pytest.fixture(scope="session")
def default_config() -> dict:
    return yaml.safe_load((ROOT / "config.yaml").read_text())


@pytest.fixture
def config(default_config) -> dict:
    return copy.deepcopy(default_config)


def lmp() -> str:
    exe = BIN / "lmp"
    return str(exe) if exe.exists() else shutil.which("lmp")


def run_chain(tmp: Path, scene: dict, name: str = "ten_particle", launcher=()) -> Path:
    """Generate and run one chain in tmp; return the run directory."""
    from lammps_inputs.chain import write_run

    tmp.mkdir(parents=True, exist_ok=True)
    write_run({"name": name, "spacing": "dt", "scene": scene, "config_sha256": "test"}, tmp)
    subprocess.run([*launcher, lmp(), "-in", "chain.in", "-log", "lammps.log", "-screen", "none"],
                   cwd=tmp, check=True, capture_output=True)
    return tmp


@pytest.fixture
def ten_scene(default_config) -> dict:
    from analysis.config import resolved_scene

    return resolved_scene(default_config, "ten_particle")


def dump_of(run: Path) -> Path:
    """The trajectory dump a run wrote: binary by default, text when asked."""
    return next(p for p in (run / "chain.bin", run / "chain.dump") if p.exists())
