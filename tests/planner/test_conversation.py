"""The conversation policy on its own: a reading, the scene and the parts of the last task in, commands out.

The session is used only to build the inputs (a world, its words, a task under way); `decide` is called
directly and nothing it returns is carried out, so these check the decisions, not their effects."""
from __future__ import annotations

import ast
import copy
import dataclasses
import typing
from pathlib import Path

from nlu import semantics as U
from nlu import understand
from nlu.semantics import Instruction, Reading
from planner import dialogue
from planner.conversation import Means, decide
from planner.phrasing import NOTHING_TO_STOP
from planner.dialogue import (
    Ask, Cancel, CancelAll, Command, Conversation, Learn, LearnMeal, Pause, Record, Replace, Reply, Resume, Submit,
    Teaching, Unhalt,
)
from planner.teaching import Lesson
from repl.session import Session


def _decide(s: Session, text: str) -> tuple[Command, ...]:
    """What the policy would do about `text` said now, read as the session would read it; nothing done."""
    reading = understand(text, s.lexicon, s.context)
    return decide(reading, s.scene(), s.talk, Means(s.goals, s.lexicon))


def _started(world: str, *said: str, seconds: float = 1.0) -> Session:
    s = Session(world)
    for text in said:
        assert s.say(text)[0].startswith("OK")
    s.advance(seconds)
    return s


def test_a_correction_of_a_running_task_replaces_that_part() -> None:
    s = _started("office", "Go to the Beta desk.")
    running = s.talk.parts[0].task
    commands = _decide(s, "Actually, the Alpha desk.")
    replaced = [c for c in commands if isinstance(c, Replace)]
    assert len(replaced) == 1 and replaced[0].old is running
    assert str(replaced[0].said) == "goTo(alpha_desk)" and replaced[0].description == "go to the Alpha desk"
    assert Reply("OK.") in commands and not any(isinstance(c, Submit) for c in commands)
    assert commands[-1] == Record(0)
    assert s.goals.current is running  # deciding changed nothing


def test_never_mind_cancels_the_live_parts_latest_first() -> None:
    s = _started("office", "Go to the Alpha desk and pick up the red block.")
    live = [p.task for p in s.talk.parts]
    assert len(live) == 2
    commands = _decide(s, "Never mind.")
    assert [c.task for c in commands if isinstance(c, Cancel)] == live[::-1]
    assert commands[-1] == Reply("OK.")


def test_never_mind_with_nothing_under_way_cancels_nothing() -> None:
    commands = _decide(Session("office"), "Never mind.")
    assert not any(isinstance(c, Cancel) for c in commands) and commands[-1] == Reply("OK, I was not doing anything.")


def test_put_it_down_at_a_desk_submits_placing_it_on_that_desk() -> None:
    s = Session("office")
    s.say("Pick up the red block.")
    assert s.run_until_idle(120)
    commands = _decide(s, "Put it down.")
    (submit,) = [c for c in commands if isinstance(c, Submit)]
    assert submit.description == "put the red block on the Alpha desk"
    assert s.scene().holds(("at", "robot", "alpha_desk"))


def test_put_it_down_when_not_holding_it_says_so_and_submits_nothing() -> None:
    s = Session("office")
    commands = _decide(s, "Put the red block down.")
    assert not any(isinstance(c, Submit) for c in commands)
    assert commands[-1] == Reply("I am not holding the red block.")


def test_stop_cancels_everything_and_a_bare_wait_halts_only_with_a_task() -> None:
    s = _started("office", "Go to the Beta desk.")
    assert _decide(s, "Stop.")[-2:] == (CancelAll(), Reply("OK."))
    assert _decide(s, "Wait.")[-2:] == (Pause(anyway=True), Reply("What should I do instead?"))
    # with nothing under way no stop is done, so no "OK." (issue 24): it says so and asks
    assert _decide(Session("office"), "Wait.")[-1] == Reply(NOTHING_TO_STOP)
    assert _decide(Session("office"), "Stop.")[-1] == Reply(NOTHING_TO_STOP)


def test_an_ambiguous_description_asks_and_remembers_the_question() -> None:
    s = Session("blocks")
    commands = _decide(s, "Pick up the box.")
    asked = commands[0]
    assert isinstance(asked, Ask) and asked.question is not None and asked.question.candidates
    assert isinstance(commands[-1], Reply) and commands[-1].text.startswith("Which box")


def test_a_meal_defined_is_learnt_as_foods_and_an_unknown_food_is_refused() -> None:
    s = Session("kitchen")
    assert LearnMeal("four", ("soda", "grapes", "milk")) in _decide(s, "Meal number four is soda, grapes and milk.")
    refused = _decide(s, "Meal number five is soda and pizza.")
    assert refused[-1] == Reply("I don't know the word 'pizza'.") and not any(isinstance(c, LearnMeal) for c in refused)


