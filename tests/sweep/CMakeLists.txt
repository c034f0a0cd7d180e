# odori sweep: the local backend and the Slurm backend on a real single-node cluster (issue 16).
