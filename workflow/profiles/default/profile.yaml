# Runtime settings picked up by every `snakemake` call in this folder.
cores: 2
printshellcmds: true
rerun-incomplete: true
