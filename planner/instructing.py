"""Acting on instructions understood: each part filled in from the world, planned, checked, then submitted
(or put in place of the part it corrects) — as commands for the session to carry out."""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import ContextManager, Protocol

from nlu.semantics import Arg, Instruction, Reading, Ref
from planner.dialogue import Cancel, Command, Conversation, Emit, Note, Record, Replace, Reply, Scene, Submit
from planner.goal_manager import Task
from planner.library import NEEDS_SCRIPT
from planner.motion import off_the_map
from planner.phrasing import describe
from planner.scripts import ExpandError
from planner.strips import GroundAction, Stopped
from planner.belt import why_unreachable
from planner.supply import short_of
from planner.tasking import Planned, Planner, Refusal, Request, goal_for, plan_instruction


class Planning(Planner, Protocol):
    """The goal manager as planning sees it: its plans, and planning that what is said next may stop."""

    def interruptible(self) -> ContextManager[None]: ...


@dataclass(frozen=True)
class Acted:
    """What acting on some instructions comes to: whether they were taken ("OK."), and the commands."""

    ok: bool
    commands: tuple[Command, ...]


def instruct(reading: Reading, said: list[Instruction], scene: Scene, talk: Conversation,
             planner: Planning) -> Acted:
    """Act on the instructions of one utterance (one, or a sequence's parts), each its own task done in
    order; a correction replaces the part it reaches. Replies "OK." when taken, or says why not."""
    part = reading.part if reading.part is not None and reading.part < len(talk.parts) else None
    corrected = talk.parts[part].task if part is not None and reading.corrects is not None else None
    if corrected is None:
        corrected = halted_task(scene, talk)
    notes: list[Command] = [Note(f"corrects {reading.corrects}")] if reading.corrects is not None else []
    planned, failed = _plan_parts(reading, said, scene, corrected, planner, notes)
    if failed is None and len(planned) > 1 and scene.at.plate is not None:  # "serve meal two four times"
        failed = short_of([p[1].goal for p in planned], scene.at.facts, scene.at.plate, scene.at.homes,
                          lambda s: scene.labels.get(s, s))
    if failed is not None:
        return Acted(False, (*notes, Reply(failed)))
    pending = scene.pending
    if corrected is None and len(planned) == 1 and _already(planned[0][0], planned[0][1], planned[0][2], scene):
        return Acted(True, (*notes, Reply("I'm already doing that.")))
    out: list[Command] = [*notes]
    # queued: done after what is under way
    out.append(Reply(f"OK, after I {pending[-1].description}.") if corrected is None and pending else
               Reply(f"OK, I will {planned[0][2]}.") if len(planned) == 1 and _said_back(planned[0][0]) else Reply("OK."))
    if len(planned) > 1:
        out.append(Emit("sequence", " → ".join(f"{i + 1}. {p[2]}" for i, p in enumerate(planned))))
    out += [Reply(remark) for remark in reading.remarks]
    if corrected is not None and part is not None:
        # A correction of an earlier part of a sequence: the parts after it are asked again after it.
        out += [Cancel(p.task) for p in reversed(talk.parts[part + 1:])]  # the last first: none starts as another goes
    for k, (ins0, found, description) in enumerate(planned):
        out.append(Replace(corrected, found, description, ins0) if k == 0 and corrected is not None
                   else Submit(found, description, ins0))
    out.append(Record(part if corrected is not None and part is not None else 0))
    return Acted(True, tuple(out))


def halted_task(scene: Scene, talk: Conversation) -> Task | None:
    """The task the robot halted to ask "What should I do instead?" about, when it still waits: whatever is
    said next is the answer and takes its place. Queued behind it instead, it would wait for a "go on" that the
    person, having answered, never thinks to say: the robot would stand still without a word."""
    return scene.current if talk.halted and scene.paused and scene.current is not None else None


def _said_back(ins: Instruction) -> bool:
    """A taught verb used with other things than its steps' ("but use the milk"): said back, so the person hears
    which things it will use."""
    return bool(ins.swaps) and ins.action != "deliver"


def _plan_parts(reading: Reading, said: list[Instruction], scene: Scene, corrected: Task | None,
                planner: Planning, notes: list[Command]) -> tuple[list[tuple[Instruction, Planned, str]], str | None]:
    """Each part filled in and planned, and what to say when one cannot be (None: all can); the planner's
    notes on each part planned go to `notes`."""
    planned: list[tuple[Instruction, Planned, str]] = []
    pending = scene.pending
    ahead = pending[-1].said if pending and corrected is None else None
    for k, ins0 in enumerate(said):
        # what is done before it: the part before, or the task it will wait for ("now put it down")
        ins = prepared(ins0, scene, planned[-1][0] if planned else ahead)
        if isinstance(ins, str):
            return planned, ins
        description = describe(ins, scene.labels)
        after = planned[-1][1].goal if planned else (pending[-1].goal if pending and corrected is None else None)
        # The first part is planned now, from here (a task behind one under way, too: whether it can be
        # done is said before "OK"); a part after it is planned when it starts, from where the robot is then.
        request = Request(ins, reading.corrects, corrected if k == 0 else None, after, now=k == 0)
        try:
            with planner.interruptible():
                found = plan_instruction(scene.at, request, planner)
        except ExpandError as err:  # a script from a hand-edited store, say: the robot says so and goes on
            return planned, f"I cannot {description}: {err}."
        except Stopped:  # something else was said while it was planned (the REPL plans off its loop)
            return planned, f"I stopped planning {description}."
        if isinstance(found, Refusal) or (ins.action in NEEDS_SCRIPT and ins.action not in scene.at.scripts):
            return planned, _refusal(ins, found, description, scene)
        notes += [Note(n) for n in found.notes]
        why = _unsafe(found, description, scene, first=k == 0 and (corrected is not None or not pending))
        if why is not None:
            return planned, why
        planned.append((ins0, found, description))
    return planned, None


