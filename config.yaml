# The default workflow: every scene at standard accuracy (omega*dt = 0.01).
# Units: k, m, d, v0 in LAMMPS lj units; times in units of 1/omega, omega = sqrt(k/m).
# v0/omega = 0.01 d keeps every compression below 1 % of the spacing.
lammps:
  command: lmp

# The step of every scene, unless a scene sets its own omega_dt (a frame interval below the
# step is raised to it).  Measured error, verdicts and cost of each preset: make tradeoff,
# results/tradeoff_verdicts.json and the report's "Verdicts at every preset".
preset: standard
presets:
  rough: {omega_dt: 0.1}
  fast: {omega_dt: 0.05}
  standard: {omega_dt: 0.01}
  # precise and long: the similarity pulse's energy from the exact 2000-chain (truncation 2e-6,
  # where the default's 300-chain leaves 2e-5 and gives the same verdicts: docs/speed.md).
  precise: {omega_dt: 0.0025, similarity: {exact_chain: 2000}}
  # The moving window to omega t = 10^6 and fly-off chains to N = 10^5 (3-5 min
  # on 2 cores); every other scene at the standard step.
  long:
    omega_dt: 0.01
    similarity: {exact_chain: 2000}
    window:
      omega_t: 1000000.0
      flyoff_n: [100, 200, 300, 500, 1000, 2000, 3000, 5000, 10000, 20000, 30000, 50000, 100000]

