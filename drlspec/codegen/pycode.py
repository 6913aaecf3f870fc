"""Small code-writing helpers: safe local names, vector layouts and rendered expressions.

Generated code only ever contains identifiers produced here and expressions rendered from
the validated syntax tree (numbers via ``repr(float)``), so nothing from a spec's text is
pasted into a generated file.
"""

from __future__ import annotations

import json
import keyword
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from drlspec.codegen.pyformat import format_statement
from drlspec.expr import parse, to_python

RESERVED = frozenset(
    {
        "a",
        "r",
        "s",
        "s_next",
        "rng",
        "math",
        "np",
        "njit",
        "abs",
        "min",
        "max",
        "round",
        "float",
        "int",
        "bool",
        "range",
        "len",
        "clip",
        "wrap_angle",
        "wrap_deg",
        "sign",
        "deg",
        "rad",
        "round_half_away",
        "dh_position",
        "attempt",
        "True",
        "False",
        "None",
    }
)
MODULE_GLOBALS = frozenset(
    {
        "annotations",
        "NAME",
        "N_STATE",
        "N_ACTION_DIMS",
        "MAX_STEPS",
        "SIMULATOR_PARAMETERS",
        "DESCRIPTION",
        "simulator",
        "simulator_reset",
        "simulator_step",
        "episode_indices",
        "tally",
        "EnvDescription",
        "CentralizedEnv",
        "DecentralizedEnv",
        "AECEnv",
        "aec_view",
        "aec_env",
        "env",
        "register",
        "reset",
        "step",
        "success",
        "failure",
        "update_gate",
        "abort_unless",
        "joint_reward",
        "dimension_rewards",
        "rewards",
        "source",
        "gym_env",
        "parallel_env",
        "LABEL",
        "AGENTS",
        "N_AGENTS",
        "REFERENCE",
        "UNSUPPORTED",
        "LEARNERS",
        "RUN",
        "EXPERIMENT",
        "Coordination",
        "Exploration",
        "LearnerConfig",
        "RunConfig",
        "Schedule",
        "RBFGrid",
        "TabularGrid",
        "SOURCE",
        "SCHEMES",
        "main",
    }
)
"""Globals of the generated modules; drlspec.codegen.collisions refuses any this list misses."""
_IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_GENERATED = re.compile(r"^(reward(_\d+)?|w\d+)$")
"""Locals the generated code introduces itself (a shared reward, casadi temporaries), so spec names avoid them."""


def local(name: str) -> str:
    """The Python identifier a spec name gets in generated code."""
    if not _IDENT.match(name) or keyword.iskeyword(name):
        raise ValueError(f"not a valid spec name: {name!r}")
    stem = name.rstrip("_")
    # Renaming by the stem keeps the map one-to-one: N_STATE → N_STATE_, N_STATE_ → N_STATE__.
    # Generated modules name their constants and classes with a capital letter (N_STATE, RunConfig):
    # every capitalized spec name is renamed, so a new one in a template cannot collide either.
    taken = stem in RESERVED or stem in MODULE_GLOBALS or stem[0].isupper() or _GENERATED.match(stem)
    return f"{name}_" if taken else name


def module_name(label: str) -> str:
    """``DRL-ObsF-Ind`` → ``drl_obsf_ind``: a variant label as a module name."""
    slug = re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_")
    return slug if slug and slug[0].isalpha() else f"v_{slug}"


def number(value: float) -> str:
    """A float literal for generated code."""
    value = float(value)
    if value != value or value in (float("inf"), float("-inf")):
        raise ValueError(f"not a finite number: {value}")
    return repr(value)


def doc(text: str) -> str:
    """Text safe inside a generated triple-quoted docstring (quotes and backslashes escaped)."""
    cleaned = "".join(ch for ch in str(text) if ch.isprintable() or ch == "\n")
    return cleaned.replace("\\", "\\\\").replace('"', '\\"')


def python_json(value: object) -> str:
    """JSON of plain data as a Python literal: readable text, but every character that is not printable
    (line separators U+2028/U+2029, NEL, controls, lone surrogates) escaped, so the generated source
    keeps its lines and can be written as UTF-8."""
    text = json.dumps(value, ensure_ascii=False)
    return "".join(
        ch if ch.isprintable() else (f"\\u{ord(ch):04x}" if ord(ch) <= 0xFFFF else f"\\U{ord(ch):08x}") for ch in text
    )


