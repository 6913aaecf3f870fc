"""``drlspec schema``: the JSON Schema of a spec, for editor completion and shape checks."""

from __future__ import annotations

import json

from drlspec_cli.output import write

from drlspec import api


def schema() -> None:
    """Print the JSON Schema (draft 2020-12) of a spec, for editor completion and hover texts.

    Save it with: drlspec schema > drlspec.schema.json, then start a spec with the comment
    # yaml-language-server: $schema=drlspec.schema.json. drlspec validate remains the full check.
    """
    write(json.dumps(api.schema(), indent=2, ensure_ascii=False) + "\n")
