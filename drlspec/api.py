"""The public verbs of drlspec; the CLI is a thin layer over these."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any, TextIO

from drlspec.errors import DrlspecError, Finding, SpecError, UsageError, sort_findings
from drlspec.spec.build import LoadedSpec, build_spec
from drlspec.spec.build import load_spec as _load_spec
from drlspec.validate import check

__all__ = [
    "UsageError",
    "evaluate",
    "explain",
    "generate",
    "has_errors",
    "load_spec",
    "render",
    "report",
    "run",
    "schema",
    "teach",
    "validate",
]


def load_spec(path: str, variant: str | None = None) -> LoadedSpec:
    """Load a spec file (and specialize it to ``variant``); raises :class:`SpecError`."""
    return _load_spec(path, variant)


def _key(finding: Finding) -> tuple[str, str, str, str]:
    """What a finding says, regardless of where (variants move positions into overrides)."""
    return finding.rule, finding.severity, finding.path, finding.message


MAX_BASE_ERRORS = 1000
"""Beyond this many errors in the base spec its variants are not checked one by one: each would
repeat the base's errors (a variant is the base plus overrides), multiplying the work by the
number of variants for no new information."""


def _variants_skipped(base: LoadedSpec, base_findings: list[Finding]) -> Finding:
    """The info finding that says the variants were not checked, and why."""
    errors = sum(f.severity == "error" for f in base_findings)
    message = (
        f"the {len(base.spec.variants)} variants were not checked one by one because the base spec has "
        f"{errors:,} errors (more than {MAX_BASE_ERRORS:,}); fix those first"
    )
    return base.source.place(Finding("variants-not-checked", "info", "variants", message), ("variants",), key=True)


def _variant_findings(base: LoadedSpec, base_findings: list[Finding]) -> list[Finding]:
    """Findings that appear only in some variants (not in ``base_findings``), labelled with their names."""
    from drlspec.validate.limits import MAX_VARIANTS

    if len(base.spec.variants) > MAX_VARIANTS:
        return []  # the base's limits-variants finding says why they are not checked one by one
    if base.spec.variants and sum(f.severity == "error" for f in base_findings) > MAX_BASE_ERRORS:
        return [_variants_skipped(base, base_findings)]
    seen = {_key(finding) for finding in base_findings}
    labelled: dict[tuple[str, str, str, str], tuple[Finding, list[str]]] = {}
    for name in base.spec.variants:
        try:
            findings = check(build_spec(base.data, base.source, name))
        except SpecError as err:
            findings = err.findings
        for finding in findings:
            key = _key(finding)
            if key not in seen:
                labelled.setdefault(key, (finding, []))[1].append(name)
    result = []
    for finding, names in labelled.values():
        quoted = ", ".join(f"'{n}'" for n in names)
        label = "variant" if len(names) == 1 else "variants"
        result.append(replace(finding, message=f"in {label} {quoted}: {finding.message}"))
    return result


def validate(path: str, variant: str | None = None) -> list[Finding]:
    """Every finding for a spec file: the base and all its variants, or just ``variant``."""
    try:
        loaded = _load_spec(path, variant)
    except SpecError as err:
        return err.findings
    findings = check(loaded)
    if variant is None:
        findings += _variant_findings(loaded, findings)
    return sort_findings(findings)


def has_errors(findings: Sequence[Finding], *, strict: bool = False) -> bool:
    """Whether the findings make a spec invalid (warnings too when ``strict``)."""
    blocking = {"error", "warning"} if strict else {"error"}
    return any(finding.severity in blocking for finding in findings)


def schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a spec document, for editor completion."""
    from drlspec.spec.json_schema import spec_schema

    return spec_schema()


def explain(path: str, variant: str | None = None) -> str:
    """The five-stage Markdown report of a spec (or of one of its variants)."""
    from drlspec.teach.explain import explain as render

    return render(_load_spec(path, variant))


