"""Wall time of the full 3D mountain car reproduction, cold and warm, on this machine.

Usage: ``python benchmarks/bench_reproduction.py [jobs]``.

Runs ``drlspec run specs/mountain_car_3d.yaml --all`` (10 schemes × 25 runs × 300 episodes)
twice in fresh processes: first with empty compilation caches (numba's and drlspec's), then
again with the caches the first run left. Prints both times and the ratio to the 60 s goal,
then the comparison with the original runs (``compare_3dmc.py``).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOAL_S = 60.0


def timed_run(out: Path, env: dict[str, str], jobs: str) -> float:
    """Seconds for one full reproduction into ``out``."""
    command = [
        sys.executable,
        "-m",
        "drlspec_cli.app",
        "run",
        "specs/mountain_car_3d.yaml",
        "--all",
        "--jobs",
        jobs,
        "--quiet",
        "--out",
        str(out),
    ]
    start = time.perf_counter()
    subprocess.run(command, cwd=ROOT, env=env, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> int:
    jobs = sys.argv[1] if len(sys.argv) > 1 else "2"
    with tempfile.TemporaryDirectory() as scratch:
        base = Path(scratch)
        env = dict(os.environ, DRLSPEC_CACHE=str(base / "code"), NUMBA_CACHE_DIR=str(base / "numba"))
        cold = timed_run(base / "cold", env, jobs)
        warm = timed_run(base / "warm", env, jobs)
        print(f"cold caches: {cold:6.1f} s  ({cold / GOAL_S:.2f} of the {GOAL_S:.0f} s goal)")
        print(f"warm caches: {warm:6.1f} s  ({warm / GOAL_S:.2f} of the {GOAL_S:.0f} s goal)")
        return subprocess.run(
            [sys.executable, str(ROOT / "benchmarks" / "compare_3dmc.py"), str(base / "warm")], check=False
        ).returncode


if __name__ == "__main__":
    sys.exit(main())
