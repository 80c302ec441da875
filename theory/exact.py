"""Exact event-driven solution of the one-sided linear chain (Eqs. 1-10, generalised to any N).

Units: m = k = v0 = 1 (omega = 1).  Displacements u_i are measured from the touching
lattice sites, so the compression of contact i (between particles i and i+1) is
s_i = u_i - u_{i+1}; the contact pushes with force s_i while s_i > 0 and with zero
force otherwise (Eq. 1).

Between events every cluster of particles in mutual contact is a free harmonic chain,
propagated exactly through its normal modes (theory.modes, the paper's Eqs. 5-7).
Two kinds of event change the clusters:

* a contact opens: its compression falls through zero (the paper's detachment, Eq. 9);
* a gap closes: two clusters meet again.

The chain ahead of the pulse is at rest except for the linear chain's precursor, which falls
off faster than exponentially beyond the sound front: the solver carries only the particles up to
a reach (:func:`reach_time`) where the precursor is bounded below 1e-30 v0, far under the
round-off of the transforms, and extends it as time goes on.  So a step costs the pulse's
particles, not the whole resting chain's.

Events are bracketed on a time grid of step ``h`` (a cubic Hermite test on the exact
values and slopes at both ends of each step flags any pair that might cross within it),
then each flagged pair is sampled exactly and its crossing refined with Brent's method
to round-off.  The pairs behind every cluster join particles in free flight, whose gaps move
linearly: they are looked at only in a step that their first closing may fall in.  The solver
stops when no contact is left and no gap can ever close.
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from .modes import cos_sinc, evolve_modes, evolve_phase_space, from_modes, mode_shape_at, to_modes

#: The sampling grid of the event search, in units of 1/omega.  The fastest mode has frequency 2,
#: so one grid step advances its phase by 0.3 rad.
DEFAULT_STEP = 0.15
#: A flagged pair is sampled at instants this far apart, in units of 1/omega.
SUBSAMPLE_SPACING = 0.003125


def screen_margin(h: float) -> float:
    """The margin, as a fraction of a pair's motion h (|f'(0)| + |f'(h)|) over a step h, by which
    the cubic Hermite interpolant of its margin f must stay above zero for the pair to go unsampled:
    8 h^3, which is 1e-3 at h = 0.05.  The interpolant's error is at most h^4/384 max|f^(4)|, so
    the margin covers it wherever max|f^(4)| <= 3072 (|f'(0)| + |f'(h)|): the same condition at
    every step, so that the step sets the cost, not which events are found.  (One mode of frequency
    lambda <= 2 has max|f^(4)| = lambda^3 max|f'| <= 8 max|f'|.  For a pair grazing zero, whose
    slopes are f'' h / 2, the margin is 768 h / lambda^2 times the error: 38 at h = 0.05, 115 at
    0.15.)"""
    return 8.0 * h**3


#: The precursor ahead of the reach is held below this, in units of v0 (and v0/omega).
PRECURSOR_TOLERANCE = 1e-30


def precursor_bound(j: int, t: float, n: int) -> float:
    """Natural log of a bound on |v| and |u| of particles j+1... at times up to t (scaled units).

    A disturbance from particle 1 reaches particle j of a linear chain through the Bessel
    functions J_nu(2t) of order nu >= 2(j-1) - 1 (the free-end chain's Green's function, Eqs. 5-7
    in the infinite-chain limit); Kapteyn's inequality bounds them for 2t < nu:
    |J_nu(nu z)| <= [z e^sqrt(1-z^2) / (1 + sqrt(1-z^2))]^nu.  The factor 8 n (t + 1) covers the
    sum of the impact's and every detachment's share (each from a particle behind j, so of a
    higher order) and the displacement as the velocity's integral.  +inf where 2t >= nu.
    """
    nu = 2.0 * (j - 1) - 1.0
    if 2.0 * t >= nu:
        return np.inf
    z = 2.0 * t / nu
    r = np.sqrt(1.0 - z * z)
    return float(nu * (np.log(z) + r - np.log1p(r)) + np.log(8.0 * n * (t + 1.0)))


def reach_time(reach: int, n: int) -> float:
    """The latest time until which a solver may carry only the first ``reach`` particles.

    Until then the precursor stays below PRECURSOR_TOLERANCE from the second-to-last carried
    particle on, so the free end that the cut makes, and the resting particles beyond it,
    differ from the whole chain by less than that.
    """
    if reach >= n:
        return np.inf
    limit = np.log(PRECURSOR_TOLERANCE)
    lo, hi = 0.0, float(reach)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if precursor_bound(reach - 2, mid, n) < limit else (lo, mid)
    return lo


@dataclass
class ChainSolution:
    """Result of :func:`solve_chain` (scaled units: v0, 1/omega, v0/omega)."""

    n: int
    final_velocities: np.ndarray
    detach_times: np.ndarray  #: per particle: time after which it never touches again
    events: list = field(default_factory=list)  #: (time, contact index 0-based, "open"|"close")
    times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    displacements: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    velocities: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    final_displacements: np.ndarray = field(default_factory=lambda: np.zeros(0))
    t_end: float = 0.0  #: time of the last event
    complete: bool = True  #: False when stopped at max_time with contacts left
    time: float = 0.0  #: the time the solver stopped at

    @property
    def t_star(self) -> float:
        """First detachment time t* (contact 1-2 opens), Sec. III; 0 for a single particle."""
        for t, c, kind in self.events:
            if c == 0 and kind == "open":
                return t
        return 0.0

    @property
    def last_detachment(self) -> float:
        """Time after which every particle moves ballistically for ever."""
        return float(self.detach_times.max()) if self.n else 0.0


def _clusters(bonded: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs [a, b) of particles joined by active contacts, with b - a >= 2."""
    edges = np.flatnonzero(np.diff(np.concatenate(([False], np.asarray(bonded, bool), [False])).astype(np.int8)))
    return [(int(a), int(b) + 1) for a, b in zip(edges[::2], edges[1::2])]


