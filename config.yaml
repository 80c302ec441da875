# The default workflow: every scene at standard accuracy (omega*dt = 0.01).
# Units: k, m, d, v0 in LAMMPS lj units; times in units of 1/omega, omega = sqrt(k/m).
# v0/omega = 0.01 d keeps every compression below 1 % of the spacing.
lammps:
  command: lmp

x-material: &material
  k: 1.0
  m: 1.0
  d: 1.0
  v0: 0.01
  omega_dt: 0.01

scenes:
  ten_particle:
    why: >
      Figs. 2-3 and Sec. III are about exactly 10 particles.  The run ends one 1/omega
      after the last contact opens (omega t = 11.07, from theory.exact), so the final
      velocities are ballistic; frames every 0.05/omega resolve t* by Hermite
      interpolation far below the dt^2 error.
    <<: *material
    n: 10
    contact_model: bond
    omega_t_end: 13.0
    frame_interval: 0.05

  short_chains:
    why: >
      Sec. IV and Figs. 4 and 6: t* and the last particle's speed need the 6- and
      7-particle chains, Fig. 4 the chains of 10 to 20.  Each runs until its last
      contact has opened (omega t = 21.5 for N = 20) plus one 1/omega.
    <<: *material
    n: [6, 7, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
    contact_model: pair
    omega_t_end: 23.0
    frame_interval: 0.05

  pulse:
    why: >
      Figs. 7-11 and Eq. 38 follow one pulse.  N = 840 is the smallest chain whose far
      end the front and its precursor (6 Airy lengths, below 1e-5 of the crest) cannot
      reach by omega t = 800, the paper's last time; the paper used N = 1000.  Profiles
      are dumped only at the 10 instants the fits and Fig. 8 need; forward momentum and
      energy are reduced inside LAMMPS every 1/omega.
    <<: *material
    n: 840
    contact_model: pair
    omega_t_end: 800.0
    frame_times: [10, 20, 50, 100, 150, 200, 300, 500, 650, 800]
    thermo_interval: 1.0
    fit_range: [50, 800]
    rebound_fit_range: [20, 600]

  flyoff:
    why: >
      Fig. 12 and Eq. 41: the chains of the paper, N = 200 ... 1000.  Each runs to
      omega t = N + 6 N^(1/3), when the pulse (3.5 N^(1/3) wide) has reached the free end
      and the flying particles have separated; only the first and last frames are dumped.
    <<: *material
    n: [200, 400, 600, 800, 1000]
    contact_model: pair
    run_beyond: 6.0
