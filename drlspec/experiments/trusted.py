"""The generated code a saved policy may run: drlspec's own code cache, never a folder a results file names.

A results folder can come from anyone, and importing Python runs it, so the module and folder a
policy file records (``module``, ``search_path``) are never put on ``sys.path``.  The scheme that
acts on a policy is

- the package of the code cache the policy's module names (``<problem>_<hash>.schemes.<scheme>``:
  what ``drlspec run`` trains), imported only if the cache really is where it is found; else
- the scheme generated again from a spec: the one the caller gives (``--spec``), else the copy
  ``drlspec run`` keeps beside the results (``<results>/<label>/spec.yaml``).  A spec is data
  (parsed and rendered from templates, never executed), so a stranger's copy cannot run code;

and in both cases the policy is refused unless that code's fingerprint is the one it records
(:func:`drlspec.experiments.policies.check_policy`).  Results of ``python -m generated.<pkg>``
evaluate this way too: the spec regenerates the same code.
"""

from __future__ import annotations

import importlib
import importlib.util
import re
import sys
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Any

from drlspec.experiments.cache import cache_root
from drlspec.experiments.store import SPEC_COPY, printable

if TYPE_CHECKING:
    from drlspec.experiments.policies import StoredPolicy

CACHED_MODULE = re.compile(r"(?P<package>[A-Za-z_][A-Za-z0-9_]*_[0-9a-f]{16})\.schemes\.[A-Za-z_][A-Za-z0-9_]*")
"""A scheme module of the code cache: the package name ends in the code hash (``cached_package``)."""


def spec_copy(policy_path: Path) -> Path:
    """Where the spec copy of the results a policy (``<label>/runs/run_NNN.policy.npz``) belongs to is."""
    return policy_path.parent.parent / SPEC_COPY


def trusted_scheme(policy: StoredPolicy, spec: str | None = None) -> ModuleType:
    """The generated scheme that trained ``policy``, from the code cache or generated from a spec; checked."""
    from drlspec.experiments.package import code_fingerprint
    from drlspec.experiments.policies import PolicyError, check_policy

    scheme = cached_scheme(policy)
    if scheme is None:
        source = spec or stored_spec(policy.path)
        if source is None:
            raise PolicyError(
                f"{policy.path}: the generated code that trained it ({printable(policy.module)}) is not in the "
                f"code cache and the results keep no spec copy ({spec_copy(policy.path)}); "
                "pass --spec SPEC, the spec it was trained with"
            )
        scheme = spec_scheme(source, policy.label)
        if code_fingerprint(scheme) != policy.code:
            raise PolicyError(
                f"{policy.path}: {source} does not generate the code that trained it "
                f"(code {code_fingerprint(scheme)}, the policy's {printable(policy.code)}); "
                "pass --spec SPEC, the spec it was trained with, or train again"
            )
    check_policy(policy, scheme)
    return scheme


def stored_spec(policy_path: Path) -> str | None:
    """The spec copy kept with the results of ``policy_path``, if there is one."""
    copy = spec_copy(policy_path)
    return str(copy) if copy.is_file() else None


def cached_scheme(policy: StoredPolicy) -> ModuleType | None:
    """The policy's scheme module if its package is in the code cache (``None`` otherwise).

    Only a cache package name is honoured, and only if Python would import it from the cache
    (not from an earlier ``sys.path`` entry that happens to hold a folder of that name), unless
    this process has imported it already (then importing it runs nothing new).
    """
    from drlspec.experiments.policies import PolicyError

    match = CACHED_MODULE.fullmatch(policy.module)
    folder = cache_root()
    if match is None or not (folder / match["package"] / "__init__.py").is_file():
        return None
    package = match["package"]
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))
    if package not in sys.modules:
        origin = _origin(package)
        if origin is None or not _same_file(Path(origin), folder / package / "__init__.py"):
            raise PolicyError(f"{policy.path}: {package} is found at {origin}, not in the code cache {folder}; refused")
    try:
        return importlib.import_module(policy.module)
    except ModuleNotFoundError:
        raise PolicyError(
            f"{policy.path}: the code cache has no module {policy.module}; pass --spec SPEC or train again"
        ) from None


def _origin(package: str) -> str | None:
    """Where Python would import the top-level ``package`` from, without importing it."""
    found = importlib.util.find_spec(package)
    return None if found is None else found.origin


def _same_file(path: Path, expected: Path) -> bool:
    try:
        return path.resolve() == expected.resolve()
    except OSError:
        return False


def spec_scheme(spec: str, label: str) -> ModuleType:
    """Scheme ``label`` of ``spec`` generated into the code cache and imported (refused if it has none)."""
    from drlspec.spec.loader import load_yaml_file

    document = load_yaml_file(spec)
    return data_scheme(document.data, document, label)


def data_scheme(data: dict[str, Any], document: Any, label: str) -> ModuleType:
    """Scheme ``label`` of the spec ``data`` (of ``document``), generated into the code cache and imported."""
    from drlspec.codegen.render import build_package
    from drlspec.experiments.cache import cached_scheme
    from drlspec.spec.build import build_spec, source_map

    loaded = build_spec(data, source_map(document))
    return cached_scheme(build_package(loaded, label if label in loaded.spec.variants else None), label)
