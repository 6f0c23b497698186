"""The newcomer test: the README is read as a newcomer reads it, and what it shows is what the REPL does.

- Its first session is typed, from the README's own code block, into the real REPL in a pseudo-terminal (pyte
  keeps the screen), the correction while the robot still drives; every line the README shows is then on the
  screen, in order (the trace's times aside: they depend on how fast one types), and the REPL leaves with 0.
- Every example of its "what you can say" table is said, piped, in its world: each line gets a reply, none is
  "I don't understand" or "I don't know", and the command exits 0.
- Every topic of the guide renders (`doinstead help TOPIC`, `:help TOPIC`), a mistyped one gets "Did you mean",
  exit 2, and every file the README or a topic links exists."""
from __future__ import annotations

import io
import re
import time
from pathlib import Path

import pexpect
import pytest

from repl import guide
from repl.cli import main
from repl.commands import dispatch
from repl.session import Session
from repl.view import to_ansi
from screen import Terminal

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text()
NOT_UNDERSTOOD = ("I don't understand", "I don't know", "I can't answer", "Unknown command", "I did not catch")
KINDS = ("instructions", "corrections", "sequences", "questions", "teaching", "navigation", "kitchen", "stop / wait",
         "meta-commands")


def _section(heading: str) -> str:
    """The README's text under `## heading`, up to the next heading of that level."""
    start = README.index(f"\n## {heading}\n")
    end = README.find("\n## ", start + 1)
    return README[start:end if end > 0 else None]


def _first_session() -> list[tuple[str, list[str]]]:
    """The README's first session: each line typed at `you>`, with the lines the README shows after it."""
    block = re.search(r"\n```\n(.*?)\n```", _section("A first session"), re.S)
    assert block, "the README's first session is a plain code block"
    steps: list[tuple[str, list[str]]] = []
    for line in block.group(1).splitlines():
        if line.startswith("you> "):
            steps.append((line[len("you> "):], []))
        elif line.strip():
            steps[-1][1].append(line)
    return steps


def _shown(line: str) -> re.Pattern[str]:
    """A line the README shows, as a pattern for the screen: the trace's times are any time."""
    parts = re.split(r"t=\d+(?:\.\d+)?s", line.rstrip())
    return re.compile(r"t=\d+(?:\.\d+)?s".join(map(re.escape, parts)))


def _in_order(lines: list[str], typed: str, expected: list[str]) -> bool:
    """Whether the screen shows `you> typed` and, after it, each expected line in turn."""
    starts = [i for i, line in enumerate(lines) if line.rstrip() == f"you> {typed}"]
    if not starts:
        return False
    rest = iter(lines[starts[-1] + 1:])
    return all(any(_shown(e).fullmatch(line.rstrip()) for line in rest) for e in expected)


def test_the_readmes_first_session_typed_into_the_repl_shows_what_the_readme_shows(tmp_path: Path) -> None:
    steps = _first_session()
    assert any(typed.lower().startswith("actually") for typed, _ in steps), "the first session has a correction"
    assert sum(len(shown) for _, shown in steps) >= 10
    # As installed by the README's command (`doinstead`), with a history and store of the test's own; the world
    # runs twice as fast as the wall clock so the drives take half as long; what is said and done is the same.
    term = Terminal(["--history", str(tmp_path / "history"), "--store", str(tmp_path / "store.json"), "--speed", "2"],
                    home=tmp_path, rows=60, columns=120)
    try:
        term.wait_for(r"you>")
        for typed, shown in steps:
            term.type(typed)  # the next line is typed as soon as the README's lines are on the screen
            end = time.monotonic() + 30
            while not _in_order(term.lines(), typed, shown):
                assert time.monotonic() < end and term.child.isalive(), \
                    f"after {typed!r} the README shows {shown!r}; the screen:\n{term.text()}"
                term.read(0.1)
        term.type(":quit")
        term.child.expect(pexpect.EOF)
        term.child.close()
        assert term.child.exitstatus == 0
    finally:
        term.close()


