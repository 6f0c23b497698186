"""Parsing and rendering of the .transcript format (no session needed)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from repl.transcript import TranscriptError, norm_action, norm_reply, parse

SAMPLE = """\
# world: office
# seed: 7
# limit: 300s
# A comment about the scenario.

> Go to the Beta desk.
< OK.
~ until doing goTo(beta_desk)
+ goTo(beta_desk)
> Actually, go to the Alpha desk.
< OK, going to the Alpha desk instead.
< Stopping first.
+ goTo( alpha_desk )
~ 2s
~ 0.5s
~ until done goTo(alpha_desk)  # a note
~ until idle
? (at robot alpha_desk)
? not (at robot beta_desk)
? (holding robot block)
>
"""


def test_every_line_kind() -> None:
    t = parse(SAMPLE, "s.transcript")
    assert (t.world, t.world_line, t.seed, t.limit) == ("office", 1, 7, 300.0)
    assert [ln.kind for ln in t.prelude] == ["header", "header", "header", "comment", "blank"]
    steps = [(s.line.kind, s.line.number) for s in t.steps]
    assert steps == [("say", 6), ("until", 8), ("say", 10), ("wait", 14), ("wait", 15), ("until", 16), ("until", 17), ("say", 21)]
    go, doing, actually, two, half, done, idle, empty = t.steps
    assert go.line.text == "Go to the Beta desk." and [ln.text for ln in go.of_kind("reply")] == ["OK."]
    assert (doing.line.until, doing.line.text) == ("doing", "goTo(beta_desk)")
    assert [ln.text for ln in doing.of_kind("action")] == ["goTo(beta_desk)"]
    assert len(actually.of_kind("reply")) == 2 and actually.of_kind("action")[0].text == "goTo( alpha_desk )"
    assert (two.line.seconds, half.line.seconds) == (2.0, 0.5)
    assert (done.line.until, done.line.text) == ("done", "goTo(alpha_desk)")
    assert idle.line.until == "idle"
    checks = idle.of_kind("check")
    assert [(c.fact, c.negated) for c in checks] == [
        (("at", "robot", "alpha_desk"), False),
        (("at", "robot", "beta_desk"), True),
        (("holding", "robot", "block"), False),
    ]
    assert empty.line.text == ""


def test_defaults_without_seed_or_limit() -> None:
    t = parse("# world: office\n> hi\n")
    assert (t.seed, t.limit) == (0, 120.0)


def test_empty_transcript_with_header_has_no_steps() -> None:
    assert parse("# world: office\n").steps == []


@pytest.mark.parametrize(
    "text, line, fragment",
    [
        ("# world: office\nhello\n", 2, "unknown line prefix 'h'"),
        ("# world: office\n< OK.\n> hi\n", 2, "must follow"),
        ("# world: office\n\n+ goTo(x)\n", 3, "must follow"),
        ("# world: office\n> hi\n~ 2 minutes\n", 3, "bad ~ line"),
        ("# world: office\n~ soon\n", 2, "bad ~ line"),
        ("# world: office\n~ until forever\n", 2, "bad ~ line"),
        ("# world: office\n~ until doing goTo\n", 2, "bad ~ line"),
        ("# world: office\n~ until done\n", 2, "bad ~ line"),
        ("# world: office\n> hi\n+ not an action\n", 3, "bad action"),
        ("# world: office\n> hi\n? at robot x\n", 3, "bad fact"),
        ("# world: office\n> hi\n? (At robot x)\n", 3, "bad fact"),
        ("# world: office\n> hi\n? ()\n", 3, "bad fact"),
        ("# world: office\n> hi\n? not not (at robot x)\n", 3, "bad fact"),
        ("# seed: 1\n> hi\n", 1, "missing `# world: NAME`"),
        ("", 1, "missing `# world: NAME`"),
        ("# world: office\n# world: lab\n", 2, "repeated `# world:`"),
        ("# world: office\n> hi\n# world: lab\n", 3, "before the first step"),
        ("# world: office\n> hi\n# seed: 3\n", 3, "before the first step"),
        ("# world:\n", 1, "bad `# world:` value"),
        ("# world: office\n# seed: x\n", 2, "bad `# seed:` value"),
        ("# world: office\n# limit: 5 minutes\n", 2, "bad `# limit:` value"),
    ],
)
def test_malformed(text: str, line: int, fragment: str) -> None:
    with pytest.raises(TranscriptError) as info:
        parse(text, "bad.transcript")
    assert info.value.line == line
    assert str(info.value).startswith(f"bad.transcript:{line}: ")
    assert fragment in str(info.value)


def test_error_without_line_has_no_line_number() -> None:
    assert str(TranscriptError("x.transcript", None, "no such file")) == "x.transcript: no such file"


@pytest.mark.parametrize(
    "text",
    [
        SAMPLE,
        SAMPLE.replace("\n", "\r\n"),
        SAMPLE.rstrip("\n"),  # no final newline
        "# world: office\n\n\n   > indented  \n\t< tabbed\n",
        "# world: office\n? (at robot x)  # FAILED: does not hold\n",
    ],
)
def test_render_round_trips_byte_for_byte(text: str) -> None:
    assert parse(text).render() == text


_line = st.sampled_from(
    ["", "# c", "  ", "> Go to the Beta desk.", "< OK.", "+ goTo(a)", "~ 1s", "~ until idle", "? (at robot a)"]
)


@given(st.lists(_line), st.sampled_from(["\n", "\r\n"]), st.booleans())
def test_render_round_trips_any_valid_file(lines: list[str], eol: str, final: bool) -> None:
    text = eol.join(["# world: office", "> hi", *lines]) + (eol if final else "")
    assert parse(text).render() == text


def test_normalisation() -> None:
    assert norm_reply("  OK, going to the Alpha desk!  ") == norm_reply("ok, going to the alpha desk")
    assert norm_reply("Done...") == "done"
    assert norm_reply("Hmm?") != norm_reply("Hmm, no")
    assert norm_action("retrieveFrom( block , alpha_desk )") == norm_action("retrievefrom(block,alpha_desk)")


# -- a heard-line that is not one is refused at its line (issue 27) ----------------------------------------
import pytest as _pytest  # noqa: E402

from repl.transcript import TranscriptError as _TE, parse as _parse  # noqa: E402


@_pytest.mark.parametrize("line", ["> (heard 1.5) go to the beta desk", "> (heard -0.2) stop", "> (heard) hello",
                                   "> (heard abc) go", "> (heard 0.5 go to the beta desk", "> (Heard 2) yes",
                                   "> (heard 0.9)", "> (heard nan) go"])
def test_a_bad_heard_line_is_refused_at_its_line(line):
    with _pytest.raises(_TE, match=r"t:3: .*heard"):
        _parse(f"# world: office\n# a comment\n{line}\n", "t")


def test_good_heard_lines_still_read():
    t = _parse("# world: office\n> (heard 0.42) go to the beta desk\n> (heard 1) yes\n> (heard .9) no\n", "t")
    assert [s.line.confidence for s in t.steps] == [0.42, 1.0, 0.9]
