"""Reading the travelling pulse (Secs. VI-VII): its shape in each frame, the fitted laws of its
amplitude, width, edges, momentum and rebound, and the fly-off at the chain's end; each claim's
observable registered with ``@observable``."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from analysis.observables.measured import (
    Measured,
    ObservableError,
    observable,
    single_run,
)
from analysis.observables.short_chain import settled_velocities
from lammps_inputs.chain import contact_exponent
from theory import hertz, pulse, statements
from theory.flyoff import flying_off
from theory.profile import initial_pulse

#: Where the pulse front is read: the first point ahead of the crest where the velocity
#: falls to this fraction of the crest (the MD front never reaches zero; theory.pulse
#: applies the same fraction to g when it is compared).
FRONT_FRACTION = 0.01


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
    the drift (analysis.fitting.limits), never an error bar here.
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
    run = single_run(runs)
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
    run = single_run(runs)
    th = run["thermo"]
    lo, hi = scene["fit_range"]
    sel = (th["time"] >= lo) & (th["time"] <= hi)
    return th["time"][sel], th[name][sel], f"omega t = {lo:g}..{hi:g} ({int(sel.sum())} thermo rows)"


@observable
def forward_energy(runs, scene) -> Measured:
    """Kinetic energy of the forward-moving particles over E0 = m v0^2/2 (Fig. 7), late-time mean."""
    t, e, rng = _thermo_window(runs, scene, "forward_kinetic_energy")
    return mean_of(e, rng)


def _forward_energy_rows(runs) -> tuple[np.ndarray, np.ndarray]:
    th = single_run(runs)["thermo"]
    return th["time"], th["forward_kinetic_energy"]


@observable
def fig7_settling_time(runs, scene, window: float, swing: float) -> Measured:
    """Fig. 7: when the forward energy's swing over ``window`` falls for good below ``swing``
    (theory.statements.settling_time of the thermo rows).  A time read on rows dt_row apart lies
    anywhere within one of them: sd dt_row/sqrt(12), as a count's rounding."""
    t, e = _forward_energy_rows(runs)
    spacing = float(np.median(np.diff(t)))
    value = statements.settling_time(t, e, window, swing)
    return Measured(value, spacing / np.sqrt(12.0), f"thermo rows {spacing:g}/omega apart")


@observable
def forward_energy_shed(runs, scene, early: list[float], late: list[float]) -> float:
    """Sec. VI: the mean forward energy over ``late`` less over ``early`` (theory.statements.energy_shed)."""
    return statements.energy_shed(*_forward_energy_rows(runs), early, late)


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
    closed = np.flatnonzero(u[:-1] - u[1:] >= 0)
    if closed.size:
        # Two causes, told apart by the step: a range the pulse has not left yet (the config
        # check bounds it by the rear's law), or, at a coarse step, the wake's high-frequency
        # oscillation (Verlet's error at the chain's top frequency 2 omega) closing a gap again.
        raise ObservableError(
            f"a contact among particles 1..{upto} is still closed at the end ({closed.size} of them, the first "
            f"between particles {closed[0] + 1} and {closed[0] + 2}): at a coarse step (omega_dt above about "
            "0.05, whose rerun at 2 omega_dt oscillates in the wake) use a smaller omega_dt, else a smaller "
            "rebound_fit_range"
        )
    return v


def _rebound_fit(runs, scene, exponent) -> tuple[Measured, Measured]:
    lo, hi = scene["rebound_fit_range"]
    v = rebound_velocities(single_run(runs), hi)
    return power_fit(np.arange(lo, hi + 1), v[lo - 1 : hi], exponent, f"n = {lo}..{hi}")


@observable
def rebound_coefficient(runs, scene) -> Measured:
    """c of v(n) = c n^(-5/6) over rebound_fit_range (Eq. 40, Fig. 11)."""
    return _rebound_fit(runs, scene, pulse.REBOUND_EXPONENT)[0]


@observable
def rebound_exponent(runs, scene) -> Measured:
    """The exponent of a free power-law fit of v(n) (Eq. 40: -5/6)."""
    return _rebound_fit(runs, scene, None)[1]


