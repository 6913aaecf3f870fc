"""`drlspec teach`: an interactive, step-by-step walk through the five-stage methodology.

Each stage explains its concept in a few lines, asks its questions (one answer per line,
so a session can be scripted from a file), checks every answer at once and says what the
stage concluded. The answers become a spec, which is validated and written to disk.

Writing is safe by default: without ``output_path`` the spec goes to ``<name>.yaml`` in
the current directory, or to ``<name>_2.yaml``, ``<name>_3.yaml``, … if that file exists
(an existing file is never replaced). An explicit ``output_path`` is the caller's
choice and is replaced atomically if it exists.
"""

from __future__ import annotations

import io
import os
import tempfile
import textwrap
from collections.abc import Callable, Iterable
from importlib import resources
from pathlib import Path
from typing import Any, TextIO

import yaml

from drlspec.errors import Finding
from drlspec.teach import texts
from drlspec.teach.draft import Draft
from drlspec.teach.session import Back, Session, Stop
from drlspec.teach.stages_agents import goals_stage, rewards_stage, states_stage
from drlspec.teach.stages_model import experiment_stage, model_stage
from drlspec.teach.stages_world import actions_stage, dynamics_stage, problem_stage

EXAMPLES = {"mountain-car-3d": "mountain_car_3d.answers.yaml"}
"""Worked examples that can be replayed, by name, with their packaged answer files."""

STAGES: list[Callable[[Session, Draft], None]] = [
    problem_stage,
    actions_stage,
    dynamics_stage,
    goals_stage,
    rewards_stage,
    states_stage,
    model_stage,
    experiment_stage,
]


INTERRUPTED = 130
"""Exit code after Ctrl-C (128 + SIGINT, as shells report it)."""


class _ExampleSession(Session):
    """A session fed from a packaged answer file, printing its comment at each stage."""

    def __init__(self, answers: list[str], notes: dict[str, str], out: TextIO):
        super().__init__(io.StringIO("".join(f"{a}\n" for a in answers)), out, echo=True)
        self.notes = notes

    def heading(self, title: str) -> None:
        super().heading(title)
        for stage, note in self.notes.items():
            if title.startswith(stage):
                text = " ".join(note.split())
                self.say(textwrap.fill(f"Worked example: {text}", 76, initial_indent="> ", subsequent_indent="> "))
                self.say()


def load_example(name: str) -> tuple[list[str], dict[str, str]]:
    """The scripted answers of a worked example and its per-stage comments."""
    text = resources.files("drlspec.teach").joinpath(EXAMPLES[name]).read_text("utf-8")
    answers: list[str] = []
    notes: dict[str, str] = {}
    for entry in yaml.safe_load(text):
        notes[entry["stage"]] = entry.get("comment", "")
        answers.extend("" if a is None else str(a) for a in entry["answers"])
    return answers, notes


def teach(answers: TextIO, out: TextIO, *, example: str | None = None, output_path: str | None = None) -> int:
    """Walk through the methodology, reading one answer per line from ``answers``.

    With ``example`` the packaged answers of that worked example are replayed instead
    (``answers`` is not read). Returns 0 when a valid spec was written, 1 when the
    walk-through stopped early (answers ended, too many invalid answers, the user
    declined to continue) or the spec could not be written, 2 for an unknown example,
    130 when interrupted (Ctrl-C). Nothing is written unless the walk-through finishes.
    ``back`` restarts the pass with every accepted answer but the last one replayed silently.
    """
    if example is not None and example not in EXAMPLES:
        out.write(f"unknown example '{example}'; known examples: {', '.join(EXAMPLES)}\n")
        return 2
    replay: list[str] = []
    while True:
        session = _session(answers, out, example, replay)
        try:
            return _walk(session, output_path)
        except Back:
            replay = session.accepted[:-1]
            out.write("  (back to the previous question)\n")
        except KeyboardInterrupt:
            out.write(f"\n\nInterrupted (in '{session.where}'). Nothing was written.\n")
            return INTERRUPTED


