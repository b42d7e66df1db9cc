"""The helpers of workflow/profiles/slurm-batched, against fake SLURM commands (no cluster).

Fake ``squeue``, ``scontrol``, ``sacct``, ``sbatch`` and ``scancel`` on ``PATH`` answer what a
test tells them, call by call, and record how they were called: every branch of the status
command (running, success, failed; from squeue, scontrol or sacct; with and without an
accounting database; a controller that does not answer), the cancel and submit commands, and
the job script template that gives the job's Snakemake the cores SLURM allocated.
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import pytest
import yaml

from conftest import ROOT

PROFILE = ROOT / "workflow" / "profiles" / "slurm-batched"
COMMANDS = ("squeue", "scontrol", "sacct", "sbatch", "scancel")

# A fake SLURM command: the k-th call answers with the k-th response written for it (the last one
# once they run out): exit status, stdout and stderr; a call with no response exits 99. Every call
# is recorded as a line of tab-separated words in calls.
FAKE = r"""#!/bin/sh
name=$(basename "$0")
dir=$FAKE_SLURM_DIR
line=$name
for arg in "$@"; do line="$line	$arg"; done
printf '%s\n' "$line" >> "$dir/calls"
k=$(grep -c "^$name	\|^$name\$" "$dir/calls")
while [ "$k" -gt 0 ] && [ ! -e "$dir/$name.$k.rc" ]; do k=$((k - 1)); done
if [ "$k" -eq 0 ]; then echo "fake $name: no answer written for this call" >&2; exit 99; fi
cat "$dir/$name.$k.out"
cat "$dir/$name.$k.err" >&2
exit "$(cat "$dir/$name.$k.rc")"
"""

SLURM_INVALID = "slurm_load_jobs error: Invalid job id specified\n"
SLURM_DOWN = "slurm_load_jobs error: Unable to contact slurm controller (connect failure)\n"
NO_ACCOUNTING = "Slurm accounting storage is disabled\n"


class FakeSlurm:
    """Fake SLURM commands in a folder put first on PATH."""

    def __init__(self, root: Path):
        self.dir = root / "fake"
        self.bin = root / "bin"
        self.dir.mkdir()
        self.bin.mkdir()
        for name in COMMANDS:
            path = self.bin / name
            path.write_text(FAKE)
            path.chmod(0o755)
        (self.dir / "calls").touch()

    def answer(self, name: str, *responses: tuple[int, str, str]) -> None:
        """The answers of ``name``'s calls in turn: (exit status, stdout, stderr)."""
        for k, (rc, out, err) in enumerate(responses, start=1):
            (self.dir / f"{name}.{k}.rc").write_text(str(rc))
            (self.dir / f"{name}.{k}.out").write_text(out)
            (self.dir / f"{name}.{k}.err").write_text(err)

    def run(self, script: str | Path, *args: str, cwd: Path | None = None,
            **env: str) -> subprocess.CompletedProcess:
        environ = {**os.environ, "PATH": f"{self.bin}{os.pathsep}{os.environ['PATH']}",
                   "FAKE_SLURM_DIR": str(self.dir), "SLURM_STATUS_PAUSE": "0", **env}
        return subprocess.run([str(script), *args], capture_output=True, text=True, env=environ,
                              cwd=cwd, timeout=60)

    def calls(self, name: str | None = None) -> list[list[str]]:
        lines = (self.dir / "calls").read_text().splitlines()
        return [c for c in (line.split("\t") for line in lines) if name in (None, c[0])]


@pytest.fixture()
def slurm(tmp_path) -> FakeSlurm:
    return FakeSlurm(tmp_path)


def scontrol_record(state: str, exit_code: str = "0:0") -> str:
    """One line of ``scontrol show job -o``, as SLURM 22.05 writes it (abridged)."""
    return (f"JobId=42 JobName=ilc_benchmark_benchmark_ilc UserId=root(0) Priority=1 "
            f"JobState={state} Reason=None Dependency=(null) Requeue=1 Restarts=0 BatchFlag=1 "
            f"ExitCode={exit_code} DerivedExitCode=0:0 RunTime=00:00:07 NumCPUs=2\n")


def status(slurm: FakeSlurm, jobid: str = "42", **env: str) -> subprocess.CompletedProcess:
    out = slurm.run(PROFILE / "status.sh", jobid, **env)
    assert out.returncode != 0 or len(out.stdout.splitlines()) == 1, out.stdout
    return out


