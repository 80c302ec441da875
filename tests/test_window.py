"""The moving window: against the exact solver and the full chain, its margins,
its guards, its refusals and Verlet's long-time dispersion."""

import numpy as np
import pytest

from analysis.observables.window_sampler import window_sample
from lammps_inputs import window
from lammps_inputs.window import RetiredContactError, WindowStalledError, run_window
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


def test_the_wall_time_splits_into_lammps_runs_and_bookkeeping(window200):
    """bench/window.py's profile: the seconds inside LAMMPS's runs and the chunks they were split in."""
    r = window200
    assert 0 < r.lammps_s < r.wall_s and r.chunks == len(r.atoms_over_time) > 1


def test_every_retired_particle_has_the_right_final_velocity_at_1000():
    """1000 particles retired by omega t = 1000 against the exact 1200-chain; the recorded
    detachment bracket, 10 steps wide, holds the exact detachment time up to Verlet's
    timing error (5e-4 at omega dt = 0.01: 3 of 981 fall that far beyond a bracket)."""
    r = run_window(1000.0, detach_resolution=0.1)
    n = len(r.rebound_velocities)
    assert n > 900
    exact = solve_chain(1200)
    assert np.abs(np.array(r.rebound_velocities) - exact.final_velocities[:n]).max() < 5e-6
    lo, hi = np.array(r.detach_brackets).T
    d = exact.detach_times[:n]
    assert np.all((lo - 1e-3 < d) & (d <= hi + 1e-3)) and np.allclose(hi - lo, 0.1)


def test_a_finite_chain_flies_off_like_the_full_and_the_exact_chain():
    """n_max = 300: retired plus live particles are the whole chain.  Against the same driver
    with every particle present and none retired: within the tolerance; against the exact
    solver: Verlet's error at omega dt = 0.01 (largest on the fast fly-off particles)."""
    t_end = 300 + 6 * 300 ** (1 / 3)
    r = run_window(t_end, n_max=300)
    assert r.final_ids[-1] == 300 and len(r.rebound_velocities) + len(r.final_ids) == 300
    v = np.concatenate([r.rebound_velocities, r.final_velocity])
    full = run_window(t_end, n_max=300, initial=300, retire=False)
    assert np.abs(v - full.final_velocity).max() < 1e-6
    assert np.abs(v - solve_chain(300).final_velocities).max() < 3e-5
    assert r.atoms_max < 60


def test_window_matches_the_full_chain_run(tmp_path, ten_scene, window200):
    """Same integrator, same step: only the truncation ahead (1e-6 of the crest) can differ."""
    from analysis.reading.dump import read_dump

    scene = dict(ten_scene, n=300, omega_t_end=200.0, contact_model="pair", frame_times=[100.0])
    scene.pop("frame_interval")
    full = read_dump(dump_of(run_chain(tmp_path, scene)))["vx"][-1] / scene["v0"]
    n = len(window200.rebound_velocities)
    tol = 1e-6 * window200.peak_velocity
    assert np.abs(np.array(window200.rebound_velocities) - full[:n]).max() < tol
    assert abs(window200.forward_momentum - full[full > 0].sum()) < 10 * tol
    assert abs(window200.peak_velocity - full.max()) < tol


def test_tolerance_governs_the_error_and_the_window_size(tmp_path, ten_scene):
    """At omega t = 1000 against the full 1100-chain: the neglected precursor costs less
    than the tolerance asked for, and a looser tolerance gives a smaller window."""
    from analysis.reading.dump import read_dump

    scene = dict(ten_scene, n=1100, omega_t_end=1000.0, contact_model="pair", frame_times=[500.0])
    scene.pop("frame_interval")
    full = read_dump(dump_of(run_chain(tmp_path, scene)))["vx"][-1] / scene["v0"]
    sizes = []
    for tol in (1e-4, 1e-6):
        r = run_window(1000.0, tolerance=tol)
        n = len(r.rebound_velocities)
        assert n > 900
        assert np.abs(np.array(r.rebound_velocities) - full[:n]).max() < tol * r.peak_velocity
        assert abs(r.forward_momentum - full[full > 0].sum()) < 10 * tol
        sizes.append(r.atoms_max)
    assert sizes[0] < sizes[1] < 100  # the full chain has 1100


