# A fleet of 100 machines x 24 tasks (2,400 benchmark ILC jobs): the paper's study grown past its
# three machines (the paper's outlook). Snakemake merges this file over config/config.yaml, so
# everything not set here is the paper study's config; the machines are drawn from
# config.yaml's `fleet/distribution` (see there) and written to results/fleet.yaml.
#   snakemake -n --configfile config/fleet100.yaml       # plan it
#   snakemake --workflow-profile workflow/profiles/slurm --configfile config/fleet100.yaml
fleet:
  machines: 100

# Two thirds of the machines train, as in the paper (systems 2 and 3 of 3): 7 tasks each of
# systems 2..68, 469 of the 2,400 pairs (20%). Systems 1 and 69..100 are held out entirely.
split:
  train_systems: [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21,
                 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41,
                 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61,
                 62, 63, 64, 65, 66, 67, 68]
