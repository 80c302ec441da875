"""Workflow glue: what the Snakefile makes of a config (its checks, its runs, the spacings of
every scene).  Imports theory, analysis and lammps_inputs; none of them imports it."""