# --- the status command -------------------------------------------------------------------------

@pytest.mark.parametrize("state", ["PENDING", "CONFIGURING", "RUNNING", "COMPLETING",
                                   "SUSPENDED", "REQUEUED", "RESIZING", "SIGNALING"])
def test_a_job_squeue_lists_as_active_is_running(slurm, state):
    slurm.answer("squeue", (0, f"{state}\n", ""))
    out = status(slurm)
    assert (out.returncode, out.stdout) == (0, "running\n"), out.stderr
    assert slurm.calls() == [["squeue", "-h", "-j", "42", "-o", "%T"]]  # one call, nothing else


@pytest.mark.parametrize(("state", "verdict"), [("COMPLETED", "success"), ("FAILED", "failed"),
                                                ("CANCELLED", "failed"), ("TIMEOUT", "failed")])
def test_an_ended_state_in_squeue_decides_at_once(slurm, state, verdict):
    slurm.answer("squeue", (0, f"{state}\n", ""))
    assert status(slurm).stdout == f"{verdict}\n"
    assert [c[0] for c in slurm.calls()] == ["squeue"]


def test_a_job_that_left_squeue_and_completed_with_exit_code_0_succeeded(slurm):
    slurm.answer("squeue", (0, "", ""))
    slurm.answer("scontrol", (0, scontrol_record("COMPLETED", "0:0"), ""))
    out = status(slurm)
    assert (out.returncode, out.stdout) == (0, "success\n"), out.stderr
    assert slurm.calls("scontrol") == [["scontrol", "show", "job", "-o", "42"]]
    assert slurm.calls("sacct") == []


@pytest.mark.parametrize(("state", "exit_code"), [
    ("FAILED", "1:0"), ("CANCELLED", "0:15"), ("TIMEOUT", "0:0"), ("OUT_OF_MEMORY", "0:125"),
    ("NODE_FAIL", "0:0"), ("PREEMPTED", "0:0"), ("BOOT_FAIL", "0:0"), ("DEADLINE", "0:0"),
    ("COMPLETED", "0:9"),  # completed, yet killed by a signal: not a success
])
def test_a_job_that_left_squeue_and_did_not_complete_cleanly_failed(slurm, state, exit_code):
    slurm.answer("squeue", (0, "", ""))
    slurm.answer("scontrol", (0, scontrol_record(state, exit_code), ""))
    out = status(slurm)
    assert (out.returncode, out.stdout) == (0, "failed\n"), out.stderr


def test_a_job_scontrol_still_sees_active_is_running(slurm):
    slurm.answer("squeue", (0, "", ""))  # e.g. a partition squeue does not show
    slurm.answer("scontrol", (0, scontrol_record("RUNNING"), ""))
    assert status(slurm).stdout == "running\n"


@pytest.mark.parametrize(("record", "verdict"), [
    ("COMPLETED|0:0\n", "success"), ("FAILED|2:0\n", "failed"),
    ("CANCELLED by 0|0:15\n", "failed"), ("RUNNING|0:0\n", "running"),
    ("COMPLETED|1:0\n", "failed"),
])
def test_a_job_the_controller_forgot_is_decided_by_the_accounting_database(slurm, record,
                                                                            verdict):
    slurm.answer("squeue", (1, "", SLURM_INVALID))
    slurm.answer("scontrol", (1, "", SLURM_INVALID))
    slurm.answer("sacct", (0, record, ""))
    out = status(slurm)
    assert (out.returncode, out.stdout) == (0, f"{verdict}\n"), out.stderr
    assert slurm.calls("sacct") == [["sacct", "-n", "-X", "-P", "-o", "State,ExitCode", "-j",
                                     "42"]]


def test_without_an_accounting_database_a_forgotten_job_failed_and_is_never_running(slurm):
    slurm.answer("squeue", (1, "", SLURM_INVALID))
    slurm.answer("scontrol", (1, "", SLURM_INVALID))
    slurm.answer("sacct", (1, "", NO_ACCOUNTING))
    out = status(slurm)
    assert (out.returncode, out.stdout) == (0, "failed\n")
    assert "no longer knows job 42" in out.stderr and "accounting storage is disabled" in out.stderr


