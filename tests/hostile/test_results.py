"""Issue 11 §3, §6, §7, §10, §11: the results folder is locked, resumable however the spec is spelled,
damaged files are named (never counted as finished), output paths fail cleanly."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from drlspec import api
from drlspec.errors import DrlspecError
from drlspec.experiments.store import LOCK_NAME, SchemeStore, printable, read_run, results_lock
from tests.hostile.helpers import ROOT, assert_clean_refusal, cli, edited, write_spec

MC3D = "specs/mountain_car_3d.yaml"
LABEL = "DRL-ObsF-Ind"
TINY = {"runs": 2, "episodes": 3, "quiet": True, "jobs": 1}


@pytest.fixture(autouse=True)
def _private_cache(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished results folder of one scheme (2 runs × 3 episodes), copied per test."""
    os.environ.setdefault("DRLSPEC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))
    out = tmp_path_factory.mktemp("finished")
    api.run(MC3D, [LABEL], out=str(out), **TINY)  # type: ignore[arg-type]
    return out


def _copy(finished: Path, tmp_path: Path) -> Path:
    out = tmp_path / "results"
    shutil.copytree(finished, out)
    return out


def test_lock_refuses_a_second_command(tmp_path: Path) -> None:
    with results_lock(tmp_path):
        expected = f"in use by another drlspec run \\(pid {os.getpid()}\\)"
        with pytest.raises(DrlspecError, match=expected), results_lock(tmp_path):
            pass
    with results_lock(tmp_path):  # released on exit
        pass


def test_lock_of_a_killed_process_does_not_block(tmp_path: Path) -> None:
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys, time; from pathlib import Path; from drlspec.experiments.store import results_lock\n"
            "with results_lock(Path(sys.argv[1])):\n    print('held', flush=True); time.sleep(60)",
            str(tmp_path),
        ],
        stdout=subprocess.PIPE,
        text=True,
    )
    assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
    with pytest.raises(DrlspecError, match="in use"), results_lock(tmp_path):
        pass
    holder.kill()
    holder.wait()
    assert (tmp_path / LOCK_NAME).exists()
    with results_lock(tmp_path):
        pass


def test_same_spec_spelled_differently_resumes(finished: Path, tmp_path: Path) -> None:
    out = _copy(finished, tmp_path)
    copy = tmp_path / "cases" / "mountain_car_3d.yaml"
    copy.parent.mkdir()
    shutil.copy(ROOT / MC3D, copy)
    stamp = (out / LABEL / "runs" / "run_001.npz").stat().st_mtime_ns
    for spelled in (f"./{MC3D}", MC3D.replace("/", "//"), str(copy)):
        api.run(spelled, [LABEL], out=str(out), **TINY)  # type: ignore[arg-type]
    assert (out / LABEL / "runs" / "run_001.npz").stat().st_mtime_ns == stamp


