"""Observables measured on a stored run, one per claim (named in theory/claims.toml).

Each takes the record of analysis.store.read_run (time in 1/omega, displacement in
v0/omega, velocity in v0) and returns a float or a list.
"""
from __future__ import annotations

import numpy as np


class ObservableError(ValueError):
    """The run does not contain what the observable needs."""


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


def t_star(run: dict) -> float:
    """t*, when particle 1 leaves the chain (Sec. III)."""
    return contact_opening_time(run, 0)


def final_velocities(run: dict) -> list[float]:
    """Velocities at the last frame, after checking that every contact has opened."""
    u, v = run["displacement"][-1], run["velocity"][-1]
    closed = np.flatnonzero(u[:-1] - u[1:] >= 0) if u.size > 1 else []
    if len(closed):
        raise ObservableError(f"run too short: contact {closed[0] + 1}-{closed[0] + 2} is still "
                              f"closed at omega*t = {run['time'][-1]:.4g}")
    approaching = np.flatnonzero(v[:-1] > v[1:])
    if len(approaching):
        raise ObservableError(f"run too short: particles {approaching[0] + 1} and "
                              f"{approaching[0] + 2} still approach each other")
    return v.tolist()


def rebound_velocity(run: dict) -> float:
    """eta_1 after detachment (Eq. 9): particle 1's final velocity."""
    return final_velocities(run)[0]


def energy_share_last3(run: dict) -> float:
    """Share of the impact energy v0^2/2 held by the last three particles at the end."""
    v = np.asarray(final_velocities(run))
    return float(np.sum(v[-3:] ** 2))


OBSERVABLES = {f.__name__: f for f in (t_star, final_velocities, rebound_velocity, energy_share_last3)}