def literal(value: object) -> str:
    """A Python literal of plain data (dicts, lists, strings, numbers, booleans, None)."""
    if value is None or isinstance(value, bool):
        return repr(value)
    if isinstance(value, int):
        return str(int(value))
    if isinstance(value, float):
        return number(value)
    if isinstance(value, str):
        return python_json(value)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(literal(item) for item in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{literal(str(k))}: {literal(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {type(value).__name__} into generated code")


def expression(text: str, *, rng: str = "rng") -> str:
    """Render a spec expression as Python over local names."""
    return to_python(parse(text), local, rng=rng)


def bracketed(opening: str, items: Sequence[str], closing: str, indent: int, width: int = 100) -> str:
    """``opening a, b closing`` on one line, or one item per line when it would be too long."""
    flat = f"{opening}{', '.join(items)}{closing}"
    if indent + len(flat) <= width:
        return flat
    inner = " " * (indent + 4)
    return f"{opening}\n" + "".join(f"{inner}{item},\n" for item in items) + " " * indent + closing


def call(head: str, args: Sequence[str], indent: int, width: int = 110) -> str:
    """``head(a, b)`` on one line, or one argument per line when the line would be too long."""
    return bracketed(f"{head}(", args, ")", indent, width)


def block_literal(value: object, indent: int = 0, width: int = 100) -> str:
    """Like :func:`literal`, but mappings that do not fit on a line get one entry per line."""
    flat = literal(value)
    if not isinstance(value, dict) or indent + len(flat) <= width:
        return flat
    entries = [f"{literal(str(k))}: {block_literal(v, indent + 4, width)}" for k, v in value.items()]
    return bracketed("{", entries, "}", indent, 0)


def array_literal(rows: Sequence[Sequence[float]], indent: int, width: int = 100) -> str:
    """``np.array([[...], ...])`` for a table of floats, one row per line if it is long."""
    texts = ["[" + ", ".join(number(x) for x in row) + "]" for row in rows]
    flat = f"np.array([{', '.join(texts)}])"
    if indent + len(flat) <= width:
        return flat
    inner = " " * (indent + 4)
    return (
        "np.array(\n"
        + inner
        + "[\n"
        + "".join(f"{inner}    {t},\n" for t in texts)
        + inner
        + "]\n"
        + " " * indent
        + ")"
    )


def import_line(module: str, names: Iterable[str], width: int = 120) -> str:
    """A ``from module import ...`` line ordered and wrapped as isort (ruff ``I``) expects."""
    ordered = sorted(set(names), key=lambda n: (0 if n.isupper() else 1 if n[0].isupper() else 2, n.lower()))
    flat = f"from {module} import {', '.join(ordered)}"
    if len(flat) <= width:
        return flat
    return f"from {module} import (\n" + "".join(f"    {n},\n" for n in ordered) + ")"


def import_block(stdlib: Iterable[str], third_party: dict[str, list[str]], local_lines: Iterable[str] = ()) -> str:
    """Import sections as isort orders them (drlspec counts as an installed third party).

    ``third_party`` maps a module to the names imported from it; the empty name list means
    a plain ``import module`` (``"numpy as np"`` style keys are allowed).
    """
    sections = [[f"import {m}" for m in sorted(stdlib)]]
    plain = sorted(m for m, names in third_party.items() if not names)
    froms = sorted((m, names) for m, names in third_party.items() if names)
    sections.append([f"import {m}" for m in plain] + [import_line(m, names) for m, names in froms])
    sections.append(list(local_lines))
    return "\n\n".join("\n".join(lines) for lines in sections if lines)


def wrap_statement(line: str, indent: int = 4, width: int = 120) -> list[str]:
    """One generated statement laid out as ``ruff format`` would (it starts ``indent`` columns in)."""
    return format_statement(line, width - indent)


@dataclass(frozen=True)
class Layout:
    """Names stored in a float vector, in order (state then derived, or the action vector)."""

    names: tuple[str, ...]

    def index(self, name: str) -> int:
        """Position of ``name`` in the vector."""
        return self.names.index(name)

    def unpack(self, vector: str, wanted: Iterable[str] | None = None) -> list[str]:
        """Lines ``x = s[0]`` for the wanted names (all when ``None``), in layout order."""
        keep = set(self.names if wanted is None else wanted)
        return [f"{local(n)} = {vector}[{i}]" for i, n in enumerate(self.names) if n in keep]

    def pack(self, vector: str, names: Sequence[str] | None = None) -> list[str]:
        """Lines ``s_next[0] = x`` for the given names (all when ``None``)."""
        chosen = self.names if names is None else names
        return [f"{vector}[{self.index(n)}] = {local(n)}" for n in chosen]
