"""The guide: the reference that used to fill the README, one Markdown file a topic in repl/help/, shown with rich by
`doinstead help [TOPIC]` and `:help TOPIC`. The same files are what the README links, so a reader on a web page and
one at the prompt read the same words.

A topic file may name another source file to show in its place (`<!-- show: PATH -->`, hidden on a web page): the
world-file schema is the comment at the top of sim2d/worlds/office.toml, and the transcript format is
transcripts/README.md, each kept where it is read and checked, never copied."""
from __future__ import annotations

import difflib
import re
from functools import cache
from itertools import takewhile
from pathlib import Path

HELP_DIR = Path(__file__).resolve().parent / "help"
ROOT = Path(__file__).resolve().parents[1]  # a checkout's root (transcripts/ lives there, not in the package)
_SHOW = re.compile(r"^<!-- show: (?P<path>\S+) -->$", re.MULTILINE)


@cache
def topics() -> dict[str, str]:
    """Each topic's name and title (its file's first heading), in a reader's order: the file `order.txt` lists."""
    names = (HELP_DIR / "order.txt").read_text().split()
    return {name: _title(name) for name in names if (HELP_DIR / f"{name}.md").is_file()}


def _title(name: str) -> str:
    first = (HELP_DIR / f"{name}.md").read_text().split("\n", 1)[0]
    return first.lstrip("# ").strip()


def near(name: str) -> list[str]:
    """The topics a mistyped name may have meant, closest first: the one, when one is clearly closest."""
    said = name.strip().lower().lstrip(":")
    close = difflib.get_close_matches(said, list(topics()), n=3, cutoff=0.6)
    if close and difflib.SequenceMatcher(None, said, close[0]).ratio() >= 0.85:
        return close[:1]
    starts = [t for t in topics() if len(said) >= 3 and t.startswith(said[:3])]
    return list(dict.fromkeys(close + starts))[:3]


def text(name: str) -> str:
    """A topic's Markdown, each `<!-- show: PATH -->` replaced by what that file says."""
    return _SHOW.sub(lambda m: _shown(m.group("path")), (HELP_DIR / f"{name}.md").read_text())


def _shown(path: str) -> str:
    """A source file shown inside a topic: a TOML file's leading comment as a block, a Markdown file as it is.
    Without it (an install that has no checkout beside it) the topic says where it is."""
    for base in (ROOT, HELP_DIR):
        file = (base / path).resolve()
        if file.is_file():
            break
    else:
        return f"(See `{path}` in the source.)"
    body = file.read_text()
    if file.suffix == ".toml":
        lead = takewhile(lambda line: line.startswith("#"), body.splitlines())
        return f"From `{path}`:\n\n```\n" + "\n".join(line[2:] for line in lead) + "\n```"
    return "\n".join(_down(body.splitlines()))


def _down(lines: list[str]) -> list[str]:
    """A Markdown file's headings one level down, to sit under the topic's own (not the lines of its code blocks)."""
    out, fenced = [], False
    for line in lines:
        fenced ^= line.startswith("```")
        out.append("#" + line if line.startswith("#") and not fenced else line)
    return out


def listing() -> str:
    """The topics, one a line, for `doinstead help` and `:help`."""
    width = max(map(len, topics()))
    return "\n".join(f"  {name:<{width}}  {title}" for name, title in topics().items())


def unknown(name: str) -> str:
    meant = near(name)
    hint = f" Did you mean {' or '.join(meant)}?" if meant else ""
    return f"No help topic '{name}'.{hint} The topics: {', '.join(topics())}."


def markdown(name: str) -> object:
    """The topic as rich renders it (rich imported here, not at start-up)."""
    from rich.markdown import Markdown

    return Markdown(text(name), code_theme="ansi_dark")


def main(topic: str | None) -> int:
    """`doinstead help [TOPIC]`: the topics, or one shown; an unknown topic is named with what it may have meant,
    exit 2."""
    import sys

    from repl.view import to_ansi

    if not topic:
        print("doinstead help TOPIC shows one of these (and :help TOPIC in the REPL):\n" + listing())
        return 0
    name = topic.strip().lower()
    if name not in topics():
        print(f"doinstead: {unknown(topic)}", file=sys.stderr)
        return 2
    terminal = sys.stdout.isatty()
    # piped, wide enough for the source files' long lines (a terminal crops code at its own width)
    sys.stdout.write(to_ansi(markdown(name), color=terminal, width=None if terminal else 120))
    return 0
