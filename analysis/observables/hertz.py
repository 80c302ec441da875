"""The Hertz chain and every contact k delta^alpha (Sec. II; Sec. VII after Eq. 38; the Introduction's
solitary wave): the travelling wave's crests, energies, speed and widths as LAMMPS gives them, the
striker's impact, and the kind's three figures.  Theory: theory.hertz (the virial identity, the
discrete solitary wave, Nesterenko's compacton, the impact integrated by scipy).

The wave is read particle by particle (``wave_crests``): each particle's largest velocity and its
time, and the duration it spends above a fraction of its crest, on cubics through the frames
around each crossing.  Units: theory.hertz's k = m = d = 1 (``wave_units``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from analysis.observables.measured import (
    Measured,
    ObservableError,
    mean_of,
    observable,
    power_fit,
    scene_figure,
    single_run,
)
from analysis.observables.pulse_reading import rebound_velocities
from lammps_inputs.chain import contact_exponent
from theory import hertz, pulse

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
    spread and the speed's error in quadrature.  Theory: theory.hertz.solitary_width, the discrete wave's."""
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


# ------------------------------------------------------------------ the kind's figures


def _wave_run(runs: dict) -> tuple[dict, dict, float]:
    """(run, scene, alpha) of a scene's one chain."""
    run = single_run(runs)
    scene = run["attrs"]["scene"]
    return run, scene, contact_exponent(scene)


#: The kinds whose travelling wave or pulse a joint figure of the Hertz chain reads, and how: the
#: solitary wave particle by particle (wave_crests, wave_energies), the linear
#: pulse frame by frame (analysis.fitting.series.law_series, the series pulse.equipartition's limit is of).
WAVE_KINDS = {"hertz": "wave", "pulse": "pulse"}


def _by_power(scenes: dict) -> list[tuple[float, str, str, dict]]:
    """(alpha, scene, how it is read, runs) of every scene of WAVE_KINDS among ``scenes`` ({scene:
    (kind, runs)}), by contact power and then name (a kind's variants at one power side by side)."""
    out = []
    for name, (kind, runs) in scenes.items():
        if kind in WAVE_KINDS:
            out.append((_wave_run(runs)[2], name, WAVE_KINDS[kind], runs))
    return sorted(out, key=lambda x: x[:2])


@scene_figure
def hertz_energy_ratio(runs: dict, path: Path, scenes: dict, kit) -> None:
    """Sec. VII after Eq. 38: K/U against time at every contact power the config runs, each beside
    its (alpha+1)/2 (the virial identity, theory.hertz.virial_ratio; docs/hertz.md): for a power
    contact (alpha = 3/2, 2) the travelling wave's K/U in each frame
    (wave_energies), which the lattice's phase makes oscillate,
    and its running mean from the wave's first measured passage; for the linear pulse scene
    (alpha = 1), the pulse's K/U in each of its frames, which approaches 1 as the pulse spreads (it
    is not steady; pulse.equipartition judges its limit)."""
    subplots, save, legend_beside, law_series = kit.subplots, kit.save, kit.legend_beside, kit.law_series
    fig, ax = subplots(figsize=(6.4, 4.2))
    shown, refs, drawn = [], [], []
    for i, (alpha, name, how, rs) in enumerate(_by_power(scenes)):
        color = f"C{i}"
        ratio = hertz.virial_ratio(alpha)
        if how == "pulse":
            t, kappa, _ = law_series("equipartition", rs, _wave_run(rs)[1])
            ax.plot(t, kappa, "o-", ms=4, lw=1, color=color, label=rf"$\alpha$={alpha:g} ({name}): each frame")
            shown.append(kappa)
            drawn.append(kappa)
        else:
            run, scene, _ = _wave_run(rs)
            t, kinetic, potential = wave_energies(run, scene)
            after = t >= wave_crests(run, scene).time[0]
            sel = t > 5.0
            mean = np.cumsum(kinetic[after]) / np.cumsum(potential[after])
            ax.plot(t[after], mean, lw=2, color=color, zorder=3, label=rf"$\alpha$={alpha:g} ({name}): running mean")
            band = kinetic[sel] / potential[sel]
            ax.plot(t[sel], band, lw=0.4, color=color, alpha=0.35, zorder=1, label="each frame")
            shown += [mean, kinetic[after] / potential[after]]
            drawn.append(band)
        ax.axhline(ratio, color=color, ls="--", lw=1, label=rf"$(\alpha+1)/2$ = {ratio:g}")
        refs.append(ratio)
    # The range from the formed waves on: the striker's transient would squeeze the ratios together.
    if shown:
        kit.say_off_scale(ax, kit.focus_y(ax, shown, refs, drawn), "values before the wave formed")
    ax.set_xlabel(r"time ($\sqrt{m/(k d^{\alpha-1})}$: $1/\omega$ at $\alpha$ = 1)")
    ax.set_ylabel("K/U")
    legend_beside(ax, fontsize=7)
    save(fig, path, "K/U of the travelling wave at each contact power: the virial identity's (alpha+1)/2")


