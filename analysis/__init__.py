"""Reading, storing, measuring, comparing and reporting LAMMPS runs of the chain."""
