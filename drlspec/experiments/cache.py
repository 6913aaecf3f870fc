"""Where ``drlspec run`` keeps the generated code it executes: a folder per code hash."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

from drlspec.codegen.render import Package, write_package


def cache_root() -> Path:
    """``$DRLSPEC_CACHE``, else ``$XDG_CACHE_HOME/drlspec``, else ``~/.cache/drlspec``."""
    if os.environ.get("DRLSPEC_CACHE"):
        return Path(os.environ["DRLSPEC_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "drlspec"


def package_hash(package: Package) -> str:
    """A digest of every generated file: same code, same folder."""
    digest = hashlib.sha256()
    for name, text in package.files.items():
        digest.update(name.encode() + b"\0" + text.encode() + b"\0")
    return digest.hexdigest()[:16]


def cached_package(package: Package) -> Path:
    """The folder to put on ``sys.path`` to import ``package`` (written once per hash)."""
    folder = cache_root() / f"{package.name}-{package_hash(package)}"
    if not (folder / package.name / "__init__.py").exists():
        write_package(package, folder)
    return folder
