"""LAMMPS chain: the generated input, both contact models, and agreement with theory."""

from pathlib import Path

import numpy as np
import pytest

from analysis.reading.dump import DumpPrecisionError, check_full_precision, read_dump
from lammps_inputs.chain import chain_input
from lammps_inputs.lammps_api import lammps
from theory.exact import solve_chain

from .conftest import dump_of, lmp, run_chain

pytestmark = pytest.mark.lammps


def test_input_is_commented_and_full_precision(ten_scene):
    text = chain_input("ten_particle", ten_scene, "abc123")
    assert "inputs sha256 abc123" in text.splitlines()[0]
    for block in ("Lattice", "Contact model", "Impact", "Integrator", "Outputs"):
        assert f"# --- {block}" in text
    assert "format float %.16e" in text
    # One-sided either way: the kind's default pair (harmonic/cut, cut at d) and the lepton bond.
    assert "pair_style      harmonic/cut" in text
    assert "step(-r)" in chain_input("ten_particle", dict(ten_scene, contact_model="bond"), "abc123")


def test_bond_and_pair_models_give_the_same_trajectory(tmp_path, ten_scene):
    bond = read_dump(dump_of(run_chain(tmp_path / "bond", dict(ten_scene, contact_model="bond"))))
    pair = read_dump(dump_of(run_chain(tmp_path / "pair", dict(ten_scene, contact_model="pair"))))
    assert np.array_equal(bond["step"], pair["step"])
    scale = np.abs(bond["vx"]).max()
    assert np.abs(bond["vx"] - pair["vx"]).max() <= 1e-12 * scale
    assert np.abs(bond["ux"] - pair["ux"]).max() <= 1e-12 * scale * bond["step"][-1]


def test_motion_stays_on_the_x_axis(tmp_path, ten_scene):
    run = run_chain(tmp_path, dict(ten_scene, dump_format="text"))
    rows = [
        line.split()
        for line in (run / "chain.dump").read_text().splitlines()
        if line[:1].isdigit() and len(line.split()) == 6
    ]
    assert rows and all(float(r[2]) == 0.0 and float(r[3]) == 0.0 for r in rows)


def _final_velocities(tmp, scene, omega_dt):
    s = dict(scene, omega_dt=omega_dt, frame_interval=scene["omega_t_end"])
    data = read_dump(dump_of(run_chain(tmp, s)))
    return data["vx"][-1] / scene["v0"]


def test_lammps_matches_theory_within_the_verlet_dt2_error(tmp_path, ten_scene):
    exact = solve_chain(10).final_velocities
    vel = {odt: _final_velocities(tmp_path / str(odt), ten_scene, odt) for odt in (0.01, 0.02, 0.04)}
    err = {odt: np.abs(v - exact).max() for odt, v in vel.items()}
    # Global error C dt^2: halving dt divides the error by about 4.
    for a, b in ((0.02, 0.01), (0.04, 0.02)):
        assert 2.5 < err[a] / err[b] < 6.5, err
    # The workflow's tolerance: 3 x the Richardson bound max|v(2dt) - v(dt)|/3 (analysis.judging.compare).
    bound = np.abs(vel[0.02] - vel[0.01]).max() / 3
    assert err[0.01] <= 3 * bound
    assert err[0.01] < 1e-4


def test_binary_and_text_dumps_read_the_same_float64_numbers(tmp_path, ten_scene):
    """Both paths go through MDAnalysis; the text dump's 17 digits round-trip every float64."""
    binary = read_dump(dump_of(run_chain(tmp_path / "b", ten_scene)))
    text = read_dump(dump_of(run_chain(tmp_path / "t", dict(ten_scene, dump_format="text"))))
    for key in ("step", "ux", "vx"):
        assert np.array_equal(binary[key], text[key])
    assert binary["vx"].dtype == np.float64


def test_binary_reader_is_an_mdanalysis_trajectory(tmp_path, ten_scene):
    from analysis.reading.binary_dump import binary_universe

    uni = binary_universe(dump_of(run_chain(tmp_path, ten_scene)))
    from lammps_inputs.chain import frame_steps

    assert uni.atoms.n_atoms == 10 and len(uni.trajectory) == len(frame_steps(ten_scene))  # every frame asked for
    ts = uni.trajectory[-1]
    assert ts.data["step"] == 1300 and ts.data["ux"].dtype == np.float64
    assert np.allclose(ts.positions[:, 0], np.arange(10) + ts.data["ux"], atol=1e-5)  # float32


def test_reader_refuses_a_six_digit_dump(tmp_path, ten_scene):
    run = run_chain(tmp_path, dict(ten_scene, dump_format="text"))
    check_full_precision(run / "chain.dump")
    text = (run / "chain.dump").read_text()
    lines = []
    for line in text.splitlines():
        parts = line.split()
        if line[:1].isdigit() and len(parts) == 6:
            line = " ".join([parts[0]] + [f"{float(p):g}" for p in parts[1:]])
        lines.append(line)
    (tmp_path / "six.dump").write_text("\n".join(lines) + "\n")
    with pytest.raises(DumpPrecisionError, match="17-digit"):
        read_dump(tmp_path / "six.dump")


def test_python_module_loads_with_its_mpi_library():
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none"])
    try:
        assert lmp.version() >= 20250722
        assert "LEPTON" in lmp.installed_packages and "MOLECULE" in lmp.installed_packages
    finally:
        lmp.close()


