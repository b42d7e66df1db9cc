"""benchmarks/breakdown.py: a recorded run's jobs, stages and idle CPU, read back."""

from __future__ import annotations

import sys

import pandas as pd
import pytest

from conftest import ROOT, copy_workflow

sys.path.insert(0, str(ROOT / "benchmarks"))
from breakdown import (  # noqa: E402
    benchmark_seconds,
    idle_between,
    job_windows,
    record,
    report,
    stage_of,
)

LOG = """\
[Thu Dec 17 10:00:05 2026]
localrule simulate:
    output: results/simulated/approximate/shard0.npz
    jobid: 7
    wildcards: fidelity=approximate, shard=0
[Thu Dec 17 10:00:06 2026]
rule hotstart_ilc:
    jobid: 12
[Thu Dec 17 10:00:09 2026]
Finished jobid: 12 (Rule: hotstart_ilc)
[Thu Dec 17 10:00:35 2026]
Finished jobid: 7 (Rule: simulate)
"""


def test_job_windows_read_starts_and_ends_from_the_log():
    t0 = pd.Timestamp("2026-12-17 10:00:00").timestamp()
    jobs = job_windows(LOG, t0)
    assert jobs.loc[7, "rule"] == "simulate" and jobs.loc[12, "rule"] == "hotstart_ilc"
    assert (jobs.loc[7, "start"], jobs.loc[7, "end"]) == (5.0, 35.0)
    assert (jobs.loc[12, "start"], jobs.loc[12, "end"]) == (6.0, 9.0)
    assert stage_of("simulate") == "simulated sets" and stage_of("table1") == "summaries"


def test_benchmark_files_are_read_per_rule(tmp_path):
    rows = "s\th:m:s\n{}\t0:00:01\n"
    for rel, s in [("benchmarks/hotstart_ilc/direct_sys1_task01.tsv", 0.5),
                   ("evidence/split1_k7/benchmarks/train_network_consistent-lag2.tsv", 30),
                   ("evidence/split1_k7/benchmarks/train_network_consistent_sim_only.tsv", 20)]:
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text(rows.format(s))
    table = benchmark_seconds(tmp_path).set_index("rule")["s"].to_dict()
    assert table == {"hotstart_ilc": 0.5, "train_network": 30, "train_network_sim_only": 20}


def test_idle_share_between_two_times_uses_the_samples_around_them():
    samples = pd.DataFrame({"t": [0.0, 1.0, 2.0, 3.0], "main_cpu_s": [0, 0, 0, 0],
                            "idle_s": [0.0, 1.0, 1.0, 2.0], "total_s": [0.0, 2.0, 4.0, 6.0]})
    assert idle_between(samples, 0, 3) == pytest.approx(2 / 6)
    assert idle_between(samples, 1.5, 2.5) == pytest.approx(1 / 4)  # samples at 1 and 3
    assert idle_between(samples, 2, 2) != idle_between(samples, 2, 2)  # nan: no span


def test_a_recorded_command_is_reported(tmp_path, capsys):
    out = tmp_path / "rec"
    code = record([sys.executable, "-c",
                   "import sys, time; t = time.time()\n"
                   "while time.time() - t < 1.2: pass\n"
                   "print('[Thu Dec 17 10:00:05 2026]', 'localrule table1:', '    jobid: 1',"
                   " 'Finished jobid: 1 (Rule: table1)', sep='\\n')"], out, 0.2)
    assert code == 0
    samples = pd.read_csv(out / "samples.tsv", sep="\t")
    cpu = samples["main_cpu_s"]
    assert len(samples) >= 5 and cpu.max() > 0.1 and cpu.is_monotonic_increasing  # its busy loop
    run = pd.read_csv(out / "run.tsv", sep="\t").iloc[0]
    assert run["exit"] == 0 and 1.2 <= run["wall_s"] < 10
    report(out, tmp_path / "results")
    text = capsys.readouterr().out
    assert "1 jobs finished" in text and "main Snakemake process" in text


def test_a_part_is_priced_by_its_planned_jobs_and_the_recorded_seconds(tmp_path):
    """benchmarks/plan_parts.py: a dry run's job stats per rule, priced by hand-made benchmark
    files; a rule with no record is counted apart."""
    from plan_parts import part_table, planned_jobs, recorded_seconds, summary

    (tmp_path / "work").mkdir()
    work = copy_workflow(tmp_path / "work")
    jobs = planned_jobs(work, ["results/benchmark/sys1/task01.json"])
    assert jobs["benchmark_ilc"] == 1 and jobs["build_solver"] >= 1  # from empty: the solvers
    bench = tmp_path / "results" / "benchmarks"
    for name, s in (("hotstart_ilc/a.tsv", 0.5), ("hotstart_ilc/b.tsv", 0.7),
                    ("hotstart_ilc/c.tsv", 1.5)):
        (bench / name).parent.mkdir(parents=True, exist_ok=True)
        (bench / name).write_text(f"s\th:m:s\tmax_rss\n{s}\t0:00:01\t10\n")
    seconds = recorded_seconds([tmp_path / "results"])
    assert seconds.loc["hotstart_ilc", "recorded"] == 3
    table = part_table("p", {"hotstart_ilc": 10, "other": 2}, seconds)
    row = summary(table).loc["p"]
    assert row["jobs"] == 12 and row["hotstart_ilc"] == 10 and row["jobs_unrecorded"] == 2
    assert row["est_job_s"] == pytest.approx(9.0) and row["est_median_s"] == pytest.approx(7.0)
