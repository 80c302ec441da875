"""Comparison plots: the paper's figures redrawn, theory as lines, LAMMPS as points."""

from __future__ import annotations

import inspect
from pathlib import Path

import numpy as np

from analysis.figures.canvas import legend_below, legend_beside, plt, save, sparse_minor_labels, subplots, titled
from analysis.fitting import COVERAGE
from analysis.observables import KIND_MODULES  # noqa: F401 (the figures beside a kind's observables register)
from analysis.observables import pulse_reading as reading
from analysis.observables.measured import FIGURE_FUNCTIONS, scene_figure
from analysis.paths import WINDOW_FIGURES, limit_figure
from analysis.records.steps import COARSE, FINE
from theory import flyoff, pulse, similarity
from theory.exact import solve_chain
from theory.profile import initial_pulse

#: FIGURE_FUNCTIONS (analysis.observables.measured): every scene figure's function by name, these of this module
#: and those beside a kind's observables.


def _short_chain_figure(run: dict, path: Path, which: str, number: int, label: str, max_points: int = 60) -> None:
    """Displacements or velocities of every particle of a short chain: theory.exact as lines."""
    t, sim = run["time"], run[which]
    n = sim.shape[1]
    fine = np.linspace(0.0, t[-1], 1500)
    th = getattr(solve_chain(n, times=fine), {"displacement": "displacements", "velocity": "velocities"}[which])
    every = max(1, t.size // max_points)
    colors = plt.cm.viridis(np.linspace(0, 0.95, n))
    fig, ax = subplots(figsize=(6.4, 4.2))
    for i in range(n):
        ax.plot(fine, th[:, i], color=colors[i], lw=1.2, label=f"{i + 1}" if i in (0, n - 1) else None)
        ax.plot(t[::every], sim[::every, i], "o", ms=2.5, color=colors[i])
    ax.set_xlabel(r"$\omega t$")
    ax.set_ylabel(label)
    legend_beside(ax, title="particle", fontsize=8)
    save(fig, path, f"Fig. {number}: {n}-particle chain (lines theory.exact, points LAMMPS)")


@scene_figure
def fig2_displacements(runs: dict, path: Path) -> None:
    """Fig. 2: the displacement of every particle of the 10-chain (Eqs. 8-10)."""
    _short_chain_figure(runs[10], path, "displacement", 2, r"$u_i\,\omega/v_0$")


@scene_figure
def fig3_velocities(runs: dict, path: Path) -> None:
    """Fig. 3: the velocity of every particle of the 10-chain; the final ones of Sec. III."""
    _short_chain_figure(runs[10], path, "velocity", 3, r"$\dot u_i/v_0$")


@scene_figure
def fig4_tenth_particle(runs: dict, path: Path) -> None:
    """Fig. 4: the 10th particle for N = 10..20 (Sec. IV)."""
    fig, ax = subplots(figsize=(6.4, 4.2))
    lengths = [n for n in sorted(runs) if n >= 10]
    colors = plt.cm.plasma(np.linspace(0, 0.9, len(lengths)))
    for c, n in zip(colors, lengths):
        run = runs[n]
        t = run["time"]
        ex = solve_chain(n, times=np.linspace(0, t[-1], 600))
        ax.plot(ex.times, ex.displacements[:, 9], color=c, lw=1, label=f"N={n}")
        ax.plot(t[::10], run["displacement"][::10, 9], "o", ms=2, color=c)
    ax.set_xlabel(r"$\omega t$")
    ax.set_ylabel(r"$u_{10}\,\omega/v_0$")
    legend_beside(ax, fontsize=6, ncol=2)
    save(fig, path, "Fig. 4: the 10th particle (lines theory, points LAMMPS)")


@scene_figure
def fig5_coefficients(runs: dict, path: Path) -> None:
    """Fig. 5: the coefficients b_ij of the 10-particle chain (Eq. 11), one line per mode j against
    particle i, from theory.modes; beside them the 7-particle chain's b_ij as Table III prints
    them and as theory computes them (claim n7.b_coefficients)."""
    from theory import registry
    from theory.modes import impact_coefficients

    fig, (ax, bx) = subplots(1, 2, figsize=(10, 4.2))
    b10 = impact_coefficients(10)
    i10 = np.arange(1, 11)
    for j in range(b10.shape[1]):
        ax.plot(i10, b10[:, j], "o-", ms=3, lw=1, label=f"$b_{{i{j + 1}}}$")
    ax.set_xlabel("particle i")
    ax.set_ylabel(r"$b_{ij}$ (10 particles)")
    legend_below(ax, fontsize=6, ncol=3)
    entry = registry.claim("n7.b_coefficients")
    printed = np.asarray(entry["printed"], float).reshape(7, 6)
    b7 = impact_coefficients(7)
    i7 = np.arange(1, 8)
    for j in range(6):
        bx.plot(i7, b7[:, j], "-", lw=1, color=f"C{j}", label=f"theory $b_{{i{j + 1}}}$")
        bx.plot(i7, printed[:, j], "x", ms=5, color=f"C{j}")
    bx.set_xlabel("particle i  (x: Table III as printed)")
    bx.set_ylabel(r"$b_{ij}$ (7 particles)")
    legend_beside(bx, fontsize=6, ncol=2)
    save(fig, path, "Fig. 5: the coefficients b_ij (10 particles); Table III (7 particles)")


@scene_figure
def fig6_profile(runs: dict, path: Path) -> None:
    """Fig. 6: the continuous profile of Eq. 16 against the 7-chain."""
    p = initial_pulse(7)
    run = runs[7]
    x = np.linspace(0.5, 7.5, 300)
    fig, ax = subplots(figsize=(6.4, 4.2))
    for t0, c in zip((0.8, 2.0, p.t_star), ("C0", "C1", "C2")):
        ax.plot(x, p.u_dot(x, t0), color=c, label=rf"Eq. 16, $\omega t$={t0:.4g}")
        k = int(np.argmin(np.abs(run["time"] - t0)))
        ax.plot(np.arange(1, 8), run["velocity"][k], "o", color=c, ms=4)
    ax.set_xlabel("x (particle)")
    ax.set_ylabel(r"$\dot u/v_0$")
    legend_beside(ax, fontsize=8)
    save(fig, path, "Fig. 6: continuous profile (lines) against the 7-chain (LAMMPS)")


def _one(runs: dict) -> dict:
    return next(iter(runs.values()))


@scene_figure
def fig7_forward_energy(runs: dict, path: Path, energy: dict | None = None) -> None:
    """Fig. 7: kinetic energy of the forward-moving particles against int g^2 (Eq. 25) and, with the
    pulse's energy, the similarity pulse's share.  The y range is the last decade of the run's and
    the two shares (``focus_y``): the impact's E0 at t = 0 would squeeze int g^2 and the run's
    share into one line."""
    run = _one(runs)
    th = run["thermo"]
    t, share = np.asarray(th["time"], float), np.asarray(th["forward_kinetic_energy"], float)
    fig, ax = subplots(figsize=(6.4, 4.2))
    ax.plot(t, share, label="LAMMPS")
    refs = [pulse.pulse_energy_fraction()]
    ax.axhline(refs[0], color="k", ls="--", label=rf"theory $\int g^2$ = {refs[0]:.4f}")
    if energy is not None:
        refs.append(energy["value"])
        ax.axhline(energy["value"], color="C9", lw=1.4, label=f"similarity pulse {energy['value']:.4f}")
    off = focus_y(ax, [last_decades(t, share)], refs, [share])
    say_off_scale(ax, off, f"earlier values (E0 at t = 0) of {share.size}")
    ax.set_xlabel(r"$\omega t$")
    ax.set_ylabel(r"$E_{forward}/E_0$")
    legend_beside(ax, fontsize=8)
    save(fig, path, f"Fig. 7: forward kinetic energy, N = {run['attrs']['scene']['n']}")


@scene_figure
def fig8_collapse(runs: dict, path: Path, energy: dict | None = None) -> None:
    """Fig. 8: the profiles scaled by a(t) and lambda(t) (Eq. 27) against g and, with the pulse's
    energy, against the similarity pulse in the same coordinates at the last frame's time, its
    offset delta fitted to that frame (theory.similarity.profile_deviation): the only number
    of the curve not derived."""
    run = _one(runs)
    prof = initial_pulse(7)
    fig, ax = subplots(figsize=(6.4, 4.2))
    y = np.linspace(prof.rear - 1, prof.front + 1, 400)
    ax.plot(y, np.where((y >= prof.rear) & (y <= prof.front), prof.g(y), np.nan), "k", lw=2, label="g(y)")
    if energy is not None:
        t_last, v_last = float(run["time"][-1]), run["velocity"][-1]
        n_all = np.arange(1, v_last.size + 1, dtype=float)
        _, delta = similarity.profile_deviation(n_all, v_last, t_last, energy["value"], reading.FRONT_FRACTION)
        x = (y - pulse.shift()) * pulse.width(t_last) + prof.crest[0] + t_last
        ax.plot(
            y,
            similarity.velocity(x, t_last, energy["value"], delta) / pulse.amplitude(t_last),
            color="C2",
            lw=2,
            ls="--",
            label=rf"similarity pulse, Ai$^2$, $\omega t$={t_last:g}",
        )
    for k, t in enumerate(run["time"]):
        if t < 5:
            continue
        n = np.arange(1, run["velocity"].shape[1] + 1)
        yy = (n - prof.crest[0] - t) / pulse.width(t) + pulse.shift()
        sel = (yy > prof.rear - 1) & (yy < prof.front + 1)
        ax.plot(yy[sel], run["velocity"][k, sel] / pulse.amplitude(t), "o", ms=3, label=rf"$\omega t$={t:g}")
    ax.set_xlabel(r"$y = (n - x_{max} - \omega t)/\lambda(t) + x_{max} + \omega t^*$")
    ax.set_ylabel(r"$\dot u / a(t)$")
    legend_beside(ax, fontsize=7)
    save(fig, path, "Fig. 8: scaled profiles against g (Eq. 27) and the similarity pulse")


@scene_figure
def fig9_front_rear(runs: dict, path: Path) -> None:
    """Fig. 9: the front and rear of the pulse against Eq. 34."""
    run = _one(runs)
    prof = initial_pulse(7)
    shapes = [
        reading.pulse_shape(t, run["displacement"][k], run["velocity"][k]) for k, t in enumerate(run["time"]) if t >= 5
    ]
    tt = np.array([s.time for s in shapes])
    tl = np.linspace(tt.min(), tt.max(), 200)
    fig, ax = subplots(figsize=(6.4, 4.2))
    ax.plot(tl, pulse.front_coefficient() * tl ** (1 / 3), "C0-", label="front, theory")
    ax.plot(tl, pulse.rear_coefficient() * tl ** (1 / 3), "C1-", label="rear, theory")
    ax.plot(
        tt,
        [s.front - prof.crest[0] - s.time for s in shapes],
        "C0o",
        label=f"front (v = {reading.FRONT_FRACTION:g} crest), LAMMPS",
    )
    ax.plot(tt, [s.rear - prof.crest[0] - s.time for s in shapes], "C1o", label="rear (v = 0), LAMMPS")
    ax.set_xscale("log")
    ax.set_xlabel(r"$\omega t$")
    ax.set_ylabel(r"$n - x_{max} - \omega t$")
    legend_beside(ax, fontsize=7)
    save(fig, path, "Fig. 9: front and rear of the pulse (Eq. 34)")


@scene_figure
def fig10_momentum(runs: dict, path: Path) -> None:
    """Fig. 10: the forward momentum against Eq. 39."""
    th = _one(runs)["thermo"]
    fig, ax = subplots(figsize=(6.4, 4.2))
    ax.plot(th["time"], th["forward_momentum"], label="LAMMPS")
    t1 = th["time"][th["time"] > 1]
    ax.plot(t1, pulse.momentum_coefficient() * t1**pulse.MOMENTUM_EXPONENT, "k--", label="theory, Eq. 39")
    ax.set_xlabel(r"$\omega t$")
    ax.set_ylabel(r"$K_f/(m v_0)$")
    legend_beside(ax)
    save(fig, path, "Fig. 10: forward momentum")


@scene_figure
def fig11_rebound(runs: dict, path: Path) -> None:
    """Fig. 11: the rebound velocities and their ratio to Eq. 40."""
    run = _one(runs)
    hi = run["attrs"]["scene"]["rebound_fit_range"][1]
    eta = reading.rebound_velocities(run, hi)
    n = np.arange(1, hi + 1)
    law = pulse.rebound_velocity(n)
    fig, axes = subplots(1, 2, figsize=(9, 3.8))
    axes[0].loglog(n, -eta, "o", ms=2, label="LAMMPS")
    axes[0].loglog(n, -law, "k--", label="Eq. 40")
    axes[0].set_xlabel("n")
    axes[0].set_ylabel(r"$-v(n)/v_0$")
    legend_below(axes[0])
    axes[1].semilogx(n, eta / law, "o", ms=2)
    axes[1].axhline(1, color="k", lw=0.5)
    axes[1].set_xlabel("n")
    axes[1].set_ylabel(r"$\eta(n)/v(n)$")
    save(fig, path, "Fig. 11: rebound velocities and their ratio to Eq. 40")


@scene_figure
def fig12_flyoff(runs: dict, path: Path, energy: dict) -> None:
    """Fig. 12: the fly-off velocities against Eq. 41 and against the chord law (theory.flyoff, the
    similarity pulse reflected at the free end; one curve per N, since it carries the lattice's
    finite-N terms), in Eq. 41's scaled variables."""
    prof = initial_pulse(7)
    fig, ax = subplots(figsize=(6.4, 4.2))
    for k, (nn, run) in enumerate(sorted(runs.items())):
        v = run["velocity"][-1]
        particle = np.arange(1, nn + 1)
        y = (particle - nn) / pulse.width(nn) + pulse.shift()
        sel = y > prof.rear - 2
        color = f"C{k % 10}"
        ax.plot(y[sel], v[sel] / nn**pulse.FLYOFF_VELOCITY_EXPONENT, "o", ms=3, color=color, label=f"N = {nn}")
        law = flyoff.flyoff_velocities(nn, energy["value"])
        depth = np.arange(law.size)
        ax.plot(
            (-depth) / pulse.width(nn) + pulse.shift(),
            law / nn**pulse.FLYOFF_VELOCITY_EXPONENT,
            "-",
            lw=0.9,
            color=color,
        )
    # Eq. 41 in its own variables, v N^(1/6) against y, is the same curve for every N: drawn at N = 1.
    yl = np.linspace(prof.rear, pulse.shift(), 200)
    ax.plot(yl, pulse.flyoff_velocity_eq41(1.0 + (yl - pulse.shift()) * pulse.width(1.0), 1.0), "k-", label="Eq. 41")
    ax.plot([], [], "-", color="0.4", lw=0.9, label="chord law (theory.flyoff), each N")
    ax.set_xlabel(r"$(n - N)/\lambda(N) + x_{max} + \omega t^*$")
    ax.set_ylabel(r"$v(n)\,N^{1/6}/v_0$")
    legend_beside(ax, fontsize=7)
    save(fig, path, "Fig. 12: fly-off velocities (points LAMMPS; black Eq. 41; thin lines the chord law)")


#: One function per figure, named after its file (a scene kind's figures, pipeline.scenes.SCENE_KINDS).


def figure_kit():
    """What a scene figure defined beside its kind's observables draws with, handed to it as its
    ``kit`` argument, so that its module imports no later stage: the canvas (``subplots``, ``save``,
    ``legend_beside``, ``plt``), this module's ``focus_y`` and ``say_off_scale``, and the laws' series
    (analysis.fitting.series.law_series)."""
    from types import SimpleNamespace

    from analysis.figures import canvas  # the canvas as it is now (a test may stand in for its save)
    from analysis.fitting.series import law_series  # lazy: only a kind's own figures read it

    return SimpleNamespace(
        subplots=canvas.subplots,
        save=canvas.save,
        legend_beside=canvas.legend_beside,
        plt=canvas.plt,
        focus_y=focus_y,
        say_off_scale=say_off_scale,
        law_series=law_series,
    )


def draw_figures(
    figures, paths, energy: dict | None = None, expect: dict | None = None, kinds: dict | None = None
) -> None:
    """Figures of the scenes (their rows of pipeline.scenes.SCENE_KINDS), each file
    (results/SCENE/NAME.png) drawn by the function named after it from its scene's runs at dt;
    ``energy`` (the similarity pulse's) for the functions that draw that pulse too (those taking
    ``energy``), every scene's runs with its kind ({scene: (kind, runs)}, from ``kinds``: {scene:
    kind}; a scene's name where it has none) for a joint figure (those taking ``scenes``), and
    ``figure_kit`` to those taking ``kit``."""
    from analysis.records.store import records_of  # lazy: the law figures' job (limit_figures) reads no record

    by_scene: dict[str, dict] = {}
    for rec in records_of(paths, expect):
        by_scene.setdefault(rec["attrs"]["scene_name"], {})[int(rec["attrs"]["scene"]["n"])] = rec
    figures = list(map(Path, figures))
    for path in figures:
        if path.parent.name not in by_scene:
            raise ValueError(f"{path}: no records of scene {path.parent.name!r} among {', '.join(map(str, paths))}")
        draw = FIGURE_FUNCTIONS[path.stem]
        takes = inspect.signature(draw).parameters
        extra = {"energy": energy} if "energy" in takes else {}
        if "scenes" in takes:
            extra["scenes"] = {s: ((kinds or {}).get(s, s), rs) for s, rs in by_scene.items()}
        if "kit" in takes:
            extra["kit"] = figure_kit()
        with titled(scene_note(path, figures, by_scene)):
            draw(by_scene[path.parent.name], path, **extra)


def scene_note(path: Path, figures: list[Path], by_scene: dict) -> str | None:
    """Where several scenes draw the same figure (a kind and its variants), the line under its title
    naming the scene and what sets it apart: each scene setting whose value differs among them (the
    chain lengths among them), read from the runs' records.  None where one scene draws it."""
    scenes = sorted({f.parent.name for f in figures if f.name == path.name})
    if len(scenes) < 2:
        return None

    def settings(scene):
        runs = by_scene[scene]
        return {**{k: v for k, v in next(iter(runs.values()))["attrs"]["scene"].items() if k != "n"}, "n": sorted(runs)}

    every = {s: settings(s) for s in scenes}
    mine = every[path.parent.name]
    differs = [k for k in sorted(mine) if any(every[s].get(k) != mine[k] for s in scenes)]
    return f"scene {path.parent.name}: " + ", ".join(f"{k} = {mine[k]}" for k in differs)


#: Where the local exponents' figure turns from linear to logarithmic (|local exponent - theory|).
LOCAL_EXPONENT_LINEAR = 1e-3


def window_figures(result: dict, outdir: Path) -> None:
    """The long-time laws (Eqs. 33, 39, 40, 41) on log axes and their local exponents."""
    outdir = Path(outdir)  # canvas.save makes it
    laws = {law["law"]: law for law in result["laws"]}
    s = {k: np.asarray(v) for k, v in result["series"].items()}
    fig, axes = subplots(2, 2, figsize=(10, 7.5))
    for ax, key, name in (
        (axes[0, 0], "amplitude", "amplitude a(t)"),
        (axes[0, 0], "width", "width lambda(t)"),
        (axes[0, 1], "momentum", "forward momentum K_f(t)"),
    ):
        law = laws[name]
        ax.loglog(s["time"], s[key], "o", ms=3, label=f"window: {name}")
        c = law["coefficient"][0]
        ax.loglog(
            s["time"],
            c * s["time"] ** law["theory_exponent"],
            "-",
            lw=1,
            label=f"{c:.4g} t^{law['theory_exponent']:.3g} (last decade)",
        )
    axes[0, 0].set_xlabel("omega t")
    axes[0, 1].set_xlabel("omega t")
    v = -np.asarray(result["rebound"])
    n = np.unique(np.geomspace(1, v.size, 3000).astype(int))  # log-spaced particles
    v = v[n - 1]
    law = laws["rebound velocity v(n)"]
    axes[1, 0].loglog(n, v, ".", ms=1, label="-v(n), window")
    axes[1, 0].loglog(
        n,
        -law["coefficient"][0] * n ** law["theory_exponent"],
        "-",
        lw=1,
        label=f"{law['coefficient'][0]:.4g} n^(-5/6)",
    )
    axes[1, 0].loglog(
        n,
        -pulse.rebound_coefficient() * n**pulse.REBOUND_EXPONENT,
        "--",
        lw=1,
        label=f"theory {pulse.rebound_coefficient():.4g}",
    )
    axes[1, 0].set_xlabel("particle n")
    for name, mark in (("fly-off count", "s"), ("end velocity v(N)", "^")):
        if name in laws:
            ns, y = (np.asarray(a, float) for a in laws[name]["series"])
            axes[1, 1].loglog(
                ns, y, mark, label=f"{name}: {laws[name]['coefficient'][0]:.4g} N^{laws[name]['theory_exponent']:.3g}"
            )
            axes[1, 1].loglog(ns, laws[name]["coefficient"][0] * ns ** laws[name]["theory_exponent"], "-", lw=1)
    axes[1, 1].set_xlabel("chain length N")
    for ax in axes.ravel():
        legend_below(ax, fontsize=7)
    save(fig, outdir / WINDOW_FIGURES[0], "Long-time laws from the moving window (Eqs. 33, 39, 40, 41)")
    fig, ax = subplots(figsize=(7, 4.5))
    for law in result["laws"]:
        loc = law.get("local_exponents")
        if loc:
            x, p, sp = (np.array(a) for a in zip(*loc))
            ax.errorbar(
                x,
                p - law["theory_exponent"],
                yerr=sp,
                fmt="o-",
                ms=3,
                label=f"{law['law']} (theory {law['theory_exponent']:.4g})",
            )
    ax.axhline(0.0, color="k", lw=0.8)
    # The deviations span 1e-4 (the amplitude) to 0.2 (the front's first decade): on a linear axis
    # the front's early approach would squeeze every law that has arrived into the zero line.
    # Symmetric log, linear within LOCAL_EXPONENT_LINEAR of zero, shows each law's approach.
    ax.set_yscale("symlog", linthresh=LOCAL_EXPONENT_LINEAR, linscale=0.6)
    ax.set_xscale("log")
    ax.set_xlabel("omega t (pulse) or n (rebound), centre of a one-decade fit")
    ax.set_ylabel(f"local exponent - theory (symmetric log, linear within {LOCAL_EXPONENT_LINEAR:g})")
    legend_beside(ax, fontsize=7)
    save(fig, outdir / WINDOW_FIGURES[1], "Approach of the local exponents to -1/6, 1/3, 1/6, -5/6")
    similarity_convergence(result.get("profile_convergence") or {}, outdir / WINDOW_FIGURES[2])


def similarity_convergence(conv: dict, path: Path) -> None:
    """How fast the measured profile becomes the similarity pulse: the largest deviation over the
    pulse (rear to the 1 % front) relative to the crest, delta fitted, against omega t, from the
    moving window's pulse samples at dt and 2 dt (analysis.fitting.asymptotics.profile_convergence)."""
    fig, ax = subplots(figsize=(6.4, 4.2))
    drawn = False
    for sp, mark in ((FINE, "o-"), (COARSE, "s--")):
        if conv.get(sp) and conv[sp][0]:
            t, dev = np.asarray(conv[sp][0]), np.asarray(conv[sp][1])
            ax.loglog(t, dev, mark, ms=3, lw=0.8, label=f"moving window, omega dt = {conv['omega_dt'][sp]:g}")
            drawn = True
    if drawn:
        legend_beside(ax, fontsize=7, title=f"energy {conv['energy']:.6g} (theory.exact)", title_fontsize=7)
    else:
        ax.text(0.5, 0.5, "no pulse samples", ha="center", transform=ax.transAxes)
    ax.set_xlabel("omega t")
    ax.set_ylabel("max |v - V| over the pulse / crest")
    save(fig, path, "The profile converges to the similarity pulse A t^(-1/6) Ai^2")


#: What each law's series measures (analysis.fitting.series), for the compensated figures' y axis.
SERIES_WORDS = {
    "amplitude": "amplitude a(t)",
    "crest": "crest velocity a(t) g(x_max)",
    "width": "width lambda(t)",
    "front_offset": "front offset n_f - x_max - omega t",
    "rear_offset": "rear offset n_b - x_max - omega t",
    "wavelength": "wavelength n_f - n_b",
    "equipartition": "kinetic / potential energy of the pulse",
    "momentum": "forward momentum K_f",
    "forward_energy": "forward kinetic energy / E0",
    "rebound": "rebound velocity v(n)",
    "flyoff_count": "number of particles flying off",
    "flyoff_end_velocity": "last particle's velocity v(N)",
}


def _power_words(p: float) -> str:
    """An exponent as the paper prints it: a fraction with a small denominator (-1/6, 1/3)."""
    from fractions import Fraction

    f = Fraction(p).limit_denominator(12)
    return f"{f.numerator}/{f.denominator}" if f.denominator != 1 else f"{f.numerator}"


def law_axis_label(law: dict) -> str:
    """The compensated figure's y axis: the local exponent of the measured quantity, or the quantity
    over the variable to the claimed power (the local coefficient), naming the quantity."""
    what = SERIES_WORDS.get(law["series"], law["series"])
    if law["quantity"] == "exponent":
        return f"local exponent of {what}"
    if law["power"] == 0:
        return what
    return f"{what} / ({law['variable']})^({_power_words(law['power'])})"


#: The compensated figures' y range is chosen from the last decade of the measured range (where the
#: limit is read) and the reference values, so that the limit, the printed, theory's and the
#: similarity pulse's values stand apart; earlier points that fall outside are counted in the legend.
FOCUS_DECADES = 1.0


def padded_range(values) -> tuple[float, float]:
    """(lo, hi) that holds every finite one of ``values`` with a margin of 15 % of their spread."""
    vals = np.asarray([v for v in np.ravel(np.asarray(values, float)) if np.isfinite(v)], float)
    lo, hi = (float(vals.min()), float(vals.max())) if vals.size else (0.0, 1.0)
    pad = 0.15 * (hi - lo) or 0.01 * abs(hi) or 0.01
    return lo - pad, hi + pad


def last_decades(x, y, decades: float = FOCUS_DECADES):
    """The points (x, y) within ``decades`` of the largest x: where a series reaches what it tends to."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    return y[x >= np.nanmax(x) / 10**decades] if x.size else y


def focus_y(ax, shown, refs=(), drawn=()) -> int:
    """Set ``ax``'s y range from what the figure is about, ``shown`` (the part of each series that
    makes its point) and ``refs`` (the reference values it is compared with), so that early
    transients and outliers do not squeeze them into one line; returns how many of ``drawn`` (every
    plotted value) then fall off the scale, which the figure says in its legend (``say_off_scale``)."""
    lo, hi = padded_range([*np.concatenate([np.ravel(s) for s in shown] or [[]]), *refs])
    ax.set_ylim(lo, hi)
    every = np.concatenate([np.ravel(np.asarray(d, float)) for d in drawn] or [[]])
    return int(np.sum((every < lo) | (every > hi)))


def say_off_scale(ax, count: int, what: str = "earlier points") -> None:
    """A legend entry saying how many plotted values lie off the focused scale (``focus_y``)."""
    if count:
        ax.plot([], [], " ", label=f"{count} {what} off scale")


def _focus_range(law: dict, refs: list[float]) -> tuple[float, float]:
    """(lo, hi) of a compensated figure's y axis: the reference values and the points of the last
    FOCUS_DECADES of x, padded."""
    xs = np.array([v for src in law["local"].values() for v in src[FINE][0]], float)
    ys = np.array([v for src in law["local"].values() for v in src[FINE][1]], float)
    return padded_range([*last_decades(xs, ys), *refs])


def compensated_figure(law: dict, path: Path) -> None:
    """One law's local coefficient y/x^p (or local exponent) against log x: full chains and window
    as points, the paper's and Hinch and Saint-Jean's constants as lines, the band of the limit, and
    where the printed value is crossed (analysis.judging.verdicts); the legend beside the axes, the y range
    from the last decade and the reference values (``_focus_range``)."""
    fig, ax = subplots(figsize=(6.4, 4.2))
    styles = {"full": ("o", "C0", "full chains (LAMMPS)"), "window": (".", "C1", "moving window (LAMMPS)")}
    for source, per_spacing in law["local"].items():
        mark, color, label = styles[source]
        x, c, s = per_spacing[FINE]
        if s is not None and any(v > 0 for v in s):
            bars = np.asarray(s) * COVERAGE
            drawn = ax.errorbar(
                x, c, yerr=bars, fmt=mark, color=color, ms=4, elinewidth=0.8, label=label + f", {COVERAGE:g} sigma"
            )
            # The bars faint: an early point's 3 sigma can span the whole focused range, and the
            # points, the limit band and the lines are what the figure is about.
            for bar in drawn[2]:
                bar.set_alpha(0.3)
        else:
            ax.plot(x, c, mark, color=color, ms=4, label=label)
    a = law["asymptotic"]
    refs = [law["printed"]]
    if "value" in a:
        ax.axhspan(
            a["value"] - a["three_sigma"],
            a["value"] + a["three_sigma"],
            color="C2",
            alpha=0.25,
            label=f"limit {a['value']:.5g} +- {a['three_sigma']:.2g} (3 sigma)",
        )
        refs += [a["value"] - a["three_sigma"], a["value"] + a["three_sigma"]]
    else:
        ax.plot([a["last"][0]], [a["last"][1]], "x", color="C3", ms=8, label="no limit determined: last value")
        refs.append(a["last"][1])
        if "tail_mean" in a:  # what the tail measures, when theory says it is not yet the limit
            m = a["tail_mean"]
            lo, hi = (float(v) for v in m["range"].split(".."))
            ax.fill_between(
                [lo, hi],
                m["value"] - COVERAGE * m["sigma"],
                m["value"] + COVERAGE * m["sigma"],
                color="C7",
                alpha=0.2,
                label=f"tail's mean {m['value']:.4g} +- {COVERAGE * m['sigma']:.2g} (3 sigma; not a limit)",
            )
    ax.axhline(law["printed"], color="k", ls="--", lw=1, label=f"paper {law['printed']:g}")
    sim = law.get("similarity")
    verdict = (" (LAMMPS agrees)" if sim["agrees"] else " (LAMMPS disagrees)") if sim else ""
    chord = bool(sim) and sim["law"].startswith("chord_")
    refs += _chord_overlay(ax, law, verdict if chord else "")
    if sim and not chord:
        ax.axhline(sim["value"], color="C9", ls="-", lw=1.6, label=f"similarity pulse {sim['value']:.6g}{verdict}")
        refs.append(sim["value"])
    if law.get("hsj") is not None:
        ax.axhline(law["hsj"], color="C4", ls=":", lw=1.2, label=f"Hinch and Saint-Jean {law['hsj']:g}")
        refs.append(law["hsj"])
    # The scale is the tail's and the reference values': a theory far off is named, not drawn.
    lo, hi = _focus_range(law, refs)
    ax.set_ylim(lo, hi)
    off = not lo <= law["theory"] <= hi
    ax.axhline(
        law["theory"],
        color="C5",
        ls="-.",
        lw=0.8,
        label=f"theory {law['theory']:.5g}" + (" (off scale)" if off else ""),
    )
    outside = sum(
        int(np.sum((np.asarray(src[FINE][1], float) < lo) | (np.asarray(src[FINE][1], float) > hi)))
        for src in law["local"].values()
    )
    say_off_scale(ax, outside)
    for key, color, whose in (
        ("printed_value_matches_at", "k", "the paper's"),
        ("hsj_matches_at", "C4", "Hinch and Saint-Jean's"),
    ):
        x0 = law.get(key)
        if x0:
            ax.axvline(x0, color=color, lw=0.6, alpha=0.7, label=f"{whose} value is the local one at {x0:.3g}")
    ax.set_xscale("log")
    sparse_minor_labels(ax.xaxis)
    ax.set_xlabel(law["variable"])
    ax.set_ylabel(law_axis_label(law))
    legend_beside(ax, fontsize=7)
    kind = "local exponent" if law["quantity"] == "exponent" else "local coefficient"
    save(fig, path, f"{law['claim']}: its {kind} along {law['variable']}")


def _chord_overlay(ax, law: dict, verdict: str) -> list[float]:
    """The chord law (theory.flyoff) on a law's compensated figure: its finite-N value as a curve; for
    the count, the exact solver's counts and the posterior half of the pulse (a fixed shape's
    count).  Returns the values drawn, for the axis' scale."""
    ys = []
    curve = (law.get("finite_n") or {}).get("curve")
    if curve:
        ax.plot(*curve, "-", color="C6", lw=1.6, label=f"chord law (theory.flyoff){verdict}")
        ys += list(curve[1])
    sim = law.get("similarity") or {}
    if sim.get("law") == "chord_counts":
        if sim.get("exact"):
            n, count = (np.asarray(a, float) for a in zip(*sim["exact"]))
            ax.plot(n, count / n ** law["power"], "D", mfc="none", color="C3", ms=7, label="theory.exact")
            ys += list(count / n ** law["power"])
        half = similarity.posterior_half()
        ax.axhline(half, color="C8", ls=":", lw=1.2, label=f"posterior half of the pulse {half:.4g}")
        ys.append(half)
    return ys


def limit_figures(laws: list[dict], outdir: Path) -> None:
    """Every law's compensated figure, named after its claim (analysis.paths.limit_figure)."""
    outdir = Path(outdir)  # canvas.save makes it
    for law in laws:
        compensated_figure(law, outdir / limit_figure(law["claim"]))