def rebound_errors(runs, scene) -> np.ndarray:
    """|1 - eta(n)/v(n)| with v(n) of Eq. 40 (theory's coefficient), n = 1.. the fit range's end."""
    hi = scene["rebound_fit_range"][1]
    eta = rebound_velocities(single_run(runs), hi)
    return np.abs(1 - eta / pulse.rebound_velocity(np.arange(1, hi + 1)))


@observable
def rebound_first_particle_error(runs, scene) -> float:
    """Fig. 11: the largest relative error of Eq. 40 (rebound_errors)."""
    return float(np.max(rebound_errors(runs, scene)))


@observable
def rebound_error_at_first(runs, scene) -> float:
    """Fig. 11: the error at n = 1 less the largest at n > 1 (theory.statements.first_particle_margin)."""
    return statements.first_particle_margin(rebound_errors(runs, scene))


@observable
def rebound_ratio_trend(runs, scene) -> float:
    """Fig. 11: the largest rise of the error from one n to the next (theory.statements.largest_rise)."""
    return statements.largest_rise(rebound_errors(runs, scene))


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


#: Crest fractions at which the edges are read for the threshold study of Eq. 34.
EDGE_FRACTIONS = (0.1, 0.01, 0.001)


def edge_coefficients(runs, scene, side: str, fractions=EDGE_FRACTIONS) -> list[Measured]:
    """c of n_edge = x_max + omega t + c (omega t)^(1/3) with the edge read where the velocity
    falls to each fraction of the crest (Sec. VI; theory.pulse.edge_coefficient applies the
    same definition to g)."""
    run = single_run(runs)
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


@observable
def fig8_collapse(runs, scene, window: list[float]) -> float:
    """Fig. 8: the largest deviation of the frames inside ``window`` from Eq. 27's pulse, in units of
    its crest, each frame's offset fitted (theory.statements.collapse_deviation)."""
    run = single_run(runs)
    keep = [k for k, t in enumerate(run["time"]) if t in statements.collapse_times([t], window)]
    if not keep:
        raise ObservableError(f"the run has no frame inside omega t = {window} (it has {run['time'].tolist()})")
    return statements.collapse_deviation(run["velocity"][keep], run["time"][keep])


@observable
def flyoff_fastest_at_end(runs, scene) -> float:
    """Sec. VII: the last particle's fly-off velocity less the largest of the others', at its smallest
    over the chains (theory.statements.fastest_at_end_margin)."""
    return min(statements.fastest_at_end_margin(flyoff_velocities(runs[n])) for n in sorted(runs))


@observable
def total_momentum(runs, scene) -> float:
    """Sec. VII: the chain's total momentum at the last frame, in m v0 (theory.statements.total_momentum)."""
    return statements.total_momentum(single_run(runs)["velocity"][-1])


def _drift_term(runs, scene, where: str, term: str) -> Measured:
    """One term of theory.statements.drift_law_fit to the crest's, the front's or the rear's
    positions (``where``) over the fit range; its one sigma holds the fit's error and the range's,
    the largest change when the first or the last frame is left out (the terms drift along the
    range: the t^(1/3) law is not yet the pulse's)."""
    shapes, rng = _shapes(runs, scene)
    t, x = np.array([s.time for s in shapes]), np.array([getattr(s, where) for s in shapes])
    k = statements.DRIFT_TERMS.index(term)
    coef, sigma = statements.drift_law_fit(t, x)
    shifts = [
        abs(statements.drift_law_fit(t[sel], x[sel])[0][k] - coef[k]) for sel in (slice(1, None), slice(None, -1))
    ]
    spread = max(shifts)  # the config check asks for pipeline.scenes.FIT_FRAMES frames in the range
    return Measured(float(coef[k]), float(np.hypot(sigma[k], spread)), rng + " (with the range's error)")


@observable
def pulse_speed(runs, scene) -> Measured:
    """Secs. VI-VII: the crest's speed over the fit range (theory.statements.drift_law_fit)."""
    return _drift_term(runs, scene, "crest", "speed")


@observable
def edge_law_term(runs, scene, edge: str, term: str) -> Measured:
    """Sec. VI, Eq. 34: the offset or the speed (theory.statements.DRIFT_TERMS) of the front or the
    rear (``edge``), every term of n = x0 + c omega t + b (omega t)^(1/3) fitted over the fit range."""
    if edge not in ("front", "rear"):
        raise ObservableError(f"edge_law_term reads the front or the rear, not {edge!r}")
    return _drift_term(runs, scene, edge, term)


