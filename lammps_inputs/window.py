"""A moving window around the pulse: simulate only the particles the pulse touches.

Driven through the LAMMPS Python API (lammps_inputs.lammps_api) in chunks of steps, in
reduced units k = m = d = 1 (omega = 1; v0 is a parameter, results are in v0 and 1/omega):

* **Ahead** of the pulse, particles at rest are created before the precursor reaches
  them.  The precursor's edge is where |v| has fallen to ``tolerance`` of the crest; it
  moves at most at the largest group velocity of the chain, omega d, so a window that
  ends one chunk length (plus 2 particles) beyond the edge at every pass never lets an
  amplitude above the tolerance reach its free end, whose reflection is then below the
  tolerance too.  ``ahead`` adds optional Airy lengths (t/8)^(1/3) of safety: beyond its
  first lobes the precursor decays like Ai(s) ~ exp(-2/3 s^(3/2)).  The effect of each
  margin on the rebound velocities stays below tolerance x crest (docs/window.md; against
  the full chain in tests/test_window.py).
* **Behind** it, a particle is retired once (i) it is out of contact with the particle
  ahead, (ii) it stands ``behind`` Airy lengths behind the rear (0 by default), and (iii)
  the pair cannot meet again in a way that matters: it separates, or its gap cannot close
  before the run ends at the present speeds, or it closes slower than ``swap_tolerance``
  times the particle's speed.  No margin behind the rear is needed: the particle ahead
  is still pushed back by the pulse, but v(n) increases with n (Eq. 40), so it ends
  faster than the one retired behind it.  The last case of (iii) is real: far behind the
  pulse neighbours leave with velocities that differ by less than Verlet's own error, so
  a strict "separating" rule stalls the window (see SWAP_FLOOR).  Two equal masses that meet
  through a linear contact exchange their velocities, so a neglected meeting changes
  each record by the closing speed, below swap_tolerance of it.
* On retirement the particle's velocity, position and time are recorded exactly (it is
  ballistic from then on, so this is its whole future), and its detachment time as the
  bracket (lo, hi]: lo is the last step at which LAMMPS saw one of its contacts
  compressed (a nonzero force on it, sampled every ``detach_resolution`` (1/omega by
  default) by fix store/state), hi = lo + that interval.  Sampling every step would make
  it exact to one step at several times the cost of a step (docs/window.md).
* The window is re-centred by whole spacings (exact in float64) so that absolute
  positions stay below a few 10^3 d whatever omega t: the round-off of the contact
  force stays that of small positions instead of growing with omega t.

The contact model is pair harmonic/cut (no bonds to re-wire when atoms come and go).
LAMMPS is set up for a window whose atoms come and go at every chunk: atom ids grow to
omega t, so the id map is a hash (an array map is as long as the largest id and is
rebuilt at every creation and deletion); neighbour bins are wide (few bins to clear at
each chunk's rebuild) and the lists are rebuilt on a clock set by v0 instead of a
displacement check at every step (lammps_inputs.chain.neighbour_rebuild_steps); thermo
prints the step only, LAMMPS times the loop alone and atoms are not sorted (none of it is
read).  docs/speed.md gives the measured cost of each part.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from theory import pulse

from .chain import pair_contact

#: Below this fraction of the crest the edge detector sees the window's own free end,
#: which reflects the precursor it truncates (far below it the window runs away:
#: docs/window.md).  A factor 10 below the default 1e-6 is allowed.
MIN_TOLERANCE = 1e-7
#: The precursor left out ahead must stay below this share of the crest (right-open).
MAX_TOLERANCE = 1e-2
#: The extra Airy lengths kept ahead of the precursor's edge and behind the rear: at most this.
MAX_MARGIN = 20
#: Width of the window's neighbour bins, in d: a few particles per bin (bench/window.py
#: prints the set-up cost per chunk).
NEIGHBOUR_BIN = 8.0
#: Re-centre the window once its first particle is this far (in d) from the origin.
RECENTRE_AT = 1000.0
#: The window may hold at most this many Airy lengths plus WINDOW_SLACK particles;
#: more means the retirement rule stalled (a bug or a margin that cannot be met).
WINDOW_AIRY_LENGTHS = 60.0
WINDOW_SLACK = 200
#: Verlet scatters the rebound velocities of neighbours by an amount that, relative to
#: their value, grows with n: Verlet's absolute error is set by the pulse while v(n) falls
#: as n^(-5/6) (docs/window.md gives the measured scatter).  Far behind the pulse the
#: physical velocity difference of neighbours, (5/6) v(n)/n, is far below that scatter, so
#: pairs approach that fast without any physics in it; the swap tolerance must exceed
#: SWAP_FLOOR (omega dt)^2,
#: or the window stalls.  A neglected meeting would exchange two neighbours' records
#: (each by less than the closing speed) and leaves the set of velocities, hence a fit of
#: v(n) over thousands of particles, unchanged to first order.
SWAP_FLOOR = 8.0


class RetiredContactError(RuntimeError):
    """A retired particle would have been touched again: the margin behind was too small."""


class WindowStalledError(RuntimeError):
    """The window grew far beyond the pulse's need: particles behind cannot be retired."""


