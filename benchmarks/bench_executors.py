"""The executor backends on the full 3D mountain car workload, in one run.

Usage: ``python benchmarks/bench_executors.py [--repeat N] [--runs R] [--episodes E]``.

Trains every scheme of ``specs/mountain_car_3d.yaml`` (``--all``: ten schemes × 25 runs × 300
episodes) with the local backend on 1 and 2 processes and with Ray on 2 workers (a Ray instance
this script starts), each in a fresh process and results folder, after one warm-up that fills
numba's cache. A configuration's time is the whole training phase as ``drlspec run`` spends it:
making the executor (spawning the pool, starting Ray), every run (each worker, or the one process,
loads the compiled code once) and closing it; aggregation and plots are the same for every backend
and left out.

Prints the wall times (best of ``--repeat``), the parallel efficiency of 2 local processes over 1
(goal ≥ 85 %) and Ray's overhead over 2 local processes (goal ≤ 10 %), and the same two ratios on
CPU time (every process of a configuration, Ray's daemons included). On a machine that others load,
wall times measure the scheduler more than the backends (Linux's autogroups share the CPUs between
sessions, so one command gets its session's share); the CPU ratios say what each backend costs
whatever the load. Checks that every backend made bit-identical runs.
"""

from __future__ import annotations

import argparse
import importlib
import os
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from collections.abc import Callable
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "specs" / "mountain_car_3d.yaml"
EFFICIENCY_GOAL = 0.85
OVERHEAD_GOAL = 0.10
TAG = "DRLSPEC_BENCH_TAG"


def _jobs(runs: int | None, episodes: int | None) -> tuple[Path, list]:
    """The search path and one :class:`SchemeJob` per scheme of the spec, as ``drlspec run --all`` makes them."""
    from drlspec.api import load_spec
    from drlspec.codegen.render import build_package
    from drlspec.experiments.cache import cached_package
    from drlspec.experiments.package import code_fingerprint, import_package
    from drlspec.experiments.runner import SchemeJob

    folder, name = cached_package(build_package(load_spec(str(SPEC))))
    package = import_package(folder, name)
    jobs = []
    for label, module in package.SCHEMES.items():
        scheme = importlib.import_module(f"{name}.schemes.{module}")
        experiment = scheme.EXPERIMENT
        jobs.append(
            SchemeJob(
                label,
                scheme.__name__,
                runs or experiment["runs"],
                episodes or experiment["episodes"],
                experiment["seed"],
                code_fingerprint(scheme),
            )
        )
    return folder, jobs


class CpuMeter:
    """CPU seconds of this process (less the meter's own thread) and of every process carrying this run's
    tag in its environment (the pool's workers, Ray's daemons and workers, which inherit it), sampled
    from ``/proc`` twice a second while they live."""

    def __init__(self) -> None:
        self.tag = f"{TAG}={uuid.uuid4().hex}".encode()
        os.environ[TAG] = self.tag.split(b"=", 1)[1].decode()
        self.ticks: dict[tuple[int, int], int] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._sample, daemon=True)
        self._own = self._meter_own = 0.0

    def __enter__(self) -> CpuMeter:
        self._own = time.process_time()
        self._thread.start()
        return self

    def __exit__(self, *_: object) -> None:
        self._stop.set()
        self._thread.join()
        self._own = time.process_time() - self._own - self._meter_own

    def _sample(self) -> None:
        while True:
            for status in Path("/proc").glob("[0-9]*/stat"):
                self._read(status.parent)
            self._meter_own = time.thread_time()
            if self._stop.wait(0.5):
                return

    def _read(self, folder: Path) -> None:
        try:
            if self.tag not in (folder / "environ").read_bytes().split(b"\0"):
                return
            fields = (folder / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            return
        start, used = int(fields[19]), int(fields[11]) + int(fields[12])  # starttime, utime + stime
        self.ticks[(int(folder.name), start)] = used

    @property
    def seconds(self) -> float:
        return self._own + sum(self.ticks.values()) / os.sysconf("SC_CLK_TCK")


def _timed(make_executor: Callable, jobs: list, folder: Path, out: Path) -> tuple[float, float]:
    """Seconds of the whole training phase, and of the part after the executor was up and before it closed."""
    from drlspec.experiments.runner import run_jobs

    start = time.perf_counter()
    executor = make_executor()
    connect = getattr(executor, "connect", None)
    if connect is not None:
        connect()
    ready = time.perf_counter()
    try:
        run_jobs(jobs, folder, out, quiet=True, executor=executor)
        done = time.perf_counter()
    finally:
        executor.close()
    return time.perf_counter() - start, done - ready


def _runs(out: Path) -> tuple[dict[str, bytes], float]:
    """Every stored run's returns and steps, byte for byte, and the runs' learning seconds summed."""
    stored, seconds = {}, 0.0
    for path in sorted(out.glob("*/runs/run_*[0-9].npz")):
        with np.load(path) as data:
            stored[str(path.relative_to(out))] = data["returns"].tobytes() + data["steps"].tobytes()
            seconds += float(data["seconds"])
    return stored, seconds


def _load() -> str:
    one, five, fifteen = os.getloadavg()
    return f"load average {one:.2f}, {five:.2f}, {fifteen:.2f} on {os.cpu_count()} CPUs"


BACKENDS = {
    "local, 1 process": ("local", 1),
    "local, 2 processes": ("local", 2),
    "ray, 2 workers": ("ray", 2),
}


def _slug(name: str) -> str:
    return "".join(char if char.isalnum() else "-" for char in name)


def _executor(name: str) -> Callable:
    from drlspec.experiments.executors import LocalExecutor
    from drlspec.experiments.ray_executor import RayExecutor

    backend, workers = BACKENDS[name]
    return (lambda: RayExecutor(workers=workers)) if backend == "ray" else (lambda: LocalExecutor(workers))


def _arguments() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="measure each backend this many times, keep the best")
    parser.add_argument("--runs", type=int, help="runs per scheme (default the spec's, 25)")
    parser.add_argument("--episodes", type=int, help="episodes per run (default the spec's, 300)")
    parser.add_argument("--measure", choices=list(BACKENDS), help=argparse.SUPPRESS)  # one configuration, in a child
    parser.add_argument("--out", type=Path, help=argparse.SUPPRESS)
    return parser.parse_args()


