"""The moving window (issue 7, first slice): against the exact solver and the full chain."""
import numpy as np
import pytest

from analysis.window import RetiredContactError, run_window
from theory.exact import solve_chain

from .conftest import dump_of, run_chain

pytestmark = pytest.mark.lammps


@pytest.fixture(scope="module")
def window200():
    return run_window(200.0)


def test_window_rebound_velocities_match_the_exact_chain(window200):
    r = window200
    n = len(r.rebound_velocities)
    assert n > 150 and r.atoms_max < 100  # a 300-particle chain would need 300
    exact = solve_chain(300).final_velocities[:n]
    assert np.abs(np.array(r.rebound_velocities) - exact).max() < 5e-6  # Verlet at omega dt = 0.01


def test_every_retired_particle_has_the_right_final_velocity_at_1000():
    """1000 particles retired by omega t = 1000 against the exact 1200-chain."""
    r = run_window(1000.0)
    n = len(r.rebound_velocities)
    assert n > 900
    exact = solve_chain(1200).final_velocities[:n]
    assert np.abs(np.array(r.rebound_velocities) - exact).max() < 5e-6


def test_window_matches_the_full_chain_run(tmp_path, ten_scene, window200):
    """Same integrator, same step: only the truncation ahead and behind can differ."""
    from analysis.dump import read_dump

    scene = dict(ten_scene, n=300, omega_t_end=200.0, contact_model="pair", frame_times=[100.0])
    scene.pop("frame_interval")
    full = read_dump(dump_of(run_chain(tmp_path, scene)))["vx"][-1] / scene["v0"]
    n = len(window200.rebound_velocities)
    assert np.abs(np.array(window200.rebound_velocities) - full[:n]).max() < 1e-9
    assert abs(window200.forward_momentum - full[full > 0].sum()) < 1e-6
    assert abs(window200.peak_velocity - full.max()) < 1e-9


def test_the_recontact_guard():
    """A retired particle (at 10.0, moving at -0.1 from t = 5) and the first live one behind
    the gap: caught once the live one, slower, has closed the gap."""
    from analysis.window import check_retired

    ghost = (10.0, -0.1, 5.0)
    check_retired(ghost, 11.2, 6.0, 1.0, 3, 6.0)  # gap 0.3: fine
    with pytest.raises(RetiredContactError, match="too small a margin"):
        check_retired(ghost, 10.8, 7.0, 1.0, 3, 6.0)  # gap 0.0


def test_tolerance_governs_the_error_and_the_window_size(tmp_path, ten_scene):
    """At omega t = 1000 against the full 1100-chain: the neglected precursor costs less
    than the tolerance asked for, and a looser tolerance gives a smaller window."""
    from analysis.dump import read_dump

    scene = dict(ten_scene, n=1100, omega_t_end=1000.0, contact_model="pair", frame_times=[500.0])
    scene.pop("frame_interval")
    full = read_dump(dump_of(run_chain(tmp_path, scene)))["vx"][-1] / scene["v0"]
    sizes = []
    for tol in (1e-4, 1e-6):
        r = run_window(1000.0, tolerance=tol)
        n = len(r.rebound_velocities)
        assert n > 900
        assert np.abs(np.array(r.rebound_velocities) - full[:n]).max() < tol
        assert abs(r.forward_momentum - full[full > 0].sum()) < 10 * tol
        sizes.append(r.atoms_max)
    assert sizes[0] < sizes[1] < 120  # the full chain has 1100


@pytest.mark.parametrize("tol", [1e-8, 0.05])
def test_a_tolerance_the_window_cannot_meet_is_refused(tol):
    with pytest.raises(ValueError, match="allowed range \\[1e-07, 0.01\\)"):
        run_window(10.0, tolerance=tol)