def airy_length(t: float) -> float:
    """The front's Airy length (theory.pulse.airy_length), the window's unit of margin."""
    return pulse.airy_length(t)


@dataclass
class WindowResult:
    omega_t: float
    omega_dt: float
    wall_s: float
    atom_steps: int
    atoms_max: int
    lammps_s: float = 0.0  #: wall seconds inside LAMMPS's runs (set-up included); the rest is bookkeeping
    chunks: int = 0
    rebound_velocities: list = field(default_factory=list)  #: particles 1, 2, ... in order, v0
    retire_times: list = field(default_factory=list)  #: 1/omega
    retire_positions: list = field(default_factory=list)  #: displacement from the site, v0/omega
    detach_brackets: list = field(default_factory=list)  #: (lo, hi]: the last opening, 1/omega
    peak_velocity: float = 0.0
    forward_momentum: float = 0.0
    atoms_over_time: list = field(default_factory=list)  #: (omega t, atoms)
    samples: list = field(default_factory=list)  #: dicts, one per sample time
    final_ids: list = field(default_factory=list)  #: particles alive at the end
    final_displacement: list = field(default_factory=list)  #: v0/omega
    final_velocity: list = field(default_factory=list)  #: v0
    recontacts_neglected: int = 0
    max_swap_ratio: float = 0.0  #: largest closing/|v| accepted
    approaching_retired: int = 0  #: retired pairs that still close
    swap_tolerance: float = 0.0
    lammps_version: str = ""


def check_retired(
    last_retired, x_first: float, v_first: float, t: float, n_retired: int, behind: float, swap_tolerance: float
) -> bool:
    """Raise if the first live particle has reached the newest retired one and matters.

    last_retired: (position, velocity, retirement time) of that particle, which moves ballistically.
    Returns True when the two met at a closing speed within swap_tolerance (neglected).
    """
    if last_retired is None:
        return False
    gap = x_first - (last_retired[0] + last_retired[1] * (t - last_retired[2])) - 1.0
    if gap > 0:
        return False
    closing = last_retired[1] - v_first
    if closing <= swap_tolerance * abs(last_retired[1]):
        return True
    raise RetiredContactError(
        f"particle {n_retired} was retired at omega t = {last_retired[2]:g} but particle "
        f"{n_retired + 1} reaches it at omega t = {t:g} (gap {gap:.3g}, closing at "
        f"{closing:.3g}, {closing / abs(last_retired[1]):.3g} of its speed, more than "
        f"swap_tolerance = {swap_tolerance:g}): behind = {behind} Airy lengths is "
        f"too small a margin"
    )


def retirable(ids, gap, closing, ratio, before: float, remaining: float, swap_tolerance: float) -> int:
    """How many particles, from the back, the rule retires now.

    A particle goes when it stands before ``before`` (the rear less the margin), is out of
    contact with the one ahead (gap > 0), and the pair separates, cannot close within
    ``remaining`` at its present speeds, or closes slower than ``swap_tolerance`` of its
    speed (``ratio``); the first particle that fails stops the count.
    """
    ok = (ids[:-1] < before) & (gap > 0) & ((closing <= 0) | (gap > closing * remaining) | (ratio <= swap_tolerance))
    bad = np.flatnonzero(~ok)
    return int(bad[0]) if bad.size else len(ok)


