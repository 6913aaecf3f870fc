"""The executor seam: local processes and Ray make bit-identical runs, store each as it arrives, resume alike."""

from __future__ import annotations

import contextlib
import importlib.util
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path

import pytest
from drlspec_cli.app import app
from typer.testing import CliRunner

from drlspec import api
from drlspec.experiments.executors import Backend, Executor, LocalExecutor
from drlspec.experiments.ray_executor import INSTALL_HINT, RayExecutor
from drlspec.experiments.tasks import RunResult, RunTask, ensure_code, package_files

MC3D = "specs/mountain_car_3d.yaml"
LABELS = ["DRL-ObsF-Ind", "CRL-5a"]
SMALL = {"runs": 3, "episodes": 5, "quiet": True}
HAS_RAY = importlib.util.find_spec("ray") is not None
needs_ray = pytest.mark.skipif(not HAS_RAY, reason="ray is not installed (pip install 'drlspec[ray]')")


def curves(folder: Path) -> dict[str, bytes]:
    """Each scheme's ``episodes.csv``, byte for byte."""
    return {p.parent.name: p.read_bytes() for p in sorted(folder.glob("*/episodes.csv"))}


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A code cache of this module's own (numba compiles the generated env once for all its tests)."""
    folder = tmp_path_factory.mktemp("code-cache")
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("DRLSPEC_CACHE", str(folder))
        yield folder


@pytest.fixture(scope="module")
def reference(cache: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, bytes]:
    """The runs of the local backend with one worker, in this process."""
    out = tmp_path_factory.mktemp("reference")
    api.run(MC3D, LABELS, jobs=1, out=str(out), **SMALL)
    assert set(curves(out)) == set(LABELS)
    return curves(out)


def test_local_two_workers_equal_one(reference: dict[str, bytes], tmp_path: Path) -> None:
    api.run(MC3D, LABELS, jobs=2, out=str(tmp_path), backend="local", **SMALL)
    assert curves(tmp_path) == reference


@needs_ray
def test_ray_two_workers_equal_local(reference: dict[str, bytes], tmp_path: Path) -> None:
    with RayExecutor(workers=2) as executor:
        api.run(MC3D, LABELS, out=str(tmp_path), executor=executor, **SMALL)
    assert curves(tmp_path) == reference
    assert sorted(executor.placements) == sorted((label, index) for label in LABELS for index in range(3))


@needs_ray
@pytest.mark.slow
@pytest.mark.parametrize("workers", [1, 3])
def test_ray_any_number_of_workers_equals_local(reference: dict[str, bytes], tmp_path: Path, workers: int) -> None:
    api.run(MC3D, LABELS, jobs=workers, out=str(tmp_path), backend="ray", **SMALL)
    assert curves(tmp_path) == reference


class Interrupted:
    """An executor whose command is interrupted (Ctrl-C) when run ``finished + 1`` comes back."""

    def __init__(self, inner: Executor, finished: int):
        self.inner, self.finished = inner, finished
        self.name, self.placements = inner.name, inner.placements

    def run(self, tasks: Sequence[RunTask]) -> Iterator[tuple[RunTask, RunResult]]:
        with contextlib.closing(self.inner.run(tasks)) as results:
            for count, item in enumerate(results):
                if count == self.finished:
                    raise KeyboardInterrupt
                yield item

    def close(self) -> None:
        self.inner.close()


def executor_for(backend: str) -> Executor:
    """Ray on two workers; local in this process (its pool is tested above, and costs a spawn)."""
    return RayExecutor(workers=2) if backend == "ray" else LocalExecutor(workers=1)


@pytest.mark.parametrize(
    ("first", "then"),
    [("local", "local"), pytest.param("local", "ray", marks=needs_ray), pytest.param("ray", "local", marks=needs_ray)],
)
def test_interrupted_run_resumes_on_either_backend(
    reference: dict[str, bytes], tmp_path: Path, first: str, then: str
) -> None:
    interrupted = Interrupted(executor_for(first), finished=2)
    with pytest.raises(KeyboardInterrupt):
        try:
            api.run(MC3D, LABELS, out=str(tmp_path), executor=interrupted, **SMALL)
        finally:
            interrupted.close()
    stored = sorted(tmp_path.glob("*/runs/run_*[0-9].npz"))
    assert len(stored) == 2  # each run was stored as it arrived, before the interruption
    stamps = {path: path.stat().st_mtime_ns for path in stored}
    api.run(MC3D, LABELS, jobs=2 if then == "ray" else 1, out=str(tmp_path), backend=then, **SMALL)
    assert {path: path.stat().st_mtime_ns for path in stored} == stamps  # finished runs are not redone
    assert curves(tmp_path) == reference


def test_a_finished_run_starts_no_workers(reference: dict[str, bytes], tmp_path: Path) -> None:
    api.run(MC3D, LABELS, jobs=1, out=str(tmp_path), **SMALL)
    executor = LocalExecutor(workers=2)
    api.run(MC3D, LABELS, out=str(tmp_path), executor=executor, **SMALL)
    assert executor.placements == {} and executor._pool is None


def test_shipped_code_is_written_once_where_the_folder_is_not_visible(
    reference: dict[str, bytes], cache: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (package,) = [p.name for p in cache.iterdir() if p.name.startswith("mountain_car_3d_")]
    files = package_files(str(cache), package)
    assert "__init__.py" in files and any(name.startswith("schemes/") for name in files)
    assert ensure_code(str(cache), package, {}) == str(cache)  # visible: used as it is
    node_cache = tmp_path / "node-cache"
    monkeypatch.setenv("DRLSPEC_CACHE", str(node_cache))
    assert ensure_code(str(tmp_path / "elsewhere"), package, files) == str(node_cache)
    assert package_files(str(node_cache), package) == files
    stamp = (node_cache / package / "__init__.py").stat().st_mtime_ns
    ensure_code(str(tmp_path / "elsewhere"), package, files)
    assert (node_cache / package / "__init__.py").stat().st_mtime_ns == stamp


def invoke(*args: str) -> tuple[int, str]:
    result = CliRunner().invoke(app, ["run", MC3D, "--variant", "CRL-5a", "--runs", "1", "--episodes", "2", *args])
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    return result.exit_code, result.output


def test_missing_ray_is_one_line(cache: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # what `import ray` meets where it is not installed
    code, output = invoke("--backend", "ray", "--out", str(tmp_path), "--quiet")
    assert code == 1
    assert output.strip().splitlines() == [f"drlspec: {INSTALL_HINT}"]
    assert "pip install 'drlspec[ray]'" in INSTALL_HINT


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--backend", "dask"], "unknown backend 'dask'; choose one of local, ray"),
        (["--address", "auto"], "--address needs --backend ray"),
        (["--backend", "ray", "--address", "my cluster"], "expected auto, HOST:PORT or ray://HOST:PORT"),
    ],
)
def test_backend_options_are_checked(args: list[str], message: str, tmp_path: Path) -> None:
    code, output = invoke(*args, "--out", str(tmp_path))
    assert code == 2 and message in output and "Traceback" not in output
    assert not list(tmp_path.glob("*/runs/*"))


def test_backend_addresses() -> None:
    for address in ("auto", "127.0.0.1:6379", "head.ray.svc:6379", "ray://10.0.0.5:10001", "[::1]:6379"):
        assert Backend("ray", address).address == address
    assert Backend().name == "local" and Backend().address is None
