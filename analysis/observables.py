"""Observables measured on stored runs, one per claim (named in theory/claims.toml).

Each takes ``runs`` (chain length n -> record of analysis.store.read_runs, in units of
v0 and 1/omega) and ``scene``, the scene's config, and returns a float, a list, or a
:class:`Measured` when the value comes from a fit and has a fit uncertainty.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from theory import pulse
from theory.flyoff import flying_off
from theory.profile import initial_pulse
from theory.registry import registrar

#: Every claim's observable by name (a claim's ``observable`` key), each registered where it is
#: defined with ``@observable``: (runs, scene, **obs_args) -> value or Measured.
OBSERVABLES: dict = {}
observable = registrar(OBSERVABLES)

#: Where the pulse front is read: the first point ahead of the crest where the velocity
#: falls to this fraction of the crest (the MD front never reaches zero; theory.pulse
#: applies the same fraction to g when it is compared).
FRONT_FRACTION = 0.01


class ObservableError(ValueError):
    """The run does not contain what the observable needs."""


@dataclass
class Measured:
    """A fitted value with its one-sigma fit uncertainty and the range it was fitted over."""

    value: float
    sigma: float = 0.0
    fit_range: str = ""


def value_of(x):
    return x.value if isinstance(x, Measured) else x


# ----------------------------------------------------------------- short chains (Secs. III-IV)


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


def _only(runs: dict, n: int | None = None) -> dict:
    if n is None:
        if len(runs) != 1:
            raise ObservableError(f"expected one chain length, got {sorted(runs)}")
        return next(iter(runs.values()))
    if n not in runs:
        raise ObservableError(f"the scene has no {n}-particle run (it has {sorted(runs)})")
    return runs[n]


@observable
def t_star(runs, scene, n: int | None = None) -> float:
    """t*, when particle 1 leaves the chain (Sec. III)."""
    return contact_opening_time(_only(runs, n), 0)


@observable
def t_star_difference(runs, scene, n_long: int, n_short: int) -> float:
    """t*(n_long) - t*(n_short) (Sec. IV)."""
    return t_star(runs, scene, n_long) - t_star(runs, scene, n_short)


@observable
def last_velocity_at_t_star(runs, scene, n: int) -> float:
    """eta_n(t*), the last particle's velocity when particle 1 detaches, by a cubic spline."""
    run = _only(runs, n)
    ts = contact_opening_time(run, 0)
    return float(CubicSpline(run["time"], run["velocity"][:, -1])(ts))


@observable
def detachment_time(runs, scene, particle: int) -> float:
    """When particle i loses its last contact: the later opening of its two contacts (Eq. 10)."""
    run = _only(runs)
    i = particle - 1
    times = [contact_opening_time(run, c) for c in (i - 1, i) if 0 <= c < run["velocity"].shape[1] - 1]
    return max(times)


@observable
def ballistic_intercept(runs, scene, particle: int) -> float:
    """c in zeta_i(t) = c + v_i t after particle i's detachment (Eqs. 9 and 10)."""
    run = _only(runs)
    v = settled_velocities(run)
    i = particle - 1
    return float(run["displacement"][-1, i] - v[i] * run["time"][-1])


@observable
def final_velocities(runs, scene) -> list[float]:
    """Velocities at the last frame, after checking that every contact has opened."""
    return settled_velocities(_only(runs)).tolist()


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


# ----------------------------------------------------------------- the travelling pulse (Secs. VI-VII)


def _fit_log(lx, ly, exponent):
    if exponent is not None:
        r = ly - exponent * lx
        sig = r.std(ddof=1) / np.sqrt(r.size) if r.size > 1 else 0.0
        return float(r.mean()), float(sig), float(exponent), 0.0
    if lx.size < 3:
        p, lc = np.polyfit(lx, ly, 1)
        return float(lc), 0.0, float(p), 0.0
    (p, lc), cov = np.polyfit(lx, ly, 1, cov=True)
    return float(lc), float(np.sqrt(cov[1, 1])), float(p), float(np.sqrt(cov[0, 0]))


