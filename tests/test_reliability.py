"""No wrong verdict from a legal-looking config, no stale success after a fault, clear errors.

Each test provokes one failure a user met: a refusal names the key and the value; a
detection corrupts a file the way it happens and expects the named error or a rebuild.
"""

import json
import shlex
import shutil
import subprocess
import sys

import numpy as np
import pytest
import yaml

from pipeline.config import ConfigError, check_config, load_config
from tests.conftest import BIN, ROOT, dump_of, refused, run_chain, snakemake, tiny_config

# ---------------------------------------------------------------- 1. sampling is part of the uncertainty


def test_a_frame_interval_too_coarse_for_t_star_is_refused(config):
    config["scenes"]["ten_particle"]["frame_interval"] = 0.5
    refused(config, "scenes.ten_particle.frame_interval = 0.5", "allowed range [omega_dt, 0.2]")


def test_too_few_thermo_rows_in_the_fit_range_are_refused(config):
    config["scenes"]["pulse"]["thermo_interval"] = 1.0e6
    refused(config, "scenes.pulse.thermo_interval = 1000000.0", "thermo rows", "allowed range (0, ")


def test_the_sampling_error_enters_the_uncertainty():
    """Every other frame dropped: the difference joins the record's uncertainty."""
    from analysis.compare import every_other_frame, sampling_error, verdict
    from analysis.observables import t_star
    from theory import registry
    from theory.exact import solve_chain

    times = np.arange(0, 13.0, 0.2)
    sol = solve_chain(10, times=times)
    run = {"time": times, "displacement": sol.displacements, "velocity": sol.velocities}
    full, sparse = t_star({10: run}, None), t_star({10: every_other_frame(run)}, None)
    samp = float(sampling_error(full, sparse))
    assert samp > abs(full - sol.t_star)  # a bound for the error of the frames as read
    entry = registry.claim("n10.t_star")
    r = verdict(entry, sol.t_star, full, full, {}, error_bound=0.0, sampling=samp)
    assert r["uncertainty"] == pytest.approx(samp) and "sampling" in r["tolerance_reason"]


# ---------------------------------------------------------------- 2. chains too short for their claims


def test_flyoff_chains_too_short_for_the_law_are_refused(config):
    config["scenes"]["flyoff"]["n"] = [2, 3, 4]
    refused(config, "scenes.flyoff.n = [2, 3, 4]", "allowed range [11, inf)")


# ---------------------------------------------------------------- 3. N = 1 through the workflow


@pytest.mark.workflow
@pytest.mark.lammps
def test_a_single_particle_runs_through_the_workflow(tmp_path):
    """N = 1 (the tradeoff's exact case): LAMMPS gives it no temperature, the store does not call it diverged."""
    cfg = tiny_config()
    cfg["tradeoff"]["cases"] = {"ten_particle": {"n": 1, "omega_t_end": 2.0, "particles": 1}}
    (tmp_path / "one.yaml").write_text(yaml.safe_dump(cfg))
    r = snakemake(tmp_path, tmp_path / "one.yaml", "results/tradeoff.json")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    records = json.loads((tmp_path / "results/tradeoff.json").read_text())
    assert records and max(rec["error_max"] for rec in records) < 1e-12  # a free particle: exact


# ---------------------------------------------------------------- 4. a truncated dump


