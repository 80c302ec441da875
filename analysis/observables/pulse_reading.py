"""Reading the travelling pulse (Secs. VI-VII): its shape in each frame, the fitted laws of its
amplitude, width, edges, momentum and rebound, and the fly-off at the chain's end; each claim's
observable registered with ``@observable``."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from analysis.observables.measured import (
    Measured,
    ObservableError,
    mean_of,
    observable,
    power_fit,
    single_run,
)
from analysis.observables.short_chain import settled_velocities
from theory import pulse, statements
from theory.flyoff import flying_off
from theory.profile import initial_pulse

#: Where the pulse front is read: the first point ahead of the crest where the velocity
#: falls to this fraction of the crest (the MD front never reaches zero; theory.pulse
#: applies the same fraction to g when it is compared).
FRONT_FRACTION = 0.01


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


def pulse_series(samples: dict) -> dict:
    """Time series of the pulse laws (Eqs. 21, 33, 34, 38, 39; Fig. 7) from samples of the pulse:
    arrays ``time``, ``peak``, ``front``, ``rear``, ``energy_ratio`` and, where measured,
    ``forward_momentum`` and ``forward_kinetic_energy``.  The one home of their formulas: the
    observables over a fit range and analysis.fitting.series along a run or the window read it."""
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


def shape_samples(shapes: list[PulseShape]) -> dict:
    """The arrays pulse_series reads, from pulse shapes."""
    return {
        key: np.array([getattr(s, key) for s in shapes]) for key in ("time", "peak", "front", "rear", "energy_ratio")
    }


def _fit_range_law(runs, scene, law: str):
    """(omega t, the law's series of pulse_series, the range's words) over the fit range."""
    shapes, rng = _shapes(runs, scene)
    s = pulse_series(shape_samples(shapes))
    return s["time"], s[law], rng


def _amplitude_series(runs, scene):
    """(omega t, a(t) = crest / g(x_max)) over the fit range (Eq. 21)."""
    return _fit_range_law(runs, scene, "amplitude")[:2]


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
    return _fit_range_law(runs, scene, "width")[:2]


@observable
def width_coefficient(runs, scene) -> Measured:
    """c of lambda(t) = c (omega t)^(1/3) (Eq. 33), the exponent fixed."""
    return power_fit(*_width_series(runs, scene), pulse.WIDTH_EXPONENT)[0]


@observable
def width_exponent(runs, scene) -> Measured:
    """The exponent of a free power-law fit of lambda(t) (Eq. 33: 1/3)."""
    return power_fit(*_width_series(runs, scene))[1]


def _per_cube_root(runs, scene, law: str) -> Measured:
    """The mean of a law's series over (omega t)^(1/3) across the fit range."""
    t, y, rng = _fit_range_law(runs, scene, law)
    return mean_of([float(v) / float(time) ** (1 / 3) for time, v in zip(t, y)], rng)


def _offset_coefficient(runs, scene, edge: str) -> Measured:
    return _per_cube_root(runs, scene, f"{edge}_offset")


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
    return _per_cube_root(runs, scene, "wavelength")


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
def flyoff_count_coefficient(runs, scene) -> Measured:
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
def flyoff_fewest(runs, scene) -> float:
    """Sec. VII: how many particles fly off the end, at its smallest over the chains
    (theory.statements.flyoff_fewest)."""
    return float(min(flyoff_velocities(runs[n]).size for n in sorted(runs)))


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
