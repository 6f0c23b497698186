"""One utterance through nlu: tag, repair, parse, resolve — or a Problem naming what went wrong."""
from __future__ import annotations

from dataclasses import replace

from nlu.lexicon import Lexicon
from nlu.parser import parse
from nlu.reference import resolve
from nlu.repair import repair
from nlu.semantics import Instruction, Problem, Reading, Utterance

_SKIP = ("EDIT", "INSTEAD", "FILLER", "COMMA", "PLEASE")


def understand(text: str, lexicon: Lexicon) -> Reading:
    """Read one utterance; the Reading keeps every stage for `:why`."""
    reading = Reading(said=text)
    tokens = lexicon.tag(text)
    unknown = [t for t in tokens if t.kind == "UNKNOWN"]
    if unknown:
        # An imperative starts with its verb, so an unknown first content word is an unknown action.
        content = [t for t in tokens if t.kind not in _SKIP]
        if content and content[0] is unknown[0]:
            verb = unknown[0].text
            reading.problem = Problem(f"I don't know how to {verb}.")
        else:
            reading.problem = Problem(f"I don't know the word '{unknown[0].text}'.")
        return reading
    parsed = parse(text, repair(tokens), lexicon)
    if isinstance(parsed, Problem):
        reading.problem = parsed
        return reading
    reading.utterance = parsed
    if parsed.instruction is not None:
        resolved = resolve_instruction(parsed.instruction, lexicon)
        if isinstance(resolved, Problem):
            reading.problem = resolved
        else:
            reading.resolved = resolved
    return reading


def resolve_instruction(ins: Instruction, lexicon: Lexicon) -> Instruction | Problem:
    args = []
    for arg in ins.args:
        found = resolve(arg.ref, arg.sem_type, lexicon.entities)
        if isinstance(found, Problem):
            return found
        args.append(replace(arg, symbol=found))
    return replace(ins, args=tuple(args))


__all__ = ["understand", "Reading", "Utterance"]