@pytest.mark.lammps
def test_a_dump_cut_at_a_frame_boundary_is_refused(tmp_path, ten_scene):
    from analysis.store import IncompleteRunError, store_run
    from lammps_inputs.chain import frame_steps

    run = run_chain(tmp_path, dict(ten_scene, omega_t_end=12.0))
    dump = dump_of(run)
    data = dump.read_bytes()
    frames = len(frame_steps(json.loads((run / "scene.json").read_text())["scene"]))
    assert len(data) % frames == 0
    dump.write_bytes(data[: -len(data) // frames])  # the last frame, exactly
    meta = json.loads((run / "scene.json").read_text())
    with pytest.raises(IncompleteRunError, match=str(dump)):
        store_run(dump, run / "lammps.log", run / "chain.in", "ten_particle", meta["scene"], "x", tmp_path / "r.h5")
    dump.write_bytes(data[: len(data) // 2 + 5])  # mid-frame: the message names the file
    from analysis.binary_dump import BinaryDumpError

    with pytest.raises(BinaryDumpError, match=str(dump)):
        store_run(dump, run / "lammps.log", run / "chain.in", "ten_particle", meta["scene"], "x", tmp_path / "r.h5")
    assert not (tmp_path / "r.h5").exists()


# ---------------------------------------------------------------- 6-8. non-finite, integer, duplicate keys


@pytest.mark.parametrize(
    "where,key,value",
    [
        (("scenes", "ten_particle"), "m", float("inf")),
        (("scenes", "pulse"), "omega_t_end", float("nan")),
        (("scenes", "ten_particle"), "k", float("-inf")),
    ],
)
def test_non_finite_numbers_are_refused(config, where, key, value):
    config[where[0]][where[1]][key] = value
    refused(config, f"{'.'.join(where)}.{key} = {value!r}", "not a finite number")


def test_nan_in_a_list_is_refused(config):
    config["tradeoff"]["omega_dts"][2] = float("nan")
    refused(config, "tradeoff.omega_dts.2 = nan", "not a finite number", key="tradeoff.omega_dts.2")


@pytest.mark.parametrize("where,value", [(("ten_particle", "n"), 10.0), (("short_chains", "n"), [6.0, 7, 10])])
def test_a_float_is_not_an_integer(config, where, value):
    config["scenes"][where[0]][where[1]] = value
    refused(config, f"scenes.{where[0]}.n", "wrong type", "integer")


@pytest.mark.workflow
def test_duplicate_keys_are_refused_with_both_lines(tmp_path):
    text = (ROOT / "config.yaml").read_text() + "preset: fast\n"
    (tmp_path / "dup.yaml").write_text(text)
    with pytest.raises(ConfigError) as e:
        load_config(tmp_path / "dup.yaml")
    first = next(i for i, line in enumerate(text.splitlines(), 1) if line.startswith("preset:"))
    assert e.value.keys == ["preset"]
    assert f"key 'preset' appears twice, on lines {first} and {len(text.splitlines())}" in str(e.value)
    r = snakemake(tmp_path, tmp_path / "dup.yaml", "-n")
    assert r.returncode != 0 and "appears twice" in r.stdout + r.stderr


# ---------------------------------------------------------------- 9. the cost guard


def test_a_run_far_beyond_the_machine_is_refused_with_its_cost(config):
    config["scenes"]["flyoff"]["n"] = [200, 400, 400000]
    msg = refused(config, "max_atom_steps = 1e+11", "atom-steps", "core-hours", "scenes.flyoff", key="max_atom_steps")
    config["max_atom_steps"] = 1e14
    check_config(config)  # the key raises the ceiling
    assert "e+13" in msg


def test_the_cost_estimate_prices_the_window_at_its_own_rate(config):
    """Core-hours: the window's atom-steps at its measured rate, the scenes' at the plain chain's."""
    import re

    from pipeline.config import NS_PER_ATOM_STEP, WINDOW_NS_PER_ATOM_STEP, atom_steps

    config["max_atom_steps"] = 1e6
    est = atom_steps(config)
    msg = refused(config, "core-hours", key="max_atom_steps")
    hours = float(re.search(r"about ([0-9.e+-]+) core-hours", msg).group(1))
    scenes = sum(v for k, v in est.items() if k != "window")
    want = (scenes * NS_PER_ATOM_STEP + est["window"] * WINDOW_NS_PER_ATOM_STEP) * 1e-9 / 3600
    assert est["window"] > 0 and hours == pytest.approx(want, rel=2e-3)  # printed to 3 digits
    assert hours > sum(est.values()) * NS_PER_ATOM_STEP * 1e-9 / 3600


def test_the_exact_solver_cli_is_bounded():
    r = subprocess.run([sys.executable, "-m", "theory", "exact", "--n", "1000000"], capture_output=True, text=True)
    assert r.returncode == 2 and "allowed range [1, 20000]" in r.stderr and len(r.stderr.splitlines()) == 1


# ---------------------------------------------------------------- 10. the module command lines


def _cli(*args):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, cwd=ROOT)


def test_lammps_inputs_cli_refuses_bad_meta(tmp_path):
    meta = json.loads(
        next((ROOT / "tests").glob("conftest.py")).read_text()
        and json.dumps(
            {
                "name": "ten_particle",
                "spacing": "dt",
                "config_sha256": "x",
                "scene": {
                    "n": 10,
                    "k": 1.0,
                    "m": 1.0,
                    "d": 1.0,
                    "v0": 0.01,
                    "omega_dt": 0.01,
                    "omega_t_end": 13.0,
                    "contact_model": "pair",
                    "frame_interval": 0.05,
                },
            }
        )
    )
    for bad, frag in (
        ("{bad", "Expecting property name"),
        (json.dumps({"scene": {}}), "META.name: missing key"),
        (json.dumps({**meta, "scene": {**meta["scene"], "omega_t_end": -1000}}), "scene.omega_t_end = -1000"),
        (json.dumps({**meta, "scene": {k: v for k, v in meta["scene"].items() if k != "k"}}), "scene.k: missing key"),
    ):
        r = _cli("-m", "lammps_inputs", bad, str(tmp_path))
        assert r.returncode == 2 and frag in r.stderr and len(r.stderr.splitlines()) == 1, r.stderr
    assert not (tmp_path / "chain.in").exists()
    assert _cli("-m", "lammps_inputs", json.dumps(meta), str(tmp_path)).returncode == 0
    assert "usage" in _cli("-m", "lammps_inputs", "--help").stdout


def test_config_cli(tmp_path):
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["scenes"]["pulse"]["omega_t_end"] = float("nan")
    (tmp_path / "nan.yaml").write_text(yaml.safe_dump(cfg))
    r = _cli("-m", "pipeline.config", str(tmp_path / "nan.yaml"))
    assert r.returncode == 2 and "scenes.pulse.omega_t_end = nan" in r.stderr
    r = _cli("-m", "pipeline.config")
    assert r.returncode == 2 and "usage" in r.stderr
    assert _cli("-m", "pipeline.config", "config.yaml").returncode == 0


@pytest.mark.parametrize("value", ["1e7", "inf", "nan", "-5"])
def test_bench_window_refuses_horizons_the_config_refuses(value):
    r = _cli("bench/window.py", "--omega-t", value, "--json")
    assert r.returncode == 2 and "allowed range (0, 1e+06]" in r.stderr


# ---------------------------------------------------------------- 11. --config merges into config.yaml


@pytest.mark.workflow
def test_config_override_merges_into_the_default_config(tmp_path):
    r = subprocess.run(
        [str(BIN / "snakemake"), "-n", "--cores", "1", "--config", "preset=long"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert "flyoff_n100000" in r.stdout + r.stderr  # the long preset's horizon, on config.yaml's scenes


# ---------------------------------------------------------------- 12. LAMMPS's own message


@pytest.mark.workflow
def test_lammps_message_reaches_the_rule_log_and_the_error(tmp_path):
    fake = tmp_path / "fake_lmp"
    fake.write_text(
        "#!/bin/sh\n# like LAMMPS: the error goes to the -log file, nothing to the screen\n"
        'while [ $# -gt 0 ]; do [ "$1" = -log ] && log=$2; shift; done\n'
        "echo 'ERROR: Lost atoms: original 10 current 9 (fake)' > \"$log\"; exit 1\n"
    )
    fake.chmod(0o755)
    cfg = tiny_config()
    cfg["lammps"]["command"] = str(fake)
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    r = snakemake(tmp_path, tmp_path / "c.yaml", "results/ten_particle/n10/dt/chain.bin")
    assert r.returncode != 0 and "ERROR: Lost atoms" in r.stdout + r.stderr
    assert "ERROR: Lost atoms" in (tmp_path / "results/ten_particle/n10/dt/logs/simulate.txt").read_text()


# ---------------------------------------------------------------- 14-15. interpreter and warnings


def test_a_wrong_python_is_refused_before_a_venv_is_made(tmp_path):
    for f in ("Makefile", "pyproject.toml", "requirements.lock"):
        shutil.copy(ROOT / f, tmp_path / f)
    fake = tmp_path / "python3.10"
    fake.write_text(
        f'#!/bin/sh\nexec {shlex.quote(sys.executable)} -c "import sys; sys.version_info = (3, 10, 0); '
        f'sys.argv = sys.argv[1:]; exec(sys.argv[0])" "$2"\n'
    )
    fake.chmod(0o755)
    r = subprocess.run(["make", "venv", f"PYTHON={fake}"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode != 0 and "needs Python 3.11" in r.stdout + r.stderr
    assert not (tmp_path / ".venv").exists()
    (tmp_path / ".venv/bin").mkdir(parents=True)
    shutil.copy(fake, tmp_path / ".venv/bin/python")
    r = subprocess.run(["make", "venv"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode != 0 and "remove .venv" in r.stdout + r.stderr


@pytest.mark.workflow
def test_a_dry_run_prints_no_schema_warning():
    r = subprocess.run([str(BIN / "snakemake"), "-n", "--cores", "1"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0 and "No validator found" not in r.stdout + r.stderr
