"""Steps in people's shapes (a doer first, numbered, a description, words after them) and taught verbs used in
another form than they were taught: read as the instructions they are (nlu/step_forms.py)."""
import pytest

from nlu import Context, Lexicon, understand
from nlu.semantics import Teach, TeachEnd
from nlu.step_forms import base_name, plain_step
from nlu.taught import taught_verbs
from repl.world_language import entities
from sim2d import World


def _lexicon(world: str, taught: dict[str, int] | None = None) -> Lexicon:
    return Lexicon(entities(World.from_name(world).spec), taught=taught_verbs(taught or {}))


@pytest.mark.parametrize("world, line, meant", [
    ("office", "You go to the Alpha desk.", "goTo(alpha_desk)"),
    ("office", "then we pick up the red block", "graspObject(red_block)"),
    ("office", "Step 2: you put the red block on the Beta desk", "placeObject(red_block,beta_desk)"),
    ("blocks", "step one, put the red box on the blue table", "placeObject(red_box,blue_table)"),
    ("tools", "With the wrench you tighten the bolt.", "tightenWith(bolt,wrench)"),
    ("kitchen", "The grapes go on the plate.", "placeObject(grapes,plate)"),
    ("kitchen", "the peaches on the plate", "placeObject(peaches,plate)"),
    ("building", "End at the front door.", "goTo(front_door)"),
    ("office", "Pick up the red block, thanks.", "graspObject(red_block)"),
    ("tools", "Then hit the bolt with the hammer, bang!", "hitWith(bolt,hammer)"),
])
def test_a_step_in_another_shape_is_the_instruction(world, line, meant):
    for teaching in (True, False):  # in a lesson or not
        reading = understand(line, _lexicon(world), Context(teaching=teaching))
        assert reading.problem is None and str(reading.resolved).replace(" ", "") == meant, (line, teaching)


def test_what_has_none_of_these_shapes_is_left_as_said():
    lex = _lexicon("building")
    for line in ("to your left", "Go to the hallway end.", "Turn right forty five degrees."):
        assert plain_step(line, lex, Context()) == line


@pytest.mark.parametrize("line, steps, named", [
    ("Put it on the Beta desk, done.", ("put it on the beta desk",), None),
    ("Put it down. That's it!", ("put it down",), None),
    ("Go to the Alpha desk and that's how you tidy the Alpha desk.", ("go to the alpha desk",), "tidy"),
    ("Put the red block on the Beta desk, perfect, that's all.", ("put the red block on the beta desk",), None),
])
def test_a_last_step_and_an_ending_in_one_line(line, steps, named):
    said = understand(line, _lexicon("office"), Context(teaching=True)).utterance
    assert isinstance(said, TeachEnd) and said.steps == steps
    assert (said.instruction.action if said.instruction else None) == named
    assert not isinstance(understand(line, _lexicon("office"), Context()).utterance, TeachEnd)


@pytest.mark.parametrize("line, action", [
    ("OK so, I'll teach you to tidy up the Beta desk.", "tidyUp"),
    ("Can I teach you something? Let me teach you how to polish the red block.", "polish"),
    ("Right, listen, let me show you how to polish the red block.", "polish"),
    ("I teach you how to polish the red block.", "polish"),
    ("lemme show you how to polish the red block", "polish"),
    ("gonna teach you how to polish the red block", "polish"),
])
def test_openings_people_use(line, action):
    said = understand(line, _lexicon("office"), Context()).utterance
    assert isinstance(said, Teach) and said.instruction is not None and said.instruction.action == action


def test_names_said_with_an_ing_form_are_the_verb():
    assert base_name(["patrolling"]) == ["patrol"]
    assert base_name(["do", "the", "tidying"]) == ["tidy"]
    assert base_name(["checking", "the", "desks"]) == ["check", "the", "desks"]
    said = understand("Scouting means go to the mountain, then go to the bridge.", _lexicon("map"), Context()).utterance
    assert isinstance(said, Teach) and said.instruction.action == "scout" and len(said.steps) == 2
    said = understand("That's how you do the tidying.", _lexicon("office"), Context(teaching=True)).utterance
    assert isinstance(said, TeachEnd) and said.instruction.action == "tidy"
    assert isinstance(understand("Finish.", _lexicon("office"), Context(teaching=True)).utterance, TeachEnd)


@pytest.mark.parametrize("taught, line, meant", [
    ({"tidy": 1}, "Tidy up the Beta desk.", "tidy(beta_desk)"),
    ({"tidyUp": 1}, "Tidy the Beta desk.", "tidyUp(beta_desk)"),
    ({"chillOut": 0}, "Chill.", "chillOut()"),
    ({"hike": 0}, "Go hiking.", "hike()"),
    ({"check": 1}, "Check on the Alpha desk.", "check(alpha_desk)"),
])
def test_a_taught_verb_in_another_form(taught, line, meant):
    reading = understand(line, _lexicon("office", taught), Context())
    assert reading.problem is None and str(reading.resolved).replace(" ", "") == meant