class _State:
    """Positions, velocities and contact topology, with exact propagation.

    Each multi-particle cluster keeps its modal coordinates and momenta at the current time,
    stacked [q; p] (one transform moves both), so that the state at any later instant of the
    step, or one particle's path at many instants, costs one inverse transform or one dot product.
    """

    def __init__(self, u, v, bonded, reach=None):
        self.u, self.v, self.bonded = u, v, bonded
        self.reach = u.size if reach is None else reach
        self.refresh()

    def refresh(self):
        """Recompute clusters after a topology change (or a longer reach)."""
        self.clusters = _clusters(self.bonded[: self.reach - 1])
        self.single = np.ones(self.u.size, bool)
        self.owner = np.full(self.u.size, -1)
        for k, (a, b) in enumerate(self.clusters):
            self.single[a:b] = False
            self.owner[a:b] = k
        self.set(self.u, self.v)
        self.free_pairs, self.free_closing = self._free_pairs()
        self.screen = None

    def _free_pairs(self) -> tuple[int, float]:
        """(f, tau): the pairs 0..f-1, behind every cluster, join free particles, whose gaps change
        linearly until the next topology change; the first of them closes tau from now (inf if
        none does).  The event search looks at them only in a step that tau may fall in."""
        if not self.clusters:
            return 0, 0.0
        f = max(0, self.clusters[0][0] - 1)
        closing = _next_closing(self.u[: f + 1], self.v[: f + 1])
        return f, np.inf if closing is None else closing[0]

    def set(self, u, v, modes=None):
        """Move to a new state with the same topology.

        Passing the rotated modal coordinates avoids a transform round trip per step, so
        that round-off does not random-walk the energy and momentum of a cluster.
        """
        self.u, self.v = u, v
        self.modes = modes if modes is not None else [to_modes(np.stack([u[a:b], v[a:b]])) for a, b in self.clusters]

    def step(self, u, v, modes, h: float):
        """Move on by a step h without an event (set), the free pairs' first closing h nearer."""
        self.set(u, v, modes)
        self.free_closing -= h

    def advanced(self, tau: float, with_modes: bool = False):
        """State after tau (and, on request, the clusters' modal coordinates then)."""
        u = self.u + self.v * tau * self.single
        v = self.v.copy()
        modes = []
        for (a, b), qp0 in zip(self.clusters, self.modes):
            qp = evolve_phase_space(qp0, tau)
            u[a:b], v[a:b] = from_modes(qp)
            modes.append(qp)
        return (u, v, modes) if with_modes else (u, v)

    def at(self, taus: np.ndarray):
        """The states at the instants taus (1-D) from now, in one transform per cluster:
        displacements and velocities, each of shape (taus.size, n)."""
        taus = np.asarray(taus, dtype=float)
        u = self.u + self.v * (taus[:, None] * self.single)
        v = np.repeat(self.v[None, :], taus.size, axis=0)
        for (a, b), qp0 in zip(self.clusters, self.modes):
            q, p = evolve_modes(qp0[0], qp0[1], taus)
            u[:, a:b], v[:, a:b] = from_modes(q), from_modes(p)
        return u, v

    def pair_margin(self, i):
        """f_i(taus) for taus (1-D) from now, exactly: +s_i for an active contact, -s_i for a gap
        (an event is f_i falling below 0).  As a function of the instants alone, its coefficients
        taken once, f_i(t) = sum_j [A_j cos(lambda_j t) + B_j sin(lambda_j t)/lambda_j] + c + d t:
        each mode's share of the pair's two particles is summed before any instant is asked for.
        The event search samples a flagged pair and refines its crossing by Brent's method, a
        dozen instants more, through the same function, so the samples and the root agree in sign."""
        sign = 1.0 if self.bonded[i] else -1.0
        free = [0.0, 0.0]  # c + d t of the particles in free flight
        terms = {}  # cluster -> (A, B) of its particles in the pair
        for j, s in ((i, sign), (i + 1, -sign)):
            k = self.owner[j]
            if k < 0:
                free[0] += s * self.u[j]
                free[1] += s * self.v[j]
                continue
            a, b = self.clusters[k]
            w = s * mode_shape_at(b - a, j - a)
            q0, p0 = self.modes[k]
            prev = terms.get(k)
            terms[k] = (q0 * w, p0 * w) if prev is None else (prev[0] + q0 * w, prev[1] + p0 * w)
        parts = [(self.clusters[k][1] - self.clusters[k][0], ab) for k, ab in terms.items()]
        c, d = free

        def f(taus):
            out = c + d * taus
            for size, (a_j, b_j) in parts:
                cos, sinc = cos_sinc(size, taus)
                out = out + cos @ a_j + sinc @ b_j
            return out

        return f


