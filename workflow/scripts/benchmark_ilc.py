"""Rule benchmark_ilc: the benchmark ILC run of one machine-task pair (Sec. IV-A).

A ``shell:`` job, ``python workflow/scripts/benchmark_ilc.py ARGS``: the arguments are those of
``hotstart.study.ilc_job``, which runs the pair and writes its run file.
"""

import sys
import time

started = time.time()  # the job's wall-clock start, logged at its end
# The study's modules load from Python's bytecode cache (__pycache__, as Python's default is),
# also where the environment turns writing it off (PYTHONDONTWRITEBYTECODE): thousands of ILC
# jobs import them, and compiling them cost 55-65 ms of each job (docs/performance.md).
sys.dont_write_bytecode = False

from hotstart.study.ilc_job import run_job  # noqa: E402

run_job(sys.argv[1:], method="benchmark", started=started)