def test_recentring_changes_only_the_round_off(monkeypatch):
    """Shifting by whole spacings is exact in float64; afterwards positions near 50 d instead
    of 600 d round differently, by ulp(600) / (v0/omega) = 1e-11 v0 per step, a random walk
    of about 1e-9 v0 over 12000 steps: far below the tolerance (1e-6 of the crest)."""
    a = run_window(600.0, omega_dt=0.05)
    monkeypatch.setattr(window, "RECENTRE_AT", 50.0)
    b = run_window(600.0, omega_dt=0.05)
    assert len(a.rebound_velocities) == len(b.rebound_velocities)
    assert np.abs(np.subtract(a.rebound_velocities, b.rebound_velocities)).max() < 1e-8
    assert abs(a.peak_velocity - b.peak_velocity) < 1e-8
    # positions come back in true coordinates (displacements in v0/omega; 1e-13 d is 1e-11 of them)
    assert np.abs(np.subtract(a.retire_positions, b.retire_positions)).max() < 1e-6
    assert np.abs(np.subtract(a.final_displacement, b.final_displacement)).max() < 1e-6


def test_the_recontact_guards():
    """A retired particle (at 10.0, moving at -0.1 from t = 5) and the first live one behind
    the gap: caught once the live one has closed the gap faster than swap_tolerance allows."""
    from lammps_inputs.window import check_retired, check_retired_pairs

    last_retired = (10.0, -0.1, 5.0)
    assert not check_retired(last_retired, 11.2, -0.2, 6.0, 3, 0.0, 1e-3)  # gap 0.3: fine
    assert check_retired(last_retired, 10.8, -0.10001, 7.0, 3, 0.0, 1e-3)  # met at 1e-4 of its speed: neglected
    with pytest.raises(RetiredContactError, match="too small a margin"):
        check_retired(last_retired, 10.8, -0.2, 7.0, 3, 0.0, 1e-3)  # met at 100 % of its speed
    ids, v = np.array([7, 8]), np.array([-0.1, -0.09])
    check_retired_pairs(ids, np.array([1e-3, 1e-3]), np.array([-0.01, 1e-9]), v, 5.0, 100.0, 1e-3)
    with pytest.raises(RetiredContactError, match="would meet again"):
        check_retired_pairs(ids, np.array([1e-3, 1e-3]), np.array([-0.01, 1e-3]), v, 5.0, 100.0, 1e-3)


def test_a_late_recontact_is_caught_and_the_default_margin_prevents_it(monkeypatch):
    """Provoked: at omega dt = 0.1 Verlet leaves neighbours approaching at up to 0.36 (omega dt)^2
    of their speed.  With no swap tolerance and a retirement horizon that ends now, such pairs
    are retired and the driver's check fires; with no swap tolerance but the run's end as
    horizon, they are never retired and the window stalls instead (its guard fires); the
    default rule runs through."""
    monkeypatch.setattr(window, "SWAP_FLOOR", 0.0)
    with pytest.raises(RetiredContactError, match="retirement margin is too small"):
        run_window(2000.0, omega_dt=0.1, swap_tolerance=0.0, horizon=0.0)
    with pytest.raises(WindowStalledError, match="cannot be retired"):
        run_window(2000.0, omega_dt=0.1, swap_tolerance=0.0)
    monkeypatch.undo()
    r = run_window(2000.0, omega_dt=0.1)
    assert r.atoms_max < 110 and r.max_swap_ratio <= window.SWAP_FLOOR * 0.1**2


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"tolerance": 1e-8}, r"tolerance = 1e-08: .*allowed range \[1e-07, 0.01\)"),
        ({"tolerance": 0.05}, r"allowed range \[1e-07, 0.01\)"),
        ({"swap_tolerance": 1e-4, "omega_dt": 0.05}, r"swap_tolerance = 0.0001: allowed range \[0.02, 0.05\]"),
        ({"behind": -1.0}, r"behind = -1.0 Airy lengths: allowed range \[0, 20\]"),
        ({"ahead": 30.0}, r"ahead = 30.0 Airy lengths: allowed range \[0, 20\]"),
        ({"omega_dt": 1.0}, r"omega_dt = 1.0: allowed range \(0, 1\)"),
        ({"n_max": 1}, r"n_max = 1: allowed range \[2, inf\)"),
    ],
)
def test_margins_that_cannot_meet_the_tolerance_are_refused(kwargs, match):
    with pytest.raises(ValueError, match=match):
        run_window(10.0, **kwargs)


