"""The study on a real single-node SLURM cluster started on this machine (tests/cluster/slurm.sh).

The smoke study runs through both SLURM profiles: workflow/profiles/slurm (Snakemake's SLURM
executor plugin) and workflow/profiles/slurm-batched (the cluster-generic plugin with sbatch, whose
group jobs run their members side by side). Each run's files must equal the local run's byte for
byte, its jobs must really have been SLURM jobs, and a broken input must fail the run in bounded
time, naming the failed job's log. For the batched profile also: a group's members overlap in
time and take less than the sum of their times; a job killed with scancel fails the run, and a
rerun finishes it with the same results; an interrupted run (SIGINT) cancels its SLURM jobs.
Every call is bounded in time; a cluster that does not start fails the tests (it does not skip
them).
"""

from __future__ import annotations

import contextlib
import csv
import re
import shutil
import signal
import subprocess
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from conftest import ROOT, copy_workflow

pytestmark = pytest.mark.cluster  # a SLURM started on this machine (as root)

SCRIPT = ROOT / "tests" / "cluster" / "slurm.sh"
PROFILE = ["--workflow-profile", "workflow/profiles/slurm"]
BATCHED = ["--workflow-profile", "workflow/profiles/slurm-batched"]
SMOKE = ["--configfile", "config/smoke.yaml"]
ILC_LOG = re.compile(r"results/logs/(?:benchmark|hotstart|twin)_ilc/\S+\.log")
JOB_SPAN = re.compile(r"^job: start (\d+\.\d+) end (\d+\.\d+) \(Unix s\)$", re.M)


def bounded(cmd: list[str], cwd: Path, seconds: float) -> subprocess.CompletedProcess:
    """Run ``cmd`` with a hard time limit that also stops the SLURM jobs it submitted
    (SIGINT to Snakemake cancels them; KILL 60 s later if it does not exit)."""
    return subprocess.run(["timeout", "--foreground", "-s", "INT", "-k", "60", str(seconds), *cmd],
                          cwd=cwd, capture_output=True, text=True)


def squeue() -> list[tuple[str, str, str]]:
    """(job id, state, name) of every job in the queue."""
    out = subprocess.run(["squeue", "-h", "-o", "%i|%T|%j"], capture_output=True, text=True,
                         timeout=20)
    return [tuple(line.split("|", 2)) for line in out.stdout.splitlines() if line.count("|") == 2]