def power_fit(x, y, exponent: float | None = None, fit_range: str | None = None) -> tuple[Measured, Measured]:
    """Fit y = c x^p in log-log; with ``exponent`` fixed, only c.  One-sigma fit errors; both
    carry ``fit_range`` (default: x's range and the points).

    The error is the fit's own: a law that still drifts over the range is a measurement of
    the drift (analysis.limits), never an error bar here.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    lx, ly = np.log(x), np.log(np.abs(y))
    sign = float(np.sign(y[0]))
    rng = fit_range or f"{x.min():g}..{x.max():g} ({x.size} points)"
    lc, s_lc, p, s_p = _fit_log(lx, ly, exponent)
    c = float(np.exp(lc))
    return Measured(sign * c, c * s_lc, rng), Measured(p, s_p, rng)


def mean_of(values, rng: str) -> Measured:
    """Mean with its standard error."""
    a = np.asarray(values, float)
    sig = a.std(ddof=1) / np.sqrt(a.size) if a.size > 1 else 0.0
    return Measured(float(a.mean()), float(sig), rng)


@dataclass
class PulseShape:
    """Crest, rear and front of one frame's velocity profile (positions in particle numbers)."""

    time: float
    crest: float
    peak: float
    rear: float
    front: float
    energy_ratio: float


def pulse_edge(time: float, v: np.ndarray, i: int, level: float, side: str) -> float:
    """Where the velocity falls to ``level`` ahead of (``side`` "front") or behind ("rear") the
    crest particle i, linearly interpolated, in particle numbers (1-based)."""
    if side == "rear":
        behind = np.flatnonzero(v[:i] <= level)
        if behind.size == 0:
            raise ObservableError(f"no particle behind the crest at omega*t = {time:g} is below {level:.3g}")
        j = behind[-1]  # v[j] <= level < v[j+1]
        return float(j + 1 + (level - v[j]) / (v[j + 1] - v[j]))
    ahead = np.flatnonzero(v[i:] <= level)
    if ahead.size == 0:
        raise ObservableError(f"the front at omega*t = {time:g} has reached the chain's end")
    k = i + ahead[0]  # v[k-1] > level >= v[k]
    return float(k + (v[k - 1] - level) / (v[k - 1] - v[k]))


def pulse_shape(time: float, u: np.ndarray, v: np.ndarray) -> PulseShape:
    """Read the pulse of one frame: the crest by a parabola through the top three particles,
    the rear where v crosses zero behind it, the front where v falls to FRONT_FRACTION of it."""
    i = int(np.argmax(v))
    if i == 0 or i == v.size - 1:
        raise ObservableError(f"the crest at omega*t = {time:g} is at the chain's end")
    a, b, c = v[i - 1], v[i], v[i + 1]
    shift = 0.5 * (a - c) / (a - 2 * b + c)
    crest = i + 1 + shift
    peak = b - 0.25 * (a - c) * shift
    rear = pulse_edge(time, v, i, 0.0, "rear")
    front = pulse_edge(time, v, i, FRONT_FRACTION * peak, "front")
    lo, hi = int(np.floor(rear)), int(np.ceil(front))
    ke = 0.5 * np.sum(v[lo:hi] ** 2)
    pe = 0.5 * np.sum(np.clip(u[lo - 1 : hi] - u[lo : hi + 1], 0, None) ** 2)
    return PulseShape(time, crest, peak, rear, front, float(ke / pe))


def pulse_shapes(run: dict, scene: dict) -> list[PulseShape]:
    lo, hi = scene["fit_range"]
    return [
        pulse_shape(t, run["displacement"][k], run["velocity"][k])
        for k, t in enumerate(run["time"])
        if lo - 1e-9 <= t <= hi + 1e-9
    ]


def _shapes(runs, scene):
    run = _only(runs)
    shapes = pulse_shapes(run, scene)
    if len(shapes) < 3:
        raise ObservableError(f"only {len(shapes)} frames inside fit_range {scene['fit_range']}")
    return shapes, f"omega t = {scene['fit_range'][0]:g}..{scene['fit_range'][1]:g} ({len(shapes)} frames)"


def theory_profile():
    """The initial pulse g(x) of Sec. V (7-particle eigenvalues, Table II), as theory computes it."""
    return initial_pulse(7)


def _amplitude_series(runs, scene):
    """(omega t, a(t) = crest / g(x_max)) over the fit range (Eq. 21)."""
    shapes, _ = _shapes(runs, scene)
    g_max = theory_profile().crest[1]
    return [s.time for s in shapes], [s.peak / g_max for s in shapes]


@observable
def amplitude_coefficient(runs, scene) -> Measured:
    """c of a(t) = c (omega t)^(-1/6) (Eq. 33), the exponent fixed."""
    return power_fit(*_amplitude_series(runs, scene), pulse.AMPLITUDE_EXPONENT)[0]


