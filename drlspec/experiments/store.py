"""The results folder: one subfolder per scheme, written so an interrupted run resumes.

Layout of ``<out>/<label>/``: ``runs/run_001.npz`` (one per finished run, written
atomically), ``settings.json`` (what produced them), ``spec.yaml`` (the spec that generated
the code, when known), and after aggregation
``episodes.csv``, ``agents.csv``, ``curve.csv``, ``summary.json`` and ``curve.png``.
"""

from __future__ import annotations

import csv
import fcntl
import json
import math
import os
import sys
import tempfile
import unicodedata
import zipfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from drlspec.errors import DrlspecError, UsageError
from drlspec.experiments.summary import Summary


def atomic_write(path: Path, write: Any, mode: str = "w") -> None:
    """Write ``path`` through a temporary file and a rename: readers never see half a file, and a link
    planted at ``path`` is replaced, not written through."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        encoding = None if "b" in mode else "utf-8"
        with os.fdopen(fd, mode, encoding=encoding) as handle:
            write(handle)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_json(path: Path, data: Any) -> None:
    """Write standard JSON (NaN and infinities as ``null``) atomically, keys in a stable order."""
    text = json.dumps(_finite_json(data), indent=2, sort_keys=True, allow_nan=False) + "\n"
    atomic_write(path, lambda h: h.write(text))


LOCK_NAME = ".drlspec.lock"
SPEC_COPY = "spec.yaml"
"""The copy of the spec kept in each scheme's folder: ``drlspec evaluate`` generates the code again from it."""


class ResultsError(DrlspecError):
    """A results folder that cannot be used as it is (damaged, locked, not writable); exit code 1."""


def ensure_folder(path: Path) -> None:
    """Create the results folder ``path``, refusing a file in its place."""
    if path.exists() and not path.is_dir():
        raise ResultsError(f"{path} is a file, not a results folder; choose another --out")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise ResultsError(f"{path}: a parent of the results folder is a file; choose another --out") from None
    except OSError as err:
        raise ResultsError(f"cannot create the results folder {path}: {err.strerror}") from None


@contextmanager
def results_lock(out: Path) -> Iterator[None]:
    """Hold the results folder ``out`` for one command: a second one refuses instead of mixing runs.

    An ``fcntl`` lock belongs to the open file, so the kernel releases it when the process ends,
    however it ends: a lock file left by a killed run never blocks the next one.
    """
    ensure_folder(out)
    try:  # never through a link: a received results folder must not aim the pid write at another file
        fd = os.open(out / LOCK_NAME, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644)
        handle = os.fdopen(fd, "a+", encoding="utf-8")
    except OSError as err:
        raise ResultsError(f"cannot write in the results folder {out}: {err.strerror}") from None
    with handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.seek(0)
            holder = handle.read(32).strip() or "another process"
            raise ResultsError(
                f"{out} is in use by another drlspec run (pid {holder}); wait for it to finish or choose another --out"
            ) from None
        handle.seek(0)
        handle.truncate()
        handle.write(str(os.getpid()))
        handle.flush()
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


class DamagedRun(Exception):
    """A run file that cannot be read back as a finished run."""


def _finite_json(value: Any) -> Any:
    """``value`` with NaN and infinities as ``null``: results files are standard JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: _finite_json(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [_finite_json(item) for item in value]
    return value


def read_run(path: Path, episodes: int | None = None) -> tuple[np.ndarray, np.ndarray, float]:
    """A stored run's (returns, steps, seconds), checked; :class:`DamagedRun` says what is wrong."""
    try:
        with np.load(path, allow_pickle=False) as data:
            returns, steps, seconds = data["returns"], data["steps"], data["seconds"]
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as err:
        raise DamagedRun(f"unreadable ({type(err).__name__})") from None
    if returns.ndim != 2 or steps.shape != returns.shape[:1] or seconds.shape != ():
        raise DamagedRun("arrays of the wrong shape")
    if episodes is not None and steps.shape[0] != episodes:
        raise DamagedRun(f"{steps.shape[0]} episodes instead of {episodes}")
    if returns.dtype.kind != "f" or steps.dtype.kind not in "iu" or seconds.dtype.kind != "f":
        raise DamagedRun("arrays of the wrong type")
    if not np.isfinite(returns).all() or not math.isfinite(float(seconds)) or float(seconds) < 0:
        raise DamagedRun("non-finite returns or time")
    if (steps < 0).any():
        raise DamagedRun("negative step counts")
    return returns, steps, float(seconds)


