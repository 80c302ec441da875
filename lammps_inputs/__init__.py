"""LAMMPS inputs for 1-D chains with repulsive-only harmonic contacts."""