@observable
def crest_velocity(runs, scene) -> Measured:
    """The crest velocity a(t) g(x_max), fitted as c (omega t)^(-1/6) (Eqs. 21, 33; Fig. 8's peaks)."""
    shapes, rng = _shapes(runs, scene)
    c, _ = power_fit([s.time for s in shapes], [s.peak for s in shapes], pulse.AMPLITUDE_EXPONENT)
    return c


@observable
def amplitude_exponent(runs, scene) -> Measured:
    """The exponent of a free power-law fit of a(t) (Eq. 33: -1/6)."""
    return power_fit(*_amplitude_series(runs, scene))[1]


def _width_series(runs, scene):
    """(omega t, lambda(t) = wavelength / (x_f - x_b) of g) over the fit range (Eq. 34)."""
    shapes, _ = _shapes(runs, scene)
    p = theory_profile()
    return [s.time for s in shapes], [(s.front - s.rear) / (p.front - p.rear) for s in shapes]


@observable
def width_coefficient(runs, scene) -> Measured:
    """c of lambda(t) = c (omega t)^(1/3) (Eq. 33), the exponent fixed."""
    return power_fit(*_width_series(runs, scene), pulse.WIDTH_EXPONENT)[0]


@observable
def width_exponent(runs, scene) -> Measured:
    """The exponent of a free power-law fit of lambda(t) (Eq. 33: 1/3)."""
    return power_fit(*_width_series(runs, scene))[1]


def _offset_coefficient(runs, scene, edge: str) -> Measured:
    shapes, rng = _shapes(runs, scene)
    x_max = theory_profile().crest[0]
    return mean_of([(getattr(s, edge) - x_max - s.time) / s.time ** (1 / 3) for s in shapes], rng)


@observable
def front_coefficient(runs, scene) -> Measured:
    """c in n_front = x_max + omega t + c (omega t)^(1/3) (Sec. VI, Fig. 9)."""
    return _offset_coefficient(runs, scene, "front")


@observable
def rear_coefficient(runs, scene) -> Measured:
    """c in n_rear = x_max + omega t + c (omega t)^(1/3), c < 0 (Sec. VI, Fig. 9)."""
    return _offset_coefficient(runs, scene, "rear")


@observable
def wavelength_coefficient(runs, scene) -> Measured:
    """c in wavelength = c (omega t)^(1/3) (Eq. 34)."""
    shapes, rng = _shapes(runs, scene)
    return mean_of([(s.front - s.rear) / s.time ** (1 / 3) for s in shapes], rng)


@observable
def equipartition(runs, scene) -> Measured:
    """Kinetic over potential energy of the particles between rear and front (Eq. 38)."""
    shapes, rng = _shapes(runs, scene)
    return mean_of([s.energy_ratio for s in shapes], rng)


def _thermo_window(runs, scene, name):
    run = _only(runs)
    th = run["thermo"]
    lo, hi = scene["fit_range"]
    sel = (th["time"] >= lo) & (th["time"] <= hi)
    return th["time"][sel], th[name][sel], f"omega t = {lo:g}..{hi:g} ({int(sel.sum())} thermo rows)"


@observable
def forward_energy(runs, scene) -> Measured:
    """Kinetic energy of the forward-moving particles over E0 = m v0^2/2 (Fig. 7), late-time mean."""
    t, e, rng = _thermo_window(runs, scene, "forward_kinetic_energy")
    return mean_of(e, rng)


def _momentum_fit(runs, scene, exponent) -> tuple[Measured, Measured]:
    t, p, rng = _thermo_window(runs, scene, "forward_momentum")
    return power_fit(t, p, exponent, rng)


@observable
def momentum_coefficient(runs, scene) -> Measured:
    """c of the forward momentum K_f = c (omega t)^(1/6), units m v0 (Eq. 39, Fig. 10)."""
    return _momentum_fit(runs, scene, pulse.MOMENTUM_EXPONENT)[0]


@observable
def momentum_exponent(runs, scene) -> Measured:
    """The exponent of a free power-law fit of K_f (Eq. 39: 1/6)."""
    return _momentum_fit(runs, scene, None)[1]


def rebound_velocities(run: dict, upto: int) -> np.ndarray:
    """Final velocities of the particles 1..upto left behind by the pulse."""
    v = run["velocity"][-1, :upto]
    u = run["displacement"][-1, : upto + 1]
    if np.any(u[:-1] - u[1:] >= 0):
        raise ObservableError(f"a contact among particles 1..{upto} is still closed at the end")
    return v


