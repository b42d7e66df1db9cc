"""Rule build_solver: compile one NLP (control, correction or drive control step) to a library."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.control.drive_ocp import DriveControlStep  # noqa: E402
from hotstart.control.ocp import ControlStep, CorrectionStep, compile_solver  # noqa: E402

STEPS = {"control_step": ControlStep, "correction_step": CorrectionStep,
         "drive_control_step": DriveControlStep}

params = snakemake.params  # noqa: F821
step = snakemake.wildcards.step  # noqa: F821
structure = ({"delay_ticks": int(params.delay_ticks), "ticks_per_sample": int(params.tps)}
             if step == "drive_control_step" else {})
compile_solver(STEPS[step], snakemake.output[0], int(params.N), float(params.dt),  # noqa: F821
               int(snakemake.wildcards.substeps), **structure)  # noqa: F821
