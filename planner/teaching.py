"""One-shot teaching (paper §3.4): steps are recorded as said, and corrections are resolved when teaching ends.

Teaching changes nothing: each function takes the lesson (a frozen value the conversation holds) and gives
back the lesson after it with what it says; what is learnt or forgotten comes back as a `Taught`, which the
session keeps (and saves)."""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Mapping, Sequence

from nlu import Context, Instruction, Lexicon, Problem, understand
from nlu.understand import resolve_instruction
from nlu.semantics import Arg
from nlu.taught import VARIANT
from planner.lessons import built_in_arity, builtins, head_words
from planner.library import GOAL_PHRASES, GOALS, NEEDS_SCRIPT, PRIMITIVES
from planner.script_steps import step_calls, with_moves
from planner.phrasing import describe
from planner.scripts import Call, ExpandError, Script, ScriptLoop, expand, generalise, replace_step
from planner.script_ties import of_its_kind, tie_places
from planner.lesson_things import is_example, lesson_context, lesson_things
from planner.lesson_way_steps import plainly

Where = Callable[[str], "str | None"]  # the place a thing is on


@dataclass(frozen=True)
class Taught:
    """What teaching did: the reply, and a script to keep or the name of one to forget."""

    reply: str
    learn: Script | None = None
    forget: str | None = None
    call: Instruction | None = None  # what the lesson ended names, grounded: what "do it again" does
    confirm: Lesson | None = None  # a lesson that would replace one taught before: it begins on a yes


@dataclass(frozen=True)
class Lesson:
    """A script being taught: its action, and what the person said for each step, in order. A value: a step
    taken (or taken back) makes a new lesson, so a lesson can be read, kept and compared like any other."""

    action: str
    phrase: str  # "retrieve something from the Alpha desk"
    while_doing: bool = False  # each step is carried out as it is taught
    said: tuple[str, ...] = ()  # each step as said; what they mean is settled when teaching ends
    # Where things were when teaching began, (thing, place) in order: the lesson is about that world, even if
    # doing it moved them.
    where: tuple[tuple[str, str], ...] = ()
    named: Instruction | None = None  # what the opening named; None: the ending names it ("watch: ...")
    # Said in one line ("tidy means ..."), learnt at once with this many steps; more may follow ("then ...").
    kept: int | None = None
    learnt: tuple[str, ...] = ()  # and the steps it was learnt with then: an edit since changes them, not their number
    # What was said for the step just taken back: a correction said next is of that step ("Undo that last part."
    # ... "We'll use the grapes instead.": the step taken back, with the grapes).
    taken_back: tuple[str, ...] = ()
    # Opened by a line whose steps were not understood ("When I say patrol, I mean ... zork ..."): what is said next
    # is shown while doing, and an opening said next (that line again, or another) begins anew.
    unread: bool = False

    def place(self, thing: str) -> str | None:
        """The place `thing` was on when teaching began."""
        return next((place for name, place in self.where if name == thing), None)

    def lying(self, place: str) -> tuple[str, ...]:
        """The things that were on `place` when teaching began."""
        return tuple(name for name, at in self.where if at == place)

    def words(self) -> tuple[str, ...]:
        """The words the lesson is called by: an ending that says only them names it ("the paper round")."""
        named = self.named.verb.split() + [w for a in self.named.args for w in a.ref.words.split()] if self.named else []
        return tuple(dict.fromkeys([*self.phrase.lower().split(), *named]))

    def with_step(self, text: str) -> Lesson:
        return replace(self, said=(*self.said, text), taken_back=())

    def without_last_step(self) -> Lesson:
        """The lesson as it was before its last step (one that could not be carried out, say)."""
        return replace(self, said=self.said[:-1])


@dataclass(frozen=True)
class Known:
    """What teaching reads besides the lesson: the words steps are understood with, the scripts known, the
    primitives a script's steps may end in, and how the robot names things (to say an instruction back)."""

    lexicon: Lexicon
    scripts: Mapping[str, Script]
    primitives: frozenset[str]
    labels: Mapping[str, str]
    taught: frozenset[str] = frozenset()  # the names of the scripts the person taught (not built in)
    homes: Mapping[str, str] = field(default_factory=dict)  # thing -> the place it belongs (the world file's)
    relations: Mapping[str, Mapping[str, str]] = field(default_factory=dict)  # a place's relations to a thing


