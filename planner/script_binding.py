"""A taught script used with more things than its name had: each thing said at use that the name did not have
stands for the first constant of its kind in the steps ("do a handoff with the blue block", taught with the red
block: the block it picks up; "check the bolt with the socket": the tool it uses)."""
from __future__ import annotations

from typing import Callable

from dataclasses import replace

from nlu.semantics import Instruction
from planner.domain import Domain
from planner.scripts import Call, ExpandError, Script, tied

# The kinds a thing may be, the most particular first: a tool is an object too.
KINDS = ("tool", "place", "object")

Kind = Callable[[str], "str | None"]


def kind_in(objects: tuple[tuple[str, tuple[str, ...]], ...]) -> Kind:
    """The kind of a name among a domain's typed objects (('tool', ('hammer', ...)), ...), by KINDS' order."""
    pools = dict(objects)
    return lambda name: next((k for k in KINDS if name in pools.get(k, ())), None)


def with_more_things(script: Script, args: tuple[str, ...], kind: Kind) -> Script:
    """`script` taking `args`: each argument past its parameters becomes a parameter in place of the first
    constant of the steps of the same kind not taken by one before it. Raises ExpandError naming the thing
    when no constant of its kind is there: the person hears it before "OK.", not as a failure later."""
    steps = list(script.steps)
    params = list(script.params)
    for n, thing in enumerate(args[len(script.params):]):
        found = _stood_for(steps, thing, kind)
        var = f"?more{n}"
        params.append(var)
        steps = [Call(s.name, tuple(var if a == found else a for a in s.args)) for s in steps]
    return Script(script.name, tuple(params), tuple(steps))


def with_unused_bound(script: Script, args: tuple[str, ...], kind: Kind) -> Script:
    """`script` whose parameters its steps never use (the lesson's name said "a block", its steps the red block)
    standing for the one constant of their thing's kind: "show off the blue block" shows the blue block. A
    parameter with none of its kind to stand for, or several (which one is not said), stays as it is."""
    steps = list(script.steps)
    for param, thing in zip(script.params, args):
        if any(param in (a, (tied(a) or ("", ""))[0]) for s in steps for a in s.args) or any(thing in s.args for s in steps):
            continue
        wanted = kind(thing)
        found = {a for s in steps for a in s.args if wanted is not None and not a.startswith("?") and kind(a) == wanted}
        if len(found) != 1:
            continue
        (found,) = found
        steps = [Call(s.name, tuple(param if a == found else a for a in s.args)) for s in steps]
    return Script(script.name, script.params, tuple(steps))


def with_swaps(script: Script, swaps: tuple[tuple[str, str], ...], kind: Kind) -> Script:
    """`script` with the things said at its use in place of those its steps use: "pliers instead of wrench"
    (new, old), or "use the milk" (new, ""): the first constant of the milk's kind. Raises ExpandError naming
    the thing its steps do not use."""
    steps = list(script.steps)
    for new, old in swaps:
        if old and not any(old in s.args for s in steps):
            raise ExpandError(f"none of its steps uses the {old.replace('_', ' ')}")
        found = old or _stood_for(steps, new, kind)
        steps = [_taken_where_it_lies(Call(s.name, tuple(new if a == found else a for a in s.args)), new, found)
                 for s in steps]
    return Script(script.name, script.params, tuple(steps))


def _taken_where_it_lies(step: Call, new: str, old: str) -> Call:
    """A step that took the old thing from its place takes the new one from where that lies: "serve a drink, but
    use the milk" takes the milk from the milk bin, not from the orange juice bin (a place tied to a thing is
    read off the world when the step is planned: planner/script_course.py)."""
    if step.name == "retrieveFrom" and len(step.args) > 1 and step.args[0] == new and new != old \
            and not step.args[1].startswith("?") and "." not in step.args[1]:
        return Call(step.name, (new, f"{new}.place", *step.args[2:]))
    return step


def replaced(script: Script, swaps: tuple[tuple[str, str], ...], kind: Kind) -> tuple[str, ...]:
    """The things of the script's steps that `swaps` replace: what a correction of it changes (paper §4.1.3)."""
    try:
        return tuple(old or _stood_for(list(script.steps), new, kind) for new, old in swaps)
    except ExpandError:
        return ()


def _stood_for(steps: list[Call], thing: str, kind: Kind) -> str:
    """The first constant of the steps of `thing`'s kind, other than it; ExpandError when there is none."""
    wanted = kind(thing)
    found = next((a for s in steps for a in s.args if not a.startswith("?") and "." not in a
                  and wanted is not None and kind(a) == wanted and a != thing), None)
    if found is None:
        what = f"a {wanted}" if wanted else "anything"
        raise ExpandError(f"none of its steps uses {what} the {thing.replace('_', ' ')} could stand for")
    return found


def again_with(said: list[Instruction], swaps: tuple[tuple[str, str], ...], domain: Domain | None,
               taught: Callable[[str], bool]) -> list[Instruction] | str:
    """The last task again with other things ("do it again, but with the blue block", "same as before but to the
    Alpha desk"): a thing said in place of one of its own things (the one named, or the one of its kind) takes its
    slot; what takes no slot goes to a taught verb's steps as a swap; otherwise, what to say."""
    if len(said) != 1:
        return "Which part should I do again with that? Say it whole."
    kind = kind_in(domain.objects) if domain is not None else (lambda name: None)
    ins, left, taken = said[0], [], set()
    for new, old in swaps:
        # "do the same with grapes and peaches": each new thing takes the next slot of its kind, in order
        slot = next((i for i, a in enumerate(ins.args) if a.symbol and i not in taken and (a.symbol == old or not old and
                     kind(a.symbol) is not None and kind(a.symbol) == kind(new))), None)
        if slot is None:
            left.append((new, old))
        else:
            taken.add(slot)
            ins = ins.with_arg(slot, replace(ins.args[slot], symbol=new))
    if left and not taught(ins.action):
        return f"I don't see how the {left[0][0].replace('_', ' ')} fits what I did."
    return [replace(ins, swaps=(*ins.swaps, *left))]