class SchemeStore:
    """The results subfolder of one scheme."""

    def __init__(self, root: Path, label: str):
        self.path = root / label
        self.runs_dir = self.path / "runs"
        self.episodes: int | None = None
        self._damaged: set[int] = set()

    def _settings(self, file: Path) -> dict[str, Any]:
        try:
            existing = json.loads(file.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, ValueError) as err:
            detail = err.strerror if isinstance(err, OSError) else "not valid JSON"
            raise ResultsError(
                f"{file} is damaged ({detail}); delete {self.path} (its runs are retrained) or choose another --out"
            ) from None
        if not isinstance(existing, dict):
            raise ResultsError(f"{file} is damaged (not a JSON object); delete {self.path} or choose another --out")
        return existing

    def claim(self, settings: dict[str, Any]) -> None:
        """Record the settings, refusing to mix runs made with different ones."""
        file = self.path / "settings.json"
        self.episodes = settings.get("episodes")
        for folder in (self.path, self.runs_dir):
            if folder.is_symlink():
                raise ResultsError(f"{folder} is a link; results are written only inside the results folder")
        if file.exists():
            existing = self._settings(file)
            if existing != settings:
                changed = sorted(k for k in settings if existing.get(k) != settings[k])
                raise UsageError(
                    f"{self.path} holds runs made with other settings ({', '.join(changed)}); "
                    "choose another --out folder or delete it"
                )
        else:
            write_json(file, settings)

    def keep_spec(self, text: str) -> None:
        """Keep the text of the spec whose generated code trains the runs (:data:`SPEC_COPY`)."""
        atomic_write(self.path / SPEC_COPY, lambda handle: handle.write(text))

    def run_file(self, index: int) -> Path:
        """Where run ``index`` (0-based) is stored."""
        return self.runs_dir / f"run_{index + 1:03d}.npz"

    def done(self, index: int) -> bool:
        """Whether run ``index`` has finished earlier; a damaged run file is reported and not done."""
        file = self.run_file(index)
        if not file.exists():
            return False
        try:
            read_run(file, self.episodes)
        except DamagedRun as err:
            if index not in self._damaged:
                self._damaged.add(index)
                sys.stderr.write(f"drlspec: {file} is damaged ({err}); that run is trained again\n")
            return False
        return True

    def save_run(
        self, index: int, returns: np.ndarray, steps: np.ndarray, seconds: float, **episode_data: np.ndarray
    ) -> None:
        """Store one finished run; ``episode_data``: further per-episode arrays (outcomes, index terms)."""
        arrays: dict[str, Any] = {"returns": returns, "steps": steps, "seconds": np.float64(seconds), **episode_data}
        atomic_write(self.run_file(index), lambda h: np.savez(h, **arrays), mode="wb")

    def load_episode_data(self, count: int, name: str) -> np.ndarray | None:
        """The per-episode array ``name`` of runs 0 … count − 1 stacked (``None`` if a run lacks it)."""
        arrays = []
        for index in range(count):
            with np.load(self.run_file(index), allow_pickle=False) as data:
                if name not in data.files:
                    return None
                arrays.append(data[name])
        return np.stack(arrays)

    def load_runs(self, count: int) -> tuple[np.ndarray, np.ndarray, float]:
        """Returns (runs × episodes × agents), steps (runs × episodes) and total seconds."""
        returns, steps, seconds = [], [], 0.0
        for index in range(count):
            try:
                run_returns, run_steps, run_seconds = read_run(self.run_file(index), self.episodes)
            except DamagedRun as err:
                raise ResultsError(
                    f"{self.run_file(index)} is damaged ({err}); delete it and run again to retrain it"
                ) from None
            returns.append(run_returns)
            steps.append(run_steps)
            seconds += run_seconds
        return np.stack(returns), np.stack(steps), seconds

    def write_tables(
        self,
        performance: np.ndarray,
        index_name: str,
        companions: dict[str, np.ndarray] | None = None,
        curves: np.ndarray | None = None,
    ) -> None:
        """``episodes.csv`` (long format: the index, then its ``companions``) and ``curve.csv`` (mean, SE).

        ``curve.csv`` holds the mean and SE over runs of ``curves`` (the index's per-run curves, e.g. a
        trailing mean), by default of the index itself.
        """
        runs, episodes = performance.shape
        extra = companions or {}

        def episodes_csv(handle: Any) -> None:
            writer = csv.writer(handle, lineterminator="\n")
            writer.writerow(["run", "episode", index_name, *extra])
            for run in range(runs):
                for episode in range(episodes):
                    values = [performance[run, episode], *(column[run, episode] for column in extra.values())]
                    writer.writerow([run + 1, episode + 1, *(repr(float(v)) for v in values)])

        def curve_csv(handle: Any) -> None:
            writer = csv.writer(handle, lineterminator="\n")
            writer.writerow(["episode", "mean", "sem"])
            source = performance if curves is None else curves
            mean = source.mean(axis=0)
            sem = source.std(axis=0, ddof=1) / np.sqrt(runs) if runs > 1 else np.zeros(episodes)
            for episode in range(episodes):
                writer.writerow([episode + 1, repr(float(mean[episode])), repr(float(sem[episode]))])

        atomic_write(self.path / "episodes.csv", episodes_csv)
        atomic_write(self.path / "curve.csv", curve_csv)

    def write_agents(self, returns: np.ndarray, steps: np.ndarray, agents: list[str]) -> None:
        """``agents.csv`` (tidy, long format): ``run, episode, agent, return, steps``, one row per agent.

        ``returns`` is runs × episodes × agents, ``steps`` runs × episodes (shared by the agents).
        """
        runs, episodes, count = returns.shape
        names = agents if len(agents) == count else [f"agent_{i + 1}" for i in range(count)]

        def agents_csv(handle: Any) -> None:
            writer = csv.writer(handle, lineterminator="\n")
            writer.writerow(["run", "episode", "agent", "return", "steps"])
            for run in range(runs):
                for episode in range(episodes):
                    for agent, name in enumerate(names):
                        value = repr(float(returns[run, episode, agent]))
                        writer.writerow([run + 1, episode + 1, name, value, int(steps[run, episode])])

        atomic_write(self.path / "agents.csv", agents_csv)


