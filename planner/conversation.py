"""The conversation policy: what to do about an utterance understood, as commands for the session to carry
out. The REPL, piped input, replay and speech all drive the session, so they all follow this one policy."""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Mapping, assert_never

from nlu import semantics as U
from nlu.lexicon import Lexicon
from nlu.semantics import Instruction, Reading
from nlu.talk import small_talk
from nlu.words import TALK_ACK
from nlu.understand import ASK_INSTEAD
from planner.phrasing import NOTHING_TO_STOP
from nlu.aside_reading import skipped_remark
from nlu.confirm import answer_of
from nlu.lesson_lines import meant, sentences, staying
from nlu.lessons import NOT_LEARNING
from planner import lessons, teaching
from planner.served_corrections import past_the_arm
from planner.dialogue import (
    Ask, Cancel, CancelAll, Command, Confirm, Confirming, Conversation, Ended, Learn, LearnMeal, Note, Pause, Reply,
    Resume, Rehear, Scene, Shown, Stopped, Teaching, Unhalt,
)
from planner.resuming import go_on_after_stop
from planner.answers import answer_question
from planner.offers import offered
from planner.open_question import going_on, open_question
from planner.instructing import Planning, instruct
from planner.going_back import back_to
from planner.leaving import said_as_going, which_way_out
from planner.way_back import no_way_back
from planner.by_relation import said_by_relation
from planner.picture_of import said_as_picture
from planner.place_answers import answered_by_relation, nearest_first
from planner.facing import said_as_facing
from planner.lesson_open import kept_open, open_line, partly_understood
from planner.lesson_policy import edited, shown_with_the_end, taken_back_done_again
from planner.phrasing import answer, describe, what_was_seen
from planner.script_binding import again_with
from planner.teaching import Known, Lesson, Taught


@dataclass(frozen=True)
class Means:
    """What the policy acts with besides the values it reads: the planner (the goal manager's plans) and the
    words of this world."""

    planner: Planning
    lexicon: Lexicon


def decide(reading: Reading, scene: Scene, talk: Conversation, means: Means) -> tuple[Command, ...]:
    """The commands that answer `reading`, read against `talk` in `scene`, in the order to carry them out;
    last, what it skipped of the line ("(I skipped 'because the patient is waiting'.)")."""
    reading.problem = nearest_first(reading.problem, scene, means.lexicon)  # "the second" counts along from here
    said = _decide(reading, scene, talk, means)
    skipped = skipped_remark(reading)
    return (*said, *((Reply(skipped),) if skipped else ()))


def _decide(reading: Reading, scene: Scene, talk: Conversation, means: Means) -> tuple[Command, ...]:
    out: list[Command] = [Ask(reading.problem if reading.problem and reading.problem.candidates else None)]
    if talk.confirming is not None:  # "Shall I replace it?": a yes or a no answers it, anything else drops it
        out.append(Confirm(None))
        answered = answer_of(reading.said)
        if answered == "yes":
            return (*out, *talk.confirming.then)
        if answered == "no":
            return (*out, Reply(talk.confirming.otherwise))
    opened = open_line(reading, talk, _known(scene, means))
    if opened is not None:  # a lesson said in one line, and a line that is no part of it: closed first
        return (*out, *opened)
    lesson, said = talk.lesson, reading.utterance
    back = back_to(lesson, reading.said, means.lexicon) if lesson is not None else None
    back = back or (said_as_going(reading.said, scene, talk, means.lexicon.motion) if lesson is None else None)
    stuck = no_way_back(reading.said, scene, talk, means.lexicon.motion) if lesson is None and not back else None
    if stuck:  # "Go back the way you came." with no way back to take: said so, never "OK." (issue 24)
        reading.asides = []
        return (*out, Reply(stuck))
    if back:  # "Then head back.": to where the robot was before the step just said, said plainly
        reading.asides = []  # "the way you came" was no aside: the going back is what the line said
        return (*out, Rehear(back))
    related = (answered_by_relation(reading.said, scene, talk, means.lexicon)
               or said_by_relation(reading.said, scene, talk, means.lexicon) or said_as_facing(reading.said, scene, means.lexicon)
               or said_as_picture(reading.said, scene, means.lexicon)
               or _one_way_out(reading.said, scene, means, talk)) if lesson is None else None
    if related:  # "Go through the doorway on your left.": said again with the doorway that is
        return (*out, *related)
    taught_line = _lesson_line(reading, scene, talk, means) if lesson is not None else None
    if taught_line is not None:
        return (*out, *taught_line)
    if reading.halt:  # the person rejected what is under way: stop moving and wait for the correction
        out.append(Pause(anyway=bool(talk.parts)))
    offer = offered(reading, scene.labels)
    if offer is not None:  # the grammar could not read the line; what its phrases say is offered
        return (*out, *offer)
    if reading.problem is not None:
        return (*out, Reply(reading.problem.reply), *(Reply(r) for r in reading.remarks))
    if reading.talk:
        return (*out, Reply(_asked_again(_small_talk(reading, scene), talk, scene)))
    assert said is not None
    if not isinstance(said, (U.Social, U.Question, U.Halt, U.AskLessons)):  # asking leaves a halt as it is
        out.append(Unhalt())
    return going_on((*out, *_answer(said, reading, scene, talk, means)), scene)


