"""CPU time of a benchmarked command and of every process it starts, from ``/proc`` (Linux)."""

from __future__ import annotations

import os
import threading
import time
import uuid
from pathlib import Path

TAG = "DRLSPEC_BENCH_TAG"
"""The environment variable whose value marks the processes a measurement counts."""


class CpuMeter:
    """CPU seconds of this process (less the meter's own thread) and of every process carrying this run's
    tag in its environment (the pool's workers, Ray's daemons and workers, which inherit it), sampled
    from ``/proc`` twice a second while they live.

    The tag is ``$DRLSPEC_BENCH_TAG`` when set (a cluster started for this configuration carries it),
    else a new one; what tagged processes had used before the meter started is not counted."""

    def __init__(self) -> None:
        os.environ[TAG] = os.environ.get(TAG) or uuid.uuid4().hex
        self.tag = f"{TAG}={os.environ[TAG]}".encode()
        self.ticks: dict[tuple[int, int], int] = {}
        self.before: dict[tuple[int, int], int] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._sample, daemon=True)
        self._own = self._meter_own = 0.0

    def __enter__(self) -> CpuMeter:
        self._own = time.process_time()
        self._sweep()
        self.before = dict(self.ticks)
        self._thread.start()
        return self

    def __exit__(self, *_: object) -> None:
        self._stop.set()
        self._thread.join()
        self._own = time.process_time() - self._own - self._meter_own

    def _sample(self) -> None:
        while True:
            self._sweep()
            self._meter_own = time.thread_time()
            if self._stop.wait(0.5):
                return

    def _sweep(self) -> None:
        for status in Path("/proc").glob("[0-9]*/stat"):
            self._read(status.parent)

    def _read(self, folder: Path) -> None:
        if folder.name == str(os.getpid()):  # counted by process_time, and tagged when a cluster is
            return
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
        used = sum(ticks - self.before.get(process, 0) for process, ticks in self.ticks.items())
        return self._own + used / os.sysconf("SC_CLK_TCK")