def check_retired_pairs(ids, gap, closing, v, t: float, omega_t: float, swap_tolerance: float) -> None:
    """Raise if two neighbours about to be retired would meet before the run ends and matter.

    ids, gap, closing, v: the particles retired now (and the newest retired before them),
    the gaps and closing speeds of their pairs, their velocities (lj units, omega = 1).
    """
    meets = (closing > 0) & (gap <= closing * (omega_t - t)) & (closing > swap_tolerance * np.abs(v))
    if meets.any():
        i = int(np.flatnonzero(meets)[0])
        raise RetiredContactError(
            f"particles {int(ids[i])} and {int(ids[i]) + 1}, retired at omega t = {t:g}, would meet again at "
            f"omega t = {t + gap[i] / closing[i]:g} < {omega_t:g} (closing at {closing[i] / abs(v[i]):.3g} of "
            f"their speed, more than swap_tolerance = {swap_tolerance:g}): the retirement margin is too small"
        )


def _front_index(v: np.ndarray, level: float) -> int:
    """Index of the last particle moving faster than ``level`` (the precursor's edge)."""
    k = np.flatnonzero(np.abs(v) > level)
    return int(k[-1]) if k.size else 0


def check_window_args(omega_t, omega_dt, tolerance, swap_tolerance, behind, ahead, n_max) -> None:
    """Refuse, before anything runs, margins that cannot meet the tolerance."""
    if not MIN_TOLERANCE <= tolerance < MAX_TOLERANCE:
        raise ValueError(
            f"tolerance = {tolerance!r}: the window cannot meet it; allowed range "
            f"[{MIN_TOLERANCE:g}, {MAX_TOLERANCE:g}) (below {MIN_TOLERANCE:g} of the crest its free "
            f"end's reflection of the truncated precursor dominates)"
        )
    if not 0 < omega_dt < 1:
        raise ValueError(f"omega_dt = {omega_dt!r}: allowed range (0, 1) (velocity Verlet's limit)")
    floor = SWAP_FLOOR * omega_dt**2
    if not floor <= swap_tolerance <= max(0.05, floor):
        raise ValueError(
            f"swap_tolerance = {swap_tolerance!r}: allowed range [{floor:.3g}, "
            f"{max(0.05, floor):.3g}] (the "
            f"relative error a neglected meeting of two retired particles may cause; below "
            f"{SWAP_FLOOR:g} (omega dt)^2 Verlet's own scatter of the rebound velocities at "
            f"omega_dt = {omega_dt:g} stalls the window)"
        )
    if not 0.0 <= behind <= MAX_MARGIN:
        raise ValueError(
            f"behind = {behind!r} Airy lengths: allowed range [0, {MAX_MARGIN:g}] (an extra distance "
            f"behind the pulse's rear before a particle may retire)"
        )
    if not 0.0 <= ahead <= MAX_MARGIN:
        raise ValueError(
            f"ahead = {ahead!r} Airy lengths: allowed range [0, {MAX_MARGIN:g}] (an extra distance "
            f"beyond the precursor's edge and what it crosses in a chunk)"
        )
    if not omega_t > 0:
        raise ValueError(f"omega_t = {omega_t!r}: allowed range (0, inf)")
    if n_max is not None and n_max < 2:
        raise ValueError(f"n_max = {n_max!r}: allowed range [2, inf)")


