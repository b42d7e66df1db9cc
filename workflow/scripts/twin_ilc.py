"""Rule twin_ilc: the benchmark ILC run of one pair on its machine's digital twin.

A ``shell:`` job, ``python workflow/scripts/twin_ilc.py ARGS``: its arguments are
``hotstart.study.twin_job.run_twin_job``'s: the pair, the machine's fit, the compiled steps, the
compiled rollout of every structure the fit may read, the run file.
"""

import sys
import time

started = time.time()  # the job's wall-clock start, logged at its end
# The study's modules from Python's bytecode cache, as in benchmark_ilc.py.
sys.dont_write_bytecode = False

from hotstart.study.twin_job import run_twin_job  # noqa: E402

run_twin_job(sys.argv[1:], started=started)
