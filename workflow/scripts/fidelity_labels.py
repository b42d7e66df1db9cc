"""Rule fidelity_labels: do the simulator's labels agree with its machines? (each fidelity)"""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from pathlib import Path  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.drive_ocp import DriveControlStep  # noqa: E402
from hotstart.control.ocp import ControlStep  # noqa: E402
from hotstart.study.fidelity import check_labels, summary  # noqa: E402
from hotstart.study.pairs import make_steps  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
config = params.config
n, dt, sim = int(config["N"]), float(config["dt"]), config["simulator"]
extras = sim["plant_extras"]
label = ControlStep(n, dt, int(sim["ocp_substeps"]), library=inp.label)
drive = DriveControlStep(n, dt, int(sim["ocp_substeps"]), library=inp.drive,
                         delay_ticks=int(extras["delay_ticks"]),
                         ticks_per_sample=int(config["simulation"]["ticks_per_sample"]))
control, correction = make_steps(config, inp.control, inp.correction)
rollouts = {Path(f).stem.removeprefix("rollout_"): f for f in inp.rollouts}
rows = check_labels(config, int(params.machines), label, drive, control, correction, rollouts)
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.summary, summary(rows, float(config["ilc"]["nu_tolerance"])).to_csv(
    index=False, float_format="%.6g"))
