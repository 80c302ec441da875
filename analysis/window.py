"""A moving window around the pulse: simulate only the particles the pulse touches.

Driven through the LAMMPS Python API (analysis.lammps_api) in chunks of steps:

* ahead of the pulse, particles at rest are created before the precursor reaches them:
  the window always extends ``ahead`` Airy lengths (t/8)^(1/3) beyond the point where
  the precursor has fallen to ``tolerance`` of the crest.  Beyond its first lobes the
  harmonic chain's precursor decays like Ai(s) ~ exp(-2/3 s^(3/2)), faster than any
  exponential, so each further Airy length divides it by more than e^2;
* behind it, a particle is retired once it is out of contact, its gap to the one ahead
  cannot close before the run ends (far behind the pulse neighbours drift at equal
  velocities to 1e-8 v0, so "moving apart" alone would stall the window), and it stands
  at least ``behind`` Airy lengths behind the rear (2 by default: measured, no retired
  particle is reached again and the velocities match the full chain to 1e-9),
  where the pulse can no longer push the particle ahead of it back.  Its final velocity
  and its retirement time are recorded; it moves ballistically from then on.

Units: scene values in lj units as elsewhere; results in v0 and 1/omega.  The contact
model is pair harmonic/cut (no bonds to re-wire when atoms come and go).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

#: Below this fraction of the crest the edge detector sees the window's own free end,
#: which reflects the precursor it truncates (measured at omega t = 1000: 1e-6 and 1e-4 keep
#: the error below the tolerance; 1e-8 gave 1.2e-7 once; 3e-9 lets the window run away
#: and spoils the rebound velocities by 2e-4).  A factor 10 below 1e-6 is allowed.
MIN_TOLERANCE = 1e-7


class RetiredContactError(RuntimeError):
    """A retired particle would have been touched again: the margin behind was too small."""


@dataclass
class WindowResult:
    omega_t: float
    omega_dt: float
    wall_s: float
    atom_steps: int
    atoms_max: int
    rebound_velocities: list = field(default_factory=list)  #: particles 1, 2, ... in order, v0
    retire_times: list = field(default_factory=list)
    peak_velocity: float = 0.0
    forward_momentum: float = 0.0
    atoms_over_time: list = field(default_factory=list)  #: (omega t, atoms)


def check_retired(ghost, x_first: float, t: float, d: float, n_retired: int, behind: float) -> None:
    """Raise if the first live particle has reached the newest retired one.

    ghost: (position, velocity, retirement time) of that particle, which moves ballistically.
    """
    if ghost is None:
        return
    gap = x_first - (ghost[0] + ghost[1] * (t - ghost[2])) - d
    if gap <= 0:
        raise RetiredContactError(f"particle {n_retired} was retired at omega t = {ghost[2]:g} but particle "
                                  f"{n_retired + 1} reaches it at omega t = {t:g} (gap {gap:.3g}): "
                                  f"behind = {behind} Airy lengths is too small a margin")


def _front_index(v: np.ndarray, level: float) -> int:
    """Index of the last particle moving faster than ``level`` (the precursor's edge)."""
    k = np.flatnonzero(np.abs(v) > level)
    return int(k[-1]) if k.size else 0


def run_window(omega_t: float, omega_dt: float = 0.01, v0: float = 0.01, chunk: float = 5.0,
               tolerance: float = 1e-6, ahead: float = 2.0, behind: float = 2.0,
               n_max: int | None = None, initial: int = 40) -> WindowResult:
    """Run the window to omega*t = omega_t.  n_max: a finite chain of n_max particles.

    ``tolerance``: the precursor amplitude, relative to the crest, that may be left out.
    """
    if not MIN_TOLERANCE <= tolerance < 1e-2:
        raise ValueError(f"tolerance = {tolerance!r}: the window cannot meet it; allowed range "
                         f"[{MIN_TOLERANCE:g}, 0.01) (below {MIN_TOLERANCE:g} of the crest its free "
                         f"end's reflection of the truncated precursor dominates)")
    if not 0 < omega_dt < 1:
        raise ValueError(f"omega_dt = {omega_dt!r}: allowed range (0, 1) (velocity Verlet's limit)")
    from .lammps_api import lammps

    d, k, m = 1.0, 1.0, 1.0
    dt = omega_dt
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none"])
    span = (omega_t + 100.0) * 2.0
    n0 = min(initial, n_max) if n_max else initial
    lmp.commands_string(f"""
units           lj
dimension       3
boundary        f f f
atom_style      atomic
atom_modify     map array
region          box block {-span} {span} -0.5 0.5 -0.5 0.5
create_box      1 box
mass            1 {m}
pair_style      harmonic/cut
pair_coeff      * * {k / 2} {d}
neighbor        0.3 nsq
neigh_modify    every 1 delay 0 check yes
fix             integrate all nve
timestep        {dt}
""")
    for i in range(n0):
        lmp.command(f"create_atoms 1 single {i * d} 0.0 0.0 units box")
    lmp.command("group impactor id 1")
    lmp.command(f"velocity impactor set {v0} 0.0 0.0 units box")
    next_id = n0 + 1
    retired_v, retired_t = [], []
    atoms_max, atom_steps = n0, 0
    steps_per_chunk = max(1, int(round(chunk / omega_dt)))
    total_steps = int(math.ceil(omega_t / omega_dt - 1e-9))
    done = 0
    over_time = []
    ghost = None
    changed = True
    wall0 = time.perf_counter()
    while done < total_steps:
        n = min(steps_per_chunk, total_steps - done)
        natoms = lmp.get_natoms()
        # Atoms created or deleted since the last chunk need LAMMPS's setup (neighbour lists).
        lmp.command(f"run {n} pre {'yes' if changed else 'no'} post no")
        changed = False
        atom_steps += n * natoms
        done += n
        t = done * omega_dt
        ids = np.asarray(lmp.numpy.extract_atom("id")[:natoms]).copy()
        x = np.asarray(lmp.numpy.extract_atom("x")[:natoms, 0]).copy()
        v = np.asarray(lmp.numpy.extract_atom("v")[:natoms, 0]).copy()
        order = np.argsort(ids)
        ids, x, v = ids[order], x[order], v[order]
        airy = (max(t, 1.0) / 8.0) ** (1.0 / 3.0)
        # Ahead: the precursor's edge is where |v| falls to `tolerance` of the crest; keep
        # `ahead` Airy lengths of resting particles beyond it, plus what the front crosses
        # in a chunk (one particle per 1/omega).
        edge = ids[_front_index(v / v0, tolerance * max(v.max() / v0, 1e-300))]
        want = int(math.ceil(edge + ahead * airy + chunk * 1.5))
        if n_max:
            want = min(want, n_max)
        new = list(range(next_id, want + 1))
        for j in new:
            lmp.command(f"create_atoms 1 single {(j - 1) * d} 0.0 0.0 units box")
        next_id += len(new)
        changed |= bool(new)
        # Behind: retire from the back while the rule allows.
        crest = int(np.argmax(v))
        below = np.flatnonzero(v[:crest] <= 0)
        rear_id = ids[below[-1]] if below.size else ids[0]
        retire = []
        for i in range(len(ids) - 1):
            gap = x[i + 1] - x[i] - d
            closing = v[i] - v[i + 1]  # > 0: the gap shrinks (omega = 1 here)
            safe = closing <= 0 or gap > closing * (omega_t - t)  # cannot close before the run ends
            if ids[i] < rear_id - behind * airy and gap > 0 and safe:
                retire.append(i)
            else:
                break
        try:
            check_retired(ghost, x[0], t, d, len(retired_v), behind)
        except RetiredContactError:
            lmp.close()
            raise
        if retire:
            last = retire[-1]
            ghost = (x[last], v[last], t)  # the newest retired particle, moving ballistically
            retired_v += (v[: last + 1] / v0).tolist()
            retired_t += [t] * (last + 1)
            lmp.command(f"group gone id {int(ids[0])}:{int(ids[last])}")
            lmp.command("delete_atoms group gone compress no")
            lmp.command("group gone delete")
            changed = True
        atoms_max = max(atoms_max, lmp.get_natoms())
        over_time.append((t, lmp.get_natoms()))
    natoms = lmp.get_natoms()
    v = np.asarray(lmp.numpy.extract_atom("v")[:natoms, 0]).copy() / v0
    wall = time.perf_counter() - wall0
    lmp.close()
    return WindowResult(omega_t=omega_t, omega_dt=omega_dt, wall_s=wall, atom_steps=atom_steps,
                        atoms_max=atoms_max, rebound_velocities=retired_v, retire_times=retired_t,
                        peak_velocity=float(v.max()), forward_momentum=float(v[v > 0].sum()),
                        atoms_over_time=over_time)
