"""``drlspec reproduce`` end to end on a small SCARA table: report files, resume, re-render in seconds."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from drlspec.experiments.store import SchemeStore
from drlspec.reproduce import Settings, reproduce

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Table 5.8 with 2 runs × 10 episodes per scheme."""
    out = tmp_path_factory.mktemp("reproduction")
    reproduce(["5.8"], Settings(out, jobs=1, runs=2, episodes=10, quiet=True))
    return out


def _run_files(out: Path) -> dict[Path, int]:
    return {path: path.stat().st_mtime_ns for path in sorted(out.glob("scara_rtg/*/runs/run_???.npz"))}


def test_report_files_say_what_the_thesis_and_we_found(finished: Path) -> None:
    markdown = (finished / "REPORT.md").read_text(encoding="utf-8")
    assert "## Table 5.8" in markdown
    for label, thesis in [("DRL-Lenient", "159.05"), ("DRL-CAinc", "170.70"), ("DRL-Ind", "184.77")]:
        assert any(line.startswith(f"| {label} | {thesis} |") for line in markdown.splitlines())
    assert "![Table 5.8 learning curves](plots/table_5.8.png)" in markdown
    page = (finished / "REPORT.html").read_text(encoding="utf-8")
    assert page.count('src="data:image/png;base64,') == 1
    assert 'src="http' not in page and "<script" not in page and "plots/" not in page
    assert len(_run_files(finished)) == 4 * 2


def test_a_finished_reproduction_re_renders_in_seconds_without_training(finished: Path) -> None:
    before = _run_files(finished)
    summaries = {p: p.stat().st_mtime_ns for p in finished.glob("scara_rtg/*/summary.json")}
    start = time.process_time()  # CPU time: the machine's other load does not count
    result = reproduce(["5.8"], Settings(finished, jobs=1, runs=2, episodes=10, quiet=True))
    elapsed = time.process_time() - start
    assert elapsed < 10, elapsed
    assert _run_files(finished) == before
    assert {p: p.stat().st_mtime_ns for p in finished.glob("scara_rtg/*/summary.json")} == summaries
    assert "nothing to train in this invocation" in (finished / "REPORT.md").read_text(encoding="utf-8")
    assert result.verdicts["5.8"].trained == 4


def test_an_interrupted_reproduction_trains_only_the_missing_run(finished: Path) -> None:
    lost = SchemeStore(finished / "scara_rtg", "DRL-Ind").run_file(1)
    lost.unlink()
    before = {p: m for p, m in _run_files(finished).items()}
    recorded = json.loads((finished / "timings.json").read_text(encoding="utf-8"))["5.8"]["runs_trained"]
    reproduce(["5.8"], Settings(finished, jobs=1, runs=2, episodes=10, quiet=True))
    after = _run_files(finished)
    assert lost in after
    assert {p: m for p, m in after.items() if p != lost} == before
    timings = json.loads((finished / "timings.json").read_text(encoding="utf-8"))["5.8"]
    assert timings["runs_trained"] == recorded + 1
    assert "trained 1 runs" in (finished / "REPORT.md").read_text(encoding="utf-8")


def test_the_command_refuses_an_unknown_table(tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "drlspec_cli.app", "reproduce", "--table", "4.1", "--out", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 2
    assert "unknown table(s) 4.1" in done.stderr
    assert "Traceback" not in done.stderr
