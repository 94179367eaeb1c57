"""The repository explains itself: every `docs/<page>.md` that a tracked file cites exists, and
every `docs/<page>.md#<section>` names a heading of that page, by the anchor a Markdown
renderer makes of it (lower case; letters, digits, '_', '-' and spaces kept; spaces become
'-')."""
import re
import subprocess
import sys

from conftest import REPO

CITATION = re.compile(r"docs/([A-Za-z0-9_]+\.md)(?:#([\w\-]+))?")


def anchor(heading):
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(page):
    """The anchors of a page's headings (outside fenced code)."""
    found, fenced = set(), False
    for line in page.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            fenced = not fenced
        elif not fenced and line.startswith("#"):
            found.add(anchor(line.lstrip("#")))
    return found


def tracked_text_files():
    names = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True,
                           check=True).stdout.split()
    for name in names:
        path = REPO / name
        if not path.is_file() or name.startswith("tests/golden/"):
            continue
        try:
            yield name, path.read_text(encoding="utf-8")
        except UnicodeDecodeError:  # images and other binary files
            continue


def broken_citations():
    pages = {p.name: anchors(p) for p in (REPO / "docs").glob("*.md")}
    broken = []
    for name, text in tracked_text_files():
        for match in CITATION.finditer(text):
            page, section = match[1], (match[2] or "").rstrip("-")
            if page not in pages:
                broken.append(f"{name}: docs/{page} does not exist")
            elif section and section not in pages[page]:
                broken.append(f"{name}: docs/{page} has no section #{section}")
    return broken


def test_anchor_is_the_renderers():
    assert anchor(" The column balance") == "the-column-balance"
    assert anchor("Balanced states, short transitions") == "balanced-states-short-transitions"
    assert anchor("Method `radius_scaling` (the default)") == "method-radius_scaling-the-default"


def test_every_cited_page_and_section_exists():
    assert broken_citations() == []


def test_a_broken_citation_is_seen(monkeypatch):
    """The check is not blind: a citation of a missing section is reported."""
    bogus = "docs/genesis.md" + "#no-such-section"  # split, or this file would cite it
    monkeypatch.setattr(sys.modules[__name__], "tracked_text_files",
                        lambda: iter([("x.cpp", f"// see {bogus}")]))
    assert broken_citations() == ["x.cpp: docs/genesis.md has no section #no-such-section"]
