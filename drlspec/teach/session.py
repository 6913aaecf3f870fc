"""The question-and-answer loop of the walk-through: prompts, defaults, retries, commands.

Every answer is one line read from a text stream, so a session can be scripted. A check
either returns the parsed value or raises :class:`Invalid` with the reason, which is
shown before the question is asked again (at most :data:`MAX_ATTEMPTS` times). The
checks themselves are in :mod:`drlspec.teach.checks`.
"""

from __future__ import annotations

import io
import textwrap
from collections.abc import Callable, Sequence
from typing import TextIO, TypeVar

T = TypeVar("T")

MAX_ATTEMPTS = 5
"""Invalid answers accepted for one question before the walk-through gives up."""


class Invalid(ValueError):
    """An answer was not accepted; ``str(err)`` says why (and ``detail`` may point at it)."""

    def __init__(self, message: str, detail: str = ""):
        super().__init__(message)
        self.detail = detail


class Stop(Exception):
    """End the walk-through early with ``code`` after printing ``message``."""

    def __init__(self, code: int, message: str):
        super().__init__(message)
        self.code = code
        self.message = message


class Back(Exception):
    """The user answered ``back``: replay every accepted answer but the last one."""


COMMANDS = {
    "help": "explain the current question",
    "back": "go back to the previous question",
}
"""Answers the walk-through takes as commands at every question (so they cannot be names)."""


class Session:
    """Prints to ``out`` and reads one answer per line from ``answers``.

    Answers are echoed after their prompt when they do not come from a terminal, so a
    scripted session reads like a conversation. Every accepted answer is kept in
    ``accepted``; a session built with ``replay`` first consumes those answers silently
    (how ``back`` returns to the previous question).
    """

    def __init__(self, answers: TextIO, out: TextIO, *, echo: bool | None = None, replay: Sequence[str] = ()):
        self.answers = answers
        self.out = out
        self.echo = not _isatty(answers) if echo is None else echo
        self.where = "the start"
        self.context = ""
        self.accepted: list[str] = []
        self._replay = list(reversed(replay))
        self._sink = io.StringIO()

    @property
    def _target(self) -> TextIO:
        """Where output goes: nowhere while answers are replayed, else ``out``."""
        return self._sink if self._replay else self.out

    def say(self, text: str = "") -> None:
        """Print ``text`` (one or more lines)."""
        self._target.write(text + "\n")

    def explain(self, text: str) -> None:
        """Print a stage's explanation and keep it for ``help``."""
        self.context = text
        self.say(text)

    def heading(self, title: str) -> None:
        """Start a new section of the transcript."""
        self.where = title
        self.context = ""
        self.say()
        self.say(f"## {title}")
        self.say()

    def conclude(self, text: str) -> None:
        """State what a stage concluded."""
        self.say(textwrap.fill(f"→ {text}", 78, subsequent_indent="  ", break_on_hyphens=False))

    def _line(self, prompt: str, enter: str) -> str:
        """One line, replayed or read; echoed (``enter`` stands for an empty one) when not typed live."""
        if self._replay:
            return self._replay.pop()
        self.out.write(prompt)
        self.out.flush()
        line = self.answers.readline()
        if not line:
            if self.echo:
                self.out.write("\n")
            raise Stop(
                1,
                (
                    f"The answers ended before the walk-through was finished (in '{self.where}', "
                    "at the question above). Nothing was written."
                ),
            )
        text = line.rstrip("\r\n").strip()
        if self.echo:
            self.out.write((text or enter) + "\n")
        return text

    def _read(self, prompt: str, question: str, enter: str = "(Enter)", on_enter: str = "") -> str:
        """One answer that is not a command: ``help`` explains the question, ``back`` leaves it."""
        while True:
            text = self._line(prompt, enter)
            command = text.lower()
            if command == "back":
                if self.accepted:
                    raise Back
                self.say("  (this is the first question; there is nothing to go back to)")
            elif command == "help":
                self._help(question, on_enter)
            else:
                return text

    def _help(self, question: str, on_enter: str) -> None:
        self.say(f"  Help — {self.where}")
        self.say(textwrap.fill(f"The question: {question}.", 78, initial_indent="  ", subsequent_indent="  "))
        if on_enter:
            self.say(f"  Enter alone {on_enter}.")
        if self.context:
            self.say(textwrap.indent(self.context, "  | "))
        commands = "; ".join(f"`{name}` to {what}" for name, what in COMMANDS.items())
        self.say(f"  Answer {commands}.")

    def ask(self, question: str, check: Callable[[str], T], default: str | None = None) -> T:
        """Ask until ``check`` accepts an answer; Enter picks ``default`` when there is one."""
        shown = f" [{default}]" if default is not None else ""
        for attempt in range(1, MAX_ATTEMPTS + 1):
            enter = f"(Enter: {default})" if default else "(Enter)"
            on_enter = "" if default is None else f"answers {default or '(nothing)'}"
            raw = self._read(f"? {question}{shown}: ", question, enter, on_enter)
            text = default if not raw and default is not None else raw
            try:
                value = check(text)
            except Invalid as err:
                self._reject(err, attempt, question)
                continue
            self.accepted.append(raw)
            return value
        raise AssertionError("unreachable")

    def ask_lines(
        self, question: str, add: Callable[[str], None], done: Callable[[], None], *, label: str = ""
    ) -> None:
        """Read lines until an empty one; each goes to ``add``, the empty one to ``done``.

        Either may raise :class:`Invalid`; the line is then asked again.
        """
        self.say(textwrap.fill(f"? {question}", 78, subsequent_indent="  "))
        attempts = 0
        count = 1
        while True:
            text = self._read(f"  {label or 'line'} {count}> ", question, "(Enter: end of list)", "ends the list")
            try:
                if text:
                    add(text)
                    count += 1
                else:
                    done()
            except Invalid as err:
                attempts += 1
                self._reject(err, attempts, question)
                continue
            self.accepted.append(text)
            if not text:
                return
            attempts = 0

    def _reject(self, err: Invalid, attempt: int, question: str) -> None:
        self.say(f"  ✗ {err}")
        if err.detail:
            self.say(err.detail)
        if attempt >= MAX_ATTEMPTS:
            raise Stop(
                1,
                (f"Stopping: {MAX_ATTEMPTS} answers in a row to '{question}' were not accepted. Nothing was written."),
            )
        self.say(f"  (try again; {MAX_ATTEMPTS - attempt} attempt(s) left)")


def _isatty(stream: TextIO) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False