def _rebound_fit(runs, scene, exponent) -> tuple[Measured, Measured]:
    lo, hi = scene["rebound_fit_range"]
    v = rebound_velocities(_only(runs), hi)
    return power_fit(np.arange(lo, hi + 1), v[lo - 1 : hi], exponent, f"n = {lo}..{hi}")


@observable
def rebound_coefficient(runs, scene) -> Measured:
    """c of v(n) = c n^(-5/6) over rebound_fit_range (Eq. 40, Fig. 11)."""
    return _rebound_fit(runs, scene, pulse.REBOUND_EXPONENT)[0]


@observable
def rebound_exponent(runs, scene) -> Measured:
    """The exponent of a free power-law fit of v(n) (Eq. 40: -5/6)."""
    return _rebound_fit(runs, scene, None)[1]


@observable
def rebound_first_particle_error(runs, scene) -> float:
    """Largest |1 - eta(n)/v(n)| with v(n) of Eq. 40 (theory's coefficient), n <= the fit range."""
    hi = scene["rebound_fit_range"][1]
    eta = rebound_velocities(_only(runs), hi)
    return float(np.max(np.abs(1 - eta / pulse.rebound_velocity(np.arange(1, hi + 1)))))


# ----------------------------------------------------------------- fly-off (Sec. VII, Fig. 12)


def flyoff_velocities(run: dict) -> np.ndarray:
    """Final velocities of the particles flying off the end (theory.flyoff.flying_off: after the last
    one that does not move forward), in chain order, once they have separated for good."""
    v = run["velocity"][-1]
    return settled_velocities(run, v.size - flying_off(v).size)


@observable
def flyoff_count(runs, scene) -> Measured:
    """Number of particles flying off, fitted as c N^(1/3) (Sec. VII)."""
    ns = sorted(runs)
    counts = [flyoff_velocities(runs[n]).size for n in ns]
    c, _ = power_fit(ns, counts, pulse.FLYOFF_EXPONENT)
    c.fit_range = f"N = {', '.join(map(str, ns))}"
    return c


@observable
def flyoff_count_exponent(runs, scene) -> Measured:
    """The exponent of the fly-off count's free power-law fit over N (Sec. VII: 1/3)."""
    ns = sorted(runs)
    _, p = power_fit(ns, [flyoff_velocities(runs[n]).size for n in ns])
    p.fit_range = f"N = {', '.join(map(str, ns))}"
    return p


@observable
def flyoff_end_velocity(runs, scene) -> Measured:
    """The last particle's velocity v(N), fitted as c N^(-1/6) (Sec. VII, Fig. 12)."""
    ns = sorted(runs)
    c, _ = power_fit(ns, [flyoff_velocities(runs[n])[-1] for n in ns], pulse.FLYOFF_VELOCITY_EXPONENT)
    c.fit_range = f"N = {', '.join(map(str, ns))}"
    return c


@observable
def flyoff_eq41_deviation(runs, scene) -> float:
    """The largest deviation of the fly-off velocities v N^(1/6) from Eq. 41 over every chain
    (Fig. 12; theory.pulse.flyoff_eq41_deviation), in v0."""
    return max(pulse.flyoff_eq41_deviation(flyoff_velocities(runs[n]), n) for n in sorted(runs))


def window_sample(t: float, ids, u, v) -> dict:
    """The moving window's reading of the pulse at one instant (lammps_inputs.window's sampler):
    crest, peak, edges and KE/PE by pulse_shape, forward momentum and energy, in particle
    numbers, v0 and v0/omega (Eqs. 33-39)."""
    rec = {
        "time": t,
        "forward_momentum": float(v[v > 0].sum()),
        "forward_kinetic_energy": float(np.sum(v[v > 0] ** 2)),
        "first": int(ids[0]),
        "last": int(ids[-1]),
    }
    try:
        s = pulse_shape(t, u, v)
    except ObservableError as e:
        rec["error"] = str(e)
        return rec
    off = int(ids[0]) - 1
    rec.update(crest=s.crest + off, peak=s.peak, rear=s.rear + off, front=s.front + off, energy_ratio=s.energy_ratio)
    # The velocity profile over the pulse and a quarter of its length either side: what the
    # similarity pulse is compared with (theory.similarity.profile_deviation).
    margin = 0.25 * (s.front - s.rear) + 3.0
    lo, hi = max(0, int(np.floor(s.rear - 1 - margin))), min(v.size, int(np.ceil(s.front - 1 + margin)) + 1)
    rec.update(profile_first=int(ids[lo]), profile=np.asarray(v[lo:hi], float))
    return rec


