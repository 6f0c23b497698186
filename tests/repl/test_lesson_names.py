"""The name of what is taught (issue 23, items 1 and 6): a thing's name said with its article, a lesson named by
pointing at it, a built-in's words with more to them taught as a phrase of their own, and an opening whose steps
cannot all be read, which opens the lesson all the same. Each is checked by its use afterwards."""
from __future__ import annotations

from repl.lessons_study import STEP_LIMIT
from repl.session import Session


def _say(session: Session, *lines: str) -> list[list[str]]:
    replies = []
    for line in lines:
        replies.append(session.say(line))
        session.run_until_idle(STEP_LIMIT)
    return replies


def _taught(session: Session) -> set[str]:
    from planner.scripts import builtin_scripts
    return set(session.known.scripts) - set(builtin_scripts())


def test_a_name_with_its_article_is_learnt_without_it_and_used_with_another() -> None:
    s = Session("kitchen")
    replies = _say(s, "A fruit salad means you put the grapes on the plate.", "That's it.")
    assert "fruitSalad" in _taught(s), replies
    _say(s, "Put the grapes in the grapes bin.")
    assert ("on", "grapes", "plate") not in s.facts()
    _say(s, "Could you make me the fruit salad, please?")
    assert ("on", "grapes", "plate") in s.facts()


def test_a_lesson_named_by_pointing_at_it_after_watch() -> None:
    s = Session("map")
    replies = _say(s, "Watch: here's the zigzag.", "Go one square north.", "That's the zigzag!")
    assert replies[-1] != ["I don't know the word 'zigzag'."]
    assert "zigzag" in _taught(s), replies
    _say(s, "Go to the forest.")
    before = [f for f in s.facts() if f[:2] == ("cell", "robot")]
    _say(s, "Do the zigzag.")
    assert [f for f in s.facts() if f[:2] == ("cell", "robot")] != before


def test_a_built_in_verb_with_a_person_is_a_phrase_of_its_own() -> None:
    s = Session("tools")
    replies = _say(s, "When I say hand me the wrench, I mean pick up the wrench and raise your arm.", "Done.")
    assert not any("already" in r for rs in replies for r in rs), replies
    _say(s, "Put the wrench on the workbench.", "Lower your arm.")
    _say(s, "Hand me the pliers, would you?")
    facts = s.facts()
    assert ("holding", "robot", "pliers") in facts and ("arm-up", "robot") in facts


def test_a_built_in_verb_with_a_thing_this_world_has_not_is_not_refused() -> None:
    s = Session("kitchen")
    replies = _say(s, "I'll teach you how to make the meal nine.", "Put the chicken on the plate.",
                   "That's how you make the meal nine.")
    assert replies[0] == ["OK."], replies
    assert any(name.lower().startswith("makethemeal") for name in _taught(s)), replies
    _say(s, "Put the chicken in the chicken bin.")
    _say(s, "Please make meal nine.")
    assert ("on", "chicken", "plate") in s.facts()


def test_an_opening_whose_step_cannot_be_read_opens_the_lesson_and_names_the_step() -> None:
    s = Session("building")
    first = _say(s, "To do the kitchen run, first go to the kitchen, then go to the garage.")[0]
    assert len(first) == 1 and first[0].startswith("I'll learn how to") and "garage" in first[0]
    replies = _say(s, "Then go to the lounge.", "That's how you do the kitchen run.")
    assert _taught(s), replies
    _say(s, "Go to the office.")
    _say(s, "Do the kitchen run.")
    assert ("at", "robot", "lounge") in s.facts()


def test_a_name_that_is_the_built_in_as_said_is_still_refused() -> None:
    s = Session("office")
    assert s.say("Let me teach you how to pick up the red block.") == ["I know how to pick up something already."]
