"""The whole study from an empty results/, repeated on fresh copies, against the speed targets.

Usage: python benchmarks/study_time.py [--repeats 5] [--cores 2] [--all]
                                      [--against REV | --without METHOD,...]

Each repeat copies this checkout's tracked files (no results/, no .snakemake/) to a temporary
folder and times ``snakemake all --cores C`` there; with ``--against REV``, the same for git
revision REV, the two alternating, and the paired ratios of their wall times. By default it
builds the targets of the speed issue's measurement: the hot-start methods direct, burner and
mean (``--all``: every target of ``all``, the copy baseline and the oracle included, which has
no target). With ``--without``, this checkout alternates with itself without those hot-start
methods (``hotstart/methods`` less them): the paired differences are what the methods cost the
study. It prints each run's wall time and the figures of ``stage_times.py``, then the
medians over the runs beside their targets. The ILC run's own median tells the machine's state:
it is pure computation, so when it rises the whole machine is slower, whatever the code.
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from stage_times import figures, show

ROOT = Path(__file__).resolve().parents[1]
RESTRICTED = 'hotstart={"methods": ["direct", "burner", "mean"]}'
STUDY_TARGET_S = 120.0


def fresh_copy(dest: Path, rev: str | None = None) -> None:
    """This checkout's tracked files, with their times, in ``dest``; or revision ``rev``'s."""
    if rev is not None:
        archive = subprocess.run(["git", "archive", "--format=tar", rev], cwd=ROOT,
                                 capture_output=True)
        if archive.returncode != 0:
            sys.exit(f"--against {rev}: not a revision of {ROOT} "
                     f"({archive.stderr.decode().strip()})")
        subprocess.run(["tar", "-x", "-C", str(dest)], input=archive.stdout, check=True)
        return
    names = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for name in filter(None, names):
        src, dst = ROOT / name, dest / name
        if src.is_file():
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst)


def one_run(cores: int, everything: bool, rev: str | None = None,
            methods: list[str] | None = None) -> tuple[float, dict]:
    """Wall seconds of one study from an empty results/, and its stage figures; ``methods``:
    the hot-start methods instead of the config's."""
    with tempfile.TemporaryDirectory(prefix="study_time_") as tmp:
        work = Path(tmp)
        fresh_copy(work, rev)
        cmd = ["snakemake", "all", "--cores", str(cores), "--quiet"]
        if methods is not None:
            cmd += ["--config", f"hotstart={json.dumps({'methods': methods})}"]
        elif not everything:
            cmd += ["--config", RESTRICTED]
        log = work / "snakemake.log"
        t0 = time.perf_counter()
        with log.open("w") as out:
            done = subprocess.run(cmd, cwd=work, stdout=out, stderr=subprocess.STDOUT)
        wall = time.perf_counter() - t0
        if done.returncode != 0:
            sys.exit(f"{' '.join(cmd)} failed (exit {done.returncode}):\n"
                     + "\n".join(log.read_text().splitlines()[-30:]))
        return wall, figures(work / "results")


def paired_ratios(walls: dict[str, list[float]], against: str) -> str:
    """The paired wall-time ratios (this checkout / ``against``, run i against run i) and their
    median, as one line; ``walls``: the revision's runs, then this checkout's."""
    old, new = walls.values()
    ratios = [b / a for a, b in zip(old, new, strict=True)]
    return (f"this checkout / revision {against}, paired runs: "
            + ", ".join(f"{r:.2f}" for r in ratios) + f" (median {statistics.median(ratios):.2f})")


def paired_differences(walls: dict[str, list[float]]) -> str:
    """The paired wall-time differences (the full study minus the one without the methods) and
    their median, as one line; ``walls``: the full study's runs, then those without."""
    full, less = walls.values()
    diffs = [a - b for a, b in zip(full, less, strict=True)]
    ratios = [a / b for a, b in zip(full, less, strict=True)]
    return ("what the methods cost, paired runs: " + ", ".join(f"{d:+.1f} s" for d in diffs)
            + f" (median {statistics.median(diffs):+.1f} s, ratio {statistics.median(ratios):.2f})")


def config_methods() -> list[str]:
    """The hot-start methods of config/config.yaml."""
    import yaml

    with (ROOT / "config" / "config.yaml").open() as f:
        return list(yaml.safe_load(f)["hotstart"]["methods"])


def summary(label: str, walls: list[float], runs: list[dict], cores: int,
            everything: bool) -> None:
    """Medians over the runs, beside their targets."""
    print(f"\n{label}: medians over {len(walls)} runs")
    print(show(f"the whole study, --cores {cores}", statistics.median(walls),
               None if everything else STUDY_TARGET_S, "s"))
    for name, (_, target, unit) in runs[0].items():
        values = [figs[name][0] for figs in runs if name in figs]
        print(show(name, statistics.median(values), target, unit))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5, help="runs, each on a fresh copy")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--all", action="store_true", dest="everything",
                    help="every target of all (copy baseline and oracle included)")
    ap.add_argument("--against", metavar="REV", help="git revision to alternate with")
    ap.add_argument("--without", metavar="METHOD,...",
                    help="alternate with this checkout without these hot-start methods")
    args = ap.parse_args()
    if args.repeats < 1 or args.cores < 1:
        ap.error("--repeats and --cores must be at least 1")
    if args.against is not None and args.without is not None:
        ap.error("--against and --without are two kinds of comparison: give one")
    builds: dict[str, tuple[str | None, list[str] | None]] = {"this checkout": (None, None)}
    if args.against is not None:
        builds = {f"revision {args.against}": (args.against, None), **builds}
    if args.without is not None:
        left_out = [m.strip() for m in args.without.split(",") if m.strip()]
        methods = config_methods()
        unknown = sorted(set(left_out) - set(methods))
        if unknown:
            ap.error(f"--without: not in hotstart/methods of config/config.yaml: {unknown}")
        builds = {"this checkout, all methods": (None, methods),
                  f"this checkout, without {', '.join(left_out)}":
                  (None, [m for m in methods if m not in left_out])}
    walls: dict[str, list[float]] = {label: [] for label in builds}
    runs: dict[str, list[dict]] = {label: [] for label in builds}
    for i in range(args.repeats):
        for label, (rev, methods) in builds.items():
            wall, figs = one_run(args.cores, args.everything or methods is not None, rev,
                                 methods)
            walls[label].append(wall)
            runs[label].append(figs)
            brief = ", ".join(f"{name.split(' (')[0]} {value:.2f}"
                              for name, (value, target, _) in figs.items()
                              if target is not None and not name.startswith("peak"))
            print(f"run {i + 1}, {label}: {wall:.1f} s; {brief}", flush=True)
    for label in builds:
        summary(label, walls[label], runs[label], args.cores, args.everything)
    if args.against is not None:
        print("\nwall time, " + paired_ratios(walls, args.against))
    if args.without is not None:
        print("\nwall time, " + paired_differences(walls))


if __name__ == "__main__":
    main()