def _lesson_line(reading: Reading, scene: Scene, talk: Conversation, means: Means) -> tuple[Command, ...] | None:
    """A line said while a lesson is open: a step, its correction said plainly, or the lesson used by its name;
    None when the line is for the conversation as any other."""
    lesson, said = talk.lesson, reading.utterance
    assert lesson is not None
    plain = meant(reading.said, means.lexicon) or staying(reading.said) \
        if reading.problem and not reading.problem.candidates else None
    plain = plain or teaching.way_said(lesson, reading.said, _known(scene, means))
    if plain:  # "Not the fries, I make mistake. The cereal.": the correction it means, understood as said plainly
        return (Rehear(plain),)
    each = sentences(reading.said) if reading.problem and not reading.problem.candidates else []
    if len(each) > 1:  # "Put the juice on the plate. Oh sorry, no, the milk.": a step, then its correction
        return tuple(Rehear(x) for x in each)
    if isinstance(said, U.Instruct) and reading.resolved is not None and reading.resolved.action == lesson.action \
            and teaching.is_new(lesson.action):
        # The lesson used by its name before an ending was said ("... Migrate the blue block."): that was the whole
        # lesson, as a person takes it; it is kept, then what was said is understood again and done.
        ended, taught = teaching.end(lesson, None, _known(scene, means))
        if ended is None and taught.learn is not None:
            kept = replace(taught, reply=f"I take it that was how to {lesson.phrase}.")
            return (*_taught(lesson, ended, kept), Rehear(reading.said), Ended(lesson.phrase))
    if reading.problem is not None and reading.problem.refused is not None:
        # "Then turn the bolt with the hammer." refused: kept aside, so "no, with the wrench" next mends that step
        return (Teaching(replace(lesson, taken_back=(reading.said,))), Reply(reading.problem.reply))
    if not lesson.while_doing and isinstance(said, (U.Instruct, U.Fragment, U.SwapFoods, U.Sequence)):
        # A step of a lesson: what it means is settled when teaching ends (§3.4), not against what runs now.
        return tuple(_taught(lesson, *teaching.take(lesson, reading.said, _known(scene, means))))
    return None


def remark(kind: str, text: str, seen: tuple[str, ...] | None, labels: Mapping[str, str]) -> str | None:
    """What the robot says of its own accord when the goal manager reports an event (`kind`, `text`): what a
    picture just taken shows (`seen`: what the last picture holds, None when none was taken); else None."""
    if kind == "finished" and text == "takePicture()" and seen is not None:
        return what_was_seen(seen, labels)
    return None


def _asked_again(reply: str, talk: Conversation, scene: Scene) -> str:
    """Talk ("Thanks.") while a question waits is no answer to it: the robot still waits, so it asks again."""
    asked = open_question(talk, scene.paused)
    return f"{reply} {asked}" if asked and asked not in reply else reply


def _small_talk(reading: Reading, scene: Scene) -> str:
    reply = small_talk(reading.said)
    if reply == TALK_ACK and reading.unknown:
        # "OK." is a promise: talk with a word the robot does not know ("please do a dogleg") is not agreed to
        return f"I don't know the word '{reading.unknown[0]}'."
    if reading.question and reply == TALK_ACK:
        # "Are you going to the Alpha desk?": what it can say is what it is doing
        doing = f" {answer('what', scene.current.description, scene.at.facts, scene.labels, scene.robot)}" \
            if scene.current else ""
        return "I can't answer that." + doing
    return reply


