"""theory: modes, the exact event-driven solver and the 10-particle claims (Sec. III)."""

import numpy as np
import pytest

from theory import exact
from theory.exact import solve_chain
from theory.modes import eigenfrequencies, eigenvectors, evolve_modes, from_modes, impact_coefficients, to_modes


def one_sided_rhs(t, y, n):
    """Eq. 1 with m = k = 1: the reference the solver is checked against."""
    u = y[:n]
    s = np.maximum(u[:-1] - u[1:], 0.0)
    a = np.zeros(n)
    a[:-1] -= s
    a[1:] += s
    return np.concatenate([y[n:], a])


def dop853(n, t_end):
    from scipy.integrate import solve_ivp  # here, not at collection: every worker collects

    y0 = np.zeros(2 * n)
    y0[n] = 1.0
    opening = lambda t, y, n: y[0] - y[1]
    opening.direction = -1
    return solve_ivp(
        one_sided_rhs, (0, t_end), y0, method="DOP853", rtol=1e-12, atol=1e-14, args=(n,), events=[opening]
    )


def stiffness_matrix(n: int) -> np.ndarray:
    """The matrix L of Eq. 3 (the lower-left block of H is -omega^2 L), built entry by entry: the
    reference the closed-form modes are checked against."""
    lap = np.zeros((n, n))
    for i in range(n - 1):
        lap[i, i] += 1.0
        lap[i + 1, i + 1] += 1.0
        lap[i, i + 1] -= 1.0
        lap[i + 1, i] -= 1.0
    return lap


@pytest.mark.parametrize("n", [1, 2, 7, 10])
def test_modes_closed_form_match_numerical_eigensystem(n):
    w2, vecs = np.linalg.eigh(stiffness_matrix(n))
    assert np.allclose(np.sqrt(np.clip(w2, 0, None)), eigenfrequencies(n), atol=1e-7)
    overlap = np.abs(vecs.T @ eigenvectors(n))
    assert np.allclose(overlap, np.eye(n), atol=1e-10)


def test_a_free_cluster_evolves_by_the_matrix_exponential():
    """A free chain's exact evolution through its modes (to_modes, evolve_modes, from_modes: the
    solver's step) is exp(H t) of Eq. 3."""
    from scipy.linalg import expm

    n = 7
    rng = np.random.default_rng(1)
    u, v = rng.normal(size=n), rng.normal(size=n)
    h = np.block([[np.zeros((n, n)), np.eye(n)], [-stiffness_matrix(n), np.zeros((n, n))]])
    ref = expm(h * 2.3) @ np.concatenate([u, v])
    uu, vv = (from_modes(x) for x in evolve_modes(to_modes(u), to_modes(v), 2.3))
    assert np.abs(np.concatenate([uu, vv]) - ref).max() < 1e-13


@pytest.mark.parametrize("n", [2, 7, 190, 1000])
def test_the_stacked_step_is_evolve_modes_bit_for_bit(n):
    """evolve_phase_space, the solver's step on [q; p], and evolve_modes give the same bits, and one
    transform of the stack gives those of two transforms (the solver's round-off is unchanged)."""
    from theory.modes import evolve_phase_space

    rng = np.random.default_rng(n)
    q, p = rng.normal(size=n), rng.normal(size=n)
    for tau in (exact.DEFAULT_STEP, 0.0123456789, 3.7):
        stacked = evolve_phase_space(np.stack([q, p]), tau)
        assert all(np.array_equal(a, b) for a, b in zip(stacked, evolve_modes(q, p, tau)))
        assert all(np.array_equal(a, from_modes(b)) for a, b in zip(from_modes(stacked), stacked))


def test_impact_coefficients_reproduce_table_iii_structure():
    b = impact_coefficients(7)
    # Mirror symmetry b_{8-i,j} = (-1)^j b_ij, and b_4j = 0 for odd j (Table III).
    j = np.arange(1, 7)
    assert np.allclose(b[::-1], b * (-1.0) ** j)
    assert np.allclose(b[3, ::2], 0.0, atol=1e-15)
    # zeta_i(t) of Eq. 11 at t -> 0 has slope 1 for particle 1 and 0 for the rest.
    lam = eigenfrequencies(7)[1:]
    slope = 1 / 7 + (b * lam).sum(axis=1)
    assert np.allclose(slope, np.eye(7)[0], atol=1e-14)


@pytest.mark.parametrize("n", [2, 3, 10, 40])
def test_solver_matches_dop853(n):
    sol = solve_chain(n)
    ref = dop853(n, sol.last_detachment + 5)
    assert np.abs(ref.y[n:, -1] - sol.final_velocities).max() < 1e-8
    assert abs(ref.t_events[0][0] - sol.t_star) < 1e-9


