"""A moving window around the pulse: simulate only the particles the pulse touches.

Driven through the LAMMPS Python API (analysis.lammps_api) in chunks of steps:

* ahead of the pulse, particles at rest are created before the precursor reaches them:
  the window always extends ``ahead`` Airy lengths (t/8)^(1/3) beyond the front
  (Eq. 34); the harmonic chain's precursor decays like Ai(s) there, so 6 lengths leave
  less than 1e-5 of the crest out (analysis.scenes.PRECURSOR_AIRY_LENGTHS);
* behind it, a particle is retired once it is out of contact, moves away from the one
  ahead (v_i <= v_{i+1}), and stands at least ``behind`` Airy lengths behind the rear,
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

from .scenes import PRECURSOR_AIRY_LENGTHS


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
    back: tuple = ()  #: ids, gaps and velocities (v0) of the last live particles at the back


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
               ahead: float = PRECURSOR_AIRY_LENGTHS, behind: float = 6.0, n_max: int | None = None,
               initial: int = 40) -> WindowResult:
    """Run the window to omega*t = omega_t.  n_max: a finite chain of n_max particles."""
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
    wall0 = time.perf_counter()
    while done < total_steps:
        n = min(steps_per_chunk, total_steps - done)
        natoms = lmp.get_natoms()
        lmp.command(f"run {n} pre {'yes' if done == 0 else 'no'} post no")
        atom_steps += n * natoms
        done += n
        t = done * omega_dt
        ids = np.asarray(lmp.numpy.extract_atom("id")[:natoms]).copy()
        x = np.asarray(lmp.numpy.extract_atom("x")[:natoms, 0]).copy()
        v = np.asarray(lmp.numpy.extract_atom("v")[:natoms, 0]).copy()
        order = np.argsort(ids)
        ids, x, v = ids[order], x[order], v[order]
        airy = (max(t, 1.0) / 8.0) ** (1.0 / 3.0)
        # Ahead: keep `ahead` Airy lengths of resting particles beyond the precursor's edge.
        edge = ids[_front_index(v / v0, 1e-9)]
        want = int(math.ceil(edge + ahead * airy + chunk * 1.5))
        if n_max:
            want = min(want, n_max)
        new = list(range(next_id, want + 1))
        for j in new:
            lmp.command(f"create_atoms 1 single {(j - 1) * d} 0.0 0.0 units box")
        next_id += len(new)
        # Behind: retire from the back while the rule allows.
        crest = int(np.argmax(v))
        below = np.flatnonzero(v[:crest] <= 0)
        rear_id = ids[below[-1]] if below.size else ids[0]
        retire = []
        for i in range(len(ids) - 1):
            gap = x[i + 1] - x[i] - d
            if ids[i] < rear_id - behind * airy and gap > 0 and v[i] <= v[i + 1]:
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
        atoms_max = max(atoms_max, lmp.get_natoms())
        over_time.append((t, lmp.get_natoms()))
    natoms = lmp.get_natoms()
    v = np.asarray(lmp.numpy.extract_atom("v")[:natoms, 0]).copy() / v0
    back = (ids[:6].tolist(), (x[1:7] - x[:6] - d).tolist(), (v[:6]).tolist())
    wall = time.perf_counter() - wall0
    lmp.close()
    return WindowResult(omega_t=omega_t, omega_dt=omega_dt, wall_s=wall, atom_steps=atom_steps,
                        atoms_max=atoms_max, rebound_velocities=retired_v, retire_times=retired_t,
                        peak_velocity=float(v.max()), forward_momentum=float(v[v > 0].sum()),
                        atoms_over_time=over_time, back=back)
