# Ablation: the burner-run approach's simulator with the real machines' structure (drive lag and
# delay, play, encoder), drawn around the means in simulator.plant_extras. Merged over
# config/config.yaml; it writes to the same results/ paths, so run it in a copy of the workflow:
#   snakemake results/table1.md --cores 2 --configfile config/ablation_plant_fidelity.yaml
simulator:
  fidelity: plant
