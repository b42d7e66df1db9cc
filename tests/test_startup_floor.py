"""benchmarks/startup_floor.py: the throw-away workflow of empty jobs and its benchmark files."""

from __future__ import annotations

import re
import subprocess
import sys

from conftest import ROOT

sys.path.insert(0, str(ROOT / "benchmarks"))
from startup_floor import RULES, job_seconds, snakefile  # noqa: E402


def test_the_empty_jobs_workflow_plans_each_rule_per_job(tmp_path):
    (tmp_path / "Snakefile").write_text(snakefile(3))
    (tmp_path / "empty.py").write_text("")
    out = subprocess.run(["snakemake", "-n", "--cores", "1"], cwd=tmp_path, capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    for name in RULES:
        assert f"rule {name}:" in out.stdout + out.stderr
    assert re.search(r"^total\s+13$", out.stdout, re.M), out.stdout  # 4 rules x 3 jobs, all


def test_job_seconds_reads_the_first_figure_of_each_file(tmp_path):
    for i, s in enumerate((0.25, 0.5)):
        (tmp_path / f"{i}.tsv").write_text(f"s\th:m:s\tmax_rss\n{s}\t0:00:00\t1.0\n")
    assert sorted(job_seconds(tmp_path)) == [0.25, 0.5]
