"""One-shot teaching (paper §3.4): steps are recorded as said, and corrections are resolved when teaching ends.

The Teacher decides; it changes nothing outside its lesson. What is learnt or forgotten comes back as a
`Taught`, which the session keeps (and saves)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping

from nlu import Context, Instruction, Lexicon, Problem, understand
from nlu.understand import resolve_instruction
from nlu.semantics import Arg
from planner.library import NEEDS_SCRIPT, PRIMITIVES
from planner.scripts import Call, ExpandError, Script, ScriptLoop, expand, generalise, replace_step

Describe = Callable[..., str]  # how the robot says an instruction: (ins, generic=False) -> "retrieve something"
Where = Callable[[str], "str | None"]  # the place a thing is on


@dataclass(frozen=True)
class Taught:
    """What teaching did: the reply, and a script to keep or the name of one to forget."""

    reply: str
    learn: Script | None = None
    forget: str | None = None


@dataclass
class Lesson:
    """A script being taught: its action, and what the person said for each step."""

    action: str
    phrase: str  # "retrieve something from the Alpha desk"
    while_doing: bool = False  # each step is carried out as it is taught
    said: list[str] = field(default_factory=list)
    # Where things were when teaching began: the lesson is about that world, even if doing it moved them.
    where: dict[str, str] = field(default_factory=dict)


def resolve_known(ins: Instruction, lexicon: Lexicon, ctx: Context) -> tuple[str | None, ...]:
    """The phrase's arguments that name things; 'something' stays open (it becomes a parameter)."""
    got = resolve_instruction(ins, lexicon, ctx, {})
    if isinstance(got, Problem):
        return tuple(None for _ in ins.args)
    return tuple(a.symbol for a in got.args)


def prune(said: list[str], lexicon: Lexicon, ctx: Context, lenient: bool = False) -> list[Instruction] | Problem:
    """Replay the steps in order: a correction replaces the step it corrects, with the same substitution
    rules as everywhere else; what remains is the script, without the wrong step or its cancellation.
    lenient: a step whose description fits several things is passed over (the end of teaching settles it)."""
    steps: list[Instruction] = []
    for text in said:
        ctx.last = steps[-1] if steps else None
        reading = understand(text, lexicon, ctx)
        if reading.problem is not None and lenient and reading.problem.candidates:
            continue
        if reading.problem is not None:
            return Problem(f"I could not learn the step '{text}': {reading.problem.reply}")
        if reading.resolved is None:
            continue
        if reading.corrects is not None and steps:
            steps[-1] = reading.resolved
        else:
            steps.append(reading.resolved)
    return steps


def with_symbols(ins: Instruction, symbols: tuple[str | None, ...]) -> Instruction:
    args = tuple(Arg(a.sem_type, a.ref, a.role, s) for a, s in zip(ins.args, symbols))
    return Instruction(ins.action, args, ins.verb, ins.swaps)