def teach(answers: TextIO, out: TextIO, *, example: str | None = None, output_path: str | None = None) -> int:
    """Run the interactive methodology walk-through; returns a process exit code."""
    from drlspec.teach.walkthrough import teach as walk

    return walk(answers, out, example=example, output_path=output_path)


def generate(path: str, out: str = "generated", variant: str | None = None) -> str:
    """Write the generated package of a spec (all variants, or one) under ``out``."""
    from pathlib import Path

    from drlspec.codegen.render import generate as write

    if Path(out).exists() and not Path(out).is_dir():
        raise DrlspecError(f"{out} is a file, not an output folder; choose another --out")
    return str(write(path, out, variant))


def run(
    path: str,
    variants: Sequence[str] = (),
    *,
    runs: int | None = None,
    episodes: int | None = None,
    seed: int | None = None,
    jobs: int = 2,
    out: str | None = None,
    quiet: bool = False,
    max_memory: int | None = None,
    backend: str = "local",
    address: str | None = None,
    executor: Any = None,
) -> list[Any]:
    """Train the spec's schemes (all when ``variants`` is empty) with its generated code.

    ``max_memory`` (bytes) replaces the memory limit one run may need (:mod:`drlspec.validate.limits`).
    ``backend`` is ``local`` (``jobs`` processes) or ``ray`` (a Ray instance of ``jobs`` CPUs here, or
    the cluster at ``address``: ``auto``, ``HOST:PORT``, ``ray://HOST:PORT``). An ``executor``
    (:mod:`drlspec.experiments.executors`) made by the caller, who closes it, replaces both.
    """
    from pathlib import Path

    from drlspec.codegen.render import build_package
    from drlspec.experiments.cache import cached_package
    from drlspec.experiments.executors import Backend
    from drlspec.experiments.package import RunRequest, default_results, run_package
    from drlspec.validate.limits import check_request, episode_steps, memory_limit

    chosen = Backend(backend, address)
    with memory_limit(max_memory):
        loaded = _load_spec(path)
        package = build_package(loaded)
        experiment = loaded.spec.experiment
        too_large = check_request(
            runs or experiment.runs,
            episodes or experiment.episodes,
            episode_steps(loaded.spec),
            len(loaded.spec.agents),
        )
        if too_large:
            raise DrlspecError(too_large)
    folder, name = cached_package(package)
    results = Path(out) if out else default_results(package.name)
    text = Path(path).read_text(encoding="utf-8")
    request = RunRequest(tuple(variants), runs, episodes, seed, jobs, results, quiet, chosen, executor, text)
    return run_package(folder, name, request)


def report(paths: Sequence[str], plot: str | None = None) -> str:
    """The comparison table of finished results folders (and a combined plot)."""
    from pathlib import Path

    from drlspec.experiments.report import report as table

    return table([Path(p) for p in paths], Path(plot) if plot else None)


def evaluate(
    results: str,
    variant: str,
    *,
    episodes: int | None = None,
    run: int | None = None,
    seed: int = 0,
    world: str | None = None,
    spec: str | None = None,
) -> Any:
    """The greedy test of a trained scheme's stored policy (default: its best run); also written to evaluation.json.

    ``world`` (``kinematic`` or ``pymunk``) tests it in that fidelity of its simulator (the spec is
    generated again for it; ``spec`` when the recorded spec path is not found).
    """
    from pathlib import Path

    from drlspec.experiments.evaluate import evaluate as greedy_test

    return greedy_test(Path(results), variant, episodes=episodes, run=run, seed=seed, world=world, spec=spec)


def render(
    path: str, results: str, variant: str, out: str, *, run: int | None = None, frames: str | None = None, seed: int = 0
) -> Any:
    """Animate one greedy episode of a stored policy as a GIF (and a PNG strip of frames)."""
    from pathlib import Path

    from drlspec.experiments.render import render as animate

    strip = Path(frames) if frames else None
    return animate(path, Path(results), variant, Path(out), run=run, strip=strip, seed=seed)
