# The default workflow: every scene, standard accuracy.
# Units: k, m, d, v0 in LAMMPS lj units; times in units of 1/omega, omega = sqrt(k/m).
lammps:
  command: lmp

scenes:
  ten_particle:
    why: >
      Figs. 2-3 and Sec. III are about exactly 10 particles.  The run ends one 1/omega
      after the last contact opens (omega t = 11.07, from theory.exact), so the final
      velocities are ballistic; frames every 0.05/omega resolve t* by Hermite
      interpolation far below the dt^2 error.  v0/omega = 0.01 d keeps compressions
      tiny against the spacing.
    n: 10
    k: 1.0
    m: 1.0
    d: 1.0
    v0: 0.01
    contact_model: bond
    omega_dt: 0.01
    omega_t_end: 13.0
    frame_interval: 0.05
