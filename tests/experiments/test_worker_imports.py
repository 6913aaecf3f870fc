"""A worker (local pool or Ray) imports what running generated code needs, not the spec toolchain;
the package's verbs still come from ``from drlspec import ...`` as before."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from drlspec import api

GENERATED = Path(__file__).resolve().parents[2] / "generated"
TOOLCHAIN = ("pydantic", "jinja2", "typer", "casadi", "drlspec.api", "drlspec.spec", "drlspec.codegen")
"""What a spec is loaded, validated and generated with: a worker that trains needs none of it."""


def test_a_worker_does_not_import_the_spec_toolchain() -> None:
    """What a worker imports to train a 3DMC run: the executors, the runtime and the generated scheme."""
    probe = (
        f"import importlib, sys; sys.path.insert(0, {str(GENERATED)!r})\n"
        "import drlspec.experiments.executors, drlspec.experiments.ray_executor, drlspec.runtime.api\n"
        "importlib.import_module('mountain_car_3d.schemes.drl_obsl_ind')\n"
        f"print(sorted(name for name in {TOOLCHAIN!r} if name in sys.modules))\n"
    )
    imported = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True, text=True).stdout
    assert imported.strip() == "[]"


def test_the_verbs_are_the_api_functions() -> None:
    # subpackages named like verbs: importing them binds their module to the package's attribute
    import drlspec.teach.session
    import drlspec.validate.core

    for name in drlspec.VERBS:
        assert getattr(drlspec, name) is getattr(api, name), name
    from drlspec import UsageError, run, teach, validate

    assert (run, teach, validate) == (api.run, api.teach, api.validate)
    assert UsageError is api.UsageError
    assert set(drlspec.__all__) <= set(dir(drlspec))
    assert set(drlspec.__all__) > drlspec.VERBS
