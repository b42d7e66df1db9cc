"""The floor of a Snakemake job's start-up on this machine: jobs that start and do nothing.

Usage: python benchmarks/startup_floor.py [--jobs 40] [--cores 1]

Writes a throw-away workflow to a temporary folder with one rule per kind of empty job, each
with a ``benchmark:`` directive as the study's ILC rules have, and ``--jobs`` jobs of each:

- ``shell_true``: ``shell: "true"`` (Snakemake's job start and the shell alone);
- ``shell_python``: ``python -c pass`` (plus Python and this machine's ``site``);
- ``shell_numpy_casadi``: ``python -c "import numpy, casadi"`` (plus the two packages every ILC
  job imports): the floor of a ``shell:`` ILC job, beside which its start-up (job minus the
  logged ``ILC run:``) is the study's own part;
- ``script_empty``: an empty ``script:`` (Snakemake's script preamble instead).

It runs them with ``snakemake --cores N`` (default 1: no job waits for a CPU) and prints each
rule's median, minimum and maximum job seconds from the benchmark files.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

RULES = {
    "shell_true": 'shell:\n        "true"',
    "shell_python": 'shell:\n        "python -c pass"',
    "shell_numpy_casadi": "shell:\n        \"python -c 'import numpy, casadi'\"",
    "script_empty": 'script:\n        "empty.py"',
}
RULE = """
rule {name}:
    output:
        touch("out/{name}/{{i}}.txt"),
    benchmark:
        "benchmarks/{name}/{{i}}.tsv"
    {action}
"""


def snakefile(jobs: int) -> str:
    """The throw-away workflow: every rule's ``jobs`` jobs as targets of ``all``."""
    targets = ", ".join(f'expand("out/{name}/{{i}}.txt", i=range({jobs}))' for name in RULES)
    text = f"rule all:\n    input:\n        {targets},\n"
    return text + "".join(RULE.format(name=n, action=a) for n, a in RULES.items())


def job_seconds(folder: Path) -> list[float]:
    """The first figure (``s``) of every benchmark file in ``folder``."""
    return [float(p.read_text().splitlines()[1].split("\t")[0]) for p in folder.glob("*.tsv")]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=40)
    ap.add_argument("--cores", type=int, default=1)
    args = ap.parse_args()
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    with tempfile.TemporaryDirectory(prefix="startup_floor_") as tmp:
        work = Path(tmp)
        (work / "Snakefile").write_text(snakefile(args.jobs))
        (work / "empty.py").write_text("")
        out = subprocess.run(["snakemake", "--cores", str(args.cores), "--quiet"], cwd=work,
                             capture_output=True, text=True, timeout=3600)
        if out.returncode != 0:
            sys.exit(f"snakemake failed (exit {out.returncode}):\n{out.stderr[-2000:]}")
        print(f"{args.jobs} jobs per rule, --cores {args.cores}: job seconds (benchmark files)")
        for name in RULES:
            s = job_seconds(work / "benchmarks" / name)
            print(f"  {name:20s} median {statistics.median(s):.3f}  "
                  f"min {min(s):.3f}  max {max(s):.3f}")


if __name__ == "__main__":
    main()
