"""Wall time of a full ``drlspec reproduce`` from cold caches, then of re-rendering the finished report.

Usage: ``python benchmarks/bench_reproduce.py [OUT] [--jobs J] [--table T ...]``.

Runs ``drlspec reproduce`` in a fresh process with empty compilation caches (drlspec's code cache
and numba's) into ``OUT`` (default: a new temporary folder, kept so the report can be read), then
runs it again, which finds every run stored and only re-renders the report. Prints both times, the
per-table times of the cold run, the CPU time of all its processes (what two idle cores would need at
least) and the load average before and after (other work on the machine slows the measurement; the
goal is 15 minutes on two cores).
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOAL_S = 15 * 60.0


def timed(command: list[str], env: dict[str, str]) -> tuple[float, float, str]:
    """Wall seconds and CPU seconds (the command and every process it waited for) of one command, and its output."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, env=env, check=False, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if done.returncode not in (0, 1):  # 1: a figure outside its band, still a finished reproduction
        sys.stderr.write(done.stderr[-4000:])
    return wall, cpu, done.stdout


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", type=Path)
    parser.add_argument("--jobs", default="2")
    parser.add_argument("--table", action="append", default=[])
    args = parser.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="drlspec-reproduce-"))
    caches = Path(tempfile.mkdtemp(prefix="drlspec-caches-"))
    env = dict(os.environ, DRLSPEC_CACHE=str(caches / "code"), NUMBA_CACHE_DIR=str(caches / "numba"))
    command = [sys.executable, "-m", "drlspec_cli.app", "reproduce", "--out", str(out), "--jobs", args.jobs, "--quiet"]
    for table in args.table:
        command += ["--table", table]
    load_before = os.getloadavg()
    cold, cold_cpu, printed = timed(command, env)
    load_after = os.getloadavg()
    warm, warm_cpu, _ = timed(command, env)
    print(printed, end="")
    print(f"cold caches, nothing stored: {cold:7.1f} s ({cold / GOAL_S:.2f} of the 15-minute goal)")
    print(f"  CPU time of all its processes: {cold_cpu:.1f} s, i.e. at least {cold_cpu / 2:.1f} s on 2 idle cores")
    print(f"finished, re-rendered:       {warm:7.1f} s (CPU {warm_cpu:.1f} s)")
    print(
        f"load average before: {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f}; "
        f"after: {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f} (1, 5, 15 min)"
    )
    print(f"report: {out / 'REPORT.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