def test_a_job_no_record_of_which_exists_failed(slurm):
    slurm.answer("squeue", (0, "", ""))
    slurm.answer("scontrol", (1, "", SLURM_INVALID))
    slurm.answer("sacct", (0, "", ""))  # an accounting database without the job
    out = status(slurm)
    assert (out.returncode, out.stdout) == (0, "failed\n")
    assert "sacct has no record of it" in out.stderr


def test_a_controller_that_answers_again_is_asked_again(slurm):
    slurm.answer("squeue", (1, "", SLURM_DOWN), (0, "RUNNING\n", ""))
    out = status(slurm)
    assert (out.returncode, out.stdout) == (0, "running\n")
    assert len(slurm.calls("squeue")) == 2


@pytest.mark.parametrize("where", ["squeue", "scontrol"])
def test_a_controller_that_does_not_answer_stops_the_run_after_the_tries(slurm, where):
    if where == "scontrol":
        slurm.answer("squeue", (0, "", ""))
    slurm.answer(where, (1, "", SLURM_DOWN))
    out = status(slurm, SLURM_STATUS_TRIES="3")
    assert out.returncode == 1 and out.stdout == ""  # Snakemake: "Failed to obtain job status"
    assert "Unable to contact slurm controller" in out.stderr
    assert len(slurm.calls(where)) == 3


def test_a_state_it_does_not_know_stops_the_run(slurm):
    slurm.answer("squeue", (0, "", ""))
    slurm.answer("scontrol", (0, scontrol_record("WIBBLING"), ""))
    out = status(slurm)
    assert out.returncode == 1 and out.stdout == ""
    assert "WIBBLING" in out.stderr


def test_a_job_id_with_a_cluster_asks_that_cluster(slurm):
    slurm.answer("squeue", (0, "CLUSTER: beta\n", ""))
    slurm.answer("scontrol", (0, "CLUSTER: beta\n" + scontrol_record("COMPLETED"), ""))
    assert status(slurm, "42;beta").stdout == "success\n"
    assert slurm.calls("squeue") == [["squeue", "-M", "beta", "-h", "-j", "42", "-o", "%T"]]
    assert slurm.calls("scontrol")[0][:3] == ["scontrol", "-M", "beta"]


def test_the_status_command_needs_one_job_id(slurm):
    out = slurm.run(PROFILE / "status.sh")
    assert out.returncode == 2 and "usage" in out.stderr
    assert slurm.calls() == []


# --- the cancel command -------------------------------------------------------------------------

def test_cancel_runs_one_scancel_for_all_jobs(slurm):
    slurm.answer("scancel", (0, "", ""))
    out = slurm.run(PROFILE / "cancel.sh", "11", "12", "13")
    assert out.returncode == 0, out.stderr
    assert slurm.calls() == [["scancel", "11", "12", "13"]]


def test_cancelling_jobs_that_have_ended_is_not_an_error(slurm):
    slurm.answer("scancel", (1, "", "scancel: error: Kill job error on job id 11: Invalid job id "
                             "specified\nscancel: error: Kill job error on job id 12: Job/step "
                             "already completing or completed\n"))
    out = slurm.run(PROFILE / "cancel.sh", "11", "12")
    assert out.returncode == 0, out.stderr


def test_any_other_scancel_error_is_reported(slurm):
    slurm.answer("scancel", (1, "", "scancel: error: Unable to contact slurm controller\n"))
    out = slurm.run(PROFILE / "cancel.sh", "11")
    assert out.returncode == 1
    assert "Unable to contact slurm controller" in out.stderr


def test_cancel_passes_each_jobs_cluster(slurm):
    slurm.answer("scancel", (0, "", ""))
    out = slurm.run(PROFILE / "cancel.sh", "11;alpha", "12", "13;alpha", "14;beta")
    assert out.returncode == 0, out.stderr
    assert slurm.calls() == [["scancel", "12"], ["scancel", "-M", "alpha", "11", "13"],
                             ["scancel", "-M", "beta", "14"]]


def test_cancel_needs_job_ids(slurm):
    out = slurm.run(PROFILE / "cancel.sh")
    assert out.returncode == 2 and slurm.calls() == []


# --- the submit command -------------------------------------------------------------------------

