# Snakemake 7 profile for a SLURM cluster, using Snakemake's built-in SLURM executor (7.21):
#   snakemake --profile pipeline/profiles/slurm --configfile configs/paper.yaml
# Run it on a login node, from the repository root, with the repository on a file system the
# compute nodes share and the C++ executables built (build/bin). Every job becomes one sbatch
# job: a rule's threads are its --cpus-per-task, resources mem_mb its --mem (MiB) and
# resources runtime its -t (minutes). The rules declare both (pipeline/rules/*.smk); the
# defaults below cover any rule that does not.
slurm: true
jobs: 20                # at most this many jobs queued or running at once
latency-wait: 60        # seconds to wait for outputs to appear on the shared file system
rerun-incomplete: true
printshellcmds: true
keep-going: true
default-resources:
  - mem_mb=1000
  - runtime=10
  # Partition and account: uncomment and fill in. Without them, Snakemake takes the
  # cluster's default partition (sinfo) and guesses the account (sacct).
  # - slurm_partition=YOUR_PARTITION
  # - slurm_account=YOUR_ACCOUNT