def _answer(said: U.Utterance, reading: Reading, scene: Scene, talk: Conversation,
            means: Means) -> tuple[Command, ...]:
    """What each kind of utterance asks for."""
    known = _known(scene, means)
    match said:
        case U.Stop():
            if not scene.pending and not scene.paused:  # nothing to stop: "OK." would promise a stop (issue 24)
                return (Reply(NOTHING_TO_STOP),)
            return (Stopped(talk.live(scene.pending), scene.time), CancelAll(), Reply("OK."))
        case U.Social(reply=reply) | U.Cannot(reply=reply):
            reply = _learnt_already(talk) if reply == NOT_LEARNING and talk.ended else reply
            return (Reply(_asked_again(reply, talk, scene) if isinstance(said, U.Social) else reply),)
        case U.Question(topic=topic):
            return (Reply(answer_question(topic, scene, talk, means.lexicon.entities)),)
        case U.DefineMeal(number=number, foods=foods):
            return _define_meal(number, foods, scene)
        case U.Teach(instruction=ins, while_doing=while_doing, steps=steps, ends=ends, whole=whole):
            begun, taught = _lesson_at_once(talk.lesson, ins, while_doing, steps, (ends, whole), scene, known)
            if taught.confirm is not None:
                return _ask_first(taught.reply, (Teaching(taught.confirm), Reply("OK.")), "OK, I keep what I know.")
            return _taught(talk.lesson, begun, taught)
        case U.AskLessons():
            return (Reply(lessons.told(scene.at.scripts, scene.taught, scene.labels)),)
        case U.TeachEnd(instruction=ins, steps=steps):
            if talk.lesson is None and talk.ended is not None and not steps:  # "That's all, thank you!" said again
                return (Reply(_learnt_already(talk)),)
            ended = _taught(talk.lesson, *_end_after(talk.lesson, ins, steps, known))
            learnt = talk.lesson is not None and any(isinstance(c, Learn) and c.script for c in ended)
            return (*shown_with_the_end(talk.lesson, steps, scene, talk, means.planner, known), *ended,
                    *((Ended(talk.lesson.phrase),) if learnt and talk.lesson else ()))
        case U.Again(swaps=swaps):
            return _again(scene, talk, means, swaps)
        case U.Forget(instruction=ins):
            return _keep(teaching.forget(ins, known))
        case U.EditLesson():
            return edited(said, scene, talk, means.planner, known)
        case U.EditScript(script=script, old=old, new=new):
            return _keep(teaching.edit(script, old, new, scene.where.get, known))
        case U.Cancel():  # "Don't move the red block. Move the blue one instead.": what instead, heard after
            return (*_cancel_last(scene, talk), *((Rehear(reading.after),) if reading.after else ()))
        case U.Resume():
            return _resume(scene, talk, means)
        case U.Negate():
            assert reading.negated is not None
            return (*_negate(reading.negated, scene, talk), *((Rehear(reading.after),) if reading.after else ()))
        case U.Instruct() | U.Fragment() | U.SwapFoods() | U.Sequence():
            return _act(reading, scene, talk, means)
        case U.Halt():
            # Only editing terms ("No!", "Wait."): halt, and the next utterance says what to do instead.
            return (Pause(anyway=True), Reply(ASK_INSTEAD)) if talk.parts else (Reply(NOTHING_TO_STOP),)
        case _:
            assert_never(said)