def run_window(
    omega_t: float,
    omega_dt: float = 0.01,
    v0: float = 0.01,
    chunk: float = 5.0,
    tolerance: float = 1e-6,
    ahead: float = 0.0,
    behind: float = 0.0,
    n_max: int | None = None,
    initial: int = 40,
    samples=(),
    sampler=None,
    progress=None,
    swap_tolerance: float | None = None,
    retire: bool = True,
    horizon: float | None = None,
    detach_resolution: float = 1.0,
) -> WindowResult:
    """Run the window to omega*t = omega_t.  n_max: a finite chain of n_max particles.

    ``tolerance``: the precursor amplitude, relative to the crest, that may be left out.
    ``samples``: times at which ``sampler(t, ids, u, v)`` measures the pulse (ids the particle
    numbers, u the displacements in v0/omega, v the velocities in v0; the caller's function,
    analysis.observables.window_sampler.window_sample in the workflow, returns a dict).  ``chunk``: the
    shortest time between two bookkeeping passes; it grows as one Airy length.
    ``retire=False`` keeps every particle (the same run without the window behind).
    ``progress``: called with a line of text every half decade of omega t (``progress_line``).
    ``swap_tolerance``: default SWAP_FLOOR (omega dt)^2, the integrator's own scatter.
    ``horizon``: until when a retired pair must stay apart at its present speeds (default
    omega_t; a shorter one is a margin too small, which the driver's checks catch).
    ``detach_resolution``: time (1/omega) between LAMMPS's samples of each particle's
    contact, the width of the detachment brackets (its cost: docs/window.md).
    """
    horizon = omega_t if horizon is None else horizon
    if swap_tolerance is None:
        swap_tolerance = SWAP_FLOOR * omega_dt**2
    check_window_args(omega_t, omega_dt, tolerance, swap_tolerance, behind, ahead, n_max)
    if len(samples) and sampler is None:
        raise ValueError("samples need a sampler: the function that reads the pulse at each sample time")
    w = _Window(omega_t, omega_dt, v0, n_max, initial, retire, swap_tolerance, detach_resolution)
    total_steps = int(math.ceil(omega_t / omega_dt - 1e-9))
    sample_steps = sorted({min(total_steps, int(round(s / omega_dt))) for s in samples if s > 0})
    wall0 = time.perf_counter()
    next_report = 10.0
    try:
        while w.done < total_steps:
            t = w.run_chunk(_chunk_end(w.done, total_steps, omega_dt, chunk, sample_steps))
            if progress and t >= next_report:
                progress(progress_line(t, omega_t, w.natoms, w.res.atom_steps, time.perf_counter() - wall0))
                next_report *= 10**0.5
            order, ids, x, v = w.chain_state(w.natoms)
            if w.done in sample_steps:
                w.res.samples.append(sampler(t, ids, (x - (ids - 1)) / v0, v / v0))
            w.grow_ahead(t, ids, v, tolerance, ahead, chunk)
            if retire:
                w.retire_behind(t, order, ids, x, v, behind, horizon)
                w.recentre(x)
            w.res.atoms_max = max(w.res.atoms_max, w.lmp.get_natoms())
            w.res.atoms_over_time.append((t, w.lmp.get_natoms()))
    except Exception:
        w.lmp.close()
        raise
    w.res.wall_s = time.perf_counter() - wall0
    return w.finish()


def progress_line(t: float, omega_t: float, atoms: int, atom_steps: int, wall_s: float) -> str:
    """Where a window run stands: the time reached, the atoms held, the throughput and the time
    left, from its cost growing as (omega t)^(4/3) (atoms ~ one Airy length, (omega t)^(1/3))."""
    rate = atom_steps / max(wall_s, 1e-9)
    left = atom_steps * ((omega_t / t) ** (4 / 3) - 1.0) / rate
    return (
        f"window: omega t = {t:.4g} of {omega_t:.4g}, {atoms} atoms, {rate:.3g} atom-steps/s, about {left:.0f} s left"
    )


def _chunk_end(done: int, total_steps: int, omega_dt: float, chunk: float, sample_steps) -> int:
    """The step the next chunk runs to: one chunk of max(chunk, one Airy length), cut at the
    next sample time and at the end."""
    n = max(1, int(round(max(chunk, airy_length(done * omega_dt)) / omega_dt)))
    target = min(done + n, total_steps)
    nxt = [s for s in sample_steps if s > done]
    return nxt[0] if nxt and nxt[0] < target else target


def window_box(lo: float, hi: float, omega_dt: float, v0: float) -> str:
    """LAMMPS commands of the window's empty box, lo..hi along the chain, with the contact and
    the integrator (reduced units, k = m = d = 1).  LAMMPS times the loop alone (``timer loop``):
    its timers' calls at every step would cost more than the step of a small window's atoms."""
    return f"""
units           lj
dimension       3
boundary        f f f
atom_style      atomic
atom_modify     map hash sort 0 0.0
region          box block {lo} {hi} -0.5 0.5 -0.5 0.5
create_box      1 box
mass            1 1.0
{pair_contact(1.0, 1.0, v0 * omega_dt, binsize=NEIGHBOUR_BIN)}fix             integrate all nve
timestep        {omega_dt}
thermo_style    custom step
timer           loop
"""


def sampling_steps(detach_resolution: float, omega_dt: float) -> int:
    """Steps between LAMMPS's samples of each particle's contact (the detachment brackets' width)."""
    return max(1, int(round(detach_resolution / omega_dt)))


