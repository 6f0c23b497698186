"""Action scripts: parsing the script format, and expanding a call into the primitives it runs."""
from __future__ import annotations

import gc
import re
from dataclasses import dataclass
from importlib import resources

# The format is the grammar in planner/script.lark. It is line-based (every head and step is one line),
# so it is read a line at a time with this expression, which accepts exactly the lines the grammar
# does (tests/planner/test_store_robustness.py checks the two agree): a store of 8 MB is read in a fraction of
# a second, where lark's parser took half a minute.
_WS = r"[ \t]*"
_NAME = r"[A-Za-z_][A-Za-z0-9_]*"
_NUMBER = r"-?[0-9]+(?:\.[0-9]+)?"  # a motion's amount: turn(-180), drive(1.5)
_ARG = rf"(?:\?[a-z_][a-z0-9_]*|{_NAME}|{_NUMBER})"
_ARGS = rf"{_WS}(?:{_ARG}{_WS}(?:,{_WS}{_ARG}{_WS})*)?"
# groups: the name (None for a blank line or a comment), the arguments as written, ':' for a head
_LINE = re.compile(rf"{_WS}(?:({_NAME}){_WS}\(({_ARGS})\){_WS}(:?){_WS})?(?:#.*)?\r?")


class ScriptError(Exception):
    """A malformed script file; its str is FILE:LINE: message."""

    def __init__(self, message: str, file: str, line: int | None) -> None:
        super().__init__(f"{file}:{line}: {message}" if line else f"{file}: {message}")


class ExpandError(Exception):
    """A call that cannot be turned into primitives: no such step, the wrong number of arguments, a loop."""


class ScriptLoop(ExpandError):
    """A script that calls itself, directly or through others: it would never end."""


@dataclass(frozen=True)
class Call:
    """One step: a script or primitive name with arguments (variables '?x' or constants)."""

    name: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.name}({','.join(self.args)})"

    def bind(self, binding: dict[str, str]) -> Call:
        return Call(self.name, tuple(_bound(a, binding) for a in self.args))


# A step's place may be tied to a parameter's thing: ?x_place is where the thing ?x lies when the script is used,
# ?x_home where it belongs (its place in the world file): "put it back in the soda bin", used with the fries,
# puts them in the fries bin. Bound, it is "fries.home", which the planner reads off the world it plans in.
# ?x_doorway is the doorway of the room ?x is (or stands in): "check on the kitchen" went through the kitchen's;
# ?x_other the other place of ?x's kind, where the kind has two ("prep the Beta desk" took from the Alpha desk).
# ?x_on_T is a thing, not a place: the one lying on the place ?x when the script is used, T the lesson's ("tidy
# the Alpha desk" moved the red block on it; "tidy the Beta desk" moves the block on that desk). Bound, it is
# "beta_desk.on.red_block": the lesson's thing is the one taken where it lies there among others.
# ?x_in_T is the place of T's kind in the room ?x, T the lesson's ("check the kitchen" went to the kitchen table;
# "check the office", which has no table, goes into the office). Bound, "office.in.kitchen_table".
TIES = ("place", "home", "doorway", "other")
NAMED = ("on", "in")  # the ties that name the lesson's own thing after the parameter


def tie(var: str, kind: str, thing: str = "") -> str:
    return f"{var}_{kind}_{thing}" if kind in NAMED else f"{var}_{kind}"


def tied(arg: str) -> tuple[str, str] | None:
    """The parameter and the kind of place a tied variable names ("?x_home" -> ("?x", "home"), "?x_on_red_block"
    -> ("?x", "on")), or None."""
    if not arg.startswith("?"):
        return None
    named = next((k for k in NAMED if f"_{k}_" in arg), None)
    if named is not None:
        return arg.partition(f"_{named}_")[0], named
    base, _, kind = arg.rpartition("_")
    return (base, kind) if kind in TIES and base else None


def _bound(arg: str, binding: dict[str, str]) -> str:
    if arg in binding:
        return binding[arg]
    ref = tied(arg)
    if ref is None or ref[0] not in binding:
        return arg
    if ref[1] in NAMED:
        return f"{binding[ref[0]]}.{ref[1]}.{arg.partition(f'_{ref[1]}_')[2]}"
    return f"{binding[ref[0]]}.{ref[1]}"


@dataclass(frozen=True)
class Script:
    """A named sequence of steps with parameters: retrieveFrom(?x, ?y) = approach(?y), graspObject(?x)."""

    name: str
    params: tuple[str, ...]
    steps: tuple[Call, ...]

    def render(self) -> str:
        head = f"{self.name}({', '.join(self.params)}):"
        return "\n".join([head, *(f"    {s.name}({', '.join(s.args)})" for s in self.steps)])


def parse_scripts(text: str, file: str = "<scripts>", first_line: int = 1) -> dict[str, Script]:
    """The scripts in text (the format of planner/script.lark); a malformed one raises ScriptError with
    its line, counted from first_line. A line that cannot be read is the error reported, wherever it is;
    failing that, the first script that is wrong."""
    # Reading a big store makes objects by the hundred thousand, none of them garbage: the collector,
    # which would walk them all again and again, waits until the reading is done.
    collecting = gc.isenabled()
    gc.disable()
    try:
        return _parse_scripts(text, file, first_line)
    finally:
        if collecting:
            gc.enable()


