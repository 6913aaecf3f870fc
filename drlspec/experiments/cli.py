"""The entry point of a generated package: ``python -m <package> [options]``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from drlspec.errors import DrlspecError
from drlspec.experiments.executors import BACKENDS, Backend
from drlspec.experiments.package import DEFAULT_JOBS, RunRequest, default_results, run_package
from drlspec.experiments.report import format_table


def _arguments(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description="Train the schemes of this generated package.")
    parser.add_argument("--variant", action="append", default=[], help="scheme to train (repeatable; default all)")
    parser.add_argument("--runs", type=int, help="independent runs per scheme")
    parser.add_argument("--episodes", type=int, help="episodes per run")
    parser.add_argument("--seed", type=int, help="experiment seed")
    parser.add_argument("--jobs", type=int, default=DEFAULT_JOBS, help=f"parallel processes (default {DEFAULT_JOBS})")
    parser.add_argument("--backend", choices=BACKENDS, default="local", help="who trains the runs (default local)")
    parser.add_argument("--address", help="Ray cluster to join: auto or HOST:PORT (--backend ray)")
    parser.add_argument("--out", type=Path, help="results folder (default results/<problem>, as `drlspec run`)")
    parser.add_argument("--quiet", action="store_true", help="no progress display")
    return parser.parse_args(argv)


def recorded_spec(source: str, search_path: Path) -> str | None:
    """The text of the spec the package records (``SOURCE``, relative to where it was generated), if found.

    Kept with the results, so ``drlspec evaluate`` can generate the code again (and checks it is the same).
    """
    if not source:
        return None
    for folder in (Path.cwd(), search_path, search_path.parent):
        candidate = folder / source
        if candidate.is_file():
            try:
                return candidate.read_text(encoding="utf-8")
            except (OSError, UnicodeDecodeError):
                return None
    return None


def main(package: str | None, argv: list[str] | None = None) -> None:
    """Parse the options, train, and print the comparison table."""
    if not package:
        raise SystemExit("run this as `python -m <generated package>`")
    args = _arguments(argv)
    root_module = sys.modules[package]
    search_path = Path(str(root_module.__file__)).resolve().parent.parent
    parts = package.split(".")
    for _ in parts[:-1]:
        search_path = search_path.parent
    out = args.out or default_results(package)
    try:
        backend = Backend(args.backend, args.address)
    except DrlspecError as err:
        raise SystemExit(f"error: {err}") from None
    request = RunRequest(
        tuple(args.variant),
        args.runs,
        args.episodes,
        args.seed,
        args.jobs,
        out,
        args.quiet,
        backend,
        spec_text=recorded_spec(str(getattr(root_module, "SOURCE", "")), search_path),
    )
    try:
        summaries = run_package(search_path, package, request)
    except DrlspecError as err:
        raise SystemExit(f"error: {err}") from None
    print(format_table(summaries))