def test_the_parts_derive_the_context_nlu_reads() -> None:
    s = _started("office", "Go to the Alpha desk and pick up the red block.")
    ctx = s.context
    assert ctx.last == s.talk.parts[-1].said and ctx.recent == tuple(p.said for p in s.talk.parts)
    assert ctx.under_way == 0 and not ctx.halted
    s.say("Wait.")
    assert s.context.halted and s.talk.halted


# One utterance of every kind, with what the policy's answer to it must contain.
EVERY_KIND: list[tuple[str, type]] = [
    ("Go to the Alpha desk.", Submit), ("Go to the Alpha desk and pick up the red block.", Submit),
    ("Actually, the Alpha desk.", Replace), ("Don't go to the Beta desk.", Cancel), ("Stop.", CancelAll),
    ("Never mind.", Cancel), ("Wait.", Pause), ("Go on.", Resume), ("Thank you.", Reply),
    ("Where are you?", Reply), ("I will teach you how to retrieve the block.", Reply),
    ("That is how you retrieve the block.", Reply), ("Forget how to retrieve the block.", Learn),
    ("When you retrieve the block, replace approach the Alpha desk with approach the Beta desk.", Learn),
    ("I will teach you how to stop.", Reply), ("Do it again.", Reply), ("What have I taught you?", Reply),
]


def test_every_kind_of_utterance_gets_its_command() -> None:
    kinds = set()
    for text, wanted in EVERY_KIND:
        s = _started("office", "Go to the Beta desk.")
        reading = understand(text, s.lexicon, s.context)
        assert reading.problem is None, (text, reading.problem)
        kinds.add(type(reading.utterance))
        commands = decide(reading, s.scene(), s.talk, Means(s.goals, s.lexicon))
        assert any(isinstance(c, wanted) for c in commands), (text, commands)
        assert isinstance(commands[0], Ask)
        halting = isinstance(reading.utterance, (U.Social, U.Question, U.Halt, U.AskLessons))
        assert (Unhalt() in commands) != halting, text
    # the kitchen's: a meal defined, and a meal changed without its verb
    s = _started("kitchen", "Deliver meal number one.")
    for text in ("Meal number four is soda, grapes and milk.", "Peaches instead of grapes."):
        reading = understand(text, s.lexicon, s.context)
        kinds.add(type(reading.utterance))
        assert decide(reading, s.scene(), s.talk, Means(s.goals, s.lexicon))
    # in a lesson: an edit of it ("scratch that last step")
    s = _started("office", "I will teach you how to retrieve something from the Alpha desk.")
    s.say("Approach the Beta desk.")
    reading = understand("Scratch that last step.", s.lexicon, s.context)
    kinds.add(type(reading.utterance))
    assert any(isinstance(c, Teaching) for c in decide(reading, s.scene(), s.talk, Means(s.goals, s.lexicon)))
    assert kinds == set(typing.get_args(U.Utterance))


def test_the_policy_module_matches_every_kind_of_utterance() -> None:
    """The one `match` on utterances in the policy names every kind (and ends in assert_never)."""
    import inspect

    from planner import conversation

    source = inspect.getsource(conversation._answer)
    assert "assert_never(said)" in source
    for kind in typing.get_args(U.Utterance):
        assert f"U.{kind.__name__}()" in source or f"U.{kind.__name__}(" in source, kind.__name__


def test_decide_reads_frozen_values() -> None:
    s = _started("office", "Go to the Beta desk.")
    import dataclasses

    for value in (s.scene(), s.talk, s.talk.parts[0]):
        assert dataclasses.is_dataclass(value) and type(value).__dataclass_params__.frozen  # type: ignore[attr-defined]
    assert isinstance(s.talk.parts[0].said, Instruction) and not isinstance(s.talk, Reading)


# -- the policy is a function: the same inputs give the same commands and are left as they were ------------

def _pure(s: Session, talk: Conversation, text: str) -> tuple[Command, ...]:
    """decide on `text` twice, read against `talk` (not the session's own record): the commands are equal
    each time, and the reading, the scene, the conversation and the world are as they were."""
    ctx = talk.context(tuple(s.goals.pending()), s.facts(), s.discourse, s.told, s.scene().where.get)
    reading = understand(text, s.lexicon, ctx)
    scene, means = s.scene(), Means(s.goals, s.lexicon)
    before = (copy.deepcopy(reading), s.scene(), copy.deepcopy(talk) if not talk.parts else talk)
    world = (s.facts(), s.pose(), tuple(s.goals.pending()), dict(s.scripts))
    first = decide(reading, scene, talk, means)
    assert decide(reading, scene, talk, means) == first, text
    assert (reading, scene, talk) == before, text
    assert (s.facts(), s.pose(), tuple(s.goals.pending()), dict(s.scripts)) == world, text
    return first


