# Snakemake 9 profile for a SLURM cluster (snakemake-executor-plugin-slurm, which make venv-slurm installs):
#   make venv-slurm && .venv/bin/snakemake --profile profiles/slurm [--configfile my.yaml]
# For a real site, change slurm_partition, set slurm_account (and drop slurm-no-account),
# use slurm-status-command: sacct where accounting is on, and set cores to the cores of
# one node.  LAMMPS runs serially here, every chain of a scene at one spacing in one batch job; for MPI runs use
# profiles/slurm-mpi, which launches each LAMMPS run through srun with several tasks.
executor: slurm
jobs: 20
cores: 2                                     # a node's cores
latency-wait: 15
slurm-no-account: true                       # this test cluster has no accounting ...
slurm-status-command: squeue                 # ... so sacct would fail: ask squeue
slurm-init-seconds-before-status-checks: 5   # the plugin's default waits 40 s
slurm-keep-successful-logs: true
default-resources:
  slurm_partition: debug
  runtime: 10          # minutes
  mem_mb: 500          # Snakemake itself runs in each job: 300 MB is the least that works
  cpus_per_task: 1
