"""A guard that no spec name rebinds a name the generated code defines for itself.

:func:`drlspec.codegen.pycode.local` renames spec names that would collide with the generated
modules' own globals (``N_STATE``, ``MAX_STEPS``, ``RunConfig``, …). That list is written by
hand, so this guard reads the *rendered* modules (their syntax trees) and refuses, located at the
spec's name, any spec name that still lands on a generated global: a drifted list then gives a
clean finding instead of silently wrong code.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator, Mapping
from collections.abc import Set as AbstractSet

from drlspec.codegen.pycode import local
from drlspec.errors import Finding, SpecError
from drlspec.spec.build import LoadedSpec
from drlspec.spec.merge import Path, dotted


def _parameter_constant(node: ast.stmt, parameters: AbstractSet[str]) -> bool:
    """``tolerance = 1.0``: how a spec parameter is bound (its value is always a float literal)."""
    if not (isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name)):
        return False
    value = node.value.operand if isinstance(node.value, ast.UnaryOp) else node.value
    return node.targets[0].id in parameters and isinstance(value, ast.Constant) and type(value.value) is float


def module_globals(source: str, parameters: AbstractSet[str] = frozenset()) -> set[str]:
    """Names bound at the top level of a module by the generated code itself.

    Left out: the constants of spec ``parameters`` and names a scheme imports from its
    environment module (the environment's own check covers those).
    """
    names: set[str] = set()
    for node in ast.parse(source).body:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.ImportFrom) and node.level > 0:
            continue
        elif isinstance(node, ast.Import | ast.ImportFrom):
            names.update((alias.asname or alias.name).split(".")[0] for alias in node.names)
        elif _parameter_constant(node, parameters):
            continue
        elif isinstance(node, ast.Assign | ast.AnnAssign | ast.AugAssign):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            names.update(n.id for t in targets for n in ast.walk(t) if isinstance(n, ast.Name))
    return names


def spec_names(loaded: LoadedSpec) -> Iterator[tuple[Path, str]]:
    """Every user-chosen name that becomes a Python identifier, with where it is declared."""
    spec = loaded.spec
    sections: dict[str, Mapping[str, object]] = {
        "parameters": spec.parameters,
        "state": spec.state,
        "derived": spec.derived,
        "actions.dimensions": spec.actions.dimensions,
    }
    for section, names in sections.items():
        for name in names:
            yield (*section.split("."), name), name


def collisions(loaded: LoadedSpec, files: Mapping[str, str]) -> list[Finding]:
    """Findings for spec names that coincide with a global of a generated Python module."""
    parameters = {local(name) for name in loaded.spec.parameters}
    generated: set[str] = set()
    for relative, text in files.items():
        if relative.endswith(".py"):
            generated |= module_globals(text, parameters)
    findings = []
    for path, name in spec_names(loaded):
        if local(name) in generated:
            message = f"'{name}' is a name the generated code defines itself; rename it"
            finding = Finding("names-reserved", "error", dotted(path), message)
            findings.append(loaded.source.place(finding, path, key=True))
    return findings


def refuse_collisions(loaded: LoadedSpec, files: Mapping[str, str]) -> None:
    """Raise a located :class:`SpecError` when a spec name would rebind a generated global."""
    found = collisions(loaded, files)
    if found:
        raise SpecError(found)