@dataclass
class QueueWatch:
    """What squeue shows, sampled every half second while a run goes on (a thread)."""

    seen: dict[str, set[str]] = field(default_factory=dict)  # job id -> states seen
    _stop: threading.Event = field(default_factory=threading.Event)

    def __enter__(self) -> QueueWatch:
        self._thread = threading.Thread(target=self._watch, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(timeout=30)

    def _watch(self) -> None:
        while not self._stop.wait(0.5):
            for jobid, state, _ in squeue():
                self.seen.setdefault(jobid, set()).add(state)


def external_ids(log: str) -> list[str]:
    """The SLURM job ids Snakemake submitted, from its log (either plugin)."""
    return re.findall(r"with (?:SLURM jobid|external jobid '?)(\d+)", log)


def run_files(root: Path) -> list[Path]:
    return sorted(p.relative_to(root) for p in (root / "results").glob("**/*.json")
                  if "/hotstart/" in str(p) or "/benchmark/" in str(p))


def assert_equals_local(root: Path, smoke: Path) -> None:
    runs = run_files(root)
    assert len(runs) == 12 + 8 * 7  # every benchmark and hot-started run of `all`
    for rel in runs:
        assert (root / rel).read_bytes() == (smoke / rel).read_bytes(), rel
    assert (root / "results/table1.csv").read_bytes() == (smoke / "results/table1.csv").read_bytes()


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


# --- workflow/profiles/slurm: Snakemake's SLURM executor plugin -----------------------------------

@pytest.fixture(scope="module")
def slurm_study(cluster, smoke, tmp_path_factory):
    root = copy_workflow(tmp_path_factory.mktemp("slurm"))
    t0 = time.perf_counter()
    out = bounded(["snakemake", *PROFILE, "all", *SMOKE], root, 900)
    elapsed = time.perf_counter() - t0
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return root, out.stdout + out.stderr, elapsed


def test_the_smoke_study_on_slurm_equals_the_local_run(slurm_study, smoke):
    root, log, elapsed = slurm_study
    assert_equals_local(root, smoke)
    submitted = log.count("with SLURM jobid")
    assert submitted >= 5, log[-3000:]  # the jobs really went through SLURM
    print(f"smoke study on SLURM: {elapsed:.0f} s, {submitted} SLURM jobs")


def test_a_broken_input_fails_the_run_in_bounded_time_naming_the_log(slurm_study):
    root, _, _ = slurm_study
    broken_input_fails(root, PROFILE)


def broken_input_fails(root: Path, profile: list[str]) -> None:
    """A corrupted compiled solver fails its ILC job, and the run, naming the job's log."""
    solver = root / "results" / "solvers" / "control_step_rk1.so"
    solver.write_bytes(b"not a shared library")
    target = "results/benchmark/sys1/task01.json"
    t0 = time.perf_counter()
    out = bounded(["snakemake", *profile, target, "--force", *SMOKE], root, 300)
    elapsed = time.perf_counter() - t0
    text = out.stdout + out.stderr
    assert out.returncode not in (0, 124), text[-3000:]  # failed, and not by the time limit
    assert elapsed < 240, elapsed
    assert "results/logs/benchmark_ilc/sys1_task01.log" in text, text[-3000:]
    shutil.rmtree(root / ".snakemake" / "locks", ignore_errors=True)


# --- workflow/profiles/slurm-batched: the cluster-generic plugin with sbatch ----------------------

@pytest.fixture(scope="module")
def batched_study(cluster, smoke, tmp_path_factory):
    root = copy_workflow(tmp_path_factory.mktemp("batched"))
    t0 = time.perf_counter()
    with QueueWatch() as watch:
        out = bounded(["snakemake", *BATCHED, "all", *SMOKE], root, 600)
    elapsed = time.perf_counter() - t0
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return root, out.stdout + out.stderr, elapsed, watch.seen


@dataclass
class GroupJob:
    """A SLURM job of the batched profile, from its log under results/logs/slurm/."""

    jobid: str
    wall: float  # s, the job script's end minus its start
    members: list[str]  # the logs of the ILC jobs it ran

    @classmethod
    def read(cls, path: Path) -> GroupJob:
        text = path.read_text()
        start = re.search(r"^jobscript\.sh: SLURM job (\d+) .* start (\d+\.\d+)$", text, re.M)
        end = re.search(r"^jobscript\.sh: SLURM job \d+ end (\d+\.\d+) exit 0$", text, re.M)
        assert start and end, text[-2000:]
        members = sorted(set(ILC_LOG.findall(text)))
        return cls(start[1], float(end[1]) - float(start[2]), members)


def member_span(root: Path, log: str) -> tuple[float, float]:
    """An ILC job's start and end, as it logs them (Unix s, to the millisecond)."""
    m = JOB_SPAN.search((root / log).read_text())
    assert m, log
    return float(m[1]), float(m[2])


def member_seconds(root: Path, log: str) -> float:
    """An ILC job's wall time from its benchmark file (Snakemake's measurement, column s)."""
    rule, stem = Path(log).parent.name, Path(log).stem
    with open(root / "results" / "benchmarks" / rule / f"{stem}.tsv") as fh:
        return float(next(csv.DictReader(fh, delimiter="\t"))["s"])


def test_the_smoke_study_through_the_batched_profile_equals_the_local_run(batched_study, smoke):
    root, log, elapsed, seen = batched_study
    assert_equals_local(root, smoke)
    ids = external_ids(log)
    assert len(ids) >= 5 and len(set(ids)) == len(ids), log[-3000:]  # real SLURM jobs
    assert set(seen) <= set(ids), (seen, ids)  # squeue showed only this run's jobs...
    assert len(set(seen) & set(ids)) >= len(ids) // 2, (seen, ids)  # ... and most of them
    logs = {GroupJob.read(p).jobid for p in (root / "results" / "logs" / "slurm").glob("*.log")}
    assert logs == set(ids)  # each SLURM job logged under results/logs/slurm, with its id
    print(f"smoke study, batched profile: {elapsed:.0f} s, {len(ids)} SLURM jobs "
          f"({len(seen)} seen in squeue)")


def test_a_group_jobs_members_run_side_by_side(batched_study):
    root, _, _, _ = batched_study
    groups = [g for g in map(GroupJob.read, (root / "results" / "logs" / "slurm").glob("*.log"))
              if len(g.members) > 1]
    # every ILC job, grouped: the benchmark's, the twins' and the 7 methods' hot starts
    assert sum(len(g.members) for g in groups) == 12 + 12 + 8 * 7, groups
    for group in groups:
        spans = sorted(member_span(root, m) for m in group.members)
        overlaps = sum(b[0] < a[1] for a, b in zip(spans, spans[1:], strict=False))
        busy = max(end for _, end in spans) - spans[0][0]  # first member's start to last's end
        total = sum(member_seconds(root, m) for m in group.members)
        print(f"group job {group.jobid}: {len(group.members)} members, {overlaps} overlaps; "
              f"wall {group.wall:.1f} s, members {busy:.1f} s, members' sum {total:.1f} s")
        assert overlaps >= 1, (group, spans)
        assert busy < total, (group, busy, total)
        # The group job's wall time against its members' sum is a speed figure (printed above;
        # benchmarks/cluster_time.py gives a group job's CPU per member), not asserted: the
        # job's own Snakemake start and end (about 3 s) make it depend on the machine's load.


@contextlib.contextmanager
def drained(cmd: list[str], root: Path) -> Iterator[tuple[subprocess.Popen, Callable[[], str]]]:
    """A running command whose output a thread reads as it comes, as a terminal would.

    An unread pipe fills (64 KiB) and blocks Snakemake's main thread in its log handler, which
    swallows a KeyboardInterrupt (Snakemake 9.27 ``ColorizingTextHandler.emit``): a Ctrl-C test
    must not test that. Yields the process and a function that returns its output so far."""
    lines: list[str] = []
    with subprocess.Popen(cmd, cwd=root, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True) as run:
        reader = threading.Thread(target=lambda: lines.extend(run.stdout), daemon=True)
        reader.start()
        try:
            yield run, lambda: "".join(lines)
        finally:
            if run.poll() is None:
                run.kill()
            reader.join(timeout=30)


def test_a_job_killed_with_scancel_fails_the_run_and_a_rerun_finishes_it(batched_study, smoke):
    root, _, _, _ = batched_study
    # The hot-start runs as targets: Snakemake rebuilds a missing file it is asked for, not one
    # whose consumers (Table I) are up to date.
    targets = [str(p) for p in run_files(root) if "/hotstart/" in str(p)]
    cmd = ["timeout", "--foreground", "-s", "INT", "-k", "60", "300", "snakemake", *BATCHED,
           *targets, "--forcerun", "hotstart_ilc", *SMOKE]
    t0 = time.perf_counter()
    with drained(cmd, root) as (run, output):
        victim = None
        while victim is None and run.poll() is None and time.perf_counter() - t0 < 200:
            victim = next((j for j, state, name in squeue()
                           if state == "RUNNING" and name.startswith("ilc_hotstart")), None)
            time.sleep(0.5)
        assert victim, "no hot-start group job was seen running"
        victim_log = root / "results" / "logs" / "slurm" / f"ilc_hotstart_hotstart_ilc-{victim}.log"
        t1 = time.perf_counter()
        while not (victim_log.exists() and ILC_LOG.search(victim_log.read_text())):
            assert time.perf_counter() - t1 < 60, "the group job started no member"
            time.sleep(0.2)
        time.sleep(0.5)  # its first members are under way
        subprocess.run(["scancel", victim], check=True, timeout=30)
        run.wait(timeout=420)
    log = output()
    elapsed = time.perf_counter() - t0
    assert run.returncode not in (0, 124), log[-3000:]  # failed, and not by the time limit
    # The group that failed is the one scancel killed: its members that had started.
    failed = set(ILC_LOG.findall(log[log.index("Error in group"):]))
    started = set(ILC_LOG.findall(victim_log.read_text()))
    assert started and started <= failed, (started, failed)
    missing = [t for t in targets if not (root / t).exists()]
    print(f"killed SLURM job {victim}: the run failed after {elapsed:.0f} s, "
          f"{len(missing)} hot-start runs missing")
    assert missing
    shutil.rmtree(root / ".snakemake" / "locks", ignore_errors=True)
    out = bounded(["snakemake", *BATCHED, *targets, "--rerun-incomplete", *SMOKE], root, 400)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert_equals_local(root, smoke)


def test_an_interrupted_batched_run_cancels_its_slurm_jobs(batched_study):
    root, _, _, _ = batched_study
    targets = [str(p) for p in run_files(root) if "/hotstart/" in str(p)]
    # Status checks 10 s apart: the executor takes the jobs it is checking out of the list it
    # cancels from (docs/cluster.md), so an interrupt during a check would miss them.
    cmd = ["timeout", "--foreground", "-s", "INT", "-k", "60", "300", "snakemake", *BATCHED,
           *targets, "--forcerun", "hotstart_ilc", "--seconds-between-status-checks", "10",
           *SMOKE]
    with drained(cmd, root) as (run, output):
        t0 = time.perf_counter()
        while run.poll() is None and time.perf_counter() - t0 < 200:
            if any(state == "RUNNING" and name.startswith("ilc_hotstart")
                   for _, state, name in squeue()):
                break
            time.sleep(0.5)
        time.sleep(2)  # every group job submitted; its first status check is over
        run.send_signal(signal.SIGINT)  # Ctrl-C; timeout passes it on to Snakemake
        t1 = time.perf_counter()
        run.wait(timeout=120)
    log = output()
    stopped = time.perf_counter() - t1
    ids = external_ids(log)
    assert len(ids) >= 2 and run.returncode != 0, log[-3000:]
    time.sleep(6)  # SLURM's KillWait (5 s) after scancel's SIGTERM
    states = {j: scontrol_state(j) for j in ids}
    print(f"interrupted: Snakemake stopped {stopped:.1f} s after SIGINT; its SLURM jobs: {states}")
    assert stopped < 60, stopped
    assert set(states.values()) == {"CANCELLED"}, states  # scancel ended them, not their end
    shutil.rmtree(root / ".snakemake" / "locks", ignore_errors=True)


def scontrol_state(jobid: str) -> str:
    out = subprocess.run(["scontrol", "show", "job", "-o", jobid], capture_output=True,
                         text=True, timeout=20)
    m = re.search(r" JobState=(\w+)", out.stdout)
    return m[1] if m else out.stderr.strip()


def test_a_broken_input_fails_the_batched_run_in_bounded_time_naming_the_log(batched_study):
    root, _, _, _ = batched_study
    broken_input_fails(root, BATCHED)