def _act(reading: Reading, scene: Scene, talk: Conversation, means: Means) -> tuple[Command, ...]:
    """An instruction, a sequence or the part of one that corrects what came before. A correction of an
    earlier part of a sequence comes with the parts after it, read again (`reading.steps`)."""
    def act_on(ins: Instruction) -> tuple[bool, tuple[Command, ...]]:
        said = reading.steps if reading.corrects is not None and reading.steps else [ins]
        acted = instruct(reading, said, scene, talk, means.planner)
        return acted.ok, acted.commands

    lesson = talk.lesson
    reading = past_the_arm(reading, scene) or reading  # "no, meal two instead of meal one" once meal one went out
    if lesson is not None and reading.resolved is not None and (not reading.steps or reading.corrects is None):
        # Teaching while doing: each step is carried out as it is taught; corrections (and any undo they
        # need) run for real, but the script is still pruned from what was said.
        taking, taught = teaching.take(lesson, reading.said, _known(scene, means))
        if taught.reply != "OK.":
            return (Reply(taught.reply),)
        anew = taken_back_done_again(lesson, taking, reading.said, scene, talk, means.planner, _known(scene, means))
        if anew is not None:  # "We'll use the grapes instead." just after a step was taken back: that step anew
            return anew
        ok, commands = act_on(reading.resolved) if not reading.steps else _all_of(reading, scene, talk, means)
        # when it cannot be carried out it says why, and the step is not kept; a correction's task takes the
        # place of the step it corrects among those shown
        keep = len(talk.shown) - (1 if reading.corrects is not None and talk.shown else 0)
        return (Teaching(taking), *commands, Shown(keep)) if ok else commands
    if reading.steps and reading.corrects is None:
        return instruct(reading, reading.steps, scene, talk, means.planner).commands
    if reading.resolved is not None:
        return act_on(reading.resolved)[1]
    return ()


def _lesson_at_once(lesson: Lesson | None, ins: Instruction | None, while_doing: bool, steps: tuple[str, ...],
                    ends: tuple[bool, bool], scene: Scene, known: Known) -> tuple[Lesson | None, Taught]:
    """A lesson opened, with the steps said in the same utterance taken, and ended if it says so ("..., and
    that's it"); said in one line ("to tidy the desk, first ..., then ...", `ends[1]`), it is learnt at once and
    stays open for more steps (planner/lesson_open.py). The first reply that is not "OK." is the answer."""
    lesson = teaching.still_open(lesson)
    got = teaching.start(lesson, ins, while_doing, scene.where, known)
    if lesson is not None or got[0] is None:
        return got
    missed: list[tuple[str, str]] = []
    for step in steps:  # a step not understood is named; the lesson is open all the same, for it to be said again
        taken = teaching.take(got[0], step, known)
        if taken[1].reply == "OK.":
            got = taken
        else:
            missed.append((step, taken[1].reply))
    if missed:
        return partly_understood(got[0], missed, ends[1] and not ends[0], known)
    if not any(ends):
        return got
    ended = teaching.end(got[0], None, known)
    return (kept_open(got[0], ended[1]) if ends[1] and not ends[0] else ended[0]), ended[1]


def _learnt_already(talk: Conversation) -> str:
    """An ending said once the lesson has ended: what it taught is known (never "I was not learning anything")."""
    return f"I know how to {talk.ended} now."


def _end_after(lesson: Lesson | None, ins: Instruction | None, steps: tuple[str, ...],
               known: Known) -> tuple[Lesson | None, Taught]:
    """The last steps said with the ending ("put it on the bench, done") taken, then the lesson ended."""
    for step in steps if lesson is not None else ():
        taken = teaching.take(lesson, back_to(lesson, step, known.lexicon) or step, known)
        if taken[1].reply != "OK.":
            return taken
        lesson = taken[0]
    return teaching.end(lesson, ins, known)


def _again(scene: Scene, talk: Conversation, means: Means, swaps: tuple[tuple[str, str], ...] = ()) -> tuple[Command, ...]:
    """'Do it again': what the lesson just ended names, or the last task asked for (every part of it); "..., but
    with the blue block": with that thing in place of its own (planner/script_binding.py)."""
    said = [talk.taught] if talk.taught is not None else [p.said for p in talk.parts]
    if not said:
        return (Reply("What should I do again? I have not done anything yet."),)
    if swaps:
        changed = again_with(said, swaps, means.planner.domain, teaching.is_new)
        if isinstance(changed, str):
            return (Reply(changed),)
        said = changed
    again = Reading(said="do it again", resolved=said[0], steps=said if len(said) > 1 else [])
    return instruct(again, said, scene, talk, means.planner).commands


def _all_of(reading: Reading, scene: Scene, talk: Conversation, means: Means) -> tuple[bool, tuple[Command, ...]]:
    acted = instruct(reading, reading.steps, scene, talk, means.planner)
    return acted.ok, acted.commands
