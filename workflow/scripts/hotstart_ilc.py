"""Rule hotstart_ilc: the ILC run of one validation pair, hot-started by one method.

A ``shell:`` job, ``python workflow/scripts/hotstart_ilc.py METHOD ARGS``: the arguments after
the method are those of ``hotstart.study.ilc_job`` (with ``--predictions``), which runs the pair
from the method's start and writes its run file.
"""

import sys
import time

started = time.time()  # the job's wall-clock start, logged at its end
# The study's modules from Python's bytecode cache, as in benchmark_ilc.py.
sys.dont_write_bytecode = False

from hotstart.study.ilc_job import run_job  # noqa: E402

if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
    sys.exit("usage: hotstart_ilc.py METHOD ARGS (ARGS: see hotstart.study.ilc_job)")
run_job(sys.argv[2:], method=sys.argv[1], started=started)
