"""A taught verb used with changes said beside it (issue 23, item 4; paper §4.1.3): "X instead of Y", "use X",
"but with X" in the same line as the use or the next, said back before it is done; a direction and a count in
the lesson's name are parameters in the map world; a thing its name had under a preposition ("show off a
block") is the thing said at use. Other wordings, personas and worlds than the development sets."""
from __future__ import annotations

from repl.session import Session

STEPS = 400


def _talk(world: str, *lines: str) -> tuple[Session, list[str]]:
    session = Session(world)
    replies: list[str] = []
    for k, line in enumerate(lines):
        if line.startswith("~ "):
            session.advance(float(line[2:]))
            continue
        replies += session.say(line)
        if k + 1 >= len(lines) or not lines[k + 1].startswith("~ "):
            session.run_until_idle(STEPS)
    return session, replies


_BRACE = ("I'll teach you how to brace the bolt.", "Turn the bolt with the screwdriver.",
          "Hit the bolt with the mallet.", "That's how you brace the bolt.")


def test_two_swaps_in_the_next_sentence_of_the_use_line_replace_both_tools():
    session, replies = _talk("tools", *_BRACE, "Brace the bolt. The wrench instead of the screwdriver, "
                             "the hammer instead of the mallet.")
    assert replies[-1] == "OK, I will brace the grey bolt with the wrench instead of the screwdriver " \
                          "and the hammer instead of the mallet."
    facts = session.facts()
    assert ("turned", "bolt", "wrench") in facts and ("hit", "bolt", "hammer") in facts
    assert ("turned", "bolt", "screwdriver") not in facts and ("hit", "bolt", "mallet") not in facts


def test_but_use_x_this_time_stands_for_the_thing_of_its_kind():
    session, replies = _talk("tools", *_BRACE, "ok brace the bolt but this time use the socket")
    assert replies[-2:] == ["OK, I will brace the grey bolt with the socket.", "(I skipped 'this time'.)"]
    assert ("turned", "bolt", "socket") in session.facts()


def test_a_swap_said_on_the_next_line_while_the_use_is_under_way_changes_it():
    session, replies = _talk("kitchen", "Let me show you how to fix a snack.", "Put the grapes on the plate.",
                             "That's how you fix a snack.", "Put the grapes back in the grapes bin.",
                             "Fix a snack.", "~ 1", "Sorry, the peaches instead of the grapes.")
    assert "OK, I will fix a snack with the peaches instead of the grapes." in replies[-3:]
    facts = session.facts()
    assert ("on", "peaches", "plate") in facts and ("on", "grapes", "plate") not in facts


def test_a_swap_of_a_thing_no_step_uses_is_refused_before_ok():
    session, replies = _talk("tools", *_BRACE, "Brace the bolt, but the pliers instead of the wrench.")
    assert "none of its steps uses the wrench" in replies[-1]
    assert not replies[-1].startswith("OK")
    assert ("turned", "bolt", "pliers") not in session.facts()


def test_a_swap_said_with_a_built_in_verb_is_no_taught_change():
    """Only a taught verb's use takes changes: a built-in instruction with "instead of" reads as before."""
    _, replies = _talk("kitchen", "Let me show you how to fix a snack.", "Put the grapes on the plate.",
                       "That's how you fix a snack.", "Put the milk on the plate. Soda instead of cereal.")
    assert not replies[-1].startswith("OK, I will")


def test_a_direction_in_the_lessons_name_is_a_parameter():
    session, replies = _talk("map", "I'll teach you how to dash to the north.", "Move up three squares.",
                             "Move right one square.", "That's how you dash to the north.", "Dash to the south.")
    assert replies[-1] == "OK."
    assert ("cell", "robot", "1", "-3") in session.facts()


def test_a_count_in_the_lessons_name_is_a_parameter():
    session, replies = _talk("map", "i'll teach u how to hop 1 square", "go down one square", "go left 1 square",
                             "thats how u hop 1 square", "hop 2 squares")
    assert replies[-1] == "OK."
    assert ("cell", "robot", "-2", "-2") in session.facts()


def test_a_thing_the_name_said_after_a_particle_is_the_thing_at_use():
    session, replies = _talk("blocks", "Here's how you show off a box, kids.", "Pick up the green box.",
                             "Raise your arm.", "That's how you show off a box.", "Put the green box on the blue table.",
                             "Lower your arm.", "Now show off the red box, please.")
    assert replies[-1] == "OK."
    facts = session.facts()
    assert ("holding", "robot", "red_box") in facts and ("arm-up", "robot") in facts


def test_again_but_with_another_thing_does_the_taught_task_with_it():
    session, replies = _talk("office", "I'll teach you how to do the round.", "Pick up the red block.",
                             "Put it on the Beta desk.", "That's it.", "Do the round.",
                             "Do it again, but with the blue block.")
    assert replies[-1] == "OK, I will do the round with the blue block."
    assert ("on", "blue_block", "beta_desk") in session.facts()


def test_same_as_before_but_to_another_place_takes_the_place_slot():
    session, replies = _talk("office", "Here's how you ferry the red block to the Beta desk.", "Pick up the red block.",
                             "Put it on the Beta desk.", "That's it.", "Ferry the red block to the Beta desk.",
                             "Same as before, but to the Alpha desk.")
    assert replies[-1] == "OK."
    assert ("on", "red_block", "alpha_desk") in session.facts()


def test_again_with_a_thing_that_fits_no_built_in_task_is_refused():
    _, replies = _talk("office", "Go to the Beta desk.", "Do it again, but with the red block.")
    assert replies[-1] == "I don't see how the red block fits what I did."