def resolve_known(ins: Instruction, lexicon: Lexicon, ctx: Context) -> tuple[str | None, ...]:
    """The phrase's arguments that name things; 'something' stays open (it becomes a parameter)."""
    got = resolve_instruction(ins, lexicon, ctx, {})
    if isinstance(got, Problem):
        return tuple(None for _ in ins.args)
    return tuple(a.symbol for a in got.args)


def prune(said: Sequence[str], lexicon: Lexicon, ctx: Context, lenient: bool = False) -> list[Instruction] | Problem:
    """Replay the steps in order: a correction replaces the step it corrects, with the same substitution
    rules as everywhere else; what remains is the script, without the wrong step or its cancellation.
    lenient: a step whose description fits several things is passed over (the end of teaching settles it)."""
    steps = replay(said, lexicon, ctx, lenient)
    return steps if isinstance(steps, Problem) else [st.ins for st in steps if st.settled and st.ins is not None]


@dataclass(frozen=True)
class Step:
    """One step of a lesson replayed: what it means, and which of the things said make it up (the step, its
    corrections and what was said after them that named no step). Not settled: its description fits several
    things, and the end of teaching decides which (`ins` is then the instruction as said, waiting)."""

    ins: Instruction | None
    said: tuple[int, ...]
    settled: bool = True


def replay(said: Sequence[str], lexicon: Lexicon, ctx: Context, lenient: bool = False) -> list[Step] | Problem:
    """`prune`'s steps, each with what was said for it, so a lesson edit can take a whole step back."""
    steps: list[Step] = []
    ctx.lesson_steps = True
    for i, text in enumerate(said):
        ctx.last = steps[-1].ins if steps else None
        reading = understand(text, lexicon, ctx)
        problem = reading.problem
        if problem is not None and problem.refused is not None and i + 1 < len(said):
            # "Then turn the bolt with the hammer." (refused: the hammer is not for turning) "No, with the wrench.":
            # the step as said waits for its correction, and is no step without one
            steps.append(Step(problem.refused, (i,), settled=False))
            continue
        if problem is not None and not (lenient and problem.candidates):
            return Problem(f"I could not learn the step '{text}': {problem.reply}", refused=problem.refused)
        if problem is None and (is_example(reading.resolved, ctx.lesson_action) and not reading.steps
                                or reading.steps and all(is_example(s, ctx.lesson_action) for s in reading.steps)):
            continue  # "like hide the blue brick": an example of the lesson (planner/lesson_things.py), no step
        reading.steps = [s for s in reading.steps if not is_example(s, ctx.lesson_action)]
        flagged = reading.utterance is not None and getattr(reading.utterance, "flagged_correction", False)
        if problem is not None and problem.pending is not None and not (flagged and steps):
            steps.append(Step(problem.pending[0], (i,), settled=False))
        elif problem is None and reading.steps and reading.corrects is None:
            # several steps in one utterance: "pick up the red block and put it on the desk"
            steps.extend(Step(step, (i,)) for step in reading.steps)
        elif problem is None and reading.resolved is not None and (reading.corrects is None or not steps):
            steps.append(Step(reading.resolved, (i,)))
        elif steps:  # a correction replaces the step; what names none stays with it
            fixed = reading.resolved if problem is None and reading.resolved is not None else None
            last = steps[-1]
            steps[-1] = Step(fixed or last.ins, (*last.said, i), last.settled or fixed is not None)
            if fixed is not None and last.ins is not None:
                _same_thing_changed(steps, last.ins, fixed)
        else:
            steps.append(Step(None, (i,)))
    return steps


