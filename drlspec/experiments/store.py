"""The results folder: one subfolder per scheme, written so an interrupted run resumes.

Layout of ``<out>/<label>/``: ``runs/run_001.npz`` (one per finished run, written
atomically), ``settings.json`` (what produced them), and after aggregation
``episodes.csv``, ``curve.csv``, ``summary.json`` and ``curve.png``.
"""

from __future__ import annotations

import csv
import json
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from drlspec.errors import UsageError


def _atomic_write(path: Path, write: Any, mode: str = "w") -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, mode) as handle:
            write(handle)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_json(path: Path, data: Any) -> None:
    """Write JSON atomically, keys in a stable order."""
    _atomic_write(path, lambda h: h.write(json.dumps(data, indent=2, sort_keys=True) + "\n"))


class SchemeStore:
    """The results subfolder of one scheme."""

    def __init__(self, root: Path, label: str):
        self.path = root / label
        self.runs_dir = self.path / "runs"

    def claim(self, settings: dict[str, Any]) -> None:
        """Record the settings, refusing to mix runs made with different ones."""
        file = self.path / "settings.json"
        if file.exists():
            existing = json.loads(file.read_text(encoding="utf-8"))
            if existing != settings:
                changed = sorted(k for k in settings if existing.get(k) != settings[k])
                raise UsageError(
                    f"{self.path} holds runs made with other settings ({', '.join(changed)}); "
                    "choose another --out folder or delete it"
                )
        else:
            write_json(file, settings)

    def run_file(self, index: int) -> Path:
        """Where run ``index`` (0-based) is stored."""
        return self.runs_dir / f"run_{index + 1:03d}.npz"

    def done(self, index: int) -> bool:
        """Whether run ``index`` has finished earlier."""
        return self.run_file(index).exists()

    def save_run(self, index: int, returns: np.ndarray, steps: np.ndarray, seconds: float) -> None:
        """Store one finished run."""
        _atomic_write(
            self.run_file(index),
            lambda h: np.savez(h, returns=returns, steps=steps, seconds=np.float64(seconds)),
            mode="wb",
        )

    def load_runs(self, count: int) -> tuple[np.ndarray, np.ndarray, float]:
        """Returns (runs × episodes × agents), steps (runs × episodes) and total seconds."""
        returns, steps, seconds = [], [], 0.0
        for index in range(count):
            with np.load(self.run_file(index)) as data:
                returns.append(data["returns"])
                steps.append(data["steps"])
                seconds += float(data["seconds"])
        return np.stack(returns), np.stack(steps), seconds

    def write_tables(self, performance: np.ndarray, index_name: str) -> None:
        """``episodes.csv`` (long format) and ``curve.csv`` (mean and SE per episode)."""
        runs, episodes = performance.shape

        def episodes_csv(handle: Any) -> None:
            writer = csv.writer(handle, lineterminator="\n")
            writer.writerow(["run", "episode", index_name])
            for run in range(runs):
                for episode in range(episodes):
                    writer.writerow([run + 1, episode + 1, repr(float(performance[run, episode]))])

        def curve_csv(handle: Any) -> None:
            writer = csv.writer(handle, lineterminator="\n")
            writer.writerow(["episode", "mean", "sem"])
            mean = performance.mean(axis=0)
            sem = performance.std(axis=0, ddof=1) / np.sqrt(runs) if runs > 1 else np.zeros(episodes)
            for episode in range(episodes):
                writer.writerow([episode + 1, repr(float(mean[episode])), repr(float(sem[episode]))])

        _atomic_write(self.path / "episodes.csv", episodes_csv)
        _atomic_write(self.path / "curve.csv", curve_csv)


def read_curve(folder: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``episode, mean, sem`` columns of a scheme's ``curve.csv``."""
    data = np.loadtxt(folder / "curve.csv", delimiter=",", skiprows=1, ndmin=2)
    return data[:, 0], data[:, 1], data[:, 2]
