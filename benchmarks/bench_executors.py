"""The executor backends on the full 3D mountain car workload, in one run.

Usage: ``python benchmarks/bench_executors.py [--repeat N] [--runs R] [--episodes E]``.

Trains every scheme of ``specs/mountain_car_3d.yaml`` (``--all``: ten schemes × 25 runs × 300
episodes) four ways: the local backend on 1 and on 2 processes; Ray on 2 workers as ``--backend
ray`` alone uses it (the command starts a Ray instance and stops it); and Ray on 2 workers as a
cluster is used (``ray start --head --num-cpus 2`` beforehand, untimed; the command joins it with
``--address`` and leaves it running). Each configuration runs in a fresh process and results
folder, after one warm-up that fills numba's cache. A configuration's time is the whole training
phase as ``drlspec run`` spends it: making the executor (spawning the pool, starting or joining
Ray), every run (each worker, or the one process, loads the compiled code once) and closing it;
aggregation and plots are the same for every backend and left out.

Prints the wall times (best of ``--repeat``), the parallel efficiency of 2 local processes over 1
(goal ≥ 85 %), Ray's overhead over 2 local processes (goal ≤ 10 %) with its own instance (start and
stop included, and, labelled, without them) and on the running cluster, and the same ratios on CPU
time (every process of a configuration, Ray's daemons included). On a machine that others load,
wall times measure the scheduler more than the backends (Linux's autogroups share the CPUs between
sessions, so one command gets its session's share; the cluster is started in this script's session
so that it gets no share of its own); the CPU ratios vary less with the load, though they too rise
with it. Checks that every backend made bit-identical runs.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
from cpu_meter import TAG, CpuMeter  # beside this script

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "specs" / "mountain_car_3d.yaml"
EFFICIENCY_GOAL = 0.85
OVERHEAD_GOAL = 0.10
RAY = Path(sys.executable).parent / "ray"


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


def _timed(make_executor: Callable, jobs: list, folder: Path, out: Path) -> tuple[float, float, float]:
    """Seconds of the whole training phase, of making the executor (Ray: starting or joining it) and of closing it."""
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
    end = time.perf_counter()
    return end - start, ready - start, end - done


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


OWN, CLUSTER = "ray, 2 workers, own instance", "ray, 2 workers, running cluster"
BACKENDS = {
    "local, 1 process": ("local", 1),
    "local, 2 processes": ("local", 2),
    OWN: ("ray", 2),
    CLUSTER: ("cluster", 2),
}


def _slug(name: str) -> str:
    return "".join(char if char.isalnum() else "-" for char in name)


def _executor(name: str, address: str | None) -> Callable:
    from drlspec.experiments.executors import LocalExecutor
    from drlspec.experiments.ray_executor import RayExecutor

    backend, workers = BACKENDS[name]
    if backend == "local":
        return lambda: LocalExecutor(workers)
    return lambda: RayExecutor(address=address if backend == "cluster" else None, workers=workers)


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@contextlib.contextmanager
def _running_cluster(env: dict[str, str], log: Path) -> Iterator[tuple[str, float]]:
    """A one-node cluster of 2 CPUs as ``ray start --head`` makes it: its address and seconds to start it.

    ``ray start --block`` runs in a process group of its own, so stopping it stops every process of the node;
    not in a session of its own, which would give the node its own share of the CPUs (Linux's autogroups)
    and flatter it against the other configurations on a loaded machine.
    """
    port, temp_dir = _free_port(), tempfile.mkdtemp(prefix="ray-bench-", dir="/tmp")  # Ray's socket paths are short
    command = [str(RAY), "start", "--head", "--block", "--node-ip-address", "127.0.0.1", "--port", str(port)]
    command += ["--num-cpus", "2", "--include-dashboard", "false", "--disable-usage-stats", "--temp-dir", temp_dir]
    command += ["--dashboard-port", str(_free_port()), "--dashboard-agent-listen-port", str(_free_port())]
    start = time.perf_counter()
    with log.open("w") as handle:
        node = subprocess.Popen(command, stdout=handle, stderr=subprocess.STDOUT, env=env, process_group=0)
    try:
        while "Ray runtime started" not in log.read_text():
            if node.poll() is not None or time.perf_counter() - start > 120:
                raise RuntimeError(f"ray start did not come up:\n{log.read_text()}")
            time.sleep(0.2)
        started = time.perf_counter() - start
        time.sleep(3.0)  # a running cluster has settled before a command joins it
        yield f"127.0.0.1:{port}", started
    finally:
        node.send_signal(signal.SIGTERM)
        with contextlib.suppress(subprocess.TimeoutExpired):
            node.wait(timeout=30)
        with contextlib.suppress(ProcessLookupError):
            os.killpg(node.pid, signal.SIGKILL)
        node.wait()
        shutil.rmtree(temp_dir, ignore_errors=True)


def _arguments() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="measure each backend this many times, keep the best")
    parser.add_argument("--runs", type=int, help="runs per scheme (default the spec's, 25)")
    parser.add_argument("--episodes", type=int, help="episodes per run (default the spec's, 300)")
    parser.add_argument("--measure", choices=list(BACKENDS), help=argparse.SUPPRESS)  # one configuration, in a child
    parser.add_argument("--address", help=argparse.SUPPRESS)
    parser.add_argument("--out", type=Path, help=argparse.SUPPRESS)
    return parser.parse_args()


Measured = tuple[float, float, float, float]
"""A configuration's seconds: wall time in all, making the executor, closing it, CPU time of all its processes."""


def _measure(name: str, args: argparse.Namespace) -> Measured:
    """Time ``name`` in a fresh process, as a command would run it (its imports and compiled code its own)."""
    command = [sys.executable, __file__, "--measure", name, "--out", str(args.out / _slug(name))]
    for option in ("runs", "episodes"):
        if getattr(args, option):
            command += [f"--{option}", str(getattr(args, option))]
    env = {key: value for key, value in os.environ.items() if key not in (TAG, "RAY_ADDRESS")}
    if BACKENDS[name][0] != "cluster":
        child = subprocess.run(command, check=True, capture_output=True, text=True, env=env)
    else:
        env[TAG] = uuid.uuid4().hex  # the cluster's processes count as this configuration's
        with _running_cluster(env, args.out / "ray-start.log") as (address, started):
            print(f"  (ray start --head took {started:.1f} s, not counted)", flush=True)
            child = subprocess.run(
                [*command, "--address", address], check=True, capture_output=True, text=True, env=env
            )
    total, up, closing, cpu = (float(word) for word in child.stdout.split()[-4:])
    return total, up, closing, cpu


def main() -> int:
    args = _arguments()
    if args.measure:
        folder, jobs = _jobs(args.runs, args.episodes)
        with CpuMeter() as meter:
            total, up, closing = _timed(_executor(args.measure, args.address), jobs, folder, args.out)
        print(f"{total:.3f} {up:.3f} {closing:.3f} {meter.seconds:.3f}")
        return 0
    with tempfile.TemporaryDirectory(prefix="bench-executors-") as scratch:
        base = Path(scratch)
        os.environ["DRLSPEC_CACHE"] = str(base / "code")
        folder, jobs = _jobs(args.runs, args.episodes)
        _timed(_executor("local, 1 process", None), _jobs(1, 1)[1], folder, base / "warm-up")  # fills numba's cache
        print(f"workload: {len(jobs)} schemes × {jobs[0].runs} runs × {jobs[0].episodes} episodes; {_load()}")
        best: dict[str, Measured] = {}
        learned: dict[str, float] = {}
        results: dict[str, dict[str, bytes]] = {}
        for attempt in range(args.repeat):
            for name in BACKENDS:
                args.out = base / f"attempt-{attempt}"
                args.out.mkdir(parents=True, exist_ok=True)
                measured = _measure(name, args)
                results[name], learning = _runs(args.out / _slug(name))
                print(
                    f"  {name:34s} {measured[0]:6.1f} s wall (making the executor {measured[1]:4.1f} s, closing it "
                    f"{measured[2]:4.1f} s), {measured[3]:6.1f} s CPU, learning in the runs {learning:6.1f} s; "
                    f"load {os.getloadavg()[0]:.1f}",
                    flush=True,
                )
                fastest = min(best.get(name, measured), measured)  # by wall time; CPU time: the least of any
                best[name] = (*fastest[:3], min(best.get(name, measured)[3], measured[3]))
                learned[name] = min(learned.get(name, learning), learning)
        print(_report(best))
        print(_drift(learned))
        print(f"after: {_load()}")
        identical = all(stored == results["local, 1 process"] for stored in results.values())
        print("runs bit-identical across backends:", "yes" if identical else "NO")
        return 0 if identical else 1


def _verdict(value: float, goal: float, higher_is_better: bool) -> str:
    return "met" if (value >= goal if higher_is_better else value <= goal) else "MISSED"


def _drift(learned: dict[str, float]) -> str:
    """Whether the machine ran the same learning at the same speed for every configuration.

    Each run's learning is the same work whatever the backend, so its summed seconds differ only by
    the machine: other load, or a host whose speed changes (a shared VM). Beyond 5 % the ratios
    above compare the machine's moments more than the backends.
    """
    spread = max(learned.values()) / min(learned.values()) - 1
    verdict = "comparable" if spread <= 0.05 else "NOT comparable: the machine's speed changed, measure again"
    return f"learning in the runs differs by {spread:.1%} between configurations: {verdict}"


def _report(best: dict[str, Measured]) -> str:
    """The goals on wall time, and the same ratios on CPU time (what the backends cost, whatever the load)."""
    one, two, own, cluster = (best[name] for name in BACKENDS)
    efficiency = one[0] / (2 * two[0])
    overhead, cluster_overhead = own[0] / two[0] - 1, cluster[0] / two[0] - 1
    own_work, local_work = own[0] - own[1] - own[2], two[0] - two[1] - two[2]
    goal = f"(goal ≤ {OVERHEAD_GOAL:.0%})"
    return "\n".join(
        [
            f"best wall times: local 1 = {one[0]:.1f} s, local 2 = {two[0]:.1f} s, "
            f"ray 2 own instance = {own[0]:.1f} s, ray 2 on a running cluster = {cluster[0]:.1f} s",
            f"parallel efficiency on 2 cores: {efficiency:.1%} (goal ≥ {EFFICIENCY_GOAL:.0%}) "
            + _verdict(efficiency, EFFICIENCY_GOAL, True),
            f"Ray overhead over local 2, own instance, its start and stop included: {overhead:+.1%} {goal} "
            + _verdict(overhead, OVERHEAD_GOAL, False),
            f"  starting Ray took {own[1]:.1f} s and stopping it {own[2]:.1f} s; excluding both (the runs alone, "
            f"{own_work:.1f} s against local's {local_work:.1f} s): {own_work / local_work - 1:+.1%}",
            f"Ray overhead over local 2, running cluster (joining and leaving it included): {cluster_overhead:+.1%} "
            f"{goal} " + _verdict(cluster_overhead, OVERHEAD_GOAL, False),
            f"  joining the cluster took {cluster[1]:.1f} s and leaving it {cluster[2]:.1f} s",
            f"CPU time: local 1 = {one[3]:.1f} s, local 2 = {two[3]:.1f} s, ray own = {own[3]:.1f} s, "
            f"ray cluster = {cluster[3]:.1f} s; work efficiency of 2 processes {one[3] / two[3]:.1%}, "
            f"Ray's CPU overhead over local {own[3] / two[3] - 1:+.1%} (own), {cluster[3] / two[3] - 1:+.1%} (cluster)",
        ]
    )


if __name__ == "__main__":
    sys.exit(main())