# ----------------------------------------------------------------- series of the asymptotic laws

#: The laws' series start at omega t = 10 and at particle 10, past the impact's transient.
FIRST_TIME = 10.0
FIRST_PARTICLE = 10
#: An integer count measures a continuous law c N^(1/3) to within its rounding: sd 1/sqrt(12).
COUNT_ROUNDING_SIGMA = 1.0 / np.sqrt(12.0)


def pulse_series(samples: dict) -> dict:
    """Time series of the pulse laws (Eqs. 21, 33, 34, 38, 39; Fig. 7) from samples of the pulse:
    arrays ``time``, ``peak``, ``front``, ``rear``, ``energy_ratio`` and, where measured,
    ``forward_momentum`` and ``forward_kinetic_energy``."""
    p = theory_profile()
    t = np.asarray(samples["time"], float)
    out = {
        "time": t,
        "amplitude": samples["peak"] / p.crest[1],
        "crest": np.asarray(samples["peak"], float),
        "width": (samples["front"] - samples["rear"]) / (p.front - p.rear),
        "front_offset": samples["front"] - p.crest[0] - t,
        "rear_offset": samples["rear"] - p.crest[0] - t,
        "wavelength": samples["front"] - samples["rear"],
        "equipartition": samples["energy_ratio"],
    }
    if "forward_momentum" in samples:
        out["momentum"] = samples["forward_momentum"]
    if "forward_kinetic_energy" in samples:
        out["forward_energy"] = samples["forward_kinetic_energy"]
    return {k: np.asarray(v, float) for k, v in out.items()}


def _shape_samples(shapes: list[PulseShape]) -> dict:
    return {
        key: np.array([getattr(s, key) for s in shapes]) for key in ("time", "peak", "front", "rear", "energy_ratio")
    }


def law_series(series: str, runs: dict, scene: dict) -> tuple:
    """(x, y, one-sigma of y or None) of one law along a scene's full chains (omega t, n or N)."""
    if series in ("flyoff_count", "flyoff_end_velocity"):
        ns = sorted(runs)
        fly = [flyoff_velocities(runs[n]) for n in ns]
        if series == "flyoff_count":
            return np.array(ns, float), np.array([f.size for f in fly], float), np.full(len(ns), COUNT_ROUNDING_SIGMA)
        return np.array(ns, float), np.array([f[-1] for f in fly]), None
    run = _only(runs)
    if series == "rebound":
        hi = scene["rebound_fit_range"][1]
        n = np.arange(1, hi + 1)
        return n[FIRST_PARTICLE - 1 :].astype(float), rebound_velocities(run, hi)[FIRST_PARTICLE - 1 :], None
    if series in ("momentum", "forward_energy"):
        th = run["thermo"]
        key = "forward_momentum" if series == "momentum" else "forward_kinetic_energy"
        sel = th["time"] >= FIRST_TIME
        return th["time"][sel], th[key][sel], None
    shapes = [
        pulse_shape(t, run["displacement"][k], run["velocity"][k])
        for k, t in enumerate(run["time"])
        if t >= FIRST_TIME - 1e-9
    ]
    s = pulse_series(_shape_samples(shapes))
    return s["time"], s[series], None


#: Crest fractions at which the edges are read for the threshold study of Eq. 34.
EDGE_FRACTIONS = (0.1, 0.01, 0.001)


def edge_coefficients(runs, scene, side: str, fractions=EDGE_FRACTIONS) -> list[Measured]:
    """c of n_edge = x_max + omega t + c (omega t)^(1/3) with the edge read where the velocity
    falls to each fraction of the crest (Sec. VI; theory.pulse.edge_coefficient applies the
    same definition to g)."""
    run = _only(runs)
    lo, hi = scene["fit_range"]
    x_max = theory_profile().crest[0]
    frames = [(k, t) for k, t in enumerate(run["time"]) if lo - 1e-9 <= t <= hi + 1e-9]
    out = []
    for f in fractions:
        vals = []
        for k, t in frames:
            v = run["velocity"][k]
            i = int(np.argmax(v))
            peak = pulse_shape(t, run["displacement"][k], v).peak
            vals.append((pulse_edge(t, v, i, f * peak, side) - x_max - t) / t ** (1 / 3))
        out.append(mean_of(vals, f"omega t = {lo:g}..{hi:g} ({len(frames)} frames)"))
    return out
