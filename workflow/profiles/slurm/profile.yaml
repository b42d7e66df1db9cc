# The study on a SLURM cluster through Snakemake's executor plugin:
#   snakemake --workflow-profile workflow/profiles/slurm [targets]
# It replaces profiles/default, so it carries its settings too. Edit slurm_partition and
# slurm_account for your cluster; every rule declares runtime (minutes) and mem_mb.
executor: slurm
jobs: 100
# Group jobs run their members one after another (the jobstep plugin runs one job at a time),
# so a group job asks for one core; local rules (tables, figures) run one at a time too.
cores: 1
scheduler: greedy
rerun-incomplete: true
default-resources:
  slurm_partition: main
  slurm_account: none
  mem_mb: 500
  runtime: 10
# Without a SLURM accounting database sacct fails and the run would wait forever.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 1
# Short ILC jobs (well under a second) ride in groups of 8: one cluster job, one queue wait.
groups:
  - benchmark_ilc=ilc_benchmark
  - hotstart_ilc=ilc_hotstart
group-components:
  - ilc_benchmark=8
  - ilc_hotstart=8
report-stylesheet: workflow/report/style.css
