"""Where ``drlspec run`` keeps the generated code it executes: a folder per code hash."""

from __future__ import annotations

import ast
import hashlib
import importlib
import os
import sys
from pathlib import Path
from types import ModuleType

from drlspec.codegen.render import Package, write_package
from drlspec.errors import DrlspecError, UsageError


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


def _without_docstrings(source: str) -> str:
    """The module's syntax tree without its docstrings (they name the spec's path and title)."""
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef) and node.body:
            first = node.body[0]
            if (
                isinstance(first, ast.Expr)
                and isinstance(first.value, ast.Constant)
                and isinstance(first.value.value, str)
            ):
                node.body = node.body[1:] or [ast.Pass()]
    return ast.dump(tree)


def code_digest(sources: list[str]) -> str:
    """A digest of what the modules *compute*: how the spec's path was typed, or its prose, does not count."""
    digest = hashlib.sha256()
    for source in sources:
        digest.update(_without_docstrings(source).encode() + b"\0")
    return digest.hexdigest()[:16]


def cached_package(package: Package) -> tuple[Path, str]:
    """The folder to put on ``sys.path`` and the name to import ``package`` by.

    The name carries the code hash, so one process can train several versions of a spec
    (its modules never collide in ``sys.modules``); each version is written once.
    """
    name = f"{package.name}_{package_hash(package)}"
    folder = cache_root()
    if not (folder / name / "__init__.py").exists():
        try:
            write_package(Package(name, package.files), folder)
        except OSError as err:
            raise DrlspecError(
                f"cannot write the code cache {folder}: {err.strerror or err}; set DRLSPEC_CACHE to a writable folder"
            ) from None
    return folder, name


def import_scheme(folder: Path, name: str, variant: str) -> ModuleType:
    """Scheme ``variant`` of the generated package ``name`` found in ``folder`` (a code-cache folder)."""
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))
    root = importlib.import_module(name)
    if variant not in root.SCHEMES:
        raise UsageError(f"unknown variant {variant!r}; known: {', '.join(root.SCHEMES)}")
    return importlib.import_module(f"{name}.schemes.{root.SCHEMES[variant]}")


def cached_scheme(package: Package, variant: str) -> ModuleType:
    """Scheme ``variant`` of ``package``, written into the code cache and imported from it."""
    return import_scheme(*cached_package(package), variant)
