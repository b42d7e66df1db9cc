"""Rule build_solver: compile one NLP (control, correction or drive control step) to a library."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.control.drive_ocp import DriveControlStep  # noqa: E402
from hotstart.control.ocp import ControlStep, CorrectionStep, compile_solver  # noqa: E402

STEPS = {"control_step": ControlStep, "correction_step": CorrectionStep}

params = snakemake.params  # noqa: F821
step = snakemake.wildcards.step  # noqa: F821
if step.startswith("drive_control_step_d"):  # the drive's delay in ticks is in the name
    kind = DriveControlStep
    structure = {"delay_ticks": int(step.removeprefix("drive_control_step_d")),
                 "ticks_per_sample": int(params.tps)}
else:
    kind, structure = STEPS[step], {}
compile_solver(kind, snakemake.output[0], int(params.N), float(params.dt),  # noqa: F821
               int(snakemake.wildcards.substeps), flags=params.flags, **structure)  # noqa: F821