def contact_sampling(every: int) -> str:
    """Each particle's last contact, sampled inside LAMMPS every ``every`` steps (fix
    last_contact): a particle feels a force exactly while one of its contacts is compressed, and
    a contact force is never zero in compression (2K (rc - r) > 0).  Its two contact forces would
    cancel only if its two overlaps were equal to the last bit.  Reading the force, which every
    step computes anyway, spares a per-atom energy tally and its averaging fix; tests compare
    the brackets with the exact solver's detachment times."""
    return f"""
variable        last_contact atom ternary(fx!=0.0,time,f_last_contact)
fix             last_contact all store/state {every} v_last_contact
"""


class _Window:
    """The LAMMPS instance of one window run and its bookkeeping: which particles exist, where
    the origin of the positions is, and what has been recorded of the retired ones."""

    def __init__(self, omega_t, omega_dt, v0, n_max, initial, retire, swap_tolerance, detach_resolution):
        from .lammps_api import lammps

        self.omega_t, self.omega_dt, self.v0, self.n_max = omega_t, omega_dt, v0, n_max
        self.swap_tolerance = swap_tolerance
        self.detach_every = sampling_steps(detach_resolution, omega_dt)
        self.lmp = lammps(cmdargs=["-screen", "none", "-log", "none"])
        self.id_type = self.lmp.extract_atom_datatype("id")  # 32 or 64 bits, as LAMMPS was built
        hi = 3 * RECENTRE_AT + WINDOW_AIRY_LENGTHS * airy_length(omega_t) + WINDOW_SLACK
        if not retire:
            hi = max(hi, (n_max or omega_t + 100.0) + 2 * RECENTRE_AT)
        n0 = min(initial, n_max) if n_max else initial
        self.lmp.commands_string(window_box(-RECENTRE_AT, hi, omega_dt, v0))
        self.origin = 0  # true position = LAMMPS position + origin (whole spacings)
        self.create(1, n0)
        self.lmp.command("group impactor id 1")
        self.lmp.command(f"velocity impactor set {v0} 0.0 0.0 units box")
        self.next_id = n0 + 1
        self.res = WindowResult(
            omega_t=omega_t,
            omega_dt=omega_dt,
            wall_s=0.0,
            atom_steps=0,
            atoms_max=n0,
            lammps_version=str(self.lmp.version()),
            swap_tolerance=swap_tolerance,
        )
        self.lmp.commands_string(contact_sampling(self.detach_every))
        self.done, self.last_retired, self.changed, self.natoms = 0, None, True, n0

    def chain_state(self, natoms: int):
        """LAMMPS's local order, and ids, true x positions and velocities sorted along the chain
        (types and sizes passed, so that each read is one call into LAMMPS)."""
        from lammps.constants import LAMMPS_DOUBLE_2D  # here, so that the window's limits load without LAMMPS

        read = self.lmp.numpy.extract_atom
        ids = read("id", self.id_type, natoms, 1)
        order = np.argsort(ids)
        x = read("x", LAMMPS_DOUBLE_2D, natoms, 3)[order, 0] + self.origin
        v = read("v", LAMMPS_DOUBLE_2D, natoms, 3)[order, 0]
        return order, ids[order], x, v

    def create(self, first: int, last: int) -> None:
        """Resting particles first..last on their lattice sites."""
        ids_new = list(range(first, last + 1))
        xs = np.zeros(3 * len(ids_new))
        xs[0::3] = np.asarray(ids_new, float) - 1.0 - self.origin
        self.lmp.create_atoms(len(ids_new), ids_new, [1] * len(ids_new), xs.tolist())

    def run_chunk(self, target: int) -> float:
        """Run to step ``target``; returns omega t."""
        n = target - self.done
        self.natoms = self.lmp.get_natoms()
        # Atoms created or deleted since the last chunk need LAMMPS's setup (neighbour lists).
        t0 = time.perf_counter()
        self.lmp.command(f"run {n} pre {'yes' if self.changed else 'no'} post no")
        self.res.lammps_s += time.perf_counter() - t0
        self.res.chunks += 1
        self.changed = False
        self.res.atom_steps += n * self.natoms
        self.done += n
        return self.done * self.omega_dt

    def grow_ahead(self, t, ids, v, tolerance, ahead, chunk) -> None:
        """Keep ``ahead`` Airy lengths of resting particles beyond the precursor's edge, plus
        what the front crosses before the next pass (one particle per 1/omega)."""
        airy = airy_length(t)
        edge = ids[_front_index(v / self.v0, tolerance * max(v.max() / self.v0, 1e-300))]
        span = max(chunk, airy_length(t + airy))  # the next chunk's length
        want = int(math.ceil(edge + ahead * airy + span)) + 2
        if self.n_max:
            want = min(want, self.n_max)
        if want >= self.next_id:
            self.create(self.next_id, want)
            self.next_id = want + 1
            self.changed = True

    def retire_behind(self, t, order, ids, x, v, behind, horizon) -> None:
        """Retire from the back while the rule allows (``retirable``), record the retired
        particles, and stop a window that grows beyond its bound."""
        res, airy = self.res, airy_length(t)
        gap = x[1:] - x[:-1] - 1.0
        met = check_retired(self.last_retired, x[0], v[0], t, len(res.rebound_velocities), behind, self.swap_tolerance)
        if met:
            res.recontacts_neglected += 1
            self.last_retired = None
        crest = int(np.argmax(v))
        below = np.flatnonzero(v[:crest] <= 0)
        rear_id = ids[below[-1]] if below.size else ids[0]
        closing = v[:-1] - v[1:]  # > 0: the gap shrinks
        ratio = np.where(closing > 0, closing / np.maximum(np.abs(v[:-1]), 1e-300), 0.0)
        count = retirable(ids, gap, closing, ratio, rear_id - behind * airy, horizon - t, self.swap_tolerance)
        if count:
            self._record_retired(t, order, ids, x, v, gap, closing, ratio, count)
        live = self.lmp.get_natoms()
        if live > WINDOW_AIRY_LENGTHS * airy + WINDOW_SLACK:
            i = min(count, gap.size - 1)
            raise WindowStalledError(
                f"the window holds {live} particles at omega t = {t:g}, more than "
                f"{WINDOW_AIRY_LENGTHS:g} Airy lengths + {WINDOW_SLACK}: particle {int(ids[i])} cannot be "
                f"retired (gap {gap[i]:.3g}, closing {closing[i]:.3g}, rear at {rear_id})"
            )

    def _record_retired(self, t, order, ids, x, v, gap, closing, ratio, count) -> None:
        res, v0, last = self.res, self.v0, count - 1
        check_retired_pairs(ids[:count], gap[:count], closing[:count], v[:count], t, self.omega_t, self.swap_tolerance)
        self.last_retired = (x[last], v[last], t)  # the newest retired particle, moving ballistically
        res.max_swap_ratio = max(res.max_swap_ratio, float(ratio[:count].max()))
        res.approaching_retired += int(np.count_nonzero(closing[:count] > 0))
        res.rebound_velocities += (v[:count] / v0).tolist()
        res.retire_times += [t] * count
        res.retire_positions += ((x[:count] - (ids[:count] - 1)) / v0).tolist()
        touched = np.asarray(self.lmp.numpy.extract_fix("last_contact", 1, 1))[order[:count]]
        lo = np.minimum(touched, t)
        res.detach_brackets += list(zip(lo.tolist(), np.minimum(lo + self.detach_every * self.omega_dt, t).tolist()))
        self.lmp.commands_list(
            [
                f"group gone id {int(ids[0])}:{int(ids[last])}",
                "delete_atoms group gone compress no",
                "group gone delete",
            ]
        )
        self.changed = True

    def recentre(self, x) -> None:
        """Shift every position by whole spacings (exact in float64) once the window is
        RECENTRE_AT from the origin, so round-off stays that of small positions."""
        if x[0] - self.origin > RECENTRE_AT:
            shift = int(math.floor(x[0] - self.origin)) - 10
            self.lmp.command(f"displace_atoms all move {-shift} 0 0 units box")
            self.origin += shift
            self.changed = True

    def finish(self) -> WindowResult:
        """The final window's state into the result; LAMMPS closed."""
        _, ids, x, v = self.chain_state(self.lmp.get_natoms())
        v = v / self.v0
        self.lmp.close()
        res = self.res
        res.final_ids = ids.tolist()
        res.final_displacement = ((x - (ids - 1)) / self.v0).tolist()
        res.final_velocity = v.tolist()
        res.peak_velocity = float(v.max())
        res.forward_momentum = float(v[v > 0].sum())
        return res