def _lesson(commands: tuple[Command, ...]) -> Lesson | None:
    (taught,) = [c for c in commands if isinstance(c, Teaching)]
    return taught.lesson


def test_a_lesson_is_taught_through_decide_alone():
    s = Session("office")
    talk = Conversation()
    begun = _pure(s, talk, "I will teach you how to retrieve something from the Alpha desk.")
    lesson = _lesson(begun)
    assert begun[-1] == Reply("OK.") and lesson is not None and lesson.said == ()
    for step in ("First, approach the Beta desk.", "Actually, use the Alpha desk.", "Then, grab the block."):
        talk = dataclasses.replace(talk, lesson=lesson)
        commands = _pure(s, talk, step)
        lesson = _lesson(commands)
        assert commands[-1] == Reply("OK.") and lesson is not None and lesson.said[-1] == step
        assert talk.lesson is not None and len(talk.lesson.said) == len(lesson.said) - 1  # the one given is as it was
    talk = dataclasses.replace(talk, lesson=lesson)
    ended = _pure(s, talk, "That is how you retrieve the block from the Alpha desk.")
    assert _lesson(ended) is None
    (learnt,) = [c for c in ended if isinstance(c, Learn)]
    assert learnt.script is not None and learnt.forget is None and learnt.reply == "OK."
    assert learnt.script.render() == "retrieveFrom(?x, ?y):\n    approach(?y)\n    graspObject(?x)"
    assert s.talk.lesson is None and not [e for e in s.log if e.kind == "learned"]  # nothing was carried out


def test_a_step_that_means_nothing_leaves_the_lesson_as_it_was():
    s = Session("office")
    lesson = _lesson(_pure(s, Conversation(), "I will teach you how to retrieve something from the Alpha desk."))
    commands = _pure(s, Conversation(lesson=lesson), "Actually, use the Alpha desk.")
    assert not any(isinstance(c, Teaching) for c in commands) and commands[-1] != Reply("OK.")


def test_a_correction_of_a_running_task_is_decided_the_same_twice():
    s = _started("office", "Go to the Beta desk.")
    commands = _pure(s, s.talk, "Actually, the Alpha desk.")
    assert any(isinstance(c, Replace) for c in commands)
    assert _pure(s, s.talk, "Never mind.")[-1] == Reply("OK.")


# -- the session carries out commands and decides nothing ----------------------------------------------------

_SESSION = Path(__file__).resolve().parents[2] / "repl" / "session.py"
# What the session may take from nlu: understanding an utterance and the memory it is read against.
_NLU_FOR_WIRING = {"understand", "Reading", "Context", "Discourse", "Lexicon", "Entity"}
# The rooms where decisions are made: the session reaches them only through decide.
_DECIDING = {"nlu.semantics", "planner.teaching", "planner.instructing", "planner.tasking", "planner.phrasing"}


def _session_tree() -> ast.Module:
    return ast.parse(_SESSION.read_text())


def test_the_session_imports_understanding_and_the_policy_not_the_decisions():
    imported = [n for n in ast.walk(_session_tree()) if isinstance(n, ast.ImportFrom)]
    from_nlu = {a.name for n in imported if n.module == "nlu" for a in n.names}
    assert from_nlu <= _NLU_FOR_WIRING, from_nlu - _NLU_FOR_WIRING
    assert not {n.module for n in imported} & _DECIDING


def test_the_session_decides_once_per_utterance_and_applies_every_command_in_one_match():
    tree = _session_tree()
    calls = [n for n in ast.walk(tree) if isinstance(n, ast.Call) and getattr(n.func, "id", None) == "decide"]
    assert len(calls) == 1
    methods = {f.name: f for f in ast.walk(tree) if isinstance(f, ast.FunctionDef)}
    # heard once (_hear), understood and decided in _understand, which a Rehear (a lesson ended by its use) reuses
    assert calls[0] in list(ast.walk(methods["_understand"]))
    assert any(getattr(n.func, "attr", None) == "_understand" for n in ast.walk(methods["_hear"]) if isinstance(n, ast.Call))
    apply = methods["_apply"]
    (loop,) = [n for n in apply.body if isinstance(n, ast.For)]
    (match,) = loop.body
    assert isinstance(match, ast.Match)
    last = match.cases[-1]
    assert isinstance(last.pattern, ast.MatchAs) and last.pattern.pattern is None
    assert ast.unparse(last.body[0]) == "assert_never(command)"
    named = {c.pattern.cls.id for c in match.cases[:-1] if isinstance(c.pattern, ast.MatchClass)}  # type: ignore[union-attr]
    assert named == {t.__name__ for t in typing.get_args(dialogue.Command)}
    # carrying a command out is no decision: no branch in understanding, deciding or applying (a Resume's
    # reply is the one of its two the goal manager's answer picks, both given by the policy)
    for name in ("_hear", "_apply"):
        assert not [n for n in ast.walk(methods[name]) if isinstance(n, ast.If)], name
