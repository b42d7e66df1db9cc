# Runtime settings picked up by every `snakemake` call in this folder (Snakemake looks for
# profiles/default beside the Snakefile).
cores: 2
printshellcmds: true
rerun-incomplete: true
scheduler: greedy  # the ILP scheduler costs CPU per job selection; greedy is as good here
# The greedy scheduler looks at 500 of the ready jobs per round, picked at random, not at all of
# them (the evidence has thousands of ILC jobs ready at once: each round would stat and rank every
# one), and ranks them by priority alone (rule priorities order the stages), not by input sizes.
# The sample comes first: a higher-priority job waits until a round's sample holds it
# (workflow/rules/code.smk, STAGE_PRIORITY).
scheduler-subsample: 500
scheduler-greedy-omit-prioritize-by-temp-and-input: true
report-stylesheet: workflow/report/style.css  # the report opens at the top (see the file)