# The scenes, one per figure or table of the paper.  Each scene's chains, contact model, run
# length, step and sampling are its kind's defaults (the kind's row in pipeline/scenes.py,
# SCENE_KINDS, in the scaled units k = m = d = 1, v0 = 0.01): a scene here gives only its why and
# what differs.  `python -m pipeline.config config.yaml --scenes` prints every scene as it runs.
# A scene may name its kind and run beside the kind's own, e.g.
#   pulse_stiff: {kind: pulse, k: 4.0, why: the pulse at four times the stiffness}
scenes:
  ten_particle:
    why: >
      Figs. 2-3 and Sec. III are about exactly 10 particles.  The run ends one 1/omega
      after the last contact opens (omega t = 11.07, from theory.exact), so the final
      velocities are ballistic; frames every 0.05/omega resolve t* by Hermite
      interpolation far below the dt^2 error.  The step is the scene's own, 0.0025/omega at
      any preset: its claims are printed to 4 decimals, and at 0.01 the dt^2 bound (4e-5)
      cannot resolve the last-digit finding of Eq. 9's intercept (make tradeoff measured
      it); the finer step costs 1e5 atom-steps.

  ten_stiff:
    kind: ten_particle
    k: 4.0
    why: >
      Sec. III says that omega cannot change the final speeds and that times go as 1/omega: the
      10-particle chain at four times the stiffness (omega = 2), whose velocities in v0 and times in
      1/omega the claims n10.omega_free_velocities and n10.omega_scaled_time set against
      ten_particle's.

  short_chains:
    why: >
      Sec. IV and Figs. 4 and 6: t* and the last particle's speed need the 6- and
      7-particle chains, Fig. 4 the chains of 10 to 20, and its text's "greater than a
      complete wavelength" the chains to 30 (N - 10 exceeds Eq. 34's wavelength from
      N = 22 on).  Each runs until its last contact has opened (omega t = 31.9 for
      N = 30) plus one 1/omega, to omega t = 33.
      The step is the scene's own, 0.0025/omega at any preset, as ten_particle's: at 0.01
      its dt^2 bound (3e-5) is a third of eta_7(t*) = 1.1e-4, which "almost zero" reads
      against 5e-4; the finer step costs 4.6e6 atom-steps.

  pulse:
    why: >
      Figs. 7-11 and Eq. 38 follow one pulse.  The smallest chain whose far end the front
      and its precursor (6 Airy lengths, below 1e-5 of the crest) cannot reach by
      omega t = 800, the paper's last time, is N = 837 (computed, and refused below); 840
      is that rounded up to ten.  The paper used N = 1000.  Profiles
      are dumped only at the 10 instants the fits and Fig. 8 need; forward momentum and
      energy are reduced inside LAMMPS every 1/omega.

  flyoff:
    why: >
      Fig. 12 and Eq. 41: the chains of the paper, N = 200 ... 1000.  Each runs to
      omega t = N + 6 N^(1/3), when the pulse (3.5 N^(1/3) wide) has reached the free end
      and the flying particles have separated; only the first and last frames are dumped.

  hertz:
    why: >
      Sec. VII's two statements about the Hertz chain (alpha = 3/2) and the Introduction's solitary
      wave.  The striker's wave has formed by omega t = 60 (its crest then changes by less than
      1e-5); from there to 300 it passes about 80 particles, 8 blocks of 10 whole passages for the
      time averages.  N = 130 keeps the far end at rest (the wave at v_max = v0 reaches particle
      109 by 300; refused below 122).  Frames every 0.25 read each particle's crest from the three
      highest of about 18 in its half-crest passage.  The step is the scene's own, 0.1/omega: the
      runs at 0.1 and 0.2 differ by 1.2e-3 in K/U (a dt error of 4e-4, about the blocks' spread)
      and 1.8e-4 in the speed coefficient, whose extrapolation is the discrete wave's to 1e-6;
      pair lepton costs a fixed time a step whatever the chain (bench/contact_power.py), so 0.05
      would double the cost for nothing the verdicts need (docs/hertz.md).

  hertz_quadratic:
    kind: hertz
    contact_exponent: 2.0
    omega_dt: 0.2
    omega_t_end: 600.0
    fit_range: [120.0, 600.0]
    why: >
      The paper's other example, conical asperities (alpha = 2), beside the Hertz chain: its wave
      moves at half the speed (c ~ v_max^(1/3)), so the run is twice as long for the same passages,
      at twice the step (the contacts are softer: the runs at 0.2 and 0.4 differ by 2.4e-3 in K/U
      and 4.6e-4 in the speed coefficient, against the 6 % that part the discrete wave from
      Nesterenko's).

# Long times (Eqs. 33, 34, 39-41) with the moving window of lammps_inputs/window.py: only the
# particles the pulse touches are simulated.  The default horizon keeps `make run` short;
# `preset: long` (or --config preset=long) takes it to omega t = 10^6 and N = 10^5.
window:
  why: >
    The laws are asymptotic, so they are checked as far out as the window reaches:
    the pulse is sampled 8 times per decade of omega t from 10, and the rebound velocities
    of every particle left behind give v(n) for n up to omega t.  omega*dt = 0.05: Verlet's
    dispersion q - q^3 (1 - (omega dt)^2)/24 biases the laws by a constant factor, measured
    0.25 (omega dt)^2 on the crest and about 0.4 (omega dt)^2 on the width (6e-4 and 1e-3
    here), below the fits' errors; the 2 dt run measures it.  Exponents are unbiased.
    The precursor ahead is kept down to 1e-6 of the crest.
  v0: 0.01
  omega_dt: 0.05
  tolerance: 1.0e-06
  ahead: 0.0
  behind: 0.0
  omega_t: 10000.0
  samples_per_decade: 8
  flyoff_n: [100, 200, 300, 500, 1000, 2000, 3000, 5000, 10000]
  run_beyond: 6.0

# The similarity pulse (theory/similarity.py), the project's own long-time theory: every law's
# limit from one number, the pulse's energy, taken from the exact solver (never from LAMMPS).
similarity:
  why: >
    The energy is (1 - sum v_n^2)/2 over the rebound velocities of particles 1..N/2 of the
    exact N-chain, with the tail beyond them from the law itself.  N = 300 leaves a
    truncation error of about 2e-5, ten times below the uncertainty of LAMMPS's energy limit,
    and gives every verdict and every agrees value of N = 2000 (measured: docs/speed.md); the
    precise and long presets take N = 2000 (2e-6).
  exact_chain: 300

# Error against the exact solver for each step: results/tradeoff.json and tradeoff.png.
tradeoff:
  why: >
    The 10-particle chain's final velocities and the rebound velocities of particles
    1..150 of a 300-particle chain have exact answers (theory.exact).  The 300-chain runs
    to omega t = 230, when the pulse's rear (at 215) has left particle 150 behind and the
    front (at 236) has not reached the far end.  Steps come in pairs dt, dt/2 for Richardson.
  k: 1.0
  m: 1.0
  d: 1.0
  v0: 0.01
  contact_model: pair
  omega_dts: [0.00125, 0.0025, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.35, 0.5]
  cases:
    ten_particle: {n: 10, omega_t_end: 13.0, particles: 10}
    rebound: {n: 300, omega_t_end: 230.0, particles: 150}