def _same_thing_changed(steps: list[Step], old: Instruction, new: Instruction) -> None:
    """'You take the spanner and tighten the bolt with him.' ... 'No, the socket.': a thing a correction
    replaces in the last step is replaced in the steps said with it in the same line too ("him" was it)."""
    changed = {a.symbol: b for a, b in zip(old.args, new.args)
               if old.action == new.action and a.symbol and b.symbol and a.symbol != b.symbol}
    line = steps[-1].said[0]
    for k in range(len(steps) - 1):
        ins = steps[k].ins
        if ins is not None and steps[k].said == (line,) and any(a.symbol in changed for a in ins.args):
            args = tuple(replace(changed[a.symbol], role=a.role) if a.symbol in changed else a for a in ins.args)
            steps[k] = Step(replace(ins, args=args), steps[k].said, steps[k].settled)


def with_symbols(ins: Instruction, symbols: tuple[str | None, ...]) -> Instruction:
    args = tuple(Arg(a.sem_type, a.ref, a.role, s) for a, s in zip(ins.args, symbols))
    return Instruction(ins.action, args, ins.verb, ins.swaps)


def new_verb(lesson: Lesson | None) -> tuple[str, int] | None:
    """The verb a lesson teaches that the robot has never had, with how many things it takes; None for none."""
    if lesson is None or lesson.named is None or not is_new(lesson.action):
        return None
    return lesson.action, len(lesson.named.args)


def is_new(action: str) -> bool:
    """An action the robot was not built with: a verb taught (or being taught) at run time."""
    return action not in PRIMITIVES and action not in GOALS and action not in GOAL_PHRASES


def way_said(lesson: Lesson | None, text: str, known: Known) -> str | None:
    """A step of the lesson said by its room's relation ("go to its doorway"), said plainly ("go to the kitchen
    doorway."); None when it is no such step, or names no doorway here."""
    if lesson is None or lesson.named is None:
        return None
    named = resolve_known(lesson.named, known.lexicon, Context(where=lesson.place))
    plain = plainly(text, named, known.relations, known.labels)
    return plain if plain != text else None


def still_open(lesson: Lesson | None) -> Lesson | None:
    """The lesson an opening said now finds going on: none when it was opened by a line not understood."""
    return None if lesson is None or lesson.unread else lesson


def start(lesson: Lesson | None, ins: Instruction | None, while_doing: bool, where: Mapping[str, str],
          known: Known) -> tuple[Lesson | None, Taught]:
    """'I will teach you how to ...': a lesson begins. `where`: the place each thing is on now; the lesson is
    about that world. `ins` None: the ending will name it ("watch: ...")."""
    if lesson is not None and ins is None:  # "Are you ready?", "Watch closely.": said to the learner
        return lesson, Taught(f"I'm listening: show me the next step of how to {lesson.phrase}.")
    lesson = still_open(lesson)
    if lesson is not None:
        return lesson, Taught(f"I am still learning how to {lesson.phrase}.")
    if ins is None:
        return Lesson("", "do this", while_doing, where=tuple(sorted(where.items()))), Taught("OK.")
    if not is_new(ins.action) and ins.verb and all(t.kind == "UNKNOWN" for t in known.lexicon.tag(ins.verb)):
        # a word never heard whose name is one of the robot's inner actions ("undo the bolt"): a verb of its own
        ins = replace(ins, action=f"{VARIANT}{ins.action}")
    phrase = describe(ins, known.labels, generic=True)
    # (a seam for refusing lessons named like the robot's own actions: they come here with is_new false)
    if ins.action not in NEEDS_SCRIPT and not is_new(ins.action):
        # a primitive or a planned goal: a script of that name would hide what the robot was built with
        return None, Taught(f"I know how to {phrase} already.")
    wrong = _changes_built_in(ins)
    if wrong is not None:
        return None, Taught(wrong)
    lesson = Lesson(ins.action, phrase, while_doing, where=tuple(sorted(where.items())), named=ins)
    if ins.action in known.taught:  # taught before: replaced only if the person says so
        return None, Taught(f"I already know how to {phrase}. Shall I replace it?", confirm=lesson)
    return lesson, Taught("OK.")