@pytest.mark.parametrize("n", [3, 10, 60])
def test_solver_conserves_energy_and_momentum(n):
    sol = solve_chain(n, times=np.linspace(0, 1.5 * n, 200))
    v, u = sol.velocities, sol.displacements
    comp = np.clip(u[:, :-1] - u[:, 1:], 0, None)
    energy = 0.5 * (v**2).sum(axis=1) + 0.5 * (comp**2).sum(axis=1)
    assert np.abs(energy - 0.5).max() < 1e-12
    assert np.abs(v.sum(axis=1) - 1.0).max() < 1e-12
    assert abs(0.5 * (sol.final_velocities**2).sum() - 0.5) < 1e-12


def test_single_particle_and_pair_are_exact():
    one = solve_chain(1)
    assert one.final_velocities.tolist() == [1.0] and one.events == []
    two = solve_chain(2)
    # Two masses, one spring: the contact opens after half a period of sqrt(2) omega.
    assert abs(two.t_star - np.pi / np.sqrt(2)) < 1e-13
    assert np.allclose(two.final_velocities, [0.0, 1.0], atol=1e-14)


def test_solver_refuses_bad_n():
    for bad in (0, -3, 2.5):
        with pytest.raises(ValueError):
            solve_chain(bad)


def test_t_star_does_not_depend_on_the_chain_length_from_six_on():
    """N = 6, 7 and 10 give the same t* to 1e-9: the wave has not reached particle 7 yet
    (the registry pins the value itself, test_theory_claims)."""
    t10 = solve_chain(10).t_star
    assert abs(solve_chain(6).t_star - t10) < 1e-9 and abs(solve_chain(7).t_star - t10) < 1e-9


def test_second_detachment_from_the_event_list():
    """Particle 2's detachment read from the solver's contact events (not its detach_times, which
    the registry uses): 3.98584, not Eq. 10's 3.8912."""
    sol = solve_chain(10)
    t2 = [t for t, c, kind in sol.events if c == 1 and kind == "open"][0]
    assert abs(t2 - 3.98584) < 1e-5 and abs(t2 - 3.8912) > 0.09


def whole_chain(monkeypatch):
    """The solver made to carry every particle from the start, as before the precursor cut."""
    monkeypatch.setattr(exact, "reach_time", lambda reach, n: np.inf if reach >= n else 0.0)


def test_the_search_step_sets_the_cost_not_the_events():
    """The event search's grid step (0.15/omega) finds the events that a grid three times finer
    finds, in the same order, at the same times and with the same final velocities to round-off:
    its screen's margin (8 h^3 of a pair's motion) covers the cubic Hermite interpolant's error
    alike at every step, and is the former 1e-3 at 0.05."""
    assert exact.screen_margin(0.05) == pytest.approx(1e-3) and exact.DEFAULT_STEP > 0.1
    for n in (7, 10, 13, 50, 137):
        fine, default = solve_chain(n, h=0.05), solve_chain(n)
        assert [e[1:] for e in fine.events] == [e[1:] for e in default.events], n
        assert np.allclose([e[0] for e in fine.events], [e[0] for e in default.events], rtol=0, atol=1e-11), n
        assert np.abs(fine.final_velocities - default.final_velocities).max() < 1e-13, n


def test_the_precursor_cut_changes_nothing_but_round_off(monkeypatch):
    """The solver carries the chain only up to its precursor's reach (theory.exact.reach_time): the
    same final velocities, detachments, events and trajectories as the whole chain, to round-off."""
    n, times = 400, np.linspace(0.0, 500.0, 11)
    cut = solve_chain(n, times=times)
    assert exact.reach_time(200, n) < 200  # the cut is in use at the start of this chain
    whole_chain(monkeypatch)
    whole = solve_chain(n, times=times)
    assert len(cut.events) == len(whole.events)
    assert [e[1:] for e in cut.events] == [e[1:] for e in whole.events]
    np.testing.assert_allclose([e[0] for e in cut.events], [e[0] for e in whole.events], rtol=1e-13)
    np.testing.assert_allclose(cut.final_velocities, whole.final_velocities, rtol=0, atol=1e-14)
    np.testing.assert_allclose(cut.detach_times, whole.detach_times, rtol=1e-13)
    np.testing.assert_allclose(cut.velocities, whole.velocities, rtol=0, atol=1e-13)
    np.testing.assert_allclose(cut.displacements, whole.displacements, rtol=0, atol=1e-11)


@pytest.mark.parametrize("t", [5.0, 20.0, 60.0])
def test_the_precursor_bound_holds_ahead_of_the_front(monkeypatch, t):
    """Kapteyn's bound (theory.exact.precursor_bound) is above every velocity and displacement
    of the whole chain ahead of the front that stands above the transforms' round-off."""
    whole_chain(monkeypatch)
    n = 200
    sol = solve_chain(n, times=[t], max_time=t + 1.0)
    checked = 0
    for j in range(int(t) + 2, n):
        bound = np.exp(exact.precursor_bound(j, t, n))
        for x in (sol.velocities[0, j - 1 :], sol.displacements[0, j - 1 :]):
            big = np.abs(x) > 1e-13
            assert np.all(np.abs(x[big]) <= bound), (j, np.abs(x[big]).max(), bound)
            checked += big.sum()
    assert checked > 10


