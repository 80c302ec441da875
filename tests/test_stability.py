"""Numerical stability at the extremes: scales, sizes, MPI, the ghost cutoff."""

import numpy as np
import pytest

from analysis.reading.dump import read_dump
from pipeline.config import ConfigError, check_config
from theory.exact import solve_chain

from .conftest import BIN, dump_of, run_chain

pytestmark = pytest.mark.lammps


def final_scaled(tmp, scene):
    data = read_dump(dump_of(run_chain(tmp, scene)))
    return data["vx"][-1] / scene["v0"]


# Each of k, m and v0 over 1e-6..1e6, with v0/omega kept inside the allowed window.
SCALES = [
    (1e6, 1.0, 10.0),
    (1e-6, 1.0, 1e-5),
    (1.0, 1e6, 1e-5),
    (1.0, 1e-6, 10.0),
    (1.0, 1.0, 1e-6),
    (1e6, 1e-6, 1e4),
    (1e-6, 1e6, 1e-8),
]


@pytest.mark.parametrize("k,m,v0", SCALES)
def test_lammps_results_in_scaled_units_do_not_depend_on_k_m_v0(tmp_path, ten_scene, k, m, v0):
    """In units of v0 and 1/omega the run is the same, up to the round-off of absolute
    positions: N d 2^-52 against displacements of v0/omega, accumulated over the run
    (measured: 6 times that ratio at v0/omega = 1e-6 d).  At the config's limit, a ratio of
    1e-7, this is 1e-5 at most: below the 5e-5 rounding of the claims it feeds."""
    scene = dict(ten_scene, k=k, m=m, v0=v0, contact_model="pair")
    ref = dict(ten_scene, contact_model="pair")
    exact = solve_chain(10).final_velocities
    got, base = final_scaled(tmp_path / "s", scene), final_scaled(tmp_path / "b", ref)
    roundoff = 10 * scene["d"] * 2.0**-52 / (v0 / np.sqrt(k / m))
    assert np.abs(got - base).max() < 1e-9 + 100 * roundoff
    assert np.abs(got - exact).max() < 5e-5


def test_scales_outside_the_physics_are_refused(config):
    for v0, frag in ((1e6, "particles cannot pass through each other"), (1e-16, "round-off of absolute positions")):
        config["x-material"] = None
        for name in config["scenes"]:
            config["scenes"][name]["v0"] = v0
        with pytest.raises(ConfigError, match=frag):
            check_config(config)


@pytest.mark.parametrize("n", [1, 2, 3])
@pytest.mark.parametrize("model", ["bond", "pair"])
def test_smallest_chains_match_the_exact_answers(tmp_path, ten_scene, n, model):
    scene = dict(ten_scene, n=n, contact_model=model, omega_t_end=8.0)
    got = final_scaled(tmp_path, scene)
    exact = solve_chain(n).final_velocities
    assert got.shape == (n,)
    assert np.abs(got - exact).max() < 5e-5
    if n == 1:
        assert got[0] == 1.0
    if n == 2:
        assert abs(got[0]) < 5e-5 and abs(got[1] - 1) < 5e-5  # the impactor stops, the other leaves


def _mpi_scene(ten_scene, model):
    # v0/omega = 0.1 d (the largest allowed) and omega t = 40: bonds stretch to 8 d.
    return dict(
        ten_scene, n=200, v0=0.1, omega_t_end=40.0, frame_times=[20.0], contact_model=model, frame_interval=None
    )


def _clean(scene):
    return {k: v for k, v in scene.items() if v is not None}


@pytest.mark.parametrize("model", ["pair", "bond"])
def test_two_mpi_ranks_match_the_serial_run(tmp_path, ten_scene, model):
    scene = _clean(_mpi_scene(ten_scene, model))
    serial = read_dump(dump_of(run_chain(tmp_path / "serial", scene)))
    mpi = read_dump(dump_of(run_chain(tmp_path / "mpi", scene, launcher=(str(BIN / "mpirun"), "-np", "2"))))
    assert "on 2 procs" in (tmp_path / "mpi/lammps.log").read_text()
    assert np.array_equal(serial["step"], mpi["step"])
    assert np.abs(serial["vx"] - mpi["vx"]).max() <= 1e-10 * 0.1
    assert np.abs(serial["ux"] - mpi["ux"]).max() <= 1e-10 * 0.1 * 40


def test_the_ghost_cutoff_covers_the_longest_bond_of_a_fragmenting_chain(tmp_path, ten_scene):
    """lammps_inputs sizes comm_modify cutoff by 2 v0 t_end (no speed exceeds v0).  A
    20-chain fragments at its far end (relative speeds up to 0.32 v0); under 2 ranks the
    bond model runs, matches serial, and no bond ever grew longer than the cutoff."""
    from lammps_inputs.chain import ghost_cutoff

    # At a step five times the standard (omega dt = 0.05, far inside the stability limit 2): the test
    # is about how far the fragments drift apart, not the step's error, and on a short chain
    # LAMMPS's lepton bond style costs a fixed time per step (docs/speed.md).
    scene = _clean(
        dict(
            _mpi_scene(ten_scene, "bond"),
            n=20,
            omega_t_end=200.0,
            omega_dt=0.05,
            frame_times=list(np.arange(10.0, 200.0, 10.0)),
        )
    )
    serial = read_dump(dump_of(run_chain(tmp_path / "serial", scene)))
    mpi = read_dump(dump_of(run_chain(tmp_path / "mpi", scene, launcher=(str(BIN / "mpirun"), "-np", "2"))))
    assert np.abs(serial["vx"] - mpi["vx"]).max() <= 1e-10 * 0.1
    longest = scene["d"] + np.max(serial["ux"][:, 1:] - serial["ux"][:, :-1])
    assert longest > 3.0 * scene["d"]  # far beyond the 2 d a fixed cutoff would give
    assert longest < ghost_cutoff(scene)


def test_the_one_float32_stage_feeds_no_claim(tmp_path, ten_scene):
    """MDAnalysis keeps positions as float32: near 840 d that is 6e-5 d, i.e. 6e-3 v0/omega at
    v0/omega = 0.01 d, far above the claims' tolerances.  So no observable uses them: the
    stored displacement is the dump's float64 ux, bit for bit."""
    from analysis.reading.binary_dump import binary_universe
    from analysis.reading.conversion import run_record
    from analysis.records.store import read_runs, write_run_records

    scene = dict(ten_scene, n=840, omega_t_end=20.0, frame_times=[10.0], contact_model="pair")
    scene.pop("frame_interval")
    run = run_chain(tmp_path, scene)
    write_run_records(
        run / "records.h5", {"run": run_record(dump_of(run), run / "lammps.log", run / "chain.in", "pulse", scene, "t")}
    )
    rec = read_runs(run / "records.h5")["run"]
    uni = binary_universe(dump_of(run))
    ts = uni.trajectory[-1]
    lattice = np.arange(840) * scene["d"]
    loss32 = np.abs(ts.positions[:, 0].astype(np.float64) - (lattice + ts.data["ux"])).max()
    assert 0 < loss32 <= 840 * scene["d"] * 2.0**-24
    # Where the pulse is near 800 d, float32 spacing is 6.1e-5 d = 6.1e-3 v0/omega.
    worst = float(np.spacing(np.float32(800.0)))
    assert worst / (scene["v0"] / np.sqrt(scene["k"] / scene["m"])) > 1e-3
    assert np.array_equal(rec["displacement"][-1] * scene["v0"], ts.data["ux"])