@pytest.mark.parametrize("damage", [b"", b"\x00garbage" * 10, "truncated"])
def test_damaged_run_file_is_retrained(
    finished: Path, tmp_path: Path, damage: bytes | str, capsys: pytest.CaptureFixture[str]
) -> None:
    out = _copy(finished, tmp_path)
    run = out / LABEL / "runs" / "run_002.npz"
    original = run.read_bytes()
    before = read_run(run)
    run.write_bytes(original[: len(original) // 2] if isinstance(damage, str) else damage)
    assert not SchemeStore(out, LABEL).done(1)
    api.run(MC3D, [LABEL], out=str(out), **TINY)  # type: ignore[arg-type]
    assert f"{run} is damaged" in capsys.readouterr().err
    after = read_run(run)
    assert np.array_equal(after[0], before[0]) and np.array_equal(after[1], before[1])  # retrained, same result


@pytest.mark.parametrize("field", ["returns", "steps"])
def test_nan_or_negative_steps_are_not_a_finished_run(finished: Path, tmp_path: Path, field: str) -> None:
    out = _copy(finished, tmp_path)
    run = out / LABEL / "runs" / "run_001.npz"
    with np.load(run) as data:
        arrays = dict(data)
    arrays[field] = arrays[field].copy()
    arrays[field].flat[0] = np.nan if field == "returns" else -5
    np.savez(run, **arrays)
    assert not SchemeStore(out, LABEL).done(0)


@pytest.mark.parametrize("file", ["settings.json", "summary.json", "curve.csv"])
def test_damaged_json_and_csv_are_named(finished: Path, tmp_path: Path, file: str) -> None:
    out = _copy(finished, tmp_path)
    (out / LABEL / file).write_bytes(b"\xff{not json")
    args = ["run", MC3D, "--variant", LABEL, "--runs", "2", "--episodes", "3", "--jobs", "1", "--quiet"]
    result = cli(*args, "--out", str(out)) if file == "settings.json" else cli("report", str(out))
    assert_clean_refusal(result, file, "damaged")


def test_summary_json_is_standard_json(finished: Path) -> None:
    text = (finished / LABEL / "summary.json").read_text()
    json.loads(text, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}"))


def test_escape_sequences_in_a_label_are_not_printed(finished: Path, tmp_path: Path) -> None:
    out = _copy(finished, tmp_path)
    file = out / LABEL / "summary.json"
    data = json.loads(file.read_text())
    data["label"] = "evil\x1b]0;owned\x07\x1b[2J"
    file.write_text(json.dumps(data))
    result = cli("report", str(out), "--plot", str(tmp_path / "p.png"))
    assert result.exit_code == 0, result.output
    assert "\x1b" not in result.output and "\x07" not in result.output
    assert "evil\\x1b]0;owned" in result.output
    assert printable("a\u2028b\x85") == "a\\u2028b\\x85"


def test_output_paths_fail_cleanly(finished: Path, tmp_path: Path) -> None:
    a_file = tmp_path / "file"
    a_file.write_text("x")
    assert_clean_refusal(cli("run", MC3D, "--variant", LABEL, "--out", str(a_file), "--quiet"), "is a file")
    assert_clean_refusal(cli("generate", MC3D, "-o", str(a_file)), "file")
    out = _copy(finished, tmp_path)
    assert_clean_refusal(cli("report", str(out), "--plot", str(tmp_path)), "is a folder")
    assert not (tmp_path.parent / f"{tmp_path.name}.png").exists()


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_read_only_results_folder(finished: Path, tmp_path: Path) -> None:
    out = _copy(finished, tmp_path)
    out.chmod(0o500)
    try:
        result = cli("run", MC3D, "--variant", LABEL, "--out", str(out / "new"), "--quiet")
        assert_clean_refusal(result)
    finally:
        out.chmod(0o700)


def test_variant_named_like_a_results_file_is_refused(tmp_path: Path) -> None:
    spec = write_spec(tmp_path, edited("mountain_car_3d.yaml", ("  CRL-9a:", "  comparison.png:")))
    assert_clean_refusal(cli("validate", str(spec)), "'comparison.png' is a file name the results folder uses")


def test_pool_workers_die_with_a_killed_run(tmp_path: Path) -> None:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    run = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "drlspec_cli.app",
            "run",
            MC3D,
            "--variant",
            LABEL,
            "--runs",
            "4",
            "--episodes",
            "400",
            "--jobs",
            "2",
            "--quiet",
            "--out",
            str(tmp_path),
        ],
        cwd=ROOT,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 120
    children: list[int] = []
    while time.monotonic() < deadline and len(children) < 2:
        time.sleep(0.5)
        children = _children(run.pid)
    assert children, "the run started no workers"
    run.kill()
    run.wait()
    deadline = time.monotonic() + 15
    while time.monotonic() < deadline and any(_alive(pid) for pid in children):
        time.sleep(0.2)
    survivors = [pid for pid in children if _alive(pid)]
    for pid in survivors:  # do not leave this test's orphans behind when it fails
        os.kill(pid, 9)
    assert not survivors


def _children(pid: int) -> list[int]:
    found = []
    for status in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = status.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.append(int(status.parent.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_unwritable_code_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("x")
    monkeypatch.setenv("DRLSPEC_CACHE", str(blocker / "cache"))
    result = cli("run", MC3D, "--variant", LABEL, "--out", str(tmp_path / "r"), "--quiet")
    assert_clean_refusal(result, "cannot write the code cache", "set DRLSPEC_CACHE to a writable folder")


def test_unwritable_results_folder(tmp_path: Path) -> None:
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("x")
    result = cli("run", MC3D, "--variant", LABEL, "--out", str(blocker / "results"), "--quiet")
    assert_clean_refusal(result, "cannot create the results folder", "Not a directory")
    assert_clean_refusal(cli("generate", MC3D, "-o", str(blocker / "out")))