def _solved_with(monkeypatch, before_each_step, n=120, times=(1.0, 40.0, 110.0, 200.0)):
    """solve_chain(n) with ``before_each_step(state, h)`` called before each step's event search."""
    search = exact._first_event_in_step

    def step(st, u1, v1, h):
        before_each_step(st, h)
        return search(st, u1, v1, h)

    with monkeypatch.context() as m:
        m.setattr(exact, "_first_event_in_step", step)
        return solve_chain(n, times=times)


def _same_bits(a, b) -> bool:
    fields = ("final_velocities", "detach_times", "displacements", "velocities", "final_displacements")
    return all(np.array_equal(getattr(a, f), getattr(b, f)) for f in fields) and a.events == b.events


def test_the_event_search_skips_only_what_cannot_change_its_result(monkeypatch):
    """The search starts after the free pairs behind the clusters, and takes each step's start from
    the last step's end: bit for bit the solution of a search that looks at every pair and
    recomputes every margin, and the skip is in use at most steps."""
    skipped = []
    plain = _solved_with(monkeypatch, lambda st, h: skipped.append(st.free_pairs > 0 and st.free_closing > 2 * h))
    assert np.mean(skipped) > 0.9
    every_pair = _solved_with(monkeypatch, lambda st, h: setattr(st, "free_closing", 0.0))
    recomputed = _solved_with(monkeypatch, lambda st, h: setattr(st, "screen", None))
    assert _same_bits(plain, every_pair) and _same_bits(plain, recomputed)


@pytest.mark.parametrize("gap, found", [(0.4, True), (1.6, False), (20.0, False)])
def test_a_free_pair_behind_the_clusters_closing_within_the_step_is_found(gap, found):
    """Particle 1 overtakes particle 2 behind a cluster (3-8): the closing at gap / v is the step's
    event when it falls within the step, and none is reported when it falls later (``gap`` in
    steps)."""
    h = exact.DEFAULT_STEP
    gap *= h
    u, v = np.zeros(8), np.zeros(8)
    u[1:] = gap  # a gap of ``gap`` between particles 1 and 2, the rest touching
    v[0], v[2] = 1.0, 0.3  # particle 3 pushes into the cluster: no contact opens within the step
    bonded = np.array([False, False, True, True, True, True, True])
    st = exact._State(u, v, bonded.copy())
    assert st.clusters == [(2, 8)] and st.free_pairs == 1 and st.free_closing == pytest.approx(gap)
    u1, v1 = st.advanced(h)
    tau, i = exact._first_event_in_step(st, u1, v1, h)
    if found:
        assert i == 0 and tau == pytest.approx(gap, rel=1e-12)
    else:
        assert i != 0


def test_a_pairs_margin_as_a_function_of_time_is_the_states_compression():
    """_State.pair_margin(i), the function the event search samples and refines its roots on,
    gives +s_i (a contact) or -s_i (a gap) of the state propagated to the same instants: for a
    pair inside a cluster, at a cluster's edge, between two clusters and between free particles."""
    rng = np.random.default_rng(7)
    n = 12
    bonded = np.array([True, True, True, False, False, True, True, False, True, True, False], bool)
    st = exact._State(rng.normal(size=n), rng.normal(size=n), bonded)
    assert len(st.clusters) == 3
    taus = np.linspace(0.0, 0.37, 9)
    u, _ = st.at(taus)
    for i in range(n - 1):  # 2: inside; 3: edge; 7: between clusters; 4: free particles
        sign = 1.0 if bonded[i] else -1.0
        np.testing.assert_allclose(st.pair_margin(i)(taus), sign * (u[:, i] - u[:, i + 1]), rtol=0, atol=1e-13)


def test_the_system_matrix_has_a_double_zero_root_in_one_jordan_block_and_the_modes_frequencies():
    """Eqs. 6-7 from H itself (theory.registry.system_matrix), not from theory.modes: one eigenvector
    of the zero root (the rigid drift), two generalised (the drift t/N of Eq. 8a), and the other
    roots +- i lambda_j of Tables I and II."""
    from theory import registry

    for n in (7, 10):
        h = registry.system_matrix(n)
        assert 2 * n - np.linalg.matrix_rank(h) == 1 and 2 * n - np.linalg.matrix_rank(h @ h) == 2
        roots = np.linalg.eigvals(h)
        positive = np.sort(roots.imag[roots.imag > 1e-6])
        assert np.allclose(positive, eigenfrequencies(n)[1:], atol=1e-12)
        assert registry.jacobian_roots(n) == [2.0, n - 1.0]
    # a chain held at one end has no rigid motion: no zero root to count
    h = registry.system_matrix(7)
    h[7, 0] -= 1.0
    assert np.min(np.abs(np.linalg.eigvals(h))) > 1e-3
