"""Rule benchmark_ilc: the benchmark ILC run of one machine-task pair (Sec. IV-A)."""

from hotstart.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.runfile import dumps  # noqa: E402
from hotstart.runtime import write_atomic  # noqa: E402
from hotstart.study import make_steps, pair_record, run_pair  # noqa: E402

pc = snakemake.params.pair  # noqa: F821
control, correction = make_steps(pc, snakemake.input.control, snakemake.input.correction)  # noqa: F821
run = run_pair(pc, control, correction)
record = pair_record(pc, run, method="benchmark")
for solve in run.solves:
    if not solve["success"]:
        print(f"solve failed: {solve}", file=__import__("sys").stderr)
write_atomic(snakemake.output[0], dumps(record))  # noqa: F821