def test_the_neighbour_clock_misses_no_contact():
    """N steps at v0 move no particle farther than a quarter of the skin, and N is the largest such."""
    from lammps_inputs.chain import NEIGHBOUR_SKIN, neighbour_rebuild_steps

    for d, v0_dt in ((1.0, 5e-4), (2.0, 1e-3), (1e-3, 3e-7), (1.0, 0.2)):
        n = neighbour_rebuild_steps(d, v0_dt)
        assert n == 1 or n * v0_dt <= NEIGHBOUR_SKIN * d / 4 < (n + 1) * v0_dt


def _collision(gap: float) -> np.ndarray:
    """Final velocities (v0) of a particle that hits a resting chain of five from ``gap`` d away:
    the pair is outside the neighbour list at the start and must enter it in time."""
    from lammps_inputs.window import window_box

    v0, omega_dt, n = 0.01, 0.05, 6
    x = np.zeros(3 * n)
    x[0::3] = [-gap - 1.0, 0.0, 1.0, 2.0, 3.0, 4.0]
    v = np.zeros(3 * n)
    v[0] = v0
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none"])
    try:
        lmp.commands_string(window_box(-100.0, 100.0, omega_dt, v0))
        lmp.create_atoms(n, list(range(1, n + 1)), [1] * n, x.tolist(), v.tolist())
        lmp.command(f"run {round((gap + 20.0) / v0 / omega_dt)}")
        return np.array(lmp.numpy.extract_atom("v")[:n, 0]) / v0
    finally:
        lmp.close()


def test_the_neighbour_clock_gives_the_trajectory_of_a_rebuild_at_every_step(monkeypatch):
    """A rebuild every N steps instead of every step changes no bit, even for a pair that closes
    from far outside the list: a particle has at most two contacts, whose sum does not depend on
    the order of the neighbour list, and no pair can close by the skin between two rebuilds."""
    import lammps_inputs.chain as chain

    assert chain.neighbour_rebuild_steps(1.0, 0.01 * 0.05) > 100
    clock = _collision(3.0)
    assert clock[-1] > 0.5  # the impact went through the chain
    monkeypatch.setattr(chain, "neighbour_rebuild_steps", lambda d, v0_dt: 1)
    assert np.array_equal(clock, _collision(3.0))


def test_one_lammps_process_runs_every_chain_of_a_job_as_a_process_each_would(tmp_path, ten_scene):
    """lammps_inputs.simulate: two chains in one LAMMPS process, under a path with a space, a quote,
    '#' and '$' (the input triple-quotes it), give each run its own log (with the version line
    LAMMPS writes once) and the dump a process of its own gives, bit for bit."""
    import json
    import os

    from lammps_inputs.simulate import main as simulate_main
    from pipeline.runs import with_identity

    home = tmp_path / "a b'c #$x wd_ünï"  # LAMMPS rewrites the non-ASCII characters of an input line
    home.mkdir()
    runs = []
    for n in (6, 10):
        scene = dict(ten_scene, n=n, omega_t_end=8.0)
        meta = with_identity({"name": "ten_particle", "n": n, "spacing": "dt", "scene": scene})
        runs.append({"dir": str(home / f"n{n}"), "meta": meta})
    cwd = os.getcwd()
    os.chdir(home)
    try:
        assert simulate_main([json.dumps(runs), "--main", str(home / "logs/lammps"), "--", lmp()]) == 0
    finally:
        os.chdir(cwd)
    for run in runs:
        d = Path(run["dir"])
        log = (d / "lammps.log").read_text()
        assert log.startswith("LAMMPS (") and "Loop time" in log and f"{run['meta']['n']} atoms" in log
        alone = run_chain(tmp_path / f"alone{run['meta']['n']}", run["meta"]["scene"])
        assert (d / "chain.bin").read_bytes() == (alone / "chain.bin").read_bytes()
    main = (home / "logs/lammps.in").read_text()
    assert 'shell cd """n6"""' in main and 'shell cd """.."""' in main and main.isascii(), main


def test_a_failed_run_of_a_job_is_named_with_lammps_own_words(tmp_path, ten_scene, monkeypatch):
    """The second of two runs fails (its data file removed after it is written, as a full disk
    would): the job names that run and shows LAMMPS's error line."""
    import json

    from lammps_inputs import simulate
    from pipeline.runs import with_identity

    runs = [
        {
            "dir": str(tmp_path / f"n{n}"),
            "meta": with_identity({"name": "t", "n": n, "spacing": "dt", "scene": dict(ten_scene, n=n)}),
        }
        for n in (6, 7)
    ]
    real = simulate.write_input_files

    def write_then_lose(meta, d):
        real(meta, d)
        if meta["n"] == 7:
            (Path(d) / "chain.data").unlink()

    monkeypatch.setattr(simulate, "write_input_files", write_then_lose)
    with pytest.raises(RuntimeError) as e:
        simulate.simulate(simulate.parse_runs(json.dumps(runs)), [lmp()], tmp_path / "main")
    text = str(e.value)
    assert text.startswith(f"{tmp_path / 'n7'}: LAMMPS") and "ERROR" in text and "chain.data" in text, text
    assert "Loop time" in (tmp_path / "n6/lammps.log").read_text()
    with pytest.raises(ValueError, match=r"RUNS\[0\] .*scene.k"):
        simulate.parse_runs(
            json.dumps(
                [{"dir": "x", "meta": {**runs[0]["meta"], "scene": {**runs[0]["meta"]["scene"], "k": float("nan")}}}]
            )
        )
