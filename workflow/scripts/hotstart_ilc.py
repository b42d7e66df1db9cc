"""Rule hotstart_ilc: the ILC run of one validation pair, hot-started by one method."""

import sys
import time

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821
started = time.time()  # the job's wall-clock start, logged at its end


from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.pairs import make_plant, make_steps, pair_record, run_pair  # noqa: E402
from hotstart.study.runfile import dumps, load, prediction_alpha, prediction_for  # noqa: E402

pc = snakemake.params.pair  # noqa: F821
method = snakemake.wildcards.method  # noqa: F821
doc = load(snakemake.input.predictions)  # noqa: F821
init = prediction_for(doc, pc["system"], pc["task_number"])
alpha0 = prediction_alpha(doc, pc["system"], pc["task_number"])
control, correction = make_steps(pc, snakemake.input.control, snakemake.input.correction)  # noqa: F821
t0 = time.perf_counter()
run = run_pair(pc, control, correction, init, make_plant(pc, snakemake.input.rollout), alpha0)  # noqa: F821
print(f"ILC run: {time.perf_counter() - t0:.3f} s", file=sys.stderr)
for solve in run.solves:
    if not solve["success"]:
        print(f"solve failed: {solve}", file=sys.stderr)
write_atomic(snakemake.output[0], dumps(pair_record(pc, run, method=method)))  # noqa: F821
print(f"job: start {started:.3f} end {time.time():.3f} (Unix s)", file=sys.stderr)  # when it ran