# ----------------------------------------------------------------- contacts of any power (theory.hertz)

#: Particles on either side of the crest whose energy is the travelling wave's (theory.hertz's, which
#: the impact's integration reads alike).
WAVE_HALF_WINDOW = hertz.WAVE_HALF_WINDOW
#: Blocks of whole particle passages the time averages are split into for their standard error.
WAVE_BLOCKS = 8
#: The crest fraction at which the wave's width is read (theory.hertz.WIDTH_FRACTIONS' first).
WAVE_WIDTH_FRACTION = 0.5


def wave_units(scene: dict) -> tuple[float, float]:
    """The factors that turn a record's velocities (v0) and times (1/omega, omega = sqrt(k/m)) into
    theory.hertz's units k = m = d = 1 of the contact k delta^alpha (theory.hertz.velocity_unit)."""
    alpha = contact_exponent(scene)
    return scene["v0"] / hertz.velocity_unit(scene["k"], scene["m"], scene["d"], alpha), scene["d"] ** (
        (alpha - 1.0) / 2.0
    )


@dataclass
class WaveCrests:
    """The wave as each particle it passes sees it, in theory.hertz's units: the particle (1-based),
    its velocity's largest value and when, and how long the velocity stays above
    WAVE_WIDTH_FRACTION of it; ``speed`` from the crest times, ``width`` = speed x that duration."""

    particle: np.ndarray
    crest: np.ndarray
    time: np.ndarray
    duration: np.ndarray
    speed: Measured
    range: str

    @property
    def width(self) -> np.ndarray:
        return self.speed.value * self.duration


def _crossing(t: np.ndarray, v: np.ndarray, level: float, j: int, step: int) -> float:
    """When v falls to ``level`` walking from frame j by ``step`` (+1 after the crest, -1 before),
    linearly interpolated between frames."""
    k = j
    while 0 <= k + step < v.size and v[k + step] > level:
        k += step
    if not 0 <= k + step < v.size:
        raise ObservableError(f"the velocity does not fall to {level:.3g} within the frames")
    a, b = v[k], v[k + step]
    return float(t[k] + (a - level) / (a - b) * (t[k + step] - t[k]))


def _cubic_crossing(t: np.ndarray, v: np.ndarray, level: float, j: int, step: int) -> float:
    """``_crossing`` on the cubic through the four frames around the bracketing pair (its error
    falls as the frame interval to the fourth power, not the second), the linear one where fewer
    than four frames hold it."""
    linear = _crossing(t, v, level, j, step)
    k = int(np.searchsorted(t, linear)) - 1  # the pair t[k] <= crossing < t[k+1]
    if k < 1 or k + 2 >= t.size:
        return linear
    tt, vv = t[k - 1 : k + 3], v[k - 1 : k + 3] - level
    roots = np.roots(np.polyfit(tt - t[k], vv, 3))
    real = roots[np.abs(roots.imag) < 1e-12].real + t[k]
    inside = real[(real >= t[k]) & (real <= t[k + 1])]
    return float(inside[np.argmin(np.abs(inside - linear))]) if inside.size else linear


def wave_crests(run: dict, scene: dict) -> WaveCrests:
    """Read the crest particle by particle: each particle's largest velocity by a parabola through
    its three highest frames, for the particles whose crest passes inside ``fit_range``, whose whole
    half-crest passage the frames hold, and which stand WAVE_HALF_WINDOW from the far end; the speed
    from a straight-line fit of their crest times."""
    vel, tim = wave_units(scene)
    t, v = run["time"] * tim, run["velocity"] * vel
    lo, hi = (x * tim for x in scene["fit_range"])
    h = t[1] - t[0]
    rows = []
    for n in range(v.shape[1] - WAVE_HALF_WINDOW):
        j = int(np.argmax(v[:, n]))
        if j == 0 or j == t.size - 1:
            continue
        a, b, c = v[j - 1 : j + 2, n]
        shift = 0.5 * (a - c) / (a - 2 * b + c)
        tc = t[j] + shift * h
        if not lo <= tc <= hi:
            continue
        peak = b - 0.25 * (a - c) * shift
        level = WAVE_WIDTH_FRACTION * peak
        try:
            duration = _crossing(t, v[:, n], level, j, 1) - _crossing(t, v[:, n], level, j, -1)
        except ObservableError:  # its half-crest passage is cut by the run's start or end
            continue
        rows.append((n + 1, peak, tc, duration))
    # A particle the wave has not reached by the run's end (or left behind before it formed) has its
    # largest velocity at an arbitrary frame: only crests of the wave's size are its passages.
    if rows:
        typical = np.median([row[1] for row in rows])
        rows = [row for row in rows if row[1] >= 0.5 * typical]
    if len(rows) < 3 * WAVE_BLOCKS:
        raise ObservableError(f"only {len(rows)} particles see the wave's crest inside fit_range {scene['fit_range']}")
    n, crest, tc, dur = (np.array(col, float) for col in zip(*rows))
    (slope, _), cov = np.polyfit(n, tc, 1, cov=True)
    speed = Measured(1.0 / slope, float(np.sqrt(cov[0, 0])) / slope**2, f"particles {int(n[0])}..{int(n[-1])}")
    return WaveCrests(n.astype(int), crest, tc, dur, speed, f"particles {int(n[0])}..{int(n[-1])} ({n.size})")


