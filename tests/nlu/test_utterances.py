"""The parser makes one typed value per grammar alternative, each with its own payload; no string kinds."""
from __future__ import annotations

import typing

import pytest

from nlu import Context, understand
from nlu.topics import Doing
from nlu.semantics import (
    Again, AskLessons, Cancel, Cannot, DefineMeal, EditLesson, EditScript, Forget, Fragment, Halt, Instruct,
    Instruction, Negate, Question,
    Resume, Said, Sequence, Social, Stop, SwapFoods, Teach, TeachEnd, Utterance, label,
)
from repl.session import Session

_LEXICONS = {world: Session(world).lexicon for world in ("office", "kitchen", "tools")}

# One sentence for every kind of utterance, in a world that has the words for it.
SAID = [
    ("office", "Go to the Beta desk.", Instruct),
    ("office", "Go to the Alpha desk and pick up the red block.", Sequence),
    ("office", "Actually, from the blue table.", Fragment),
    ("office", "Not the Beta desk, the Alpha desk.", Fragment),
    ("kitchen", "Chicken instead of peaches.", SwapFoods),
    ("kitchen", "Meal two with fries instead of grapes.", SwapFoods),
    ("tools", "Don't hit it.", Negate),
    ("office", "Stop.", Stop),
    ("office", "Never mind.", Cancel),
    ("office", "Wait.", Halt),
    ("office", "Go on.", Resume),
    ("office", "Thank you.", Social),
    ("office", "Where are you?", Question),
    ("kitchen", "Meal number four is soda, grapes and milk.", DefineMeal),
    ("office", "I will teach you how to retrieve the block.", Teach),
    ("office", "That is how you retrieve the block.", TeachEnd),
    ("office", "Forget how to retrieve the block.", Forget),
    ("office", "When you retrieve the block, replace approach the Alpha desk with approach the Beta desk.",
     EditScript),
    ("office", "I will teach you how to stop.", Cannot),
    ("office", "Do it again.", Again),
    ("office", "What have I taught you?", AskLessons),
    ("office", "What did I teach you?", AskLessons),
    ("office", "What do you know how to do?", AskLessons),
    ("office", "Scratch that last step.", EditLesson),  # heard only while a lesson goes on
]


@pytest.mark.parametrize("world,text,kind", SAID, ids=[t for _, t, _ in SAID])
def test_each_sentence_is_parsed_as_its_kind(world: str, text: str, kind: type) -> None:
    reading = understand(text, _LEXICONS[world], Context(teaching=kind is EditLesson))
    assert type(reading.utterance) is kind, reading.utterance
    assert reading.utterance.text == text and reading.utterance.words


def test_every_kind_of_utterance_has_a_sentence_here() -> None:
    assert set(typing.get_args(Utterance)) == {kind for _, _, kind in SAID}
    assert all(issubclass(kind, Said) for kind in typing.get_args(Utterance))


def test_payloads_are_typed_values() -> None:
    office, kitchen = _LEXICONS["office"], _LEXICONS["kitchen"]
    meal = understand("Meal number four is soda, grapes and milk.", kitchen, Context()).utterance
    assert meal == DefineMeal("four", ("soda", "grapes", "milk"), text=meal.text, words=meal.words)
    taught = understand("I will show you how to retrieve the block.", office, Context()).utterance
    assert isinstance(taught, Teach) and taught.while_doing and isinstance(taught.instruction, Instruction)
    edit = understand("When you retrieve the block, replace approach the Alpha desk with approach the Beta desk.",
                      office, Context()).utterance
    assert isinstance(edit, EditScript) and (edit.script.action, edit.old.action, edit.new.action) == \
        ("retrieveFrom", "approach", "approach")
    contrast = understand("The Alpha desk, not the Beta desk.", office, Context()).utterance
    assert isinstance(contrast, Fragment) and contrast.rejected is not None and contrast.flagged_correction
    assert contrast.part.ref.words == "the alpha desk" and contrast.rejected.ref.words == "the beta desk"
    assert understand("No, never mind.", office, Context()).utterance.edit_terms == ("no", "never mind")
    assert understand("What are you doing?", office, Context()).utterance == \
        Question(Doing(), text="What are you doing?", words=("what", "are", "you", "doing"))


def test_a_stop_at_the_end_of_a_sequence_leaves_the_part_before() -> None:
    said = understand("Go to the Beta desk and stop.", _LEXICONS["office"], Context()).utterance
    assert isinstance(said, Instruct) and said.instruction.action == "goTo"


def test_every_kind_has_a_label_for_why() -> None:
    labels = {label(understand(text, _LEXICONS[world], Context(teaching=kind is EditLesson)).utterance)
              for world, text, kind in SAID}
    assert labels == {"instruction", "sequence", "fragment", "negation", "stop", "cancel", "edits", "resume",
                      "social", "question", "define_meal", "teach", "teach_end", "forget", "edit_script", "cannot",
                      "again", "lessons", "edit_lesson"}