def read_curve(folder: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``episode, mean, sem`` columns of a scheme's ``curve.csv``."""
    file = folder / "curve.csv"
    try:
        data = np.loadtxt(file, delimiter=",", skiprows=1, ndmin=2, dtype=np.float64)
    except (OSError, ValueError, UnicodeDecodeError) as err:
        detail = err.strerror if isinstance(err, OSError) and err.strerror else "not three numeric columns"
        raise ResultsError(f"{file} is damaged ({detail}); run `drlspec run` again to rewrite it") from None
    if data.shape[1] != 3 or data.shape[0] == 0 or not np.isfinite(data).all():
        raise ResultsError(f"{file} is damaged (not three finite numeric columns); run `drlspec run` again")
    return data[:, 0], data[:, 1], data[:, 2]


def printable(text: str) -> str:
    """``text`` safe to print on a terminal: control and format characters escaped (no escape sequences)."""
    return "".join(
        char
        if unicodedata.category(char)[0] != "C" and unicodedata.category(char) not in ("Zl", "Zp")
        else char.encode("unicode_escape", "backslashreplace").decode()
        for char in text
    )


def read_summary(folder: Path) -> Summary:
    """A scheme's ``summary.json``, checked; a damaged one is a :class:`UsageError` naming the file."""
    file = folder / "summary.json"
    advice = f"delete it and run `drlspec run` again to rewrite it ({file})"
    try:
        data = json.loads(file.read_text(encoding="utf-8"))
        summary = Summary(**data)
    except (OSError, UnicodeDecodeError, ValueError, TypeError) as err:
        detail = err.strerror if isinstance(err, OSError) and err.strerror else type(err).__name__
        raise ResultsError(f"summary.json is damaged ({detail}); {advice}") from None
    numbers = [summary.final_mean, summary.final_sem, summary.median_run, summary.first_10_mean, summary.wall_time_s]
    if not isinstance(summary.label, str) or not all(isinstance(x, int | float) and math.isfinite(x) for x in numbers):
        raise ResultsError(f"summary.json is damaged (wrong field types); {advice}")
    return replace(summary, label=printable(summary.label))