def wave_energies(run: dict, scene: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, K, U) of every frame in theory.hertz's units: the kinetic and the contact energy of the
    particles within WAVE_HALF_WINDOW of the frame's fastest particle."""
    vel, tim = wave_units(scene)
    v = run["velocity"] * vel
    # the record's displacements are in v0/omega: the compression in d
    strain = scene["v0"] / (np.sqrt(scene["k"] / scene["m"]) * scene["d"])
    r = np.clip(run["displacement"][:, :-1] - run["displacement"][:, 1:], 0.0, None) * strain
    alpha = contact_exponent(scene)
    kinetic, potential = np.zeros(v.shape[0]), np.zeros(v.shape[0])
    for k in range(v.shape[0]):
        i = int(np.argmax(v[k]))
        lo, hi = max(i - WAVE_HALF_WINDOW, 0), i + WAVE_HALF_WINDOW
        kinetic[k] = 0.5 * np.sum(v[k, lo : hi + 1] ** 2)
        potential[k] = np.sum(r[k, lo:hi] ** (alpha + 1.0)) / (alpha + 1.0)
    return run["time"] * tim, kinetic, potential


@observable
def wave_energy_partition(runs, scene) -> Measured:
    """<K>/<U> of the travelling wave (``wave_energies``), each averaged over the frames between the
    crest's passage at the first and at the last particle of ``wave_crests`` (whole passages, so
    the average is over whole periods of the lattice's phase); the error is the spread of
    WAVE_BLOCKS blocks of passages.  Theory: (alpha+1)/2, the virial identity (theory.hertz)."""
    run = single_run(runs)
    crests = wave_crests(run, scene)
    t, kinetic, potential = wave_energies(run, scene)
    k_blocks, u_blocks = (_passage_blocks(t, crests, e) for e in (kinetic, potential))
    ratios = k_blocks / u_blocks
    value = k_blocks.sum() / u_blocks.sum()
    return Measured(float(value), float(ratios.std(ddof=1) / np.sqrt(WAVE_BLOCKS)), crests.range)


def _passage_blocks(t: np.ndarray, crests: WaveCrests, values: np.ndarray) -> np.ndarray:
    """The sums of ``values`` (one per frame) over WAVE_BLOCKS blocks of the frames between the
    crest's passage at the first and at the last particle of ``crests``: whole passages each."""
    edges = np.linspace(crests.time[0], crests.time[-1], WAVE_BLOCKS + 1)
    inside = (t >= edges[0]) & (t < edges[-1])
    block = np.clip(np.searchsorted(edges, t[inside], side="right") - 1, 0, WAVE_BLOCKS - 1)
    return np.bincount(block, values[inside], WAVE_BLOCKS)


@observable
def impact_crest(runs, scene) -> Measured:
    """The crest velocity in v0 of the wave the striker launches: the mean crest of ``wave_crests``,
    its standard error.  Theory: theory.hertz.impact, the same chain integrated by scipy."""
    crests = wave_crests(single_run(runs), scene)
    vel, _ = wave_units(scene)
    return mean_of(crests.crest / vel, crests.range)


