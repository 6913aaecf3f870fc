"""The entry point of a generated package: ``python -m <package> [options]``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from drlspec.errors import DrlspecError
from drlspec.experiments.package import RunRequest, run_package
from drlspec.experiments.report import format_table


def _arguments(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description="Train the schemes of this generated package.")
    parser.add_argument("--variant", action="append", default=[], help="scheme to train (repeatable; default all)")
    parser.add_argument("--runs", type=int, help="independent runs per scheme")
    parser.add_argument("--episodes", type=int, help="episodes per run")
    parser.add_argument("--seed", type=int, help="experiment seed")
    parser.add_argument("--jobs", type=int, default=2, help="parallel processes (default 2)")
    parser.add_argument("--out", type=Path, default=Path("results"), help="results folder")
    return parser.parse_args(argv)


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
    request = RunRequest(tuple(args.variant), args.runs, args.episodes, args.seed, args.jobs, args.out)
    try:
        summaries = run_package(search_path, package, request)
    except DrlspecError as err:
        raise SystemExit(f"error: {err}") from None
    print(format_table(summaries))