def _define_meal(number: str, foods: tuple[str, ...], scene: Scene) -> tuple[Command, ...]:
    """'Meal number four is soda, grapes and milk.': learnt, or asked about first when it replaces a meal."""
    missing = [f for f in foods if f not in scene.foods]
    if missing:
        return (Reply(f"I don't know the food '{missing[0]}'."),)
    learn = LearnMeal(number, tuple(scene.foods[f] for f in foods))
    before = scene.at.meals.get(f"meal_{number}")  # a meal is known by its number word (repl/world_language.py)
    if before is None or before == learn.foods:
        return (learn,)
    return _ask_first(f"I already know meal number {number}. Shall I replace it?", (learn,),
                      f"OK, meal number {number} stays as it was.")


def _ask_first(question: str, then: tuple[Command, ...], otherwise: str) -> tuple[Command, ...]:
    """Ask before replacing what the robot knows; the answer (yes or no) does `then` or says `otherwise`."""
    return (Confirm(Confirming(then, otherwise)), Reply(question))


def _one_way_out(text: str, scene: Scene, means: Means, talk: Conversation) -> tuple[Command, ...] | None:
    """"Leave the room." where there are several ways out: said so (planner/leaving.py)."""
    doorways = [e.symbol for e in means.lexicon.entities if e.kind == "doorway"]
    return which_way_out(text, scene, doorways, means.lexicon, talk) if means.lexicon.motion else None


def _known(scene: Scene, means: Means) -> Known:
    """What teaching reads, from the scene and the words."""
    return Known(means.lexicon, scene.at.scripts, scene.at.primitives, scene.labels, scene.taught, scene.at.homes,
                 scene.at.relations)


def _taught(before: Lesson | None, lesson: Lesson | None, taught: Taught) -> tuple[Command, ...]:
    """A lesson begun, taken a step further or ended: the lesson from now on (when it changed), then what
    teaching learnt or says."""
    changed = lesson != before or taught.call is not None
    return (*((Teaching(lesson, taught.call),) if changed else ()), *_keep(taught))


def _keep(taught: Taught) -> tuple[Command, ...]:
    """What teaching learnt or forgot is kept and saved; its reply said."""
    if taught.learn is None and taught.forget is None:
        return (Reply(taught.reply),)
    return (Learn(taught.learn, taught.forget, taught.reply),)


def _resume(scene: Scene, talk: Conversation, means: Means) -> tuple[Command, ...]:
    """'Go on.' after a halt. A relative move is made again towards the cell it was going to, from where
    the robot stopped; anything else is planned again from here."""
    task = scene.current if scene.paused else None
    told = task.said if task is not None else None
    part = talk.part_of(task) if task is not None else None
    if told is not None and told.relative and part is not None:
        again = Reading(said="go on", corrects=told, part=part)
        acted = instruct(again, [told], scene, talk, means.planner)
        commands = tuple(c for c in acted.commands if not isinstance(c, Note))  # notes of a reading not kept
        return commands if acted.ok else (*commands, Reply("I cannot go on."))
    if not scene.paused:
        going_on = go_on_after_stop(scene, talk, means.planner)
        if going_on is not None:
            return going_on
    return (Resume("OK.", "OK, but I was not doing anything."),)


def _cancel_last(scene: Scene, talk: Conversation) -> tuple[Command, ...]:
    """'Never mind.' / 'Scratch that.': the last task asked for is dropped, whatever part of it is left."""
    live = talk.live(scene.pending)
    return (*(Cancel(p.task) for p in reversed(live)), Reply("OK." if live else "OK, I was not doing anything."))


def _negate(ins: Instruction, scene: Scene, talk: Conversation) -> tuple[Command, ...]:
    """'Don't hit it.': the task under way or waiting that it names is cancelled. A move's number of
    steps is left out: "don't move up" names any move up."""
    said = {a.symbol for a in ins.args if a.symbol and a.sem_type != "distance"}
    for task in scene.pending:
        told = task.said
        if told is not None and told.action == ins.action and said <= {a.symbol for a in told.args}:
            return (Cancel(task), Reply(f"OK, I won't {task.description}."))
    for part in reversed(talk.parts):
        told = part.said
        if told.action == ins.action and said <= {a.symbol for a in told.args} \
                and part.task.goal.satisfied(scene.at.facts):
            return (Reply(f"That is done already: I did {part.task.description}."),)
    # Nothing under way or waiting is that: "OK" would promise a change there is none of (issue 24)
    return (Reply(f"I wasn't going to {describe(ins, scene.labels)}, so nothing changes."),)
