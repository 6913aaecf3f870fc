"""Every "docs/code-facts.md §N" reference in the repository names a section of that document."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FACTS = ROOT / "docs" / "code-facts.md"
SEARCHED = ("drlspec", "cli", "specs", "tests", "benchmarks", "docs")
SUFFIXES = {".py", ".yaml", ".md", ".j2"}
REFERENCE = re.compile(r"code-facts\.md\)? (§[\d.]*\d(?:(?:, | and |–|-)§[\d.]*\d)*)")
SECTION = re.compile(r"§(\d+(?:\.\d+)*)")
HEADING = re.compile(r"^#+ §(\d+(?:\.\d+)*) ", re.MULTILINE)
UNRESOLVED = re.compile(r"(?<![-\w])facts §")


def _sources() -> list[Path]:
    files = [ROOT / "README.md"]
    for folder in SEARCHED:
        files += [p for p in (ROOT / folder).rglob("*") if p.suffix in SUFFIXES and p != FACTS]
    return [p for p in files if p.is_file() and "__pycache__" not in p.parts]


def references() -> dict[str, list[str]]:
    """Each cited section number, with the files (and lines) citing it."""
    cited: dict[str, list[str]] = {}
    for path in _sources():
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            for match in REFERENCE.finditer(line):
                for section in SECTION.findall(match.group(1)):
                    cited.setdefault(section, []).append(f"{path.relative_to(ROOT)}:{number}")
    return cited


def test_every_cited_section_is_a_heading() -> None:
    headings = set(HEADING.findall(FACTS.read_text(encoding="utf-8")))
    cited = references()
    assert len(cited) >= 20, "the repository cites the facts document; the reference pattern must find it"
    missing = {section: where for section, where in cited.items() if section not in headings}
    assert not missing, f"sections cited but not in docs/code-facts.md: {missing}"


def test_no_reference_points_elsewhere() -> None:
    """The old form "facts §N" named a file outside the repository."""
    stale = [
        f"{path.relative_to(ROOT)}:{number}"
        for path in _sources()
        if path != Path(__file__)
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if UNRESOLVED.search(line)
    ]
    assert not stale, f"references without a document: {stale}"


def test_fidelity_options_link_the_facts() -> None:
    assert "(code-facts.md)" in (ROOT / "docs" / "fidelity.md").read_text(encoding="utf-8")
