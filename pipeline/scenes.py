"""Scene kinds: the table SCENE_KINDS, one row per kind, and the quantities from theory its
checks need.

A scene is one figure or table of the paper; its kind is its ``kind`` key in the config, else its
name (``kind_of``), so that several scenes of one kind can run side by side.  Its config
gives one chain length ``n`` or a list of them; every length runs at omega*dt and 2*omega*dt
(SPACINGS).  A row holds what the workflow knows of a kind: how long each chain runs, the
figures it draws, whether they draw the similarity pulse, and what its claims require of its
chains and runs (computed from theory: the pulse front, the fly-off's shortest chain, the error
of sampled frames).  The claims it feeds are the registry's entries naming it.  The rules,
the config checks (pipeline/config.py turns a requirement into a refusal) and the report read
this table.  Adding a kind is four files: its row here (with its schema), its claims in
theory/claims.toml (a ``@model`` theory function in theory/registry.py, or in a theory module of
its own, if it has new theory), an ``@observable`` function per claim and a ``@scene_figure``
function per figure side by side in a module of analysis/observables/ (its own, or a kind's
beside it), and its scene in config.yaml (docs/layout.md, "Scenes").  The config check refuses
a kind that lacks a piece, naming it (``incomplete_kind``, and pipeline.config.schema_problems for
its schema).
"""

from __future__ import annotations

import ast
import copy
import importlib.util
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from analysis.observables import KIND_MODULES, OBSERVABLES
from analysis.observables.hertz import WAVE_BLOCKS, WAVE_HALF_WINDOW, WAVE_WIDTH_FRACTION, wave_units
from analysis.observables.measured import FIRST_PARTICLE, FIRST_TIME
from analysis.observables.short_chain import contact_opening_time, last_velocity_at_t_star
from analysis.records.steps import SPACINGS  # noqa: F401 (the runs of every scene: dt and 2 dt; re-exported)
from lammps_inputs.chain import contact_exponent
from theory import hertz, pulse
from theory.exact import latest_detachment, solve_chain
from theory.profile import initial_pulse
from theory.registry import THEORY, claims, exact_chain

#: Sampling of frames is checked against the claims' printed rounding (5e-5, the finest).
SAMPLED_ROUNDING = 5e-5
#: The share of it the interpolation of sampled frames may take.
SAMPLING_SHARE = 0.5

#: Airy length of the front, (t/8)^(1/3) for the dispersion q - q^3/24; the precursor
#: beyond the front falls below 1e-5 of the crest within 6 Airy lengths (Ai(6)/Ai(0)).
PRECURSOR_AIRY_LENGTHS = 6.0


def kind_of(name: str, scene: dict) -> str:
    """A scene's kind: its ``kind`` key, else its name, so that a config without kinds keeps its
    meaning and two scenes of one kind (pulse and pulse_soft, kind: pulse) run side by side."""
    return scene.get("kind", name)


#: The scaled units every kind defaults to (LAMMPS lj units): k = m = d = 1, so omega = 1, and
#: v0/omega = 0.01 d, which keeps every compression below 1 % of the spacing.
SCALED_UNITS = {"k": 1.0, "m": 1.0, "d": 1.0, "v0": 0.01}


def kind_defaults(kind: str) -> dict:
    """A kind's defaults: its row's units and ``defaults`` (SCENE_KINDS).  A config's scene of
    that kind gives only what differs, and its why.  A copy: no scene's edit reaches the row."""
    return copy.deepcopy({**SCALED_UNITS, **SCENE_KINDS[kind].defaults})


def complete_scenes(config: dict) -> dict:
    """The config with every scene completed from its kind's defaults (kind_defaults, from the
    kind's row): what the workflow runs; a key the scene gives wins.  A scene of an unknown kind
    is left as it is, for the config check to name."""
    scenes = config.get("scenes")
    if not isinstance(scenes, dict):
        return config
    done = {}
    for name, sc in scenes.items():
        kind = kind_of(name, sc) if isinstance(sc, dict) else None
        if isinstance(kind, str) and kind in SCENE_KINDS:
            # A kind key equal to the scene's name is its default written out: like k: 1.0, it
            # changes nothing of the completed scene, so nothing of its runs' identity.
            given = {k: v for k, v in sc.items() if not (k == "kind" and v == name)}
            done[name] = {**kind_defaults(kind), **given}
        else:
            done[name] = sc
    return {**config, "scenes": done}