def _changes_built_in(ins: Instruction) -> str | None:
    """Why a lesson of this name would break what the robot was built with (its verb is a built-in action, or
    a synonym of one, said with another number of things), or None. A lesson under a built-in's name replaces
    that script as it is called everywhere, so it must take what the built-in takes."""
    wanted = built_in_arity(ins.action)
    if wanted is None or wanted == len(ins.args):
        return None
    built = builtins().get(ins.action)
    what = head_words(built, builtins()) if built is not None else describe(ins, {}, generic=True)
    verb = ins.verb or what.split()[0]
    said = f"I was built knowing how to {what}" if verb == what.split()[0] else \
        f"\"{verb}\" means {what}, which I was built knowing"
    return f"I cannot learn that: {said}, and it takes {wanted} things, not {len(ins.args)}. " \
        "Teach it with a word of its own."


def take(lesson: Lesson, text: str, known: Known) -> tuple[Lesson, Taught]:
    """A step: kept as said; its meaning (and any correction in it) is settled when teaching ends.
    It is tried now, with the steps before it, so a step that cannot mean anything is refused at once
    (and the lesson stays as it was)."""
    ctx = lesson_context(lesson, known.lexicon)
    text = way_said(lesson, text, known) or text  # "go to its doorway": the doorway of the lesson's room
    again = _of_the_step_taken_back(lesson, text, known)
    if again is not None:
        return replace(lesson, said=again, taken_back=()), Taught("OK.")
    tried = prune([*lesson.said, text], known.lexicon, ctx, lenient=True)
    if isinstance(tried, Problem):  # a step refused for what it asks is kept aside: a correction next mends it
        kept = replace(lesson, taken_back=(text,)) if tried.refused is not None else lesson
        return kept, Taught(tried.reply.split(": ", 1)[-1])
    return lesson.with_step(text), Taught("OK.")


def _of_the_step_taken_back(lesson: Lesson, text: str, known: Known) -> tuple[str, ...] | None:
    """What the lesson says when `text`, said right after a step was taken back, corrects that step rather
    than the one before it ("We'll use the grapes instead."), or None when it is a step of its own."""
    if not lesson.taken_back:
        return None
    alone = replay([*lesson.said, text], known.lexicon, lesson_context(lesson, known.lexicon), lenient=True)
    if isinstance(alone, list) and alone and alone[-1].said == (len(lesson.said),):
        return None  # a step of its own: "Put the grapes on the plate."
    said = (*lesson.said, *lesson.taken_back, text)
    steps = replay(said, known.lexicon, lesson_context(lesson, known.lexicon), lenient=True)
    if isinstance(steps, Problem) or not steps or len(steps[-1].said) < 2 or steps[-1].said[-1] != len(said) - 1:
        return None
    return said


def end(lesson: Lesson | None, ins: Instruction | None, known: Known) -> tuple[Lesson | None, Taught]:
    """'That is how you ...' (or 'that's it', `ins` None): the lesson ends (when it is the one named) and its
    steps become a script, or the reason they cannot."""
    wrong = _changes_built_in(ins) if ins is not None else None
    if wrong is not None:  # "That is how you fetch the red block." for a lesson of retrieving from somewhere
        return lesson, Taught(wrong)
    if lesson is None:
        what = describe(ins, known.labels, generic=True) if ins is not None else "do something"
        return None, Taught(f"I was not learning anything; say 'I will teach you how to {what}.'")
    if lesson.named is None and not lesson.said and ins is not None:
        # "Watch closely." ... "This is how we tidy away.": before any step, the ending names the lesson to come
        return start(None, ins, lesson.while_doing, dict(lesson.where), known)
    if lesson.named is None and ins is not None and ins.action not in NEEDS_SCRIPT and not is_new(ins.action):
        # "So this is how to carry red." after steps shown unnamed: a script of a primitive's name would call
        # itself or hide the built-in, so the lesson ends and the robot says it has that already
        return None, Taught(f"I know how to {describe(ins, known.labels, generic=True)} already.")
    named = _named(lesson, ins)
    if named is None and ins is None:
        return lesson, Taught("What is it called? Say \"That's how you ...\" with its name.")
    if named is None:
        assert ins is not None
        return lesson, Taught(f"I was learning how to {lesson.phrase}, "
                              f"not how to {describe(ins, known.labels, generic=True)}.")
    return None, _script_of(lesson, named, known)


