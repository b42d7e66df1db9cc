"""Rule benchmark_ilc: the benchmark ILC run of one machine-task pair (Sec. IV-A)."""

import sys
import time

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821
started = time.time()  # the job's wall-clock start, logged at its end

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.pairs import make_plant, make_steps, pair_record, run_pair  # noqa: E402
from hotstart.study.runfile import dumps  # noqa: E402

pc = snakemake.params.pair  # noqa: F821
control, correction = make_steps(pc, snakemake.input.control, snakemake.input.correction)  # noqa: F821
t0 = time.perf_counter()
run = run_pair(pc, control, correction, plant=make_plant(pc, snakemake.input.rollout))  # noqa: F821
print(f"ILC run: {time.perf_counter() - t0:.3f} s", file=sys.stderr)  # as hotstart_ilc logs it
record = pair_record(pc, run, method="benchmark")
for solve in run.solves:
    if not solve["success"]:
        print(f"solve failed: {solve}", file=sys.stderr)
write_atomic(snakemake.output[0], dumps(record))  # noqa: F821
print(f"job: start {started:.3f} end {time.time():.3f} (Unix s)", file=sys.stderr)  # when it ran