def _hermite_min(f0, d0, f1, d1, h):
    """Minimum over [0, h] of the cubic Hermite interpolant of (f, f') at both ends."""
    c0, c1 = f0, h * d0
    c2 = -3 * f0 - 2 * h * d0 + 3 * f1 - h * d1
    c3 = 2 * f0 + h * d0 - 2 * f1 + h * d1
    best = np.minimum(f0, f1)
    a, b, c = 3 * c3, 2 * c2, c1
    disc = b * b - 4 * a * c
    ok = disc >= 0
    sq = np.sqrt(np.where(ok, disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        for r in ((-b + sq) / (2 * a), (-b - sq) / (2 * a), -c / np.where(b != 0, b, np.inf)):
            r = np.where(ok & np.isfinite(r) & (r > 0) & (r < 1), r, 0.0)
            best = np.minimum(best, c0 + c1 * r + c2 * r * r + c3 * r**3)
    return best


def _next_closing(u, v):
    """(tau, contact) of the first gap to close among particles u, v moving freely, or None."""
    dv = v[:-1] - v[1:]
    gap = u[1:] - u[:-1]
    closing = dv > 0
    if not closing.any():
        return None
    tau_c = np.where(closing, np.maximum(gap, 0.0) / np.where(closing, dv, 1.0), np.inf)
    i = int(np.argmin(tau_c))
    return float(tau_c[i]), i


_NONE = np.zeros(0, int)  # no pair near zero
_NONE.flags.writeable = False


def _first_event_in_step(st: _State, u1, v1, h: float):
    """(tau, contact) of the first contact to open or close within the step h from st to (u1, v1),
    or (None, None).  A cubic Hermite screen skips the pairs that cannot cross zero; the rest are
    sampled and refined by Brent to round-off."""
    m = min(st.reach + 1, st.u.size)  # the pairs beyond are at rest and touching
    # The free pairs behind the clusters cannot cross within the step unless their first closing
    # falls in it (a step of margin for the round-off band): the search starts after them.
    lo = st.free_pairs if st.free_closing > 2.0 * h else 0
    if st.screen is not None and st.screen[0] is st.u and st.screen[1:3] == (lo, m):
        sign, top0, f0, d0, a0 = st.screen[3:]  # the last step's end, where this one starts
    else:
        sign = np.where(st.bonded[lo : m - 1], 1.0, -1.0)
        u0, v0 = st.u[lo:m], st.v[lo:m]
        f0 = sign * (u0[:-1] - u0[1:])
        d0 = sign * (v0[:-1] - v0[1:])
        a0, top0 = np.abs(d0), np.abs(st.u[:m]).max()
    end = u1[lo:m]
    f1 = sign * (end[:-1] - end[1:])
    end = v1[lo:m]
    d1 = sign * (end[:-1] - end[1:])
    a1, top1 = np.abs(d1), np.abs(u1[:m]).max()
    st.screen = (u1, lo, m, sign, top1, f1, d1, a1)  # kept for the next step, which starts at u1
    eps = 1e-12 * (1.0 + top0 + top1)
    motion = h * (a0 + a1)
    # The cubic Hermite interpolant never dips more than (4/27)(h|d0| + h|d1|) below
    # min(f0, f1); pairs that stay clear of zero by that much, and by screen_margin(h) of their
    # motion beyond it (the interpolant's own error), need no closer look (at most steps, every pair).
    margin = screen_margin(h)
    lower = np.minimum(f0, f1) - (4.0 / 27.0) * motion
    clear = lower >= margin * motion
    near = _NONE if clear.all() else np.flatnonzero(~(clear | ((lower >= -eps) & (motion <= eps))))
    if near.size:
        fmin = _hermite_min(f0[near], d0[near], f1[near], d1[near], h)
        m = motion[near]
        flagged = near[(f1[near] < -eps) | (fmin < -eps) | ((fmin < margin * m) & (m > eps))]
    else:
        flagged = near
    flagged = flagged + lo
    best_tau, best_i = None, None
    if flagged.size:
        from scipy.optimize import brentq  # lazy: a job that solves for no root skips its import

        taus = np.linspace(0.0, h, max(16, int(np.ceil(h / SUBSAMPLE_SPACING - 1e-9))) + 1)
    for i in flagged:
        path = st.pair_margin(i)
        f = path(taus)
        below = np.flatnonzero(f[1:] < -eps)
        if below.size == 0:
            continue
        k = below[0] + 1
        if best_tau is not None and taus[k - 1] >= best_tau:
            continue
        left = np.flatnonzero(f[:k] >= 0.0)
        fun = lambda x, path=path: path(np.array([x]))[0]
        if left.size:
            lo = taus[left[-1]]
            root = brentq(fun, lo, taus[k], xtol=1e-15, rtol=4 * np.finfo(float).eps)
        else:  # every earlier sample sits inside the round-off band (-eps, 0)
            root = brentq(lambda x, fun=fun, eps=eps: fun(x) + eps, 0.0, taus[k], xtol=1e-15)
        if best_tau is None or root < best_tau:
            best_tau, best_i = root, i
    return best_tau, best_i


#: What this process has spent in solve_chain: {"chains": solves, "seconds": wall seconds}.  A
#: workflow job reports it in its log, which is how bench/jobs.py counts the exact solver's time
#: inside jobs that do more than solve chains (figures' theory curves, comparisons).
SPENT = {"chains": 0, "seconds": 0.0}


def solve_chain(n: int, times=(), h: float = DEFAULT_STEP, max_time: float | None = None) -> ChainSolution:
    """Exact motion of an n-particle chain after particle 1 hits it at speed 1 (Eqs. 1-2).

    ``times``: instants (units 1/omega) at which to return displacements and velocities.
    ``max_time``: stop there (``complete`` is then False if contacts remain) instead of
    running until no contact is left.
    Returns final velocities, every contact event and each particle's detachment time.
    """
    import scipy.optimize  # noqa: F401 (the event search's Brent; loaded here so that SPENT holds no import)

    start = time.perf_counter()
    try:
        return _solve_chain(n, times, h, max_time)
    finally:
        SPENT["chains"] += 1
        SPENT["seconds"] += time.perf_counter() - start


def spent_report() -> str:
    """SPENT as the line a job's log carries (spent_in_log reads it back)."""
    return f"theory.exact: {SPENT['chains']} chains solved in {SPENT['seconds']:.6f} s"


def spent_in_log(text: str) -> float:
    """The seconds in solve_chain that a job's log reports (spent_report's lines; 0 without one)."""
    return sum(float(s) for s in re.findall(r"^theory\.exact: \d+ chains solved in ([0-9.]+) s$", text, re.M))


def _solve_chain(n, times, h: float, max_time: float | None) -> ChainSolution:
    """solve_chain's work."""
    if int(n) != n or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    n = int(n)
    times = np.sort(np.asarray(times, dtype=float))
    out_u = np.zeros((times.size, n))
    out_v = np.zeros((times.size, n))
    next_out = 0

    u = np.zeros(n)
    v = np.zeros(n)
    v[0] = 1.0
    reach, t_reach = min(n, 64), 0.0
    while t_reach < h:
        reach = min(n, 2 * reach)
        t_reach = reach_time(reach, n)
    st = _State(u, v, np.ones(n - 1, bool), reach)
    detach = np.zeros(n)
    events: list = []
    t = 0.0
    limit = 50.0 * n + 100.0  # a chain always comes apart long before this
    complete = True

    def record_until(t_new):
        """The requested instants up to t_new, from the present state (all of them at once)."""
        nonlocal next_out
        if next_out == times.size:
            return
        last = int(np.searchsorted(times, t_new, side="right"))
        if last > next_out:
            out_u[next_out:last], out_v[next_out:last] = st.at(times[next_out:last] - t)
            next_out = last

    while t < limit:
        if max_time is not None and t >= max_time:
            complete = not st.clusters and not np.any(st.v[:-1] > st.v[1:])
            break
        bonded = st.bonded
        if st.reach < n and (t + h > t_reach or not st.clusters):
            # The precursor would pass the reach within this step: carry more of the chain.
            while st.reach < n and (t + h > t_reach or not st.clusters):
                st.reach = min(n, st.reach + max(32, st.reach // 8))
                t_reach = reach_time(st.reach, n)
                if not st.clusters:
                    st.reach = n
            st.refresh()
            continue
        if not st.clusters:
            nxt = _next_closing(st.u, st.v)
            if nxt is None:
                break
            tau, i = nxt
            record_until(t + tau)
            st.u, st.v = st.advanced(tau)
            t += tau
            bonded[i] = True
            events.append((t, i, "close"))
            st.refresh()
            continue

        u1, v1, modes1 = st.advanced(h, with_modes=True)
        best_tau, best_i = _first_event_in_step(st, u1, v1, h)

        if best_tau is None:
            record_until(t + h)
            st.step(u1, v1, modes1, h)
            t += h
            continue

        record_until(t + best_tau)
        st.u, st.v = st.advanced(best_tau)
        t += best_tau
        opened = bool(bonded[best_i])
        bonded[best_i] = not opened
        events.append((t, int(best_i), "open" if opened else "close"))
        if opened:
            detach[best_i] = detach[best_i + 1] = t
        st.refresh()
    else:
        raise RuntimeError(f"chain of {n} still interacting at t = {t:.6g} (limit {limit:.6g})")

    # Requested times after the last event: ballistic.
    record_until(np.inf)
    return ChainSolution(
        n=n,
        final_velocities=st.v.copy(),
        detach_times=detach,
        events=events,
        times=times,
        displacements=out_u,
        velocities=out_v,
        final_displacements=st.u.copy(),
        t_end=events[-1][0] if events else 0.0,
        complete=complete,
        time=t,
    )


@cache
def exact_chain(n: int) -> ChainSolution:
    """solve_chain(n), solved once per process: the registry, the similarity pulse's energy and the
    fly-off law read the same chains."""
    return solve_chain(n)


def latest_detachment(lengths) -> float:
    """The time after which every chain of ``lengths`` moves ballistically for ever: the longest
    chain's last detachment, the only chain solved.

    A chain's last contact opens as the pulse leaves its free end, so one more particle opens it
    later by about the pulse's transit of one spacing, 1/omega: over N = 2..200 (every chain a
    short_chains scene may hold) each particle more adds 1.008 to 1.21 (bench/config_check.py
    --monotone prints the smallest step), far above the solver's round-off.  Solving every chain instead
    cost 40 s of config check for N = 1..200."""
    return exact_chain(max(lengths)).last_detachment
