"""The study on a real single-node SLURM cluster started on this machine (tests/cluster/slurm.sh).

The smoke study runs through workflow/profiles/slurm (Snakemake's SLURM executor plugin): its run
files must equal the local run's byte for byte, its jobs must really have been SLURM jobs, and a
broken input must fail the run in bounded time, naming the failed job's log. Every call is bounded
in time; a cluster that does not start fails the tests (it does not skip them).
"""

import shutil
import subprocess
import time
from pathlib import Path

import pytest

from conftest import ROOT, copy_workflow

SCRIPT = ROOT / "tests" / "cluster" / "slurm.sh"
PROFILE = ["--workflow-profile", "workflow/profiles/slurm"]


def bounded(cmd: list[str], cwd: Path, seconds: float) -> subprocess.CompletedProcess:
    """Run ``cmd`` with a hard time limit that also stops the SLURM jobs it submitted
    (SIGINT to Snakemake cancels them; KILL 60 s later if it does not exit)."""
    return subprocess.run(["timeout", "--foreground", "-s", "INT", "-k", "60", str(seconds), *cmd],
                          cwd=cwd, capture_output=True, text=True)


@pytest.fixture(scope="module")
def cluster():
    out = subprocess.run(["bash", str(SCRIPT), "start"], capture_output=True, text=True,
                         timeout=300)
    if out.returncode != 0:
        pytest.fail(f"the SLURM test cluster did not start:\n{out.stdout[-2000:]}"
                    f"{out.stderr[-3000:]}")
    yield
    subprocess.run(["scancel", "-u", "root"], capture_output=True, timeout=30)
    subprocess.run(["bash", str(SCRIPT), "stop"], capture_output=True, timeout=120)


@pytest.fixture(scope="module")
def slurm_study(cluster, smoke, tmp_path_factory):
    root = copy_workflow(tmp_path_factory.mktemp("slurm"))
    t0 = time.perf_counter()
    out = bounded(["snakemake", *PROFILE, "all", "--configfile", "config/smoke.yaml"], root, 900)
    elapsed = time.perf_counter() - t0
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return root, out.stdout + out.stderr, elapsed


def test_the_smoke_study_on_slurm_equals_the_local_run(slurm_study, smoke):
    root, log, elapsed = slurm_study
    runs = sorted(p.relative_to(root) for p in (root / "results").glob("**/*.json")
                  if "/hotstart/" in str(p) or "/benchmark/" in str(p))
    assert len(runs) == 12 + 8 * 5  # every benchmark and hot-started run of `all`
    for rel in runs:
        assert (root / rel).read_bytes() == (smoke / rel).read_bytes(), rel
    assert (root / "results/table1.csv").read_bytes() == (smoke / "results/table1.csv").read_bytes()
    submitted = log.count("with SLURM jobid")
    assert submitted >= 5, log[-3000:]  # the jobs really went through SLURM
    print(f"smoke study on SLURM: {elapsed:.0f} s, {submitted} SLURM jobs")


def test_a_broken_input_fails_the_run_in_bounded_time_naming_the_log(slurm_study):
    root, _, _ = slurm_study
    solver = root / "results" / "solvers" / "control_step_rk1.so"
    solver.write_bytes(b"not a shared library")
    target = "results/benchmark/sys1/task01.json"
    t0 = time.perf_counter()
    out = bounded(["snakemake", *PROFILE, target, "--force", "--configfile", "config/smoke.yaml"],
                  root, 300)
    elapsed = time.perf_counter() - t0
    text = out.stdout + out.stderr
    assert out.returncode not in (0, 124), text[-3000:]  # failed, and not by the time limit
    assert elapsed < 240, elapsed
    assert "results/logs/benchmark_ilc/sys1_task01.log" in text, text[-3000:]
    shutil.rmtree(root / ".snakemake" / "locks", ignore_errors=True)
