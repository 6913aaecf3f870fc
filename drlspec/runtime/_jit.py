"""JIT decorators shared by the runtime, and on-disk cache hygiene.

Numba's ``cache=True`` keys a function's cache entry on *its own* source file only, so a
cached kernel keeps the machine code of helpers from other files even after those files
change.  On import, this module hashes every runtime source file and clears the runtime's
``__pycache__/*.nbi|*.nbc`` entries when the hash differs from the stored one.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

from numba import njit

_HERE = Path(__file__).resolve().parent
_STAMP = _HERE / "__pycache__" / "drlspec_runtime_sources.sha256"


def _sources_digest() -> str:
    h = hashlib.sha256()
    for path in sorted(_HERE.glob("*.py")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def _invalidate_stale_cache() -> None:
    """Delete numba cache files of this package if any runtime source changed."""
    try:
        digest = _sources_digest()
        if _STAMP.exists() and _STAMP.read_text() == digest:
            return
        for pattern in ("*.nbi", "*.nbc"):
            for f in _STAMP.parent.glob(pattern):
                f.unlink(missing_ok=True)
        _STAMP.parent.mkdir(exist_ok=True)
        _STAMP.write_text(digest)
    except OSError:  # read-only install: numba falls back to its own cache dir
        pass


_invalidate_stale_cache()


def hot(fn: Callable[..., Any]) -> Any:
    """``njit(cache=True)`` without NRT reference counting, for hot-path helpers.

    Such helpers must not allocate arrays.  With reference counting on, every array argument
    or view costs atomic inc/dec operations per call (measured: ~25 ns per small call, up to
    30× slower loops); the arrays are owned by the per-run kernel, which keeps them alive.
    """
    return njit(cache=True, _nrt=False)(fn)  # type: ignore[call-overload]
