"""Scene kinds: what each scene runs and what its claims require of the run.

A scene is one figure or table of the paper.  Its config gives one chain length ``n`` or
a list of them; every length runs at omega*dt and 2*omega*dt.  The requirements here
are computed from theory (detachment times, the pulse front), so that a config that
cannot support its claims is refused before anything runs.
"""

from __future__ import annotations

import math

import numpy as np

from analysis.observables import FIRST_TIME, contact_opening_time, last_velocity_at_t_star
from theory import pulse
from theory.exact import solve_chain
from theory.profile import initial_pulse
from theory.registry import claims, exact_chain

from .problems import Problem

#: The runs of every scene: at its own step, and at twice it for the error estimate.
SPACINGS = {"dt": 1, "2dt": 2}
#: Airy length of the front, (t/8)^(1/3) for the dispersion q - q^3/24; the precursor
#: beyond the front falls below 1e-5 of the crest within 6 Airy lengths (Ai(6)/Ai(0)).
PRECURSOR_AIRY_LENGTHS = 6.0


def chain_lengths(scene: dict) -> list[int]:
    n = scene["n"]
    return sorted(n) if isinstance(n, list) else [n]


def run_length(kind: str, scene: dict, n: int) -> float:
    """omega*t_end of the run of an n-chain: flyoff runs scale with n, the others are fixed."""
    if kind == "flyoff":
        return n + scene["run_beyond"] * n ** (1.0 / 3.0)
    return scene["omega_t_end"]


def front_position(t: float) -> float:
    """Where the pulse front stands at omega*t (Eq. 34 with the computed coefficients)."""
    return float(pulse.front_position(t))


def rear_position(t: float) -> float:
    """Where the pulse rear stands at omega*t (Eq. 34 with the computed coefficients)."""
    return float(pulse.rear_position(t))


def full_chain_length(t: float) -> int:
    """The smallest chain whose far end the front and its precursor cannot reach by omega*t."""
    return math.ceil(front_position(t) + PRECURSOR_AIRY_LENGTHS * pulse.airy_length(t))


#: Sampling of frames is checked against the claims' printed rounding (5e-5, the finest).
SAMPLED_ROUNDING = 5e-5
#: The share of it the interpolation of sampled frames may take.
SAMPLING_SHARE = 0.5


def sampling_error(n: int, frame_interval: float, t_end: float) -> float:
    """Largest error of the frame-interpolated observables (t*, particle 2's detachment, eta_n(t*))
    when the exact n-chain is sampled every ``frame_interval``, as a run's frames would be."""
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


def requirement_messages(kind: str, key: str, scene: dict) -> list[Problem]:
    """Why a scene's chain or run is too small for its claims (empty when it is enough)."""
    msgs = []
    ids = ", ".join(c["id"] for c in claims() if c.get("scene") == kind)
    lengths = chain_lengths(scene)
    if kind in ("ten_particle", "short_chains"):
        need = max(exact_chain(n).last_detachment for n in lengths) + 1.0
        if scene["omega_t_end"] < need:
            msgs.append(
                Problem(
                    f"{key}.omega_t_end",
                    f"{key}.omega_t_end = {scene['omega_t_end']!r} is too short for the claims "
                    f"{ids}: the last contact of the {max(lengths)}-particle chain opens at omega*t = "
                    f"{need - 1.0:.4f} (theory.exact), and the final velocities need one more 1/omega; "
                    f"allowed range [{need:.4f}, inf)",
                )
            )
    if kind in ("ten_particle", "short_chains"):
        h = max(scene["frame_interval"], scene["omega_dt"])  # frames come at most once a step
        worst = max((sampling_error(n, h, scene["omega_t_end"]), n) for n in sorted({6, 7, 10} & set(lengths)))
        if worst[0] > SAMPLING_SHARE * SAMPLED_ROUNDING:
            msgs.append(
                Problem(
                    f"{key}.frame_interval",
                    f"{key}.frame_interval = {h!r}: interpolating frames that far apart misses t* and the "
                    f"other frame-read values of the {worst[1]}-particle chain by {worst[0]:.2g} (the exact "
                    f"solution sampled the same way), above {SAMPLING_SHARE:g} of the printed rounding "
                    f"{SAMPLED_ROUNDING:g}; allowed range [omega_dt, {_largest_interval(lengths, scene):.3g}]",
                )
            )
    if kind == "short_chains":
        missing = {6, 7} - set(lengths)
        if missing:
            msgs.append(
                Problem(
                    f"{key}.n", f"{key}.n = {scene['n']!r} lacks {sorted(missing)}: the claims n6.* and n7.* need them"
                )
            )
    if kind == "pulse":
        t_end = scene["omega_t_end"]
        need = full_chain_length(t_end)
        if scene["n"] < need:
            msgs.append(
                Problem(
                    f"{key}.n",
                    f"{key}.n = {scene['n']!r} is too short for a run to omega*t = {t_end!r}: the front "
                    f"reaches {front_position(t_end):.1f} and its precursor needs "
                    f"{PRECURSOR_AIRY_LENGTHS:g} Airy lengths (t/8)^(1/3) more before the far end; "
                    f"allowed range [{need}, inf)",
                )
            )
        lo, hi = scene["fit_range"]
        if not 0 < lo < hi <= t_end:
            msgs.append(
                Problem(
                    f"{key}.fit_range",
                    f"{key}.fit_range = {scene['fit_range']!r}: allowed 0 < lo < hi <= omega_t_end = {t_end!r}",
                )
            )
        times = scene.get("frame_times", [])
        if sum(lo <= t <= hi for t in times) < 3:
            msgs.append(
                Problem(
                    f"{key}.frame_times",
                    f"{key}.frame_times = {times!r}: a power-law fit needs at least 3 frames inside "
                    f"fit_range {scene['fit_range']!r}",
                )
            )
        nlo, nhi = scene["rebound_fit_range"]
        # Particle n has left the pulse once the rear has passed it: n < rear(t_end).
        rear = rear_position(t_end)
        if not 1 <= nlo < nhi < rear:
            msgs.append(
                Problem(
                    f"{key}.rebound_fit_range",
                    f"{key}.rebound_fit_range = {scene['rebound_fit_range']!r}: particles must have been "
                    f"left behind by the pulse, whose rear is at {rear:.1f} at omega*t = {t_end!r}; "
                    f"allowed 1 <= lo < hi < {rear:.1f}",
                )
            )
    if kind == "flyoff" and min(lengths) < flyoff_min_length():
        msgs.append(
            Problem(
                f"{key}.n",
                f"{key}.n = {scene['n']!r}: the {min(lengths)}-particle chain is too short for the claims {ids}: "
                f"the pulse must have formed (omega t >= 10) with its rear past the 7 particles that shape g by "
                f"omega t = N; allowed range [{flyoff_min_length()}, inf)",
            )
        )
    if kind == "flyoff" and len(lengths) < 3:
        msgs.append(
            Problem(
                f"{key}.n", f"{key}.n = {scene['n']!r}: fitting N^(1/3) and N^(-1/6) needs at least 3 chain lengths"
            )
        )
    return msgs


def _largest_interval(lengths, scene) -> float:
    """The largest frame interval, on a grid of halvings from 0.4, that the sampling check accepts."""
    h = 0.4
    while (
        h > 1e-3
        and max(sampling_error(n, h, scene["omega_t_end"]) for n in sorted({6, 7, 10} & set(lengths)))
        > SAMPLING_SHARE * SAMPLED_ROUNDING
    ):
        h /= 2
    return h
