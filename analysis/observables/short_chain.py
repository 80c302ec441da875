"""Observables of the short chains (Secs. III-IV): detachment times, final velocities and the
ballistic motion after them, read from the frames by Hermite interpolation."""

from __future__ import annotations

import numpy as np

from analysis.observables.measured import (
    ObservableError,
    observable,
    scene_figure,  # noqa: F401 (a kind's figure may sit beside its observables, analysis.observables.measured)
    single_run,
)
from theory import statements


def hermite_root(t0, t1, f0, d0, f1, d1) -> float:
    """Root in [t0, t1] of the cubic Hermite interpolant of f and its slope f'."""
    h = t1 - t0
    c = [2 * f0 + h * d0 - 2 * f1 + h * d1, -3 * f0 - 2 * h * d0 + 3 * f1 - h * d1, h * d0, f0]
    roots = [r.real for r in np.roots(c) if abs(r.imag) < 1e-12 and -1e-12 <= r.real <= 1 + 1e-12]
    if not roots:
        raise ObservableError(f"no root of the interpolant in [{t0}, {t1}]")
    return t0 + h * min(roots)


def contact_opening_time(run: dict, contact: int = 0) -> float:
    """First time the compression u_i - u_{i+1} of contact i falls through zero (t > 0)."""
    t, u, v = run["time"], run["displacement"], run["velocity"]
    s = u[:, contact] - u[:, contact + 1]
    ds = v[:, contact] - v[:, contact + 1]
    k = np.flatnonzero((s[1:] < 0) & (s[:-1] >= 0))
    if k.size == 0:
        raise ObservableError(f"contact {contact + 1}-{contact + 2} never opens in this run")
    k = k[0]
    return hermite_root(t[k], t[k + 1], s[k], ds[k], s[k + 1], ds[k + 1])


def settled_velocities(run: dict, first: int = 0) -> np.ndarray:
    """Last-frame velocities of particles first.., after checking they move apart for ever."""
    u, v = run["displacement"][-1, first:], run["velocity"][-1, first:]
    closed = np.flatnonzero(u[:-1] - u[1:] >= 0) if u.size > 1 else []
    if len(closed):
        raise ObservableError(
            f"run too short: contact {first + closed[0] + 1}-{first + closed[0] + 2} is "
            f"still closed at omega*t = {run['time'][-1]:.4g}"
        )
    approaching = np.flatnonzero(v[:-1] > v[1:])
    if len(approaching):
        raise ObservableError(
            f"run too short: particles {first + approaching[0] + 1} and "
            f"{first + approaching[0] + 2} still approach each other"
        )
    return v


@observable
def t_star(runs, scene, n: int | None = None) -> float:
    """t*, when particle 1 leaves the chain (Sec. III)."""
    return contact_opening_time(single_run(runs, n), 0)


@observable
def t_star_difference(runs, scene, n_long: int, n_short: int) -> float:
    """t*(n_long) - t*(n_short) (Sec. IV)."""
    return t_star(runs, scene, n_long) - t_star(runs, scene, n_short)


@observable
def last_velocity_at_t_star(runs, scene, n: int) -> float:
    """eta_n(t*), the last particle's velocity when particle 1 detaches, by a cubic spline."""
    return float(velocities_at_t_star(single_run(runs, n))[-1])


@observable
def detachment_time(runs, scene, particle: int) -> float:
    """When particle i loses its last contact: the later opening of its two contacts (Eq. 10)."""
    run = single_run(runs)
    i = particle - 1
    times = [contact_opening_time(run, c) for c in (i - 1, i) if 0 <= c < run["velocity"].shape[1] - 1]
    return max(times)


@observable
def ballistic_intercept(runs, scene, particle: int) -> float:
    """c in zeta_i(t) = c + v_i t after particle i's detachment (Eqs. 9 and 10)."""
    run = single_run(runs)
    v = settled_velocities(run)
    i = particle - 1
    return float(run["displacement"][-1, i] - v[i] * run["time"][-1])


@observable
def final_velocities(runs, scene) -> list[float]:
    """Velocities at the last frame, after checking that every contact has opened."""
    return settled_velocities(single_run(runs)).tolist()


@observable
def first_rebound_velocity(runs, scene) -> float:
    """eta_1 after detachment (Eq. 9): particle 1's final velocity."""
    return final_velocities(runs, scene)[0]


@observable
def cluster_drift_velocity(runs, scene) -> float:
    """Centre-of-mass velocity of particles 2..N after particle 1 has left (Eq. 10's middle branch)."""
    return float(np.mean(final_velocities(runs, scene)[1:]))


@observable
def energy_share_last3(runs, scene) -> float:
    """Share of the impact energy v0^2/2 held by the last three particles at the end."""
    v = np.asarray(final_velocities(runs, scene))
    return float(np.sum(v[-3:] ** 2))


# ------------------------------------------- the statements judged as relations (theory.statements)


