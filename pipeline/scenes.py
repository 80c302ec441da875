"""Scene kinds: what each scene runs, and the quantities from theory its checks need.

A scene is one figure or table of the paper.  Its config gives one chain length ``n`` or
a list of them; every length runs at omega*dt and 2*omega*dt (SPACINGS).  The lengths a
claim needs (the pulse front, the fly-off's shortest chain, the error of sampled frames)
are computed here from theory; pipeline/config.py turns them into refusals.
"""

from __future__ import annotations

import math

import numpy as np

from analysis.observables import FIRST_TIME, contact_opening_time, last_velocity_at_t_star
from analysis.steps import SPACINGS  # noqa: F401 (the runs of every scene: dt and 2 dt; re-exported)
from theory import pulse
from theory.exact import solve_chain
from theory.profile import initial_pulse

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


def frame_interpolation_error(n: int, frame_interval: float, t_end: float) -> float:
    """Largest error of the frame-interpolated observables (t*, particle 2's detachment, eta_n(t*))
    when the exact n-chain is sampled every ``frame_interval``, as a run's frames would be."""
    # The observables all happen before the last detachment: sampling beyond it adds nothing
    # (and a long run's frames would not fit in memory).
    t_end = min(t_end, solve_chain(n).last_detachment + 1.0)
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