def _parse_scripts(text: str, file: str, first_line: int) -> dict[str, Script]:
    scripts: dict[str, Script] = {}
    wrong: ScriptError | None = None
    head: Call | None = None
    head_line = 0
    steps: list[Call] = []
    # Steps repeat (goTo(?y) in script after script): each distinct line is read once and its Call shared.
    read: dict[str, _Line | None] = {}
    for line, text_line in enumerate(text.split("\n"), first_line):
        got = read.get(text_line, _UNREAD)
        if got is _UNREAD:
            m = _LINE.fullmatch(text_line)
            if m is None:
                raise ScriptError("cannot read this line as a script head 'name(?x):' or a step 'name(?x)'",
                                  file, line)
            name, args_text, colon = m.groups()
            if name is None:  # blank, or only a comment
                got = None
            else:
                args = tuple(a.strip(" \t") for a in args_text.split(",")) if args_text.strip(" \t") else ()
                got = (Call(name, args), bool(colon), tuple(a for a in args if a.startswith("?")))
            read[text_line] = got
        if got is None or wrong is not None:
            continue
        call, is_head, variables = got
        if is_head:
            if head is not None:
                if not steps:
                    wrong = ScriptError(f"script {head.name} has no steps", file, head_line)
                    continue
                scripts[head.name] = Script(head.name, head.args, tuple(steps))
            if call.name in scripts:
                wrong = ScriptError(f"script {call.name} is defined twice", file, line)
            elif len(variables) != len(call.args):
                bad = next(a for a in call.args if not a.startswith("?"))
                wrong = ScriptError(f"a script's parameters are variables like ?x, not {bad}", file, line)
            head, head_line, steps = call, line, []
        elif head is None:
            wrong = ScriptError(f"step {call} comes before any script head", file, line)
        else:
            for v in variables:
                if v not in head.args and (tied(v) or ("", ""))[0] not in head.args:
                    wrong = ScriptError(f"{v} is not a parameter of {head.name}", file, line)
                    break
            steps.append(call)
    if wrong is not None:
        raise wrong
    if head is not None:
        if not steps:
            raise ScriptError(f"script {head.name} has no steps", file, head_line)
        scripts[head.name] = Script(head.name, head.args, tuple(steps))
    return scripts


_Line = tuple[Call, bool, tuple[str, ...]]  # a head or a step: its call, whether a head, its variables
_UNREAD: _Line = (Call("", ()), False, ())


def builtin_scripts() -> dict[str, Script]:
    path = resources.files("planner").joinpath("scripts/builtin.txt")
    return parse_scripts(path.read_text(), "planner/scripts/builtin.txt")


@dataclass(frozen=True)
class ExpandedStep:
    """A primitive call of an expanded script, with the chain of script calls it came from."""

    call: Call
    origin: tuple[Call, ...]  # outermost first: (retrieveFrom(block,alpha_desk), approach(alpha_desk))


def expand(call: Call, scripts: dict[str, Script], primitives: set[str], depth: int = 0) -> list[ExpandedStep]:
    """The primitives a call runs, scripts calling scripts (and primitives) alike."""
    if call.name in primitives and call.name not in scripts:
        return [ExpandedStep(call, ())]
    script = scripts.get(call.name)
    if script is None:
        raise ExpandError(f"I know no script or primitive named {call.name}")
    if depth > 20:
        raise ScriptLoop(f"my script for {call.name} calls itself")
    if len(call.args) != len(script.params):
        raise ExpandError(f"the step {call} needs {len(script.params)} things, not {len(call.args)}")
    binding = dict(zip(script.params, call.args))
    out = []
    for step in script.steps:
        for inner in expand(step.bind(binding), scripts, primitives, depth + 1):
            out.append(ExpandedStep(inner.call, (call, *inner.origin)))
    return out


VARIABLES = ("?x", "?y", "?z", "?w", "?v")


def generalise(phrase: Call, steps: list[Call]) -> Script:
    """What came from the taught phrase becomes a parameter (§4.1.2): retrieveFrom(block, alpha_desk) with
    steps approach(alpha_desk), graspObject(block) becomes retrieveFrom(?x, ?y) = approach(?y), graspObject(?x)."""
    params = VARIABLES[: len(phrase.args)]
    binding = {value: var for value, var in zip(phrase.args, params) if value}
    return Script(phrase.name, params, tuple(Call(s.name, tuple(binding.get(a, a) for a in s.args)) for s in steps))


def replace_step(script: Script, old: Call, new: Call) -> Script | None:
    """Edit by speech (§2.3): the first step that old names (a variable matches anything) becomes new."""
    for i, step in enumerate(script.steps):
        if step.name == old.name and len(step.args) == len(old.args) and all(
            s == o or s.startswith("?") for s, o in zip(step.args, old.args)
        ):
            steps = list(script.steps)
            steps[i] = new
            return Script(script.name, script.params, tuple(steps))
    return None