def _table() -> list[tuple[str, list[str], str]]:
    """The rows of "What you can say": kind, the lines said (each a `code` span), world."""
    rows = []
    for line in _section("What you can say").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 3 and "`" in cells[1]:
            rows.append((cells[0], re.findall(r"`([^`]+)`", cells[1]), cells[2]))
    return rows


def test_the_table_has_one_example_of_each_kind_in_a_shipped_world() -> None:
    kinds = [kind for kind, _, _ in _table()]
    assert all(k in kinds for k in KINDS), kinds
    assert {world for _, _, world in _table()} <= {"office", "blocks", "tools", "map", "kitchen", "building"}


@pytest.mark.parametrize("kind, said, world", _table(), ids=[row[0] for row in _table()])
def test_every_example_of_the_table_is_understood_in_its_world(kind, said, world, tmp_path, monkeypatch, capsys):
    # said as a person types them: a second between lines, so a correction comes while the robot works
    script = "\n:wait 1s\n".join(said) + "\n"
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.setenv("DOINSTEAD_CONFIG", str(tmp_path / "none.toml"))
    monkeypatch.setattr("sys.stdin", io.StringIO(script))
    code = main(["--world", world, "--store", str(tmp_path / "store.json"), "--quiet"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert not any(bad in out for bad in NOT_UNDERSTOOD), out
    replies = out.split("you> ")[1:]
    for line, reply in zip([s for s in script.splitlines() if s], replies):
        if not line.startswith(":"):
            assert "\nrobot: " in reply, f"{line!r} got no reply:\n{out}"
        else:
            assert reply.strip() != line, f"{line!r} printed nothing:\n{out}"


def test_every_topic_of_the_guide_renders_and_the_list_names_them(capsys) -> None:
    assert main(["help"]) == 0
    listing = capsys.readouterr().out
    assert set(guide.topics()) == {p.stem for p in guide.HELP_DIR.glob("*.md")}  # none left out of the order
    for name, title in guide.topics().items():
        assert name in listing and title in listing
        assert main(["help", name]) == 0
        shown = capsys.readouterr().out
        assert title in shown and len(shown.split()) > 40, name
        assert "<!--" not in shown and "(See `" not in shown, name  # what a topic shows from elsewhere was found
        assert title in to_ansi(dispatch(Session("office"), f":help {name}"), color=False, width=120)


def test_a_mistyped_topic_is_named_with_the_one_meant_and_exits_2(capsys) -> None:
    assert main(["help", "navigaton"]) == 2
    err = capsys.readouterr().err
    assert "No help topic 'navigaton'. Did you mean navigation?" in err
    assert main(["help", "zzz"]) == 2 and "Did you mean" not in capsys.readouterr().err
    said = str(dispatch(Session("office"), ":help corections"))
    assert "Did you mean corrections?" in said
    assert "Topics of the guide (:help TOPIC): commands, corrections" in str(dispatch(Session("office"), ":help"))


def test_the_world_schema_and_the_transcript_format_are_shown_from_their_own_files(capsys) -> None:
    assert main(["help", "worlds"]) == 0
    assert "[robot]   x, y, heading" in capsys.readouterr().out  # the comment at the top of office.toml
    assert main(["help", "transcripts"]) == 0
    assert "~ until idle" in capsys.readouterr().out  # transcripts/README.md


def _links(text: str) -> list[str]:
    return [m for m in re.findall(r"\]\(([^)\s]+)\)", text) if not re.match(r"[a-z]+:", m)]


def test_every_file_the_readme_or_a_topic_links_exists_and_the_readme_links_every_topic() -> None:
    for link in _links(README):
        assert (ROOT / link).exists(), link
    for name in guide.topics():
        assert f"(repl/help/{name}.md)" in README, name
        page = guide.HELP_DIR / f"{name}.md"
        for link in _links(page.read_text()):
            assert (page.parent / link).exists(), (name, link)
