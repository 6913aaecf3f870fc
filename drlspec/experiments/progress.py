"""A small progress display on stderr: a live bar on a terminal, a line per scheme otherwise."""

from __future__ import annotations

import sys
import time
from typing import Any


class Progress:
    """Counts finished runs per scheme."""

    def __init__(self, totals: dict[str, int], stores: dict[str, Any], *, quiet: bool = False):
        self.totals = totals
        self.done = {label: sum(store.done(i) for i in range(totals[label])) for label, store in stores.items()}
        self.quiet = quiet
        self.live = sys.stderr.isatty()
        self.start = time.perf_counter()
        self._show()

    def _line(self) -> str:
        finished, total = sum(self.done.values()), sum(self.totals.values())
        width = 30
        filled = width * finished // max(total, 1)
        busy = [f"{label} {self.done[label]}/{n}" for label, n in self.totals.items() if 0 < self.done[label] < n]
        elapsed = time.perf_counter() - self.start
        return f"[{'#' * filled}{'.' * (width - filled)}] {finished}/{total} runs {elapsed:6.1f} s  {' '.join(busy)}"

    def _show(self) -> None:
        if self.live and not self.quiet:
            sys.stderr.write("\r\033[K" + self._line())
            sys.stderr.flush()

    def update(self, label: str) -> None:
        """One more run of ``label`` finished."""
        self.done[label] += 1
        if self.done[label] == self.totals[label] and not self.live and not self.quiet:
            elapsed = time.perf_counter() - self.start
            sys.stderr.write(f"{label}: {self.totals[label]} runs done ({elapsed:.1f} s)\n")
        self._show()

    def finish(self) -> None:
        """End the live line."""
        if self.live and not self.quiet:
            sys.stderr.write("\n")