def _refusal(ins: Instruction, found: Planned | Refusal, description: str, scene: Scene) -> str:
    """Why a part cannot be planned: no way to do it is known, or its goal cannot be reached from here."""
    if not isinstance(found, Refusal) or found.kind == "unknown":
        phrase = describe(ins, scene.labels, generic=True)
        return f"I cannot {phrase} because I do not know how to {phrase}."
    at = scene.at
    goal = goal_for(at, ins)
    why = why_unreachable(goal.holds, at.facts, at.plate, at.homes, lambda s: scene.labels.get(s, s)) \
        if goal is not None and at.plate is not None else None
    return f"I cannot {description}: {why}." if why is not None else f"I cannot {description}."


def _unsafe(found: Planned, description: str, scene: Scene, first: bool) -> str | None:
    """Why the world would not take a part planned (a step it refuses, a move off the map); None: it would."""
    given = list(found.given) if found.given is not None else None
    refused = _refused(given, scene)
    if refused is not None:
        return f"I cannot {description}: {refused}."
    leaving = _off_the_map(given, scene) if first else None
    if leaving is not None:
        return f"I cannot {description}: {leaving}."
    return None


def prepared(ins: Instruction, scene: Scene, before: Instruction | None = None) -> Instruction | str:
    """The instruction with what it leaves to the world filled in, or what to say when it cannot be;
    `before`: the part of a sequence done just before it, which decides where it starts."""
    if any(a.symbol is None and a.ref.pronoun == "something" for a in ins.args):
        # "something" is a parameter when teaching ("how to retrieve something"); to act, a thing is needed
        return "Which thing do you mean by \"something\"?"
    if ins.action == "retrieveFrom" and len(ins.args) == 1:
        return _from_where_it_is(ins, scene)
    if ins.action == "placeObject" and len(ins.args) == 1:
        return _where_to_put(ins, scene, before)
    return ins


def _refused(steps: list[GroundAction] | None, scene: Scene) -> str | None:
    """Why the world would refuse one of the given steps ("'cone' is not a doorway ..."), or None."""
    for step in steps or []:
        try:
            scene.world.check(step.name, step.call_args)
        except ValueError as err:
            return str(err).split(": ", 1)[-1]  # without the primitive's name: the description says it
    return None


def _off_the_map(steps: list[GroundAction] | None, scene: Scene) -> str | None:
    """Why steps made from where the robot is would take it off the map, or None: refused, not attempted."""
    grid = scene.at.grid
    found = off_the_map(steps or [], scene.at.pose, grid or 1.0, scene.world.within_bounds)
    if found is None:
        return None
    (x, y), (ux, uy) = found.start, found.along
    short = max(0.0, found.metres - 0.1)
    if not scene.world.path_clear((x, y), (x + ux * short, y + uy * short), 0.2):
        return None  # a wall comes first: it stops the robot there, and the robot says how far it got
    unit = "squares" if grid else "m"
    return f"that would take me off the map (I can go {found.far:.1f} {unit} that way)" if found.far >= 0.05 \
        else "that would take me off the map (I am at its edge)"


def _already(ins: Instruction, found: Planned, description: str, scene: Scene) -> bool:
    """The same instruction again while it is under way or waiting (a relative move: said the same)."""
    return any((t.goal == found.goal or str(t.said) == str(ins)) and t.description == description
               for t in scene.pending)


def _where_to_put(ins: Instruction, scene: Scene, before: Instruction | None = None) -> Instruction | str:
    """'Put it down.': on the place the robot is at (or will be at, after the part before it), or else the
    nearest place."""
    thing = ins.args[0].symbol or ""
    if before is None and not scene.holds(("holding", "robot", thing)):
        return f"I am not holding {scene.labels.get(thing, thing)}."
    at = next((f[2] for f in scene.at.facts if f[:2] == ("at", "robot")), None)
    if before is not None:
        names = {p.name for p in scene.spots}
        there = [a.symbol for a in before.args if a.symbol and a.symbol in names]
        taken = [scene.where.get(a.symbol) for a in before.args if a.symbol and a.symbol not in names]
        found = [*there, *(t for t in taken if t)]
        at = found[-1] if found else at
    if at is None:
        x, y = scene.robot
        places = [p for p in scene.spots if p.solid] or list(scene.spots)
        if not places:
            return "There is no place here to put it on."
        at = min(places, key=lambda p: (p.x - x) ** 2 + (p.y - y) ** 2).name
    label = scene.labels.get(at, at)
    return replace(ins, args=(*ins.args, Arg("location", Ref(label), role="on", symbol=at)))


def _from_where_it_is(ins: Instruction, scene: Scene) -> Instruction | str:
    """'Retrieve the blue block.': from the place it is on now; or what to say when it is on none."""
    thing = ins.args[0].symbol or ""
    place = scene.where.get(thing)
    if place is None:
        said = describe(ins, scene.labels).removeprefix("retrieve ")
        return f"I am holding {said} already." if scene.holds(("holding", "robot", thing)) else \
            f"Where should I take {said} from?"
    label = scene.labels.get(place, place)
    return replace(ins, args=(*ins.args, Arg("location", Ref(label), role="from", symbol=place)))
