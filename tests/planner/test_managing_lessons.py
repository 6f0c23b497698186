"""Managing lessons (issue 23, item 5): what was taught, said back with its steps; forgetting; teaching again or
defining a meal again replaces it only after a yes; lessons shown by :scripts."""
from __future__ import annotations

from planner.dialogue import Confirm, LearnMeal, Reply, Teaching
from planner.conversation import Means, decide
from nlu import understand
from repl.commands import dispatch
from repl.session import Session

LESSON = [
    "Forget how to retrieve something.",
    "I will teach you how to retrieve something from the Alpha desk.",
    "First, approach the Alpha desk.",
    "Then, grab the block.",
    "That is how you retrieve the block from the Alpha desk.",
]
SAID_BACK = "You taught me to retrieve something from somewhere: approach it, pick it up."


def taught() -> Session:
    s = Session("office")
    for line in LESSON:
        assert s.say(line) == ["OK."], line
    return s


def test_what_was_taught_is_said_back_with_its_steps():
    s = Session("office")
    assert s.say("What have I taught you?") == ["You have not taught me anything yet."]  # the built-ins are not lessons
    s = taught()
    for asked in ("What have I taught you?", "What did I teach you?", "What do you know how to do?"):
        assert s.say(asked) == [SAID_BACK], asked
    s.say("When you retrieve the block, replace approach the Alpha desk with approach the Beta desk.")
    assert s.say("What have I taught you?") == [
        "You taught me to retrieve something from somewhere: approach the Beta desk, pick it up."]


def test_asking_what_was_taught_leaves_a_halt_as_it_is():
    s = Session("office")
    s.say("Go to the Beta desk.")
    s.advance(1.0)
    s.say("Wait.")
    assert s.talk.halted
    s.say("What have I taught you?")
    assert s.talk.halted


def test_a_taught_lesson_is_forgotten_and_a_built_in_action_is_not():
    s = taught()
    assert s.say("Forget how to retrieve something.") == ["OK."]
    assert s.say("What have I taught you?") == ["You have not taught me anything yet."]
    assert "retrieveFrom" not in s.scripts
    assert s.say("Forget how to go to the Beta desk.") == [
        "I cannot forget how to go to the beta desk: I was built knowing it."]


def test_teaching_a_lesson_again_asks_and_a_no_keeps_it():
    s = taught()
    assert s.say("I will teach you how to retrieve something from the Beta desk.") == [
        "I already know how to retrieve something from the beta desk. Shall I replace it?"]
    assert s.talk.lesson is None and s.talk.confirming is not None
    assert s.say("No.") == ["OK, I keep what I know."]  # the answer, not a halt
    assert s.talk.confirming is None and s.talk.lesson is None and not s.talk.halted
    assert s.say("What have I taught you?") == [SAID_BACK]


def test_teaching_a_lesson_again_asks_and_a_yes_replaces_it():
    s = taught()
    s.say("I will teach you how to retrieve something from the Beta desk.")
    assert s.say("Yes.") == ["OK."]
    assert s.talk.lesson is not None and s.talk.confirming is None
    for line in ["Go to the Beta desk.", "Then, grab the block.", "That is how you retrieve the block from the Beta desk."]:
        assert s.say(line) == ["OK."], line
    assert s.say("What have I taught you?") == ["You taught me to retrieve something from somewhere: go to it, pick it up."]


def test_anything_but_a_yes_or_no_drops_the_question_and_is_taken_as_said():
    s = taught()
    s.say("I will teach you how to retrieve something from the Beta desk.")
    assert s.say("Go to the Beta desk.") == ["OK."]  # an instruction, carried out; no lesson begins
    assert s.talk.confirming is None and s.talk.lesson is None
    assert s.say("Yes.") == ["Mm-hm."] and s.talk.lesson is None  # nothing is waiting for it now


def test_the_policy_asks_before_replacing_and_the_answer_carries_it_out():
    s = Session("kitchen")
    assert s.say("Meal number four is soda, grapes and milk.") == ["OK."]
    assert s.say("Meal number four is soda, grapes and milk.") == ["OK."]  # the same again: nothing to ask
    reading = understand("Meal number four is soda and milk.", s.lexicon, s.context)
    commands = decide(reading, s.scene(), s.talk, Means(s.goals, s.lexicon))
    asked = next(c for c in commands if isinstance(c, Confirm))
    assert asked.confirming is not None and asked.confirming.then == (LearnMeal("four", ("soda", "milk")),)
    assert Reply("I already know meal number four. Shall I replace it?") in commands
    assert not any(isinstance(c, (LearnMeal, Teaching)) for c in commands)  # nothing replaced before the yes


def test_defining_a_meal_again_asks_first():
    s = Session("kitchen")
    assert s.say("Meal number one is soda and milk.") == ["I already know meal number one. Shall I replace it?"]
    assert s.say("Nope.") == ["OK, meal number one stays as it was."]
    assert s.scene().at.meals["meal_one"] == ("peaches", "cereal", "milk")
    s.say("Meal number one is soda and milk.")
    assert s.say("Yes, please.") == ["OK."]
    assert s.scene().at.meals["meal_one"] == ("soda", "milk")
    assert s.say("Meal number five is soda and pizza.") == ["I don't know the word 'pizza'."]


def test_scripts_marks_the_lessons_and_says_them_in_words():
    plain = str(dispatch(Session("office"), ":scripts"))
    assert "taught" not in plain
    shown = str(dispatch(taught(), ":scripts")).splitlines()
    lesson = next(line for line in shown if line.strip().startswith("retrieveFrom"))
    assert lesson.endswith("(taught: retrieve something from somewhere: approach it, pick it up)")
    assert not any("taught" in line for line in shown if line.strip().startswith("approach"))