def _named(lesson: Lesson, ins: Instruction | None) -> Instruction | None:
    """What the lesson ended names: the ending's words if they name it with its things (Scenario 2: "the
    block" for "something"), else the opening's; a new verb may be ended by its first word ("tidy" for
    "tidy up")."""
    start = lesson.named
    if ins is None or start is None:
        return ins or start
    same = ins.action == start.action or (is_new(start.action) and is_new(ins.action) and
                                          ins.verb.split()[:1] == start.verb.split()[:1])
    if not same:
        return None
    if ins.action != start.action or len(ins.args) != len(start.args):
        return start
    # "That's how you check it.": a thing the ending says only by a pronoun is the one the opening named
    return replace(ins, args=tuple(b if a.ref.pronoun and not a.symbol else a for a, b in zip(ins.args, start.args)))


def _script_of(lesson: Lesson, ins: Instruction, known: Known) -> Taught:
    ctx = lesson_context(lesson, known.lexicon)
    things = lesson_things(lesson, known.lexicon) if ins == lesson.named else ()
    symbols = tuple(x or (things[k] if k < len(things) else None)
                    for k, x in enumerate(resolve_known(ins, known.lexicon, Context(where=lesson.place))))
    ctx.salient = tuple(dict.fromkeys((*ctx.salient, *(x for x in symbols if x))))
    steps = prune(lesson.said, known.lexicon, ctx)
    if isinstance(steps, Problem):
        return Taught(steps.reply)
    if not steps:
        return Taught(f"You did not show me any steps for how to {lesson.phrase}.")
    calls = with_moves([c for st in steps for c in step_calls(st)], lesson.place)
    symbols = of_its_kind(ins.args, symbols, calls, known.lexicon.entities)
    script = tie_places(generalise(Call(ins.action, tuple(x or "" for x in symbols)), calls),
                        tuple(x or "" for x in symbols), lesson.place, known.homes, known.relations, lesson.lying)
    if any(a == "" for c in script.steps for a in c.args):
        return Taught(f"I cannot learn that: a step says \"something\", and \"{lesson.phrase}\" names nothing it could be.")
    wrong = _cannot_run(script, lesson.phrase, known)
    if wrong:
        return Taught(f"I cannot learn that: {wrong}.")
    return Taught("OK.", learn=script, call=with_symbols(ins, symbols))


def forget(ins: Instruction, known: Known) -> Taught:
    phrase = describe(ins, known.labels, generic=True)
    if ins.action not in NEEDS_SCRIPT and not is_new(ins.action):  # a verb taught is forgotten like the paper's
        return Taught(f"I cannot forget how to {phrase}: I was built knowing it.")
    if ins.action not in known.scripts:
        return Taught(f"I don't know how to {phrase}.")
    return Taught("OK.", forget=ins.action)


def edit(script_ins: Instruction, old: Instruction, new: Instruction, where: Where, known: Known) -> Taught:
    """'When you retrieve the block, replace approach the Alpha desk with approach the Beta desk.'"""
    script = known.scripts.get(script_ins.action)
    phrase = describe(script_ins, known.labels, generic=True)
    if script is None:
        return Taught(f"I don't know how to {phrase}.")
    ctx = Context(where=where)
    old_args, new_args = resolve_known(old, known.lexicon, ctx), resolve_known(new, known.lexicon, ctx)
    if None in old_args or None in new_args:
        return Taught("I don't know which step you mean.")
    changed = replace_step(script, Call(old.action, old_args), Call(new.action, new_args))  # type: ignore[arg-type]
    if changed is None:
        return Taught(f"When I {phrase}, I do not {describe(with_symbols(old, old_args), known.labels)}.")
    wrong = _cannot_run(changed, phrase, known)
    if wrong:
        return Taught(f"I cannot do that: {wrong}.")
    return Taught("OK.", learn=changed)


def _cannot_run(script: Script, phrase: str, known: Known) -> str | None:
    """Why the script, once learnt, could not be carried out (it calls itself, directly or through another
    script; a step lacks an argument), or None."""
    try:
        steps = expand(Call(script.name, script.params), {**known.scripts, script.name: script}, set(known.primitives))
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
