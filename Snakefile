# Hot-starting ILC with supervised learning on data from similar assets
# (Willems et al., CCTA 2022), reproduced in simulation. See README.md.

from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"
configfile: "config/evidence.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/validation.smk"
include: "workflow/rules/roots.smk"
include: "workflow/rules/code.smk"
include: "workflow/rules/inputs.smk"
include: "workflow/rules/studies.smk"
include: "workflow/rules/outputs.smk"
include: "workflow/rules/scheduling.smk"
include: "workflow/rules/solvers.smk"
include: "workflow/rules/benchmark.smk"
include: "workflow/rules/direct.smk"
include: "workflow/rules/burner.smk"
include: "workflow/rules/hotstart.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/evidence.smk"
include: "workflow/rules/credit_common.smk"
include: "workflow/rules/credit.smk"
include: "workflow/rules/difficulty.smk"
include: "workflow/rules/reading_common.smk"
include: "workflow/rules/reading.smk"
include: "workflow/rules/twin.smk"
include: "workflow/rules/conditions.smk"
include: "workflow/rules/findings.smk"


rule all:
    default_target: True
    input:
        final_outputs(),
