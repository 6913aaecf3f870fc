"""The jinja2 environment for generated code: strict, deterministic, autoescape off (Python)."""

from __future__ import annotations

from functools import cache
from typing import Any

import jinja2

from drlspec.codegen.pycode import doc, python_json


@cache
def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.PackageLoader("drlspec.codegen", "templates"),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        autoescape=False,
    )
    env.filters["tojson"] = python_json
    env.filters["doc"] = doc
    return env


def render(template: str, **context: Any) -> str:
    """Render ``template`` with ``context``; trailing spaces are stripped from every line."""
    text = _environment().get_template(template).render(**context)
    return "\n".join(line.rstrip() for line in text.splitlines()) + "\n"
