"""Lessons in people's frames: openings, endings and one-line lessons, and the name a new verb gets."""
import pytest

from nlu import Context, Lexicon, understand
from nlu.semantics import Again, Instruct, Teach, TeachEnd
from nlu.taught import TaughtVerb, action_name, phrase_of, taught_verbs
from repl.world_language import entities
from sim2d import World


@pytest.fixture(scope="module")
def office() -> Lexicon:
    return Lexicon(entities(World.from_name("office").spec))


@pytest.mark.parametrize("line, action, n_args, doing", [
    ("I will teach you how to tidy the Beta desk.", "tidy", 1, False),
    ("Let me show you how to swap the blocks.", "swapTheBlocks", 0, True),
    ("I'll teach you to tidy up the Alpha desk.", "tidyUp", 1, False),
    ("Here's how you set the table.", "setTheTable", 0, False),
    ("OK so let me show you how to polish the red block", "polish", 1, True),
])
def test_an_opening_names_a_new_verb_and_its_things(office, line, action, n_args, doing):
    said = understand(line, office, Context()).utterance
    assert isinstance(said, Teach) and said.instruction is not None
    assert (said.instruction.action, len(said.instruction.args), said.while_doing) == (action, n_args, doing)


def test_the_papers_lesson_still_names_the_built_in():
    lex = Lexicon(entities(World.from_name("office").spec))
    said = understand("I will teach you how to retrieve something from the Alpha desk.", lex, Context()).utterance
    assert isinstance(said, Teach) and said.instruction.action == "retrieveFrom"


@pytest.mark.parametrize("line, steps", [
    ("To tidy the Beta desk, first go to the Beta desk, then pick up the blue block.", 2),
    ("Tidy means go to the Beta desk and pick up the blue block.", 1),
    ("When I say tidy, I mean go to the Beta desk, then go to the Alpha desk.", 2),
])
def test_a_lesson_in_one_line_has_its_steps_and_is_whole(office, line, steps):
    said = understand(line, office, Context()).utterance
    assert isinstance(said, Teach) and said.whole and not said.ends and len(said.steps) == steps
    assert said.instruction.action == "tidy"


@pytest.mark.parametrize("line", ["That's it.", "Done.", "Got it?", "that's all", "OK, that's how you do it."])
def test_endings_without_a_name_end_only_a_lesson(office, line):
    assert isinstance(understand(line, office, Context(teaching=True)).utterance, TeachEnd)
    assert not isinstance(understand(line, office, Context()).utterance, TeachEnd)


def test_an_ending_names_the_new_verb(office):
    said = understand("That's how you tidy the Beta desk.", office, Context(teaching=True)).utterance
    assert isinstance(said, TeachEnd) and said.instruction.action == "tidy"


def test_do_it_again(office):
    assert isinstance(understand("Do it again.", office, Context()).utterance, Again)


def test_a_taught_verb_is_a_word_of_the_lexicon_from_its_table():
    spec = World.from_name("office").spec
    lex = Lexicon(entities(spec), taught=taught_verbs({"tidy": 1, "swapTheBlocks": 0, "retrieveFrom": 2}))
    assert set(lex.taught) == {"tidy", "swap the blocks"}  # the built-in's words are its own
    said = understand("Tidy the Alpha desk.", lex, Context()).utterance
    assert isinstance(said, Instruct) and said.instruction.action == "tidy"
    reading = understand("Go to the Beta desk and then tidy it.", lex, Context())
    assert [s.action for s in reading.steps] == ["goTo", "tidy"] and reading.steps[1].args[0].symbol == "beta_desk"
    assert reading.steps[1].args[0].sem_type == "location"  # typed by what it is, once grounded
    assert "tidy" in lex.vocabulary()


def test_names_and_phrases_are_one_table():
    assert action_name(["swap", "the", "blocks"]) == "swapTheBlocks"
    assert phrase_of("swapTheBlocks") == "swap the blocks"
    assert taught_verbs({"tidy": 1}) == (TaughtVerb("tidy", "tidy", 1),)