def chain_lengths(scene: dict) -> list[int]:
    n = scene["n"]
    return sorted(n) if isinstance(n, list) else [n]


def run_length(kind: str, scene: dict, n: int) -> float:
    """omega*t_end of the run of an n-chain of a scene of this kind (its row's ``run_length``)."""
    return SCENE_KINDS[kind].run_length(scene, n)


def fixed_length(scene: dict, n: int) -> float:
    """A run of omega_t_end, whatever the chain."""
    return scene["omega_t_end"]


def past_the_free_end(scene: dict, n: int) -> float:
    """A fly-off run: until the pulse has reached the free end, N, and run_beyond N^(1/3) more
    (the pulse is about 3.5 N^(1/3) wide), so that the flying particles have separated."""
    return n + scene["run_beyond"] * n ** (1.0 / 3.0)


def front_position(t: float) -> float:
    """Where the pulse front stands at omega*t (Eq. 34 with the computed coefficients)."""
    return float(pulse.front_position(t))


def rear_position(t: float) -> float:
    """Where the pulse rear stands at omega*t (Eq. 34 with the computed coefficients)."""
    return float(pulse.rear_position(t))


def full_chain_length(t: float) -> int:
    """The smallest chain whose far end the front and its precursor cannot reach by omega*t."""
    return math.ceil(front_position(t) + PRECURSOR_AIRY_LENGTHS * pulse.airy_length(t))


@lru_cache(maxsize=256)  # the presets' checks ask again for the same sampling
def frame_interpolation_error(n: int, frame_interval: float, t_end: float) -> float:
    """Largest error of the frame-interpolated observables (t*, particle 2's detachment, eta_n(t*))
    when the exact n-chain is sampled every ``frame_interval``, as a run's frames would be."""
    # The observables all happen before the last detachment: sampling beyond it adds nothing
    # (and a long run's frames would not fit in memory).
    t_end = min(t_end, exact_chain(n).last_detachment + 1.0)
    times = np.arange(0.0, t_end + 1e-9, frame_interval)
    sol = solve_chain(n, times=times)
    run = {"time": times, "displacement": sol.displacements, "velocity": sol.velocities}
    errs = [abs(contact_opening_time(run, 0) - sol.t_star)]
    if n >= 3:
        errs.append(abs(max(contact_opening_time(run, c) for c in (0, 1)) - sol.detach_times[1]))
    exact_v = solve_chain(n, times=[sol.t_star]).velocities[0, -1]
    errs.append(abs(last_velocity_at_t_star({n: run}, None, n) - exact_v))
    return float(max(errs))


def flyoff_min_length() -> int:
    """The shortest chain for the fly-off laws of Sec. VII: by omega t = N the pulse must have
    formed (omega t >= 10, where the laws' series start) and its rear must have left the
    7 particles whose modes shape g (Sec. V), rear(N) >= 7."""
    n = int(FIRST_TIME)
    while rear_position(n) < initial_pulse(7).n:
        n += 1
    return n


# The requirements of the scene kinds: each takes the scene's key (scenes.NAME) and its resolved
# config and yields (key, sentence) for every value too small for the kind's claims; the
# sentence names the key, the value and the allowed range.


def _claim_ids(key: str) -> str:
    """The claims of the scene at ``key`` (scenes.NAME, its name being its kind), for a message."""
    return ", ".join(scene_claims(key.rsplit(".", 1)[-1]))


