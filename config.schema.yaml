$schema: "http://json-schema.org/draft-07/schema#"
description: >
  Config of the granular-chain pulse validation workflow.  Every allowed range lives
  here; analysis/config.py turns a violation into a message naming key, value and range.
type: object
additionalProperties: false
required: [scenes, lammps]
properties:
  lammps:
    type: object
    additionalProperties: false
    required: [command]
    properties:
      command:
        type: string
        description: "the LAMMPS executable, e.g. lmp, or 'mpirun -np 2 lmp'"
  scenes:
    type: object
    description: the scenes to run; each name is one figure or table of the paper
    additionalProperties: false
    minProperties: 1
    properties:
      ten_particle: {$ref: "#/definitions/ten_particle"}
definitions:
  chain:
    type: object
    additionalProperties: false
    required: [why, n, k, m, d, v0, contact_model, omega_dt, omega_t_end, frame_interval]
    properties:
      why: {type: string, description: why this chain, run and output are enough}
      n: {type: integer, minimum: 1, description: number of particles N}
      k: {type: number, exclusiveMinimum: 0, description: contact stiffness (lj units)}
      m: {type: number, exclusiveMinimum: 0, description: particle mass (lj units)}
      d: {type: number, exclusiveMinimum: 0, description: particle spacing (lj units)}
      v0: {type: number, exclusiveMinimum: 0, description: impact speed (lj units)}
      contact_model: {enum: [bond, pair], description: one-sided bond (lepton) or pair harmonic/cut}
      omega_dt: {type: number, exclusiveMinimum: 0, description: time step in units of 1/omega}
      omega_t_end: {type: number, exclusiveMinimum: 0, description: run length in units of 1/omega}
      frame_interval: {type: number, exclusiveMinimum: 0, description: time between dumped frames, 1/omega}
  ten_particle:
    allOf:
      - $ref: "#/definitions/chain"
      - properties:
          n: {const: 10, description: "the claims n10.* are about a 10-particle chain"}