class Teacher:
    """Teaching: start a lesson, take its steps, end it into a script; forget and edit scripts.
    `describe` says an instruction back; `primitives` are what a script's steps may end in."""

    def __init__(self, describe: Describe, primitives: frozenset[str]) -> None:
        self.describe = describe
        self.primitives = primitives
        self.lesson: Lesson | None = None

    def start(self, ins: Instruction, while_doing: bool, where: dict[str, str]) -> str:
        """`where`: the place each thing is on now; the lesson is about that world."""
        if self.lesson is not None:
            return f"I am still learning how to {self.lesson.phrase}."
        if ins.action not in NEEDS_SCRIPT:
            # a primitive or a planned goal: a script of that name would hide what the robot was built with
            return f"I know how to {self.describe(ins, generic=True)} already."
        self.lesson = Lesson(ins.action, self.describe(ins, generic=True), while_doing, where=where)
        return "OK."

    def take(self, text: str, lexicon: Lexicon) -> str:
        """A step: kept as said; its meaning (and any correction in it) is settled when teaching ends.
        It is tried now, with the steps before it, so a step that cannot mean anything is refused at once."""
        assert self.lesson is not None
        ctx = Context(where=self.lesson.where.get)
        tried = prune([*self.lesson.said, text], lexicon, ctx, lenient=True)
        if isinstance(tried, Problem):
            return tried.reply.split(": ", 1)[-1]
        self.lesson.said.append(text)
        return "OK."

    def drop_last_step(self) -> None:
        """The step just taken could not be carried out (teaching while doing): it is not part of the lesson."""
        if self.lesson is not None and self.lesson.said:
            self.lesson.said.pop()

    def end(self, ins: Instruction, lexicon: Lexicon, scripts: Mapping[str, Script]) -> Taught:
        lesson = self.lesson
        if lesson is None:
            return Taught(f"I was not learning anything; say 'I will teach you how to {self.describe(ins, generic=True)}.'")
        if ins.action != lesson.action:
            return Taught(f"I was learning how to {lesson.phrase}, not how to {self.describe(ins, generic=True)}.")
        self.lesson = None
        ctx = Context(where=lesson.where.get)
        symbols = resolve_known(ins, lexicon, ctx)
        ctx.salient = tuple(x for x in symbols if x)
        steps = prune(lesson.said, lexicon, ctx)
        if isinstance(steps, Problem):
            return Taught(steps.reply)
        if not steps:
            return Taught(f"You did not show me any steps for how to {lesson.phrase}.")
        calls = [Call(st.action, tuple(a.symbol or "" for a in st.args)) for st in steps]
        script = generalise(Call(ins.action, tuple(x or "" for x in symbols)), calls)
        if any(a == "" for c in script.steps for a in c.args):
            return Taught(f"I cannot learn that: a step says \"something\", and \"{lesson.phrase}\" names nothing it could be.")
        wrong = self._cannot_run(script, lesson.phrase, scripts)
        if wrong:
            return Taught(f"I cannot learn that: {wrong}.")
        return Taught("OK.", learn=script)

    def forget(self, ins: Instruction, scripts: Mapping[str, Script]) -> Taught:
        phrase = self.describe(ins, generic=True)
        if ins.action not in NEEDS_SCRIPT:
            return Taught(f"I cannot forget how to {phrase}: I was built knowing it.")
        if ins.action not in scripts:
            return Taught(f"I don't know how to {phrase}.")
        return Taught("OK.", forget=ins.action)

    def edit(self, script_ins: Instruction, old: Instruction, new: Instruction, lexicon: Lexicon,
             scripts: Mapping[str, Script], where: Where) -> Taught:
        """'When you retrieve the block, replace approach the Alpha desk with approach the Beta desk.'"""
        script = scripts.get(script_ins.action)
        phrase = self.describe(script_ins, generic=True)
        if script is None:
            return Taught(f"I don't know how to {phrase}.")
        ctx = Context(where=where)
        old_args, new_args = resolve_known(old, lexicon, ctx), resolve_known(new, lexicon, ctx)
        if None in old_args or None in new_args:
            return Taught("I don't know which step you mean.")
        changed = replace_step(script, Call(old.action, old_args), Call(new.action, new_args))  # type: ignore[arg-type]
        if changed is None:
            return Taught(f"When I {phrase}, I do not {self.describe(with_symbols(old, old_args))}.")
        wrong = self._cannot_run(changed, phrase, scripts)
        if wrong:
            return Taught(f"I cannot do that: {wrong}.")
        return Taught("OK.", learn=changed)

    def _cannot_run(self, script: Script, phrase: str, scripts: Mapping[str, Script]) -> str | None:
        """Why the script, once learnt, could not be carried out (it calls itself, directly or through another
        script; a step lacks an argument), or None."""
        try:
            steps = expand(Call(script.name, script.params), {**scripts, script.name: script}, set(self.primitives))
        except ScriptLoop:
            return f"to {phrase} I would first have to {phrase}, without end"
        except ExpandError as err:
            return str(err)
        for step in steps:  # "put the hammer down" leaves its place to the moment: a script must name it
            schema = PRIMITIVES.get(step.call.name)
            wanted = len(schema.call if schema.call is not None else schema.params) if schema else len(step.call.args)
            if len(step.call.args) != wanted:
                return f"the step {step.call} needs {wanted} things, not {len(step.call.args)}"
        return None
