"""The ILC job of a pair on its machine's digital twin as a command: rule twin_ilc.

As ``study.ilc_job``: only the standard library at import, so the thread caps are set before
numpy loads its BLAS; the twin itself is ``study.twin``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time


def run_twin_job(argv: list[str], started: float) -> None:
    """Rule twin_ilc's job: the benchmark ILC run of one pair on its machine's twin, written as a
    run file (method ``twin``). Arguments: ``--pair JSON`` (a pair config without ``machine``,
    with the fit's ``simulator``), ``--fit F``, ``--control F --correction F``, ``--rollout F
    [F ...]`` (every structure the fit may read), ``--output F``, ``--threads N``. Logs to stderr
    as ``study.ilc_job`` does; ``started``: the job's wall-clock start (Unix s)."""
    ap = argparse.ArgumentParser(prog="twin_ilc", description=run_twin_job.__doc__.split(".")[0])
    for name in ("pair", "fit", "control", "correction", "output"):
        ap.add_argument(f"--{name}", required=True)
    ap.add_argument("--rollout", required=True, nargs="+")
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args(argv)
    try:
        pc = json.loads(args.pair)
    except ValueError as exc:
        ap.error(f"--pair is not JSON ({exc}): {args.pair[:80]!r}")
    if not isinstance(pc, dict) or "simulator" not in pc or "machine" in pc:
        ap.error("--pair: a twin's pair config holds the fit's 'simulator' and no 'machine'")
    from ..base.runtime import limit_threads

    limit_threads(args.threads)  # before numpy loads its BLAS
    from ..base.runtime import write_atomic
    from .pairs import make_steps, pair_record, run_pair
    from .runfile import dumps, load
    from .twin import twin_plant

    plant = twin_plant(pc, load(args.fit), pc["simulator"], args.rollout)
    control, correction = make_steps(pc, args.control, args.correction)
    t0 = time.perf_counter()
    run = run_pair(pc, control, correction, None, plant)
    print(f"ILC run: {time.perf_counter() - t0:.3f} s", file=sys.stderr)
    for solve in run.solves:
        if not solve["success"]:
            print(f"solve failed: {solve}", file=sys.stderr)
    write_atomic(args.output, dumps(pair_record(pc, run, method="twin", installed=("snakemake",))))
    print(f"job: start {started:.3f} end {time.time():.3f} (Unix s)", file=sys.stderr)