def test_submit_runs_sbatch_parsable_with_the_options_and_a_log_under_results(slurm, tmp_path):
    slurm.answer("sbatch", (0, "1234\n", ""))
    out = slurm.run(PROFILE / "submit.sh", "--job-name=benchmark_ilc", "--partition=main",
                    "--account=none", "--cpus-per-task=2", "--mem=1000", "--time=20",
                    "/x/snakejob.sh", cwd=tmp_path)
    assert (out.returncode, out.stdout) == (0, "1234\n"), out.stderr
    assert slurm.calls() == [["sbatch", "--parsable", "--output=results/logs/slurm/%x-%j.log",
                              "--job-name=benchmark_ilc", "--partition=main",
                              "--cpus-per-task=2", "--mem=1000", "--time=20", "/x/snakejob.sh"]]
    assert (tmp_path / "results" / "logs" / "slurm").is_dir()  # sbatch does not make it


def test_submit_passes_an_sbatch_refusal_on(slurm, tmp_path):
    slurm.answer("sbatch", (1, "", "sbatch: error: Batch job submission failed: More processors "
                            "requested than permitted\n"))
    out = slurm.run(PROFILE / "submit.sh", "--cpus-per-task=8", "/x/job.sh", cwd=tmp_path)
    assert out.returncode == 1 and out.stdout == ""
    assert "More processors requested than permitted" in out.stderr


# --- the job script -----------------------------------------------------------------------------

def job_script(tmp_path: Path, command: str) -> Path:
    """The job script template filled in as Snakemake fills it in (str.format)."""
    path = tmp_path / "snakejob.sh"
    path.write_text((PROFILE / "jobscript.sh").read_text().format(
        properties='{"type": "group", "threads": 2}', exec_job=command))
    path.chmod(0o755)
    return path


def test_the_job_script_gives_snakemake_the_allocated_cores(slurm, tmp_path):
    command = "cd '/tmp' && echo snakemake --cores 'all' --attempt 1 '$HOME' && exit 0 || exit 1"
    out = slurm.run(job_script(tmp_path, command), SLURM_CPUS_PER_TASK="3", SLURM_JOB_ID="77")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[1] == "snakemake --cores 3 --attempt 1 $HOME"  # the rest as Snakemake wrote it
    assert re.fullmatch(r"jobscript\.sh: SLURM job 77 on \?, cores 3, start \d+\.\d{3}", lines[0])
    assert re.fullmatch(r"jobscript\.sh: SLURM job 77 end \d+\.\d{3} exit 0", lines[2])
    assert lines[3].startswith("jobscript.sh: CPU time") and len(lines) == 6  # then `times`
    assert re.fullmatch(r"\d+m[\d.]+s \d+m[\d.]+s", lines[5])  # user, system of the command


def test_the_job_script_outside_slurm_runs_the_command_as_written(slurm, tmp_path):
    out = slurm.run(job_script(tmp_path, "echo snakemake --cores 2 --attempt 1 && exit 0"))
    assert out.stdout.splitlines()[1] == "snakemake --cores 2 --attempt 1"


def test_the_job_script_exits_with_the_commands_status(slurm, tmp_path):
    out = slurm.run(job_script(tmp_path, "false --cores 2 && exit 0 || exit 1"),
                    SLURM_CPUS_PER_TASK="2")
    assert out.returncode == 1
    assert re.search(r"^jobscript\.sh: SLURM job \? end \S+ exit 1$", out.stdout, re.M)


# --- the profile --------------------------------------------------------------------------------

def test_the_profile_names_its_helpers_and_the_pinned_plugin():
    profile = yaml.safe_load((PROFILE / "profile.yaml").read_text())
    assert profile["executor"] == "cluster-generic"
    helpers = [profile["cluster-generic-submit-cmd"].split()[0],
               *(f"{PROFILE.relative_to(ROOT)}/{profile[key]}"
                 for key in ("cluster-generic-status-cmd", "cluster-generic-cancel-cmd"))]
    for helper in helpers:
        assert os.access(ROOT / helper, os.X_OK), helper
    assert (PROFILE / profile["jobscript"]).is_file()
    pin = "snakemake-executor-plugin-cluster-generic==1.0.9"
    assert pin in (ROOT / "environment.txt").read_text().split()
    assert f"- {pin}" in (ROOT / "workflow" / "envs" / "study.yaml").read_text()
