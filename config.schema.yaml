$schema: "http://json-schema.org/draft-07/schema#"
description: >
  Config of the granular-chain pulse validation workflow.  Every allowed range lives
  here; pipeline/config.py turns a violation into a message naming key, value and range,
  and adds the checks that combine keys (Verlet limit, compression, run length, N).
type: object
additionalProperties: false
required: [scenes, lammps, preset, presets]
patternProperties:
  "^x-": {description: "YAML anchors shared by scenes (ignored)"}
properties:
  max_atom_steps:
    type: number
    minimum: 1000000
    maximum: 1.0e+16
    description: "ceiling of the config's estimated cost in atom-steps (every run at dt and 2 dt); default 1e11, about 22 core-minutes at 13 ns per atom-step"
  lammps:
    type: object
    additionalProperties: false
    required: [command]
    properties:
      command:
        type: string
        description: "the LAMMPS executable, e.g. lmp, or 'mpirun -np 2 lmp'"
      dump:
        enum: [binary, text]
        description: "trajectory dumps: binary float64 (default, exact and fast) or 17-digit text"
  preset:
    type: string
    pattern: "^[a-z][a-z0-9_]*$"
    description: "the entry of presets that gives its omega_dt to every scene that sets none of its own (ten_particle, short_chains and hertz keep theirs)"
  presets:
    type: object
    minProperties: 1
    # A preset's name becomes a directory (results/presets/NAME) and a word of shell commands:
    # an identifier, never a path or shell syntax.
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$", maxLength: 40}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [omega_dt]
      properties:
        omega_dt: {type: number, exclusiveMinimum: 0, description: time step in units of 1/omega}
        window:
          type: object
          additionalProperties: false
          description: "overrides of the window section (the long preset's horizon)"
          properties:
            omega_t: {$ref: "#/definitions/window_omega_t"}
            flyoff_n: {$ref: "#/definitions/window_ends_n"}
            omega_dt: {$ref: "#/definitions/window_omega_dt"}
        similarity:
          type: object
          additionalProperties: false
          description: "overrides of the similarity section (the exact chain of the precise and long presets)"
          properties:
            exact_chain: {$ref: "#/definitions/exact_chain"}
  tradeoff:
    type: object
    additionalProperties: false
    required: [why, k, m, d, v0, contact_model, omega_dts, cases]
    properties:
      why: {type: string, maxLength: 4000}
      k: {type: number, exclusiveMinimum: 0}
      m: {type: number, exclusiveMinimum: 0}
      d: {type: number, exclusiveMinimum: 0}
      v0: {type: number, exclusiveMinimum: 0}
      contact_model: {enum: [bond, pair]}
      omega_dts:
        type: array
        minItems: 3
        uniqueItems: true
        maxItems: 100
        items: {type: number, exclusiveMinimum: 0,
                description: "omega*dt of each run of the sweep; Verlet is stable below 1 (pipeline/config.py)"}
      cases:
        type: object
        minProperties: 1
        # Any name: a case's checks follow from its numbers (pipeline/config.py), not its name.
        propertyNames: {pattern: "^[a-z][a-z0-9_]*$", maxLength: 40}
        additionalProperties: {$ref: "#/definitions/tradeoff_case"}
  window:
    type: object
    additionalProperties: false
    description: "the moving window (lammps_inputs/window.py): long-time laws, k = m = d = 1"
    required: [why, v0, omega_dt, tolerance, ahead, behind, omega_t, samples_per_decade, flyoff_n, run_beyond]
    properties:
      why: {type: string, maxLength: 4000}
      v0: {type: number, exclusiveMinimum: 0, maximum: 0.1,
           description: "impact speed in units of omega d (k = m = d = 1); compressions stay below 0.1 d"}
      omega_dt: {$ref: "#/definitions/window_omega_dt"}
      # The ranges of tolerance, ahead and behind are the window's own (lammps_inputs.window:
      # MIN_TOLERANCE, MAX_TOLERANCE, MAX_MARGIN), filled in by pipeline.config.load_schema.
      tolerance: {type: number, description: "precursor amplitude, relative to the crest, that may be left out ahead"}
      ahead: {type: number, description: "extra Airy lengths kept beyond the precursor's edge"}
      behind: {type: number, description: "extra Airy lengths behind the rear before retiring"}
      omega_t: {$ref: "#/definitions/window_omega_t"}
      samples_per_decade: {type: integer, minimum: 4, maximum: 40, description: "pulse samples per decade of omega t"}
      flyoff_n: {$ref: "#/definitions/window_ends_n"}
      run_beyond: {type: number, minimum: 2, maximum: 1000,
                   description: "each fly-off chain runs to omega t = N + run_beyond * N^(1/3); at least 2, twice where the exact chain's last contact opens"}
  similarity:
    type: object
    additionalProperties: false
    required: [why, exact_chain]
    description: "the similarity pulse (theory/similarity.py): the pulse's energy from the exact solver"
    properties:
      why: {type: string, maxLength: 4000}
      exact_chain: {$ref: "#/definitions/exact_chain"}
  scenes:
    type: object
    description: "the scenes to run, by name; a scene's kind (one figure or table of the paper) is its kind key, else its name"
    # A scene name becomes a directory (results/NAME) and a word of shell commands.
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$", maxLength: 40}
    additionalProperties: false
    minProperties: 1
    # properties: one per scene of the config, {$ref: "#/definitions/<its kind's definition>"},
    # filled in by pipeline.config.load_schema from the scene table (pipeline.scenes.SCENE_KINDS):
    # which definition a scene follows depends on its kind key or its name, which JSON Schema
    # cannot read from a property's name.