def contact_events(run: dict) -> list[tuple[float, int, str]]:
    """Every opening and closing of every contact in the frames, [(time, contact, "open"|"close")],
    each at the Hermite root of its compression u_i - u_{i+1} (the form theory.statements counts)."""
    t, u, v = run["time"], run["displacement"], run["velocity"]
    events = []
    for c in range(u.shape[1] - 1):
        s, ds = u[:, c] - u[:, c + 1], v[:, c] - v[:, c + 1]
        for k in np.flatnonzero((s[1:] < 0) != (s[:-1] < 0)):
            kind = "open" if s[k + 1] < 0 else "close"
            events.append((hermite_root(t[k], t[k + 1], s[k], ds[k], s[k + 1], ds[k + 1]), c, kind))
    return sorted(events)


@observable
def peeling_order(runs, scene, n: int) -> int:
    """Sec. III's peeling order in the n-particle run: particles whose motion does not have i + 1
    pieces (theory.statements.peeling_mismatches of the run's contact events)."""
    return statements.peeling_mismatches(statements.motion_pieces(contact_events(single_run(runs, n)), n))


def velocities_at(run: dict, times) -> np.ndarray:
    """Every particle's velocity at the given times, by a cubic spline through the frames."""
    from scipy.interpolate import CubicSpline  # lazy: the window's sampler imports this module, not it

    return CubicSpline(run["time"], run["velocity"], axis=0)(np.asarray(times, float))


def velocities_at_t_star(run: dict) -> np.ndarray:
    """The velocities at the run's own t* (particle 1's detachment)."""
    return velocities_at(run, contact_opening_time(run, 0))


@observable
def five_particle_kinetic_share(runs, scene) -> float:
    """Sec. VI: the share of the kinetic energy at t* of the five particles inside g
    (theory.statements.kinetic_share_of_five)."""
    return statements.kinetic_share_of_five(velocities_at_t_star(single_run(runs)))


@observable
def rest_ahead_of_the_wave(runs, scene, profile: int = 7) -> float:
    """Sec. IV, Fig. 3: the largest speed at t* of the particles ahead of g's front x_f
    (theory.statements.largest_speed_ahead; x_f of theory.profile's g from the ``profile``-chain)."""
    from theory.profile import initial_pulse

    return statements.largest_speed_ahead(velocities_at_t_star(single_run(runs)), initial_pulse(profile).front)


@observable
def last_particle_before_t_star(runs, scene) -> float:
    """Sec. IV: the largest speed of the last particle for t <= t*, read on the frames up to the
    run's t* and at t* itself (the spline through the frames, as every velocity at t*)."""
    run = single_run(runs)
    t_star = contact_opening_time(run, 0)
    times = [*run["time"][run["time"] < t_star], t_star]
    return float(np.max(np.abs(velocities_at(run, times)[:, -1])))


@observable
def eq8_form(runs, scene) -> float:
    """Eqs. 8a-8b: the largest |zeta_i(t) - Eq. 8a| over the particles and the frames up to the run's
    t* (theory.statements.eq8_deviation), units v0/omega."""
    run = single_run(runs)
    up_to = run["time"] <= contact_opening_time(run, 0)
    return statements.eq8_deviation(run["displacement"][up_to], run["time"][up_to], run["displacement"].shape[1])


@observable
def shape_independent_of_n(runs, scene, n: int) -> float:
    """Sec. IV: the largest change of the first n velocities at t* from the n-chain's, over every
    longer chain of the scene (theory.statements.shape_change)."""
    longer = [velocities_at_t_star(runs[m]) for m in sorted(runs) if m > n]
    if not longer:
        raise ObservableError(f"the scene has no chain longer than {n} (it has {sorted(runs)})")
    return statements.shape_change(velocities_at_t_star(single_run(runs, n)), longer)


@observable
def struck_particle_velocity(runs, scene, n: int, time: float) -> float:
    """Sec. V, Fig. 6: the struck particle's velocity at ``time`` in the n-particle run, in v0
    (theory.statements.struck_particle_velocity)."""
    return float(velocities_at(single_run(runs, n), [time])[0, 0])


@observable
def fig6_deviation(runs, scene, n: int, times: list[float]) -> float:
    """Fig. 6: the largest |u_t(i, t) - eta_i(t)| between Eq. 16 and the n-particle run at the
    given times and at the run's t*, in units of the crest g(x_max) of theory.profile."""
    from theory.profile import initial_pulse

    run = single_run(runs, n)
    p = initial_pulse(n)
    ts = [*times, contact_opening_time(run, 0)]
    x = np.arange(1, n + 1)
    model = np.array([p.u_dot(x, t) for t in ts])
    return float(np.max(np.abs(velocities_at(run, ts) - model)) / p.crest[1])


def tenth_particle(runs) -> tuple[np.ndarray, np.ndarray]:
    """(N, final velocity of particle 10) of the scene's chains N >= 10 (Fig. 4)."""
    return statements.tenth_particle_velocities({n: settled_velocities(runs[n]) for n in runs})


@observable
def fig4_tenth_particle(runs, scene, measure: str) -> float:
    """One of Fig. 4's statements over the scene's chains N >= 10 (theory.statements.FIG4_MEASURES)."""
    return statements.FIG4_MEASURES[measure](*tenth_particle(runs))