@observable
def impact_energy_share(runs, scene) -> Measured:
    """The share of the impact energy m v0^2/2 the wave carries: K + U within WAVE_HALF_WINDOW of the
    crest (``wave_energies``) over the frames of the crest's passages, the spread of WAVE_BLOCKS
    blocks its error.  Theory: theory.hertz.impact."""
    run = single_run(runs)
    crests = wave_crests(run, scene)
    t, kinetic, potential = wave_energies(run, scene)
    vel, _ = wave_units(scene)
    frames = _passage_blocks(t, crests, np.ones_like(t))
    shares = _passage_blocks(t, crests, (kinetic + potential) / (0.5 * vel**2)) / frames
    return Measured(
        float(np.sum(shares * frames) / np.sum(frames)), float(shares.std(ddof=1) / np.sqrt(WAVE_BLOCKS)), crests.range
    )


@observable
def impact_left_behind(runs, scene) -> Measured:
    """The final velocities in v0 of the striker and the next particles (theory.hertz.IMPACT_BEHIND),
    every contact among them open (``rebound_velocities``).  Theory: theory.hertz.impact."""
    run = single_run(runs)
    v = rebound_velocities(run, hertz.IMPACT_BEHIND)
    return Measured(v.tolist(), np.zeros(v.size), f"particles 1..{hertz.IMPACT_BEHIND} at the run's end")


@observable
def wave_spreading_exponents(runs, scene) -> Measured:
    """[p, q] of free power-law fits crest ~ t^p and width ~ t^q over the particles of
    ``wave_crests`` (each at its crest time): the wave's diffusion, -1/6 and 1/3 for the linear
    chain (Eq. 33), 0 and 0 for a solitary wave.  sigma: the larger of the two fits'."""
    crests = wave_crests(single_run(runs), scene)
    _, p = power_fit(crests.time, crests.crest)
    _, q = power_fit(crests.time, crests.width)
    return Measured([p.value, q.value], max(p.sigma, q.sigma), crests.range)


@observable
def solitary_speed(runs, scene) -> Measured:
    """C = c / v_max^((alpha-1)/(alpha+1)) of the wave (theory.hertz's units), c from the crest times
    and v_max the mean crest; sigma from both in quadrature."""
    crests = wave_crests(single_run(runs), scene)
    power = hertz.speed_exponent(contact_exponent(scene))
    crest = mean_of(crests.crest, crests.range)
    c = crests.speed.value / crest.value**power
    sigma = c * float(np.hypot(crests.speed.sigma / crests.speed.value, power * crest.sigma / crest.value))
    return Measured(float(c), sigma, crests.range)


def passage_widths(run: dict, scene: dict, crests: WaveCrests, fraction: float) -> np.ndarray:
    """The wave's width at ``fraction`` of its crest as each particle of ``crests`` sees it: the
    speed times how long its velocity stays above that fraction of its own crest (each crossing on
    the cubic through four frames, ``_cubic_crossing``), for the particles whose passage at that
    level the frames hold."""
    vel, tim = wave_units(scene)
    t, v = run["time"] * tim, run["velocity"] * vel
    out = []
    for n, peak in zip(crests.particle, crests.crest):
        j = int(np.argmax(v[:, n - 1]))
        try:
            after, before = (_cubic_crossing(t, v[:, n - 1], fraction * peak, j, step) for step in (1, -1))
        except ObservableError:  # its passage at this level is cut by the run's start or end
            continue
        out.append(after - before)
    if len(out) < 3 * WAVE_BLOCKS:
        raise ObservableError(f"only {len(out)} particles see the wave fall to {fraction:g} of its crest in the frames")
    return crests.speed.value * np.array(out)


@observable
def solitary_widths(runs, scene, fractions) -> Measured:
    """The wave's profile, read as its width in particles at each of ``fractions`` of its crest
    (``passage_widths``): the mean over the particles of ``wave_crests``, one sigma from their
    spread and the speed's error in quadrature.  Theory: theory.hertz.width, the discrete wave's."""
    run = single_run(runs)
    crests = wave_crests(run, scene)
    value, sigma = [], []
    for f in fractions:
        w = passage_widths(run, scene, crests, f)
        mean = float(np.mean(w))
        value.append(mean)
        spread = np.std(w, ddof=1) / np.sqrt(w.size)
        sigma.append(float(np.hypot(spread, mean * crests.speed.sigma / crests.speed.value)))
    return Measured(value, np.array(sigma), crests.range)