x-common: &common
  why: {type: string, maxLength: 4000, description: "why this chain, run and output are enough (at most 4000 characters: the HTML report shows it, on a line of its own)"}
  kind: {type: string, description: "the scene kind (a row of pipeline.scenes.SCENE_KINDS); default: the scene's name"}
  k: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: contact stiffness (lj units)}
  m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: particle mass (lj units)}
  d: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: particle spacing (lj units)}
  v0: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: impact speed (lj units)}
  contact_model: {enum: [bond, pair], description: one-sided bond (lepton) or pair harmonic/cut}
  omega_dt: {type: number, exclusiveMinimum: 0, description: "time step in units of 1/omega (default: the preset's)"}
  thermo_interval: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7, description: "time between thermo rows, 1/omega"}

definitions:
  exact_chain: {type: integer, minimum: 40, maximum: 8000,
                description: "particles of the exact chain whose rebounds give the pulse's energy (cost about N^1.1: 300 takes 0.4 s, 2000 about 4 s)"}
  window_omega_t: {type: number, minimum: 1000, maximum: 1000000,
                   description: "horizon of the pulse run; the fits need two decades beyond omega t = 10,
                     and beyond 10^6 Verlet's scatter of the rebound velocities reaches the swap floor"}
  window_omega_dt: {type: number, exclusiveMinimum: 0,
                    description: "time step, 1/omega; the error estimate reruns at twice it"}
  window_ends_n:
    type: array
    minItems: 3
    maxItems: 100
    uniqueItems: true
    items: {type: integer, minimum: 100, maximum: 1000000}
    description: "fly-off chain lengths N"
  tradeoff_case:
    type: object
    additionalProperties: false
    required: [n, omega_t_end, particles]
    properties:
      n: {type: integer, minimum: 2, maximum: 2000, description: "chain length (the exact solver's reach); a lone particle moves with no step error to measure"}
      omega_t_end: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5}
      particles: {type: integer, minimum: 1, maximum: 2000, description: "particles 1..particles are compared"}
  ten_particle:
    type: object
    additionalProperties: false
    required: [why, n, k, m, d, v0, contact_model, omega_t_end, frame_interval]
    properties:
      <<: *common
      n: {type: integer, minimum: 1, const: 10, description: "the claims n10.* are about a 10-particle chain"}
      omega_t_end: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7, description: run length in units of 1/omega}
      frame_interval: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7, description: "time between dumped frames, 1/omega"}
  short_chains:
    type: object
    additionalProperties: false
    required: [why, n, k, m, d, v0, contact_model, omega_t_end, frame_interval]
    properties:
      <<: *common
      n: {type: array, minItems: 1, maxItems: 200, uniqueItems: true, items: {type: integer, minimum: 1, maximum: 200}}
      omega_t_end: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7}
      frame_interval: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7}
  pulse:
    type: object
    additionalProperties: false
    required: [why, n, k, m, d, v0, contact_model, omega_t_end, frame_times, thermo_interval,
               fit_range, rebound_fit_range]
    properties:
      <<: *common
      n: {type: integer, minimum: 1, maximum: 1000000}
      omega_t_end: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7}
      frame_times: {type: array, minItems: 1, maxItems: 1000, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7},
                    description: the instants (1/omega) at which the pulse profile is dumped}
      fit_range: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1.0e+7},
                  description: "omega t range of the power-law fits of a, lambda, front, rear, K_f"}
      rebound_fit_range: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 1, maximum: 1000000},
                          description: "particle range n of the fit of v(n)"}
  flyoff:
    type: object
    additionalProperties: false
    required: [why, n, k, m, d, v0, contact_model, run_beyond]
    properties:
      <<: *common
      n: {type: array, minItems: 1, maxItems: 100, uniqueItems: true, items: {type: integer, minimum: 1, maximum: 1000000}}
      run_beyond: {type: number, minimum: 2, maximum: 1000,
                   description: "each N-chain runs to omega t = N + run_beyond * N^(1/3); at least 2, twice where the exact chain's last contact opens"}
