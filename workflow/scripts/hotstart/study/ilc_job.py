"""The ILC job of one machine-task pair as a command: rules benchmark_ilc and hotstart_ilc.

The rules call it from ``shell:`` (``python workflow/scripts/benchmark_ilc.py ARGS``), so a job
pays for neither Snakemake's script preamble (unpickling the job, which imports Snakemake) nor
anything the run does not use. Arguments (``parse_args``):

    --pair PAIR          the pair config (``study.pairs.pair_config``) as JSON
    --control F --correction F --rollout F   the compiled NLPs and the machine's rollout
    --predictions F      a method's predictions document (hot starts only)
    --output F           the run file
    --threads N          the job's threads (BLAS/OpenMP cap)

The run file's provenance names Snakemake among the packages, as a ``script:`` job's does (its
version read from the installed package, not imported). The caller sends stderr to the rule's
log. What the job writes there: ``ILC run: x s`` (the run alone, without start-up), one line per
failed solve, and ``job: start ... end ...`` (Unix s).
"""

from __future__ import annotations

import argparse
import json
import sys
import time


def parse_args(argv: list[str]) -> argparse.Namespace:
    """The job's arguments; a ``--pair`` that is not a JSON object exits naming it."""
    ap = argparse.ArgumentParser(prog="ilc_job", description=__doc__.splitlines()[0])
    ap.add_argument("--pair", required=True)
    for name in ("control", "correction", "rollout", "output"):
        ap.add_argument(f"--{name}", required=True)
    ap.add_argument("--predictions")
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args(argv)
    try:
        args.pair = json.loads(args.pair)
    except ValueError as exc:
        ap.error(f"--pair is not JSON ({exc}): {args.pair[:80]!r}")
    if not isinstance(args.pair, dict):
        ap.error(f"--pair is not a JSON object: {args.pair!r:.80}")
    return args


def run_job(argv: list[str], method: str, started: float) -> None:
    """Run one pair's ILC (the benchmark, or hot-started by ``method``) and write its run file.

    ``started``: the job's wall-clock start (Unix s), logged at its end."""
    args = parse_args(argv)
    if (method == "benchmark") != (args.predictions is None):
        sys.exit(f"ilc_job: --predictions is {'not ' if method == 'benchmark' else ''}"
                 f"for method {method!r}")
    from ..base.runtime import limit_threads

    limit_threads(args.threads)  # before numpy loads its BLAS
    from ..base.runtime import write_atomic
    from .pairs import make_plant, make_steps, pair_record, run_pair
    from .runfile import dumps, load, prediction_alpha, prediction_for

    pc = args.pair
    init = alpha0 = None
    if args.predictions is not None:
        doc = load(args.predictions)
        init = prediction_for(doc, pc["system"], pc["task_number"])
        alpha0 = prediction_alpha(doc, pc["system"], pc["task_number"])
    control, correction = make_steps(pc, args.control, args.correction)
    t0 = time.perf_counter()
    run = run_pair(pc, control, correction, init, make_plant(pc, args.rollout), alpha0)
    print(f"ILC run: {time.perf_counter() - t0:.3f} s", file=sys.stderr)
    for solve in run.solves:
        if not solve["success"]:
            print(f"solve failed: {solve}", file=sys.stderr)
    record = pair_record(pc, run, method=method, installed=("snakemake",))
    write_atomic(args.output, dumps(record))
    print(f"job: start {started:.3f} end {time.time():.3f} (Unix s)", file=sys.stderr)
