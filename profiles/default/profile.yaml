# Runtime settings picked up by every `snakemake` call in this folder (Snakemake looks for
# profiles/default beside the Snakefile).
cores: 2
printshellcmds: true
rerun-incomplete: true
scheduler: greedy  # the ILP scheduler costs CPU per job selection; greedy is as good here
report-stylesheet: workflow/report/style.css  # the report opens at the top (see the file)
