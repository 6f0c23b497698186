"""Action scripts: parsing the script format, and expanding a call into the primitives it runs."""
from __future__ import annotations

from dataclasses import dataclass
from importlib import resources

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedInput

_PARSER = Lark(resources.files("planner").joinpath("script.lark").read_text(), parser="lalr",
               propagate_positions=True)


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
        return Call(self.name, tuple(binding.get(a, a) for a in self.args))


@dataclass(frozen=True)
class Script:
    """A named sequence of steps with parameters: retrieveFrom(?x, ?y) = approach(?y), graspObject(?x)."""

    name: str
    params: tuple[str, ...]
    steps: tuple[Call, ...]

    def render(self) -> str:
        head = f"{self.name}({', '.join(self.params)}):"
        return "\n".join([head, *(f"    {s.name}({', '.join(s.args)})" for s in self.steps)])


def _call(tree: Tree) -> Call:
    name, *args = [t for t in tree.children if isinstance(t, Token)]
    return Call(str(name), tuple(str(a) for a in args))


def parse_scripts(text: str, file: str = "<scripts>") -> dict[str, Script]:
    try:
        tree = _PARSER.parse(text if text.endswith("\n") else text + "\n")
    except UnexpectedInput as err:
        raise ScriptError("cannot read this line as a script head 'name(?x):' or a step 'name(?x)'",
                          file, err.line) from None
    scripts: dict[str, Script] = {}
    current: tuple[Call, int, list[Call]] | None = None

    def close() -> None:
        if current is None:
            return
        head, line, steps = current
        if not steps:
            raise ScriptError(f"script {head.name} has no steps", file, line)
        scripts[head.name] = Script(head.name, head.args, tuple(steps))

    for item in tree.children:
        assert isinstance(item, Tree) and isinstance(item.children[0], Tree)
        call = _call(item.children[0])
        line = item.meta.line
        if item.data == "head":
            close()
            if call.name in scripts:
                raise ScriptError(f"script {call.name} is defined twice", file, line)
            bad = [a for a in call.args if not a.startswith("?")]
            if bad:
                raise ScriptError(f"a script's parameters are variables like ?x, not {bad[0]}", file, line)
            current = (call, line, [])
        else:
            if current is None:
                raise ScriptError(f"step {call} comes before any script head", file, line)
            unknown = [a for a in call.args if a.startswith("?") and a not in current[0].args]
            if unknown:
                raise ScriptError(f"{unknown[0]} is not a parameter of {current[0].name}", file, line)
            current[2].append(call)
    close()
    return scripts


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