def _measure(name: str, args: argparse.Namespace) -> tuple[float, float, float]:
    """Time ``name`` in a fresh process, as a command would run it (its imports and compiled code its own)."""
    command = [sys.executable, __file__, "--measure", name, "--out", str(args.out / _slug(name))]
    for option in ("runs", "episodes"):
        if getattr(args, option):
            command += [f"--{option}", str(getattr(args, option))]
    child = subprocess.run(command, check=True, capture_output=True, text=True)
    total, inner, cpu = child.stdout.split()[-3:]
    return float(total), float(inner), float(cpu)


def main() -> int:
    args = _arguments()
    if args.measure:
        folder, jobs = _jobs(args.runs, args.episodes)
        with CpuMeter() as meter:
            total, inner = _timed(_executor(args.measure), jobs, folder, args.out)
        print(f"{total:.3f} {inner:.3f} {meter.seconds:.3f}")
        return 0
    with tempfile.TemporaryDirectory(prefix="bench-executors-") as scratch:
        base = Path(scratch)
        os.environ["DRLSPEC_CACHE"] = str(base / "code")
        folder, jobs = _jobs(args.runs, args.episodes)
        _timed(_executor("local, 1 process"), _jobs(1, 1)[1], folder, base / "warm-up")  # fills numba's cache
        print(f"workload: {len(jobs)} schemes × {jobs[0].runs} runs × {jobs[0].episodes} episodes; {_load()}")
        best: dict[str, tuple[float, float, float]] = {}
        results: dict[str, dict[str, bytes]] = {}
        for attempt in range(args.repeat):
            for name in BACKENDS:
                args.out = base / f"attempt-{attempt}"
                measured = _measure(name, args)
                results[name], learning = _runs(args.out / _slug(name))
                print(
                    f"  {name:20s} {measured[0]:7.1f} s wall (executor up to closing {measured[1]:6.1f} s), "
                    f"{measured[2]:6.1f} s CPU, learning summed over the runs {learning:6.1f} s; "
                    f"load {os.getloadavg()[0]:.1f}",
                    flush=True,
                )
                best[name] = min(best.get(name, measured), measured)
        print(_report(best))
        print(f"after: {_load()}")
        identical = all(stored == results["local, 1 process"] for stored in results.values())
        print("runs bit-identical across backends:", "yes" if identical else "NO")
        return 0 if identical else 1


def _verdict(value: float, goal: float, higher_is_better: bool) -> str:
    return "met" if (value >= goal if higher_is_better else value <= goal) else "MISSED"


def _report(best: dict[str, tuple[float, float, float]]) -> str:
    """The goals on wall time, and the same ratios on CPU time (what the backends cost, whatever the load)."""
    one, two, ray = (best[name] for name in BACKENDS)
    efficiency, overhead = one[0] / (2 * two[0]), ray[0] / two[0] - 1
    cpu_efficiency, cpu_overhead = one[2] / two[2], ray[2] / two[2] - 1
    return "\n".join(
        [
            f"best wall times: local 1 = {one[0]:.1f} s, local 2 = {two[0]:.1f} s, ray 2 = {ray[0]:.1f} s",
            f"parallel efficiency on 2 cores: {efficiency:.1%} (goal ≥ {EFFICIENCY_GOAL:.0%}) "
            + _verdict(efficiency, EFFICIENCY_GOAL, True),
            f"Ray overhead over local: {overhead:+.1%} (goal ≤ {OVERHEAD_GOAL:.0%}) "
            + _verdict(overhead, OVERHEAD_GOAL, False),
            f"Ray's own start and stop: {ray[0] - ray[1]:.1f} s of its wall time",
            f"CPU time: local 1 = {one[2]:.1f} s, local 2 = {two[2]:.1f} s, ray 2 = {ray[2]:.1f} s; "
            f"work efficiency of 2 processes {cpu_efficiency:.1%}, Ray's CPU overhead over local {cpu_overhead:+.1%}",
        ]
    )


if __name__ == "__main__":
    sys.exit(main())