def _session(answers: TextIO, out: TextIO, example: str | None, replay: list[str]) -> Session:
    if example is not None:
        scripted, notes = load_example(example)
        return _ExampleSession(scripted, notes, out)
    return Session(answers, out, replay=replay)


def _walk(session: Session, output_path: str | None) -> int:
    """One pass through every stage (replayed answers first), then the result."""
    session.say("# drlspec teach — modelling a decentralized RL system in five stages")
    session.say()
    session.say("Answer one question per line; Enter takes the default shown in [brackets].")
    session.say("At any question, `help` explains it and `back` returns to the previous one.")
    draft = Draft()
    try:
        for stage in STAGES:
            stage(session, draft)
    except Stop as stop:
        session.say()
        session.say(stop.message)
        return stop.code
    return _finish(session, draft, output_path)


def _finish(s: Session, d: Draft, output_path: str | None) -> int:
    s.heading("Result — the spec")
    s.say(texts.RESULT)
    s.say()
    path = Path(output_path) if output_path else _free_path(Path(), d.name)
    text = _header(d) + dump(d.document())
    findings = d.findings(text, str(path))
    for finding in findings:
        s.say(f"  {finding.format()}")
    errors = [f for f in findings if f.severity == "error"]
    s.say()
    s.say("```yaml")
    s.say(text.rstrip("\n"))
    s.say("```")
    s.say()
    try:
        _write(path, text, replace=output_path is not None)
    except OSError as err:
        s.say(f"Could not write {path}: {err.strerror or err}.")
        return 1
    if errors:
        s.say(f"Wrote {path}, but the validator found {len(errors)} error(s) listed above; fix them in the file.")
        return 1
    s.say(f"Wrote {path} ({_summary(findings)}).")
    s.say(
        f"Next: `drlspec validate {path}`, `drlspec explain {path}`, and edit the YAML for "
        "what the walk-through does not ask (variants to compare, transfer, per-agent models)."
    )
    return 0


class _SpecDumper(yaml.SafeDumper):
    """``SafeDumper`` (plain data only) writing lists of scalars inline: ``[-1.2, 0.6]``."""

    def represent_list(self, data: Iterable[Any]) -> yaml.SequenceNode:
        items = list(data)
        flow = all(isinstance(item, str | int | float | bool) for item in items)
        return self.represent_sequence("tag:yaml.org,2002:seq", items, flow_style=flow)


_SpecDumper.add_representer(list, _SpecDumper.represent_list)


def dump(document: dict[str, object]) -> str:
    """YAML text of a spec document, keys in the order a person writes them."""
    return yaml.dump(
        document, Dumper=_SpecDumper, sort_keys=False, allow_unicode=True, default_flow_style=False, width=100
    )


def _header(d: Draft) -> str:
    return (
        f"# {d.title or d.name}: written with `drlspec teach`.\n"
        "# Stages 4.1–4.5 of the methodology; edit freely and re-run `drlspec validate`.\n"
    )


def _summary(findings: list[Finding]) -> str:
    warnings = sum(f.severity == "warning" for f in findings)
    return f"0 errors, {warnings} warning(s)"


def _free_path(folder: Path, name: str) -> Path:
    """``<name>.yaml`` in ``folder``, or the first ``<name>_<k>.yaml`` that does not exist."""
    candidate = folder / f"{name}.yaml"
    k = 2
    while candidate.exists():
        candidate = folder / f"{name}_{k}.yaml"
        k += 1
    return candidate


def _write(path: Path, text: str, *, replace: bool) -> None:
    """Write ``text`` atomically; never replace an existing file unless ``replace``."""
    if not replace:
        with open(path, "x", encoding="utf-8") as handle:
            handle.write(text)
        return
    folder = path.parent if str(path.parent) else Path(".")
    fd, temp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
        os.replace(temp, path)
    except BaseException:
        Path(temp).unlink(missing_ok=True)
        raise