def runs_past_the_last_detachment(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """The final velocities need every contact open (theory.exact) and one more 1/omega: the
    longest chain's, whose contacts open last (theory.exact.latest_detachment)."""
    lengths = chain_lengths(scene)
    need = latest_detachment(lengths) + 1.0
    if scene["omega_t_end"] < need:
        yield (
            f"{key}.omega_t_end",
            f"{key}.omega_t_end = {scene['omega_t_end']!r} is too short for the claims "
            f"{_claim_ids(key)}: the last contact of the {max(lengths)}-particle chain opens at omega*t = "
            f"{need - 1.0:.4f} (theory.exact), and the final velocities need one more 1/omega; "
            f"allowed range [{need:.4f}, inf)",
        )


def _sampled_lengths(scene: dict) -> list[int]:
    return sorted({6, 7, 10} & set(chain_lengths(scene)))


def largest_frame_interval(scene: dict) -> float:
    """The largest frame interval, on a grid of halvings from 0.4, that the sampling check accepts."""
    h = 0.4
    while (
        h > 1e-3
        and max(frame_interpolation_error(n, h, scene["omega_t_end"]) for n in _sampled_lengths(scene))
        > SAMPLING_SHARE * SAMPLED_ROUNDING
    ):
        h /= 2
    return h


def frames_resolve_the_detachments(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """Frames close enough that interpolating them misses t* and the other frame-read values by
    less than SAMPLING_SHARE of the printed rounding (the exact solution sampled the same way)."""
    lengths = _sampled_lengths(scene)
    if not lengths:  # no chain whose frames are read (has_the_six_and_seven_chains names what lacks)
        return
    h = max(scene["frame_interval"], scene["omega_dt"])  # frames come at most once a step
    worst = max((frame_interpolation_error(n, h, scene["omega_t_end"]), n) for n in lengths)
    if worst[0] > SAMPLING_SHARE * SAMPLED_ROUNDING:
        step = scene["omega_dt"] > scene["frame_interval"]  # then the step sets the frames' spacing
        name = "omega_dt" if step else "frame_interval"
        allowed = (
            f"allowed: omega_dt <= {largest_frame_interval(scene):.3g} (frames come at most once a step)"
            if step
            else f"allowed range [omega_dt, {largest_frame_interval(scene):.3g}]"
        )
        yield (
            f"{key}.{name}",
            f"{key}.{name} = {scene[name]!r}: frames {h!r} apart; interpolating frames that far apart misses t* "
            f"and the other frame-read values of the {worst[1]}-particle chain by {worst[0]:.2g} (the exact "
            f"solution sampled the same way), above {SAMPLING_SHARE:g} of the printed rounding "
            f"{SAMPLED_ROUNDING:g}; {allowed}",
        )


def has_the_six_and_seven_chains(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """Sec. IV's claims n6.* and n7.* are about those two chains."""
    missing = {6, 7} - set(chain_lengths(scene))
    if missing:
        yield f"{key}.n", f"{key}.n = {scene['n']!r} lacks {sorted(missing)}: the claims n6.* and n7.* need them"


#: Fig. 4's statements (claims fig4.*) read the tenth particle over these chains: its maximum at
#: N = 10, its fall through zero (between 12 and 13) and two rebounding chains after it.
FIG4_CHAINS = range(10, 15)


def has_the_fig4_chains(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """Fig. 4's claims need the chains N = 10..14 (FIG4_CHAINS), and fig4.full_wavelength a chain
    whose distance N - 10 exceeds a wavelength (Eq. 34 at omega t = N) with a longer one beside it,
    the limit it is set against."""
    from theory.statements import half_wavelength

    ns = chain_lengths(scene)
    missing = set(FIG4_CHAINS) - set(ns)
    if missing:
        yield (
            f"{key}.n",
            f"{key}.n = {scene['n']!r} lacks {sorted(missing)}: Fig. 4's claims (fig4.*) need the chains "
            f"{FIG4_CHAINS.start}..{FIG4_CHAINS.stop - 1}",
        )
    first = next(n for n in range(11, 1000) if n - 10 > 2 * half_wavelength(n))
    if not any(first <= n < max(ns) for n in ns):
        yield (
            f"{key}.n",
            f"{key}.n = {scene['n']!r} has no chain a wavelength longer than 10 particles (N >= {first}) "
            f"short of its longest: fig4.full_wavelength sets such a chain's v_10 against a longer one's; "
            f"allowed: a chain in [{first}, max(n)) and max(n) > {first}",
        )


def the_far_end_stays_at_rest(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """The front and its precursor must not reach the far end by the end of the run."""
    t_end = scene["omega_t_end"]
    need = full_chain_length(t_end)
    if scene["n"] < need:
        yield (
            f"{key}.n",
            f"{key}.n = {scene['n']!r} is too short for a run to omega*t = {t_end!r}: the front "
            f"reaches {front_position(t_end):.1f} and its precursor needs "
            f"{PRECURSOR_AIRY_LENGTHS:g} Airy lengths (t/8)^(1/3) more before the far end; "
            f"allowed range [{need}, inf)",
        )


def the_run_covers_the_claims_windows(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """A claim that averages over windows of omega t (``obs_args`` early and late: pulse.energy_shed)
    needs the run to reach the last of them."""
    ends = {
        c["id"]: max(w[1] for w in (c["obs_args"].get("early"), c["obs_args"].get("late")) if w)
        for c in claims()
        if c.get("scene") == kind_of(key.rsplit(".", 1)[-1], scene) and {"early", "late"} & set(c.get("obs_args", {}))
    }
    if ends and scene["omega_t_end"] < max(ends.values()):
        claim = max(ends, key=ends.get)
        yield (
            f"{key}.omega_t_end",
            f"{key}.omega_t_end = {scene['omega_t_end']!r} ends before the last window of the claim {claim} "
            f"(omega t up to {ends[claim]:g}); allowed range [{ends[claim]:g}, inf)",
        )


#: Frames inside the fit range: the drift law's three terms (theory.statements.drift_law_fit) with
#: one frame left out at either end for the range's error, and a degree of freedom left over.
FIT_FRAMES = 5
#: Particles in the rebound fit's range: the free power law's two terms, one particle left out at
#: either end for the range's error, and a degree of freedom left over.
FIT_PARTICLES = 5


def the_fits_have_their_points(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """The power-law fits' range inside the run, with FIT_FRAMES frames in it; the rebound fit's
    particles left behind by the pulse (n < rear(t_end)), FIT_PARTICLES of them at least."""
    t_end = scene["omega_t_end"]
    lo, hi = scene["fit_range"]
    if not FIRST_TIME <= lo < hi <= t_end:
        yield (
            f"{key}.fit_range",
            f"{key}.fit_range = {scene['fit_range']!r}: allowed {FIRST_TIME:g} <= lo < hi <= omega_t_end = {t_end!r} "
            f"(before omega t = {FIRST_TIME:g} the impact is still forming the pulse: the laws' series start there)",
        )
    times = scene.get("frame_times", [])
    if sum(lo <= t <= hi for t in times) < FIT_FRAMES:
        yield (
            f"{key}.frame_times",
            f"{key}.frame_times = {times!r}: the fits need at least {FIT_FRAMES} frames inside "
            f"fit_range {scene['fit_range']!r} (the drift law's three terms and the range's error)",
        )
    nlo, nhi = scene["rebound_fit_range"]
    rear = rear_position(t_end)
    if not FIRST_PARTICLE <= nlo < nhi < rear:
        yield (
            f"{key}.rebound_fit_range",
            f"{key}.rebound_fit_range = {scene['rebound_fit_range']!r}: particles must have been "
            f"left behind by the formed pulse, whose rear is at {rear:.1f} at omega*t = {t_end!r} (the "
            f"first {FIRST_PARTICLE - 1} are the impact's, where the laws' series start at particle {FIRST_PARTICLE}); "
            f"allowed {FIRST_PARTICLE} <= lo < hi < {rear:.1f}",
        )
    elif nhi - nlo + 1 < FIT_PARTICLES:
        yield (
            f"{key}.rebound_fit_range",
            f"{key}.rebound_fit_range = {scene['rebound_fit_range']!r} holds {nhi - nlo + 1} particles; the free "
            f"power-law fit of v(n) needs at least {FIT_PARTICLES} (its two terms and the range's error): "
            f"allowed hi - lo >= {FIT_PARTICLES - 1}",
        )


def the_pulse_forms_before_the_end(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """Sec. VII's laws need the pulse formed, its rear past the 7 particles that shape g, by omega t = N."""
    shortest = min(chain_lengths(scene))
    if shortest < flyoff_min_length():
        yield (
            f"{key}.n",
            f"{key}.n = {scene['n']!r}: the {shortest}-particle chain is too short for the claims "
            f"{_claim_ids(key)}: the pulse must have formed (omega t >= 10) with its rear past the 7 particles "
            f"that shape g by omega t = N; allowed range [{flyoff_min_length()}, inf)",
        )


def three_lengths_for_the_fit(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """Fitting N^(1/3) and N^(-1/6) needs three chain lengths."""
    if len(chain_lengths(scene)) < 3:
        yield f"{key}.n", f"{key}.n = {scene['n']!r}: fitting N^(1/3) and N^(-1/6) needs at least 3 chain lengths"


def the_wave_stays_inside_the_chain(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """A contact-power chain (theory.hertz): the solitary wave, whose crest moves no faster than the
    discrete wave at v_max = v0 (energy bounds every speed by v0), must stay WAVE_HALF_WINDOW
    particles and its own extent (1 % of the crest) short of the far end by omega_t_end."""
    alpha = contact_exponent(scene)
    if not hertz.ALPHA_RANGE[0] <= alpha <= hertz.ALPHA_RANGE[1]:
        return  # the schema names it
    vel, tim = wave_units(scene)
    reach = hertz.speed_coefficient(alpha) * vel ** hertz.speed_exponent(alpha) * scene["omega_t_end"] * tim
    need = math.ceil(reach + hertz.solitary_width(alpha, 0.01) + WAVE_HALF_WINDOW) + 1
    if scene["n"] < need:
        yield (
            f"{key}.n",
            f"{key}.n = {scene['n']!r} is too short for a run to omega*t = {scene['omega_t_end']!r}: the "
            f"solitary wave of contact_exponent {alpha:g} at v_max <= v0 reaches particle {reach:.1f} and "
            f"the crest reading needs {WAVE_HALF_WINDOW} more and the wave's extent; allowed range [{need}, inf)",
        )


def slowest_crest(alpha: float) -> float:
    """A lower bound of the formed wave's crest after the striker's impact, in v0, at every exponent
    the config allows: theory.hertz.impact's crest rises with alpha, from about 0.46 at 1.1, and
    stays above this line (tests/test_hertz_theory.py), which costs the check no integration."""
    return 0.45 + 0.15 * (alpha - hertz.ALPHA_RANGE[0])


def the_wave_has_its_particles(key: str, scene: dict) -> Iterator[tuple[str, str]]:
    """The fit range inside the run, frames dense enough that each particle's crest is read from
    three frames within its half-crest passage (the wave passes a particle in width/c), and a fit
    range the crest crosses enough particles in for the fits' blocks."""
    lo, hi = scene["fit_range"]
    t_end = scene["omega_t_end"]
    if not 0 < lo < hi <= t_end:
        yield (
            f"{key}.fit_range",
            f"{key}.fit_range = {scene['fit_range']!r}: allowed 0 < lo < hi <= omega_t_end = {t_end!r}",
        )
    alpha = contact_exponent(scene)
    if not hertz.ALPHA_RANGE[0] <= alpha <= hertz.ALPHA_RANGE[1]:
        return  # the schema names it
    vel, tim = wave_units(scene)
    fastest = hertz.speed_coefficient(alpha) * vel ** hertz.speed_exponent(alpha)
    passage = hertz.solitary_width(alpha, WAVE_WIDTH_FRACTION) / fastest / tim  # in 1/omega, at v_max = v0
    h = max(scene["frame_interval"], scene["omega_dt"])
    if h > passage / 3:
        yield (
            f"{key}.frame_interval",
            f"{key}.frame_interval = {h!r}: each particle's crest is read from three frames within its "
            f"half-crest passage, {passage:.3g}/omega at the fastest; allowed range [omega_dt, {passage / 3:.3g}]",
        )
    # The crest passes particles at C v_max^((alpha-1)/(alpha+1)) a unit of time, v_max the formed
    # wave's crest, above slowest_crest.
    slowest = hertz.speed_coefficient(alpha) * (vel * slowest_crest(alpha)) ** hertz.speed_exponent(alpha) * tim
    need = 3 * WAVE_BLOCKS + 2  # the fit's blocks of three, and a particle cut at either end
    if 0 < lo < hi and slowest * (hi - lo) < need:
        yield (
            f"{key}.fit_range",
            f"{key}.fit_range = {scene['fit_range']!r}: the wave's crest passes at least {slowest:.3g} particles "
            f"per 1/omega, so about {slowest * (hi - lo):.3g} inside it, where its fits need {need}; allowed: "
            f"hi - lo >= {need / slowest:.4g} (or a faster wave: a larger v0)",
        )


@dataclass(frozen=True)
class SceneKind:
    """One row of SCENE_KINDS: what the workflow knows of a kind of scene."""

    #: omega*t_end of the run of an n-chain: (scene, n) -> float.
    run_length: Callable[[dict, int], float]
    #: The figures it draws, relative to results/{scene}/; each is a function of analysis.figures.plot
    #: named after its file.
    figures: tuple[str, ...]
    #: What its claims require of its chains and runs (the functions above).
    requirements: tuple[Callable[[str, dict], Iterator[tuple[str, str]]], ...]
    #: The figures that draw the similarity pulse beside the data: their jobs take its energy.
    similarity_figures: tuple[str, ...] = ()
    #: The figures that set the kind's scenes beside every other scene of the config (the Hertz
    #: chain's K/U at each contact power, the linear pulse's at alpha = 1): drawn once, in the kind's
    #: primary scene (``primary_scenes``), from the runs of every scene; their functions take ``scenes``.
    joint_figures: tuple[str, ...] = ()
    #: What its scenes' config may say: the name of a definition in config.schema.yaml (default:
    #: its own name), or, written in the row, the JSON schema of each key of its own beyond those
    #: every scene takes (config.schema.yaml's ``x-common``); each of these keys is required (the
    #: row's defaults give it unless a scene does).  pipeline.config.load_schema builds the
    #: definition, and the config check refuses a kind whose definition is nowhere, by name.
    schema: str | dict | None = None
    #: Its scenes' keys unless a scene gives them (besides SCALED_UNITS): chains, contact model,
    #: run length, step and sampling.  The reasons are the shipped config.yaml scene's ``why``.
    defaults: dict = field(default_factory=dict)


#: The scene kinds, one row each.  The claims each feeds are the registry's (``scene_claims``).
SCENE_KINDS = {
    "ten_particle": SceneKind(
        run_length=fixed_length,
        figures=("fig2_displacements.png", "fig3_velocities.png"),
        requirements=(runs_past_the_last_detachment, frames_resolve_the_detachments),
        defaults={"n": 10, "omega_dt": 0.0025, "contact_model": "pair", "omega_t_end": 13.0, "frame_interval": 0.05},
    ),
    "short_chains": SceneKind(
        run_length=fixed_length,
        figures=("fig4_tenth_particle.png", "fig5_coefficients.png", "fig6_profile.png"),
        requirements=(
            runs_past_the_last_detachment,
            frames_resolve_the_detachments,
            has_the_six_and_seven_chains,
            has_the_fig4_chains,
        ),
        defaults={
            "n": [6, 7, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 22, 24, 26, 28, 30],
            "omega_dt": 0.0025,
            "contact_model": "pair",
            "omega_t_end": 33.0,
            "frame_interval": 0.05,
        },
    ),
    "pulse": SceneKind(
        run_length=fixed_length,
        figures=(
            "fig7_forward_energy.png",
            "fig8_collapse.png",
            "fig9_front_rear.png",
            "fig10_momentum.png",
            "fig11_rebound.png",
        ),
        requirements=(the_far_end_stays_at_rest, the_fits_have_their_points, the_run_covers_the_claims_windows),
        similarity_figures=("fig7_forward_energy.png", "fig8_collapse.png"),
        defaults={
            "n": 840,
            "contact_model": "pair",
            "omega_t_end": 800.0,
            "frame_times": [10, 20, 50, 100, 150, 200, 300, 500, 650, 800],
            "thermo_interval": 1.0,
            "fit_range": [50, 800],
            "rebound_fit_range": [20, 600],
        },
    ),
    "flyoff": SceneKind(
        run_length=past_the_free_end,
        figures=("fig12_flyoff.png",),
        requirements=(the_pulse_forms_before_the_end, three_lengths_for_the_fit),
        similarity_figures=("fig12_flyoff.png",),
        defaults={"n": [200, 400, 600, 800, 1000], "contact_model": "pair", "run_beyond": 6.0},
    ),
    "hertz": SceneKind(
        run_length=fixed_length,
        figures=("hertz_energy_ratio.png", "hertz_profile.png", "hertz_crest_width.png"),
        joint_figures=("hertz_energy_ratio.png", "hertz_crest_width.png"),
        requirements=(the_wave_stays_inside_the_chain, the_wave_has_its_particles),
        # Written in the row, so that the kind and its exponent live here (config.schema.yaml holds
        # what every scene takes); the exponent's range is theory.contact_law's, where the wave exists.
        schema={
            "contact_model": {
                "const": "pair",
                "description": "pair lepton: k delta^alpha in compression, nothing in tension",
            },
            "contact_exponent": {
                "type": "number",
                "minimum": hertz.ALPHA_RANGE[0],
                "maximum": hertz.ALPHA_RANGE[1],
                "description": "alpha of the contact force k delta^alpha (3/2 Hertz, 2 conical asperities); "
                "theory.contact_law's range, where theory.hertz computes the solitary wave: below 1.1 it "
                "is wider than 20 particles",
            },
            "n": {"type": "integer", "minimum": 2, "maximum": 100000},
            "omega_t_end": {
                "type": "number",
                "exclusiveMinimum": 0,
                "maximum": 1.0e6,
                "description": "run length, 1/omega",
            },
            "frame_interval": {
                "type": "number",
                "exclusiveMinimum": 0,
                "maximum": 1.0e6,
                "description": "time between dumped frames, 1/omega",
            },
            "fit_range": {
                "type": "array",
                "minItems": 2,
                "maxItems": 2,
                "items": {"type": "number", "minimum": 0, "maximum": 1.0e6},
                "description": "omega t range in which the wave's crest passages are read (after it has formed)",
            },
        },
        defaults={
            "n": 130,
            "contact_model": "pair",
            "contact_exponent": 1.5,
            "omega_dt": 0.1,
            "omega_t_end": 300.0,
            "frame_interval": 0.25,
            "fit_range": [60.0, 300.0],
        },
    ),
}


def scene_claims(kind: str) -> list[str]:
    """The registry's claims that a scene of this kind feeds."""
    return [c["id"] for c in claims() if c.get("scene") == kind]


def _figure_sources() -> list[Path]:
    """The modules a scene figure may live in: analysis.figures.plot, and beside the observables."""
    return [Path(importlib.util.find_spec("analysis.figures.plot").origin), *(Path(m.__file__) for m in KIND_MODULES)]


def figure_functions() -> set[str]:
    """The scene figures the workflow draws: the functions decorated ``@scene_figure`` in
    analysis.figures.plot and beside the observables (analysis.observables.KIND_MODULES), read from their
    source, so that the config check knows them without loading matplotlib."""
    return set(figure_descriptions())


def figure_descriptions() -> dict[str, str]:
    """{function: the first sentence of its docstring} of every scene figure: what of the paper
    it redraws (its one description; docs/layout.md points here)."""
    out = {}
    for path in _figure_sources():
        out.update(_decorated_functions(path.read_text(), "scene_figure"))
    return out


@lru_cache(maxsize=8)
def _decorated_functions(source: str, decorator: str) -> dict[str, str]:
    """{name: first docstring line} of the top-level functions of a module's ``source`` decorated
    ``@decorator`` (parsed once per text: the check asks for every kind)."""
    return {
        node.name: (ast.get_docstring(node) or "").split("\n\n")[0].replace("\n", " ")
        for node in ast.parse(source).body
        if isinstance(node, ast.FunctionDef)
        and any(isinstance(d, ast.Name) and d.id == decorator for d in node.decorator_list)
    }


def figure_table() -> str:
    """Every scene figure as a markdown table: its file under results/ (for a scene named after
    its kind), its function and what it redraws (``python -m pipeline.scenes``)."""
    words = figure_descriptions()
    rows = ["| figure (under `results/`) | function | what it redraws |", "|---|---|---|"]
    for name, row in SCENE_KINDS.items():
        for fig in row.figures:
            stem = fig.rsplit(".", 1)[0]
            rows.append(f"| `{name}/{fig}` | `{stem}` | {words.get(stem, '(no function)')} |")
    return "\n".join(rows)


def incomplete_kind(kind: str) -> list[str]:
    """What a scene kind lacks to be run, each as a sentence naming the piece and where it goes: a
    claim in theory/claims.toml that names the kind; for each, an ``@observable`` function
    (analysis.observables.OBSERVABLES, from every module of analysis/observables/) and a theory
    function (theory.registrar.THEORY, from every module of theory/) under the names it gives; for
    each figure of the row, a ``@scene_figure`` function named after the file (analysis/figures/plot.py,
    or beside the observables: figure_functions); its similarity figures among its figures."""
    row = SCENE_KINDS[kind]
    fed = [c for c in claims() if c.get("scene") == kind]
    out = [] if fed else [f"no claim of theory/claims.toml names scene = {kind!r}"]
    known = {c["id"] for c in fed}
    for c in fed:
        # measured through a claim of its own and a variant's (analysis.judging.verdicts.across_record)
        if "across" in c:
            if c["across"]["of"] not in known:
                out.append(f"claim {c['id']} compares {c['across']['of']!r}, which scene {kind!r} does not measure")
        elif "derived" in c:  # measured through the claims it combines (analysis.judging.verdicts.derived_record)
            missing = [d for d in c["derived"]["of"] if d not in known]
            if missing:
                out.append(f"claim {c['id']} combines {missing}, which scene {kind!r} does not measure")
        elif "observable" not in c:
            out.append(f"claim {c['id']} names no observable: nothing measures it")
        elif c["observable"] not in OBSERVABLES:
            out.append(f"claim {c['id']}: no @observable function {c['observable']!r} (analysis.observables)")
        if c.get("theory") not in THEORY:
            out.append(f"claim {c['id']}: no theory function {c.get('theory')!r} (theory/, @model)")
    drawn = figure_functions()
    for fig in row.figures:
        if fig.rsplit(".", 1)[0] not in drawn:
            out.append(
                f"figure {fig}: no @scene_figure function {fig.rsplit('.', 1)[0]!r} in analysis/figures/plot.py "
                "or beside the observables (a module of analysis/observables/)"
            )
    out += [
        f"similarity figure {f}: not among the row's figures" for f in row.similarity_figures if f not in row.figures
    ]
    out += [f"joint figure {f}: not among the row's figures" for f in row.joint_figures if f not in row.figures]
    return out


def primary_scenes(kinds: dict[str, str]) -> list[str]:
    """The scene of each kind whose records verdicts.json holds (one record per claim), from
    {scene: kind}: the one named after its kind, else the first of that kind; the others are
    variants, whose verdicts the report sets beside it."""
    first = {k: min((s for s in kinds if kinds[s] == k), key=lambda s: (s != k, s)) for k in kinds.values()}
    return sorted(first.values())


#: Keys of a completed scene that say what it is, not how it runs: never a variant's difference.
DESCRIPTIVE_KEYS = ("why", "kind")


def variant_differences(scenes: dict) -> dict[str, dict]:
    """{variant: {"kind", "primary", "differs"}} of the completed ``scenes``: each variant's kind, the
    primary scene of that kind and the keys in which the variant's runs differ from it (a claim
    ``across`` a key reads the variant that differs in that key alone)."""
    kinds = {s: kind_of(s, sc) for s, sc in scenes.items()}
    primary = {kinds[p]: p for p in primary_scenes(kinds)}
    out = {}
    for s, sc in scenes.items():
        base = primary[kinds[s]]
        if s == base:
            continue
        keys = (set(sc) | set(scenes[base])) - set(DESCRIPTIVE_KEYS)
        out[s] = {
            "kind": kinds[s],
            "primary": base,
            "differs": sorted(k for k in keys if sc.get(k) != scenes[base].get(k)),
        }
    return out


def scene_figures(kinds: dict[str, str]) -> list[str]:
    """Every figure the scenes {scene: kind} draw, relative to results/: each kind's row, its joint
    figures in its primary scene only (they show every scene already)."""
    primary = set(primary_scenes(kinds))
    return [
        f"{s}/{f}"
        for s, k in kinds.items()
        for f in SCENE_KINDS[k].figures
        if s in primary or f not in SCENE_KINDS[k].joint_figures
    ]


if __name__ == "__main__":
    print(figure_table())
