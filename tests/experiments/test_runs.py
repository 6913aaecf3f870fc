"""Training through the generated code: same seed, same curves; interrupted runs resume."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec import api
from drlspec.experiments.summary import final_window, summarize

ROOT = Path(__file__).resolve().parents[2]
MC3D = "specs/mountain_car_3d.yaml"
TINY = {"runs": 2, "episodes": 3, "quiet": True}


def curves(folder: Path) -> dict[str, bytes]:
    return {p.parent.name: p.read_bytes() for p in sorted(folder.glob("*/episodes.csv"))}


@pytest.fixture(autouse=True)
def _private_cache(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


def test_same_seed_same_results_whatever_the_jobs(tmp_path: Path) -> None:
    labels = ["DRL-ObsF-Ind", "CRL-5a"]
    api.run(MC3D, labels, jobs=1, out=str(tmp_path / "a"), **TINY)
    api.run(MC3D, labels, jobs=2, out=str(tmp_path / "b"), **TINY)
    assert curves(tmp_path / "a") == curves(tmp_path / "b")
    assert set(curves(tmp_path / "a")) == set(labels)


def test_results_folder_layout(tmp_path: Path) -> None:
    (summary,) = api.run(MC3D, ["DRL-ObsL-Lenient"], jobs=1, out=str(tmp_path), **TINY)
    folder = tmp_path / "DRL-ObsL-Lenient"
    assert {p.name for p in folder.iterdir()} >= {
        "episodes.csv",
        "curve.csv",
        "summary.json",
        "curve.png",
        "runs",
    }
    assert folder.joinpath("episodes.csv").read_text().splitlines()[0] == "run,episode,return"
    assert folder.joinpath("curve.csv").read_text().splitlines()[0] == "episode,mean,sem"
    stored = json.loads(folder.joinpath("summary.json").read_text())
    assert stored["memory_cells"] == 2 * 54 * 3 == summary.memory_cells
    assert stored["reference"] == -197.12


def test_rerun_resumes_and_extends(tmp_path: Path) -> None:
    api.run(MC3D, ["DRL-ObsF-Ind"], jobs=1, out=str(tmp_path), **TINY)
    first = tmp_path / "DRL-ObsF-Ind" / "runs" / "run_001.npz"
    stamp = first.stat().st_mtime_ns
    api.run(MC3D, ["DRL-ObsF-Ind"], jobs=1, out=str(tmp_path), runs=3, episodes=3, quiet=True)
    assert first.stat().st_mtime_ns == stamp
    assert (tmp_path / "DRL-ObsF-Ind" / "runs" / "run_003.npz").exists()


def test_other_settings_are_refused(tmp_path: Path) -> None:
    api.run(MC3D, ["DRL-ObsF-Ind"], jobs=1, out=str(tmp_path), **TINY)
    with pytest.raises(api.UsageError, match="other settings"):
        api.run(MC3D, ["DRL-ObsF-Ind"], jobs=1, out=str(tmp_path), runs=2, episodes=4, quiet=True)


def test_generated_package_trains_with_python_m(tmp_path: Path) -> None:
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "generated.mountain_car_3d",
            "--variant",
            "CRL-9a",
            "--runs",
            "1",
            "--episodes",
            "2",
            "--jobs",
            "1",
            "--out",
            str(tmp_path),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr
    assert "| CRL-9a |" in result.stdout
    assert (tmp_path / "CRL-9a" / "summary.json").exists()


def test_report_table(tmp_path: Path) -> None:
    api.run(MC3D, ["DRL-ObsF-Ind"], jobs=1, out=str(tmp_path), **TINY)
    table = api.report([str(tmp_path)], plot=str(tmp_path / "all.png"))
    assert table.splitlines()[0].startswith("| scheme | final ± SE |")
    assert (tmp_path / "all.png").stat().st_size > 1000


def test_summary_counts_every_run() -> None:
    performance = np.array([[-5000.0] * 10, [-200.0] * 10, [-180.0] * 10])
    summary = summarize("x", performance, fraction=0.1, threshold=-400, higher_is_better=True, wall_time_s=1)
    assert summary.stuck_runs == 1 and summary.solved_runs == 2
    assert summary.final_mean == pytest.approx((-5000 - 200 - 180) / 3)
    assert summary.median_run == -200
    assert summary.solved_mean == -190


def test_final_window_follows_the_original_convention() -> None:
    assert final_window(300, 0.1) == slice(269, 300)
    assert final_window(2000, 0.1).stop - final_window(2000, 0.1).start == 201


def _python_m(out: Path, *options: str) -> subprocess.CompletedProcess[str]:
    command = [sys.executable, "-m", "generated.mountain_car_3d", "--variant", "CRL-9a", "--runs", "2"]
    return subprocess.run(
        [*command, "--episodes", "2", "--jobs", "1", "--out", str(out), "--quiet", *options],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
        timeout=600,
    )


def test_generated_package_refuses_an_address_without_ray(tmp_path: Path) -> None:
    result = _python_m(tmp_path, "--address", "auto")
    assert result.returncode == 1
    assert "error: --address needs --backend ray" in result.stderr
    assert "Traceback" not in result.stderr


def test_generated_package_trains_on_ray_as_on_local_processes(tmp_path: Path) -> None:
    pytest.importorskip("ray")
    local, ray = _python_m(tmp_path / "local"), _python_m(tmp_path / "ray", "--backend", "ray")
    assert local.returncode == 0, local.stderr
    assert ray.returncode == 0, ray.stderr
    episodes = [(folder / "CRL-9a" / "episodes.csv").read_bytes() for folder in (tmp_path / "local", tmp_path / "ray")]
    assert episodes[0] == episodes[1]