@scene_figure
def hertz_profile(runs: dict, path: Path, kit) -> None:
    """The Introduction's solitary wave: the wave's velocity profile in every frame of the fit
    range, against the distance from its
    crest X(t) = c (t - t_0) (the crest times' fit), scaled by the mean crest, on the discrete
    solitary wave (theory.hertz.unit_wave) and Nesterenko's compacton (theory.hertz.compacton_velocity)."""
    subplots, save, legend_beside = kit.subplots, kit.save, kit.legend_beside
    run, scene, alpha = _wave_run(runs)
    crests = wave_crests(run, scene)
    vel, tim = wave_units(scene)
    t, v = run["time"] * tim, run["velocity"] * vel
    slope, t0 = np.polyfit(crests.particle, crests.time, 1)
    v_max = float(np.mean(crests.crest))
    fig, ax = subplots(figsize=(6.4, 4.2))
    n = np.arange(1, v.shape[1] + 1)
    frames = np.flatnonzero((t >= crests.time[0]) & (t <= crests.time[-1]))
    for k in frames[:: max(1, frames.size // 60)]:
        x = n - (t[k] - t0) / slope
        near = np.abs(x) < 5
        ax.plot(x[near], v[k, near] / v_max, ".", ms=2, color="C0")
    ax.plot([], [], ".", color="C0", label="LAMMPS, every frame")
    xi = np.linspace(-5, 5, 801)
    wave = hertz.scaled(alpha, v_max)
    ax.plot(xi, wave.velocity_at(xi) / v_max, "k", lw=1.2, label="discrete solitary wave")
    ax.plot(xi, hertz.compacton_velocity(xi, alpha, v_max) / v_max, "C3--", lw=1.2, label="Nesterenko's compacton")
    ax.set_xlabel("distance from the crest (particles)")
    ax.set_ylabel(r"$v / v_{max}$")
    legend_beside(ax, fontsize=8)
    save(fig, path, f"The solitary wave, alpha = {alpha:g}: LAMMPS, the discrete wave and the long-wave compacton")


@scene_figure
def hertz_crest_width(runs: dict, path: Path, scenes: dict, kit) -> None:
    """Sec. VII's "lower diffusion": the crest and the width of the wave at every contact power the
    config runs, over their first values read, against time: for a power contact, as each particle
    sees the wave (the width at half the crest, wave_crests); for
    the linear pulse scene, frame by frame (a(t) and lambda(t) of Eq. 33,
    analysis.fitting.series.law_series), beside Eq. 33's (t/t_0)^(-1/6) and (t/t_0)^(1/3)
    (theory.pulse)."""
    subplots, save, legend_beside, law_series = kit.subplots, kit.save, kit.legend_beside, kit.law_series
    fig, ax = subplots(figsize=(6.4, 4.2))
    for i, (alpha, name, how, rs) in enumerate(_by_power(scenes)):
        color = f"C{i}"
        if how == "pulse":
            scene = _wave_run(rs)[1]
            t, crest, _ = law_series("crest", rs, scene)
            width = law_series("width", rs, scene)[1]
            ax.loglog(t, (t / t[0]) ** pulse.AMPLITUDE_EXPONENT, "--", lw=1, color=color, label=r"Eq. 33, crest")
            ax.loglog(t, (t / t[0]) ** pulse.WIDTH_EXPONENT, ":", lw=1, color=color, label=r"Eq. 33, width")
        else:
            run, scene, _ = _wave_run(rs)
            crests = wave_crests(run, scene)
            t, crest, width = crests.time, crests.crest, crests.width
        ax.loglog(t, crest / crest[0], "o", ms=2.5, color=color, label=rf"crest, $\alpha$={alpha:g} ({name})")
        label = rf"width, $\alpha$={alpha:g} ({name})"
        ax.loglog(t, width / width[0], "s", ms=2.5, mfc="none", color=color, label=label)
    ax.set_xlabel(r"time ($\sqrt{m/(k d^{\alpha-1})}$: $1/\omega$ at $\alpha$ = 1)")
    ax.set_ylabel("over the first value read")
    legend_beside(ax, fontsize=7)
    save(fig, path, "Crest and width in time at each contact power: the Hertz chain beside the linear one")