def test_verlet_biases_the_pulse_by_a_constant_factor():
    """The crest at omega dt = 0.25 against 0.05: a bias independent of t (within 10 %), of the
    sign and order of the dispersion estimate (1 - h^2)^(-1/6); measured 1.5 x it, because the
    pulse's formation near t* carries its own O(dt^2) error (reported)."""
    from theory.pulse import AMPLITUDE_EXPONENT, verlet_dispersion_bias

    times = [300.0, 1000.0, 3000.0]
    fine, coarse = (run_window(3000.0, omega_dt=h, samples=times, sampler=window_sample).samples for h in (0.05, 0.25))
    bias = np.array([c["peak"] / f["peak"] - 1 for f, c in zip(fine, coarse)])
    estimate = (1 + verlet_dispersion_bias(0.25, AMPLITUDE_EXPONENT)) / (
        1 + verlet_dispersion_bias(0.05, AMPLITUDE_EXPONENT)
    ) - 1
    assert np.ptp(bias) < 0.1 * bias.mean()
    assert 1.0 * estimate < bias.mean() < 2.0 * estimate


def test_the_benchmark_prints_one_json_object():
    """bench/window.py --omega-t T --json prints one object with the documented fields (README)."""
    import json
    import subprocess
    import sys

    from .conftest import ROOT

    out = subprocess.run(
        [sys.executable, str(ROOT / "bench/window.py"), "--omega-t", "200", "--json"],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    ).stdout
    rec = json.loads(out)
    assert set(rec) == {
        "omega_t",
        "omega_dt",
        "wall_s",
        "lammps_s",
        "atom_steps",
        "atoms_max",
        "rebound_velocities",
        "peak_velocity",
        "forward_momentum",
    }
    assert rec["omega_t"] == 200 and rec["atoms_max"] < 100 and len(rec["rebound_velocities"]) > 150
    assert rec["rebound_velocities"][0] == pytest.approx(-0.1323, abs=2e-4)
    bad = subprocess.run(
        [sys.executable, str(ROOT / "bench/window.py"), "--omega-t", "-5", "--json"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert bad.returncode == 2 and "--omega-t = -5.0: allowed range (0, 1e+06]" in bad.stderr


def test_the_retirement_rule_particle_by_particle():
    """Each clause of the rule stops the count where it fails.  In real runs the contact and
    rear clauses never bind (detachment happens behind the rear; measured), so they are
    checked here: a compressed pair, a particle ahead of the rear, a pair closing fast."""
    from lammps_inputs.window import retirable

    ids = np.arange(1, 6)
    gap = np.array([1e-3, 1e-3, 1e-3, 1e-3])
    closing = np.array([-1e-4, -1e-4, -1e-4, -1e-4])  # separating
    ratio = np.zeros(4)
    assert retirable(ids, gap, closing, ratio, 100.0, 1e3, 1e-3) == 4
    assert retirable(ids, gap, closing, ratio, 3.0, 1e3, 1e-3) == 2  # particles 3, 4 not behind the rear
    assert retirable(ids, np.array([1e-3, -1e-6, 1e-3, 1e-3]), closing, ratio, 100.0, 1e3, 1e-3) == 1  # compressed
    fast = np.array([-1e-4, 1e-4, -1e-4, -1e-4])  # pair 2-3 closes: meets after 10 < 1e3
    assert retirable(ids, gap, fast, np.array([0, 1e-2, 0, 0]), 100.0, 1e3, 1e-3) == 1
    assert retirable(ids, gap, fast, np.array([0, 1e-2, 0, 0]), 100.0, 5.0, 1e-3) == 4  # cannot meet in time
    assert retirable(ids, gap, fast, np.array([0, 1e-4, 0, 0]), 100.0, 1e3, 1e-3) == 4  # slow: a harmless swap


def test_a_long_window_reports_its_progress_every_half_decade():
    lines = []
    run_window(1000.0, omega_dt=0.05, progress=lines.append)
    assert 4 <= len(lines) <= 5  # omega t = 10, 32, 100, 316 (and 1000)
    assert all("atoms" in line and "atom-steps/s" in line and "s left" in line for line in lines)
    assert "omega t = 1" in lines[0]


def test_a_retired_particle_reached_at_a_coarse_step_is_one_line(tmp_path, monkeypatch, capsys):
    """The window job whose retired particle is reached again (window.omega_dt near Verlet's
    limit, rerun at twice it, leaves an oscillation behind the pulse): one line with its two
    remedies, no traceback, no stored file removed."""
    import json

    from analysis.__main__ import run

    def reached(**kwargs):
        raise RetiredContactError("particle 247 was retired ...: behind = 0.0 Airy lengths is too small a margin")

    monkeypatch.setattr(window, "run_window", reached)
    runs = [{"case": "pulse", "spacing": "2dt", "inputs_sha256": "x", "args": {"omega_t": 100.0}}]
    assert run(["window", json.dumps(runs), str(tmp_path / "results/window/pulse/2dt/window.h5")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "particle 247 was retired" in err, err
    assert "a smaller window.omega_dt, or a larger window.behind" in err and "no stored file was removed" in err
