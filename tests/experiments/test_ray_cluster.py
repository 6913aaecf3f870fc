"""A two-node Ray cluster on this machine (a head and a worker on 127.0.0.1, one CPU each), as
``ray start`` makes one: a small reproduction uses both nodes and equals the local backend's."""

from __future__ import annotations

import contextlib
import importlib.util
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from drlspec import api

MC3D = "specs/mountain_car_3d.yaml"
LABELS = ["DRL-ObsL-Ind", "CRL-9a"]
WORKLOAD = {"runs": 4, "episodes": 50, "quiet": True}
RAY = Path(sys.executable).parent / "ray"

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(
        importlib.util.find_spec("ray") is None or not RAY.exists(), reason="ray is not installed (drlspec[ray])"
    ),
]


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def start_node(log: Path, *args: str) -> subprocess.Popen:
    """``ray start --block`` in a session of its own: stopping it stops every process of that node."""
    command = [str(RAY), "start", "--block", "--node-ip-address", "127.0.0.1", "--num-cpus", "1", *args]
    command += ["--dashboard-agent-listen-port", str(free_port()), "--disable-usage-stats"]
    env = {key: value for key, value in os.environ.items() if key != "RAY_ADDRESS"}
    with log.open("w") as handle:
        return subprocess.Popen(command, stdout=handle, stderr=subprocess.STDOUT, env=env, start_new_session=True)


def wait_for(condition: Callable[[], bool], what: str, node: subprocess.Popen | None = None) -> None:
    """Poll ``condition`` for up to 90 s; fail at once when ``node`` has exited."""
    deadline = time.monotonic() + 90.0
    while not condition():
        if node is not None and node.poll() is not None:
            raise RuntimeError(f"ray start exited with {node.returncode} before {what} was up")
        if time.monotonic() > deadline:
            raise TimeoutError(f"the Ray cluster did not come up: {what}")
        time.sleep(0.5)


def stop_node(node: subprocess.Popen) -> None:
    """SIGTERM (``ray start --block`` then stops its node's processes), SIGKILL to the session if it lingers."""
    if node.poll() is None:
        node.send_signal(signal.SIGTERM)
        with contextlib.suppress(subprocess.TimeoutExpired):
            node.wait(timeout=30)
    with contextlib.suppress(ProcessLookupError):
        os.killpg(node.pid, signal.SIGKILL)  # whatever of that node is left
    node.wait()


@pytest.fixture
def cluster(tmp_path: Path) -> Iterator[str]:
    """The address of a fresh two-node cluster; always torn down."""
    port = free_port()
    temp_dir = tempfile.mkdtemp(prefix="drlspec-ray-", dir="/tmp")  # short: Ray's socket paths have a limit
    head_log, worker_log = tmp_path / "head.log", tmp_path / "worker.log"
    nodes = [
        start_node(
            head_log,
            "--head",
            "--port",
            str(port),
            "--temp-dir",
            temp_dir,
            "--dashboard-port",
            str(free_port()),
            "--include-dashboard",
            "false",
        )
    ]
    try:
        wait_for(lambda: "Ray runtime started" in head_log.read_text(), "the head node", nodes[0])
        nodes.append(start_node(worker_log, "--address", f"127.0.0.1:{port}"))
        wait_for(lambda: "Ray runtime started" in worker_log.read_text(), "the worker node", nodes[1])
        yield f"127.0.0.1:{port}"
    finally:
        for node in reversed(nodes):
            stop_node(node)
        shutil.rmtree(temp_dir, ignore_errors=True)


def curves(folder: Path) -> dict[str, bytes]:
    return {p.parent.name: p.read_bytes() for p in sorted(folder.glob("*/episodes.csv"))}


def test_a_reproduction_across_two_nodes_equals_the_local_one(
    cluster: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import ray

    from drlspec.experiments.ray_executor import RayExecutor

    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path / "cache"))
    api.run(MC3D, LABELS, jobs=2, out=str(tmp_path / "local"), **WORKLOAD)
    if ray.is_initialized():
        ray.shutdown()
    with RayExecutor(address=cluster) as executor:
        executor.connect()
        wait_for(lambda: sum(node["Alive"] for node in ray.nodes()) == 2, "two live nodes")
        nodes = {node["NodeID"] for node in ray.nodes() if node["Alive"]}
        api.run(MC3D, LABELS, out=str(tmp_path / "ray"), executor=executor, **WORKLOAD)
    assert len(executor.placements) == len(LABELS) * WORKLOAD["runs"]
    assert set(executor.placements.values()) == nodes  # both nodes trained runs
    assert curves(tmp_path / "ray") == curves(tmp_path / "local")
    assert set(curves(tmp_path / "local")) == set(LABELS)
