# Like profiles/slurm, but every LAMMPS run is an MPI run with 2 tasks.  The MPICH wheel does not speak
# Slurm's PMI, so `srun -n 2 lmp` would start two serial copies: inside the allocation
# its own launcher, mpirun (hydra), starts the ranks on the job's node.  On a site whose
# MPI is Slurm-aware (PMI2/PMIx), set mpi: "srun --mpi=pmi2" instead.
executor: slurm
jobs: 20
latency-wait: 15
slurm-no-account: true
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5
slurm-keep-successful-logs: true
default-resources:
  slurm_partition: debug
  runtime: 10
  mem_mb: 500
  cpus_per_task: 1
set-resources:
  simulate:
    mpi: mpirun
    tasks: 2
  tradeoff_simulate:
    mpi: mpirun
    tasks: 2
