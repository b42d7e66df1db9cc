"""Rule build_solver: compile one ILC step's NLP (control or correction) to a shared library."""

from hotstart.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.ocp import ControlStep, CorrectionStep, compile_solver  # noqa: E402

STEPS = {"control_step": ControlStep, "correction_step": CorrectionStep}

params = snakemake.params  # noqa: F821
wildcards = snakemake.wildcards  # noqa: F821
compile_solver(STEPS[wildcards.step], snakemake.output[0], int(params.N),  # noqa: F821
               float(params.dt), int(wildcards.substeps))
