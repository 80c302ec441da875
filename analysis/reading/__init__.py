"""Stage 1, reading LAMMPS output.

Enters: a run directory's dump (text or binary, LAMMPS's own format) and log.
Leaves: one run record in units of v0 and 1/omega (``conversion.run_record``), its frames, steps
and energy drift checked.  dump.py reads the dump (MDAnalysis; binary_dump.py for LAMMPS's binary
format), lammps_log.py the log, conversion.py turns both into the record.  Imports nothing of the
later stages."""
