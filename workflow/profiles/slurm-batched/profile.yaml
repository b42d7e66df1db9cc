# The study on a SLURM cluster through snakemake-executor-plugin-cluster-generic: many short
# jobs at a fair price.
#   snakemake --workflow-profile workflow/profiles/slurm-batched [targets]
# Run it from the repository root (the submit command names its helper by that path). It
# replaces profiles/default, so it carries its settings too. Edit slurm_partition and
# slurm_account for your cluster (`none`: the cluster's default); every rule declares runtime
# (minutes) and mem_mb. What each setting does: docs/cluster.md.
executor: cluster-generic
# sbatch with the job's resources; a group job's threads, mem_mb and runtime are Snakemake's
# sums over the members it runs side by side (at most `cores` wide).
cluster-generic-submit-cmd: >-
  workflow/profiles/slurm-batched/submit.sh --job-name={name}
  --partition={resources.slurm_partition} --account={resources.slurm_account}
  --nodes=1 --ntasks=1 --cpus-per-task={threads} --mem={resources.mem_mb}
  --time={resources.runtime}
# Found in this folder: running/success/failed from squeue, scontrol or sacct; scancel.
cluster-generic-status-cmd: status.sh
cluster-generic-cancel-cmd: cancel.sh
# The job's Snakemake gets the cores SLURM allocated to the job.
jobscript: jobscript.sh
# The cluster-generic plugin checks every active job this often (Snakemake's default: 10 s).
seconds-between-status-checks: 1
max-status-checks-per-second: 50
jobs: 100
# The widest a group job gets: its members run side by side on up to this many cores, and a
# group job asks for them (a group asking for more CPUs than a node has is refused by sbatch).
cores: 2
scheduler: greedy
rerun-incomplete: true
printshellcmds: true
report-stylesheet: workflow/report/style.css
default-resources:
  slurm_partition: main
  slurm_account: none
  mem_mb: 500
  runtime: 10
# Every cluster job starts Snakemake once (about 3 CPU-seconds, the workflow's parse), so jobs
# ride in groups: the short ILC jobs (about a second each) 20 to a SLURM job, and the few jobs of
# each other stage together (the compiles; the burner runs and simulated shards; the models and
# their predictions). A group's members run `cores` at a time.
groups:
  - build_solver=build
  - build_rollout=build
  - build_sensitivity=build
  - burner_run=training_data
  - simulate=training_data
  - train_forest=learn
  - train_network=learn
  - train_network_sim_only=learn
  - predict=learn
  - benchmark_ilc=ilc_benchmark
  - hotstart_ilc=ilc_hotstart
  - twin_ilc=ilc_twin
group-components:
  - build=20
  - training_data=20
  - learn=20
  - ilc_benchmark=20
  - ilc_hotstart=20
  - ilc_twin=20
