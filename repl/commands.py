"""Meta-commands (':help', ':facts', ...) from one registry, so ':help' cannot drift from dispatch."""
from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Callable

from rich.text import Text
from rich.tree import Tree

from nlu.semantics import Arg, Fragment, Instruct, SwapFoods, Utterance, label
from planner.lessons import in_words
from planner.strips import fact_str
from repl.session import Session
from repl.view import plan_text, script_tree
from sim2d.faults import FAULTS
from sim2d.render import ascii_map, describe


class Quit(Exception):
    """Raised by ':quit' to leave the REPL."""


@dataclass(frozen=True)
class Command:
    name: str
    help: str
    run: Callable[[Session, str], object]


COMMANDS: dict[str, Command] = {}


Handler = Callable[[Session, str], object]  # returns something rich can print


def command(name: str, help: str) -> Callable[[Handler], Handler]:
    def register(fn: Handler) -> Handler:
        COMMANDS[name] = Command(name, help, fn)
        return fn

    return register


def dispatch(session: Session, line: str) -> object:
    """Run ':name args'; an unknown command is a reply, not an error."""
    name, _, rest = line[1:].strip().partition(" ")
    cmd = COMMANDS.get(name.lower())
    if cmd is None:
        near = difflib.get_close_matches(name.lower(), COMMANDS, n=1, cutoff=0.6)
        if near:
            return f"Unknown command ':{name}'. Did you mean :{near[0]}? Type :help for the list."
        return f"Unknown command ':{name}'. Type :help for the list."
    return cmd.run(session, rest.strip())


@command("help", "list the meta-commands; ':help TOPIC' shows a topic of the guide")
def _help(session: Session, arg: str) -> object:
    from repl import guide

    if arg:
        name = arg.strip().lower()
        return guide.markdown(name) if name in guide.topics() else guide.unknown(arg.strip())
    lines = ["Type an instruction for the robot, e.g. 'Go to the Beta desk.' Meta-commands:"]
    lines += [f"  :{c.name:<8} {c.help}" for c in COMMANDS.values()]
    lines.append("  Ctrl-C clears the line, Ctrl-D leaves.")
    lines.append(f"Topics of the guide (:help TOPIC): {', '.join(guide.topics())}.")
    return "\n".join(lines)


@command("fault", "inject a fault to see the robot notice it (:fault alone lists them)")
def _fault(session: Session, arg: str) -> str:
    if not arg:
        return "Faults:\n" + "\n".join(f"  :fault {k} {a}".rstrip() + f"   {what}" for k, (a, what) in FAULTS.items())
    return session.inject(arg)


@command("quit", "leave the REPL (Ctrl-D does too)")
def _quit(session: Session, arg: str) -> str:
    raise Quit


@command("facts", "the facts that hold now, read off the physics")
def _facts(session: Session, arg: str) -> str:
    return "\n".join(fact_str(f) for f in sorted(session.facts())) or "(no facts)"


@command("plan", "the current goal and plan, the step under way highlighted")
def _plan(session: Session, arg: str) -> Text:
    return plan_text(session)


@command("where", "where the robot is, with a map of the world")
def _where(session: Session, arg: str) -> str:
    return describe(session.world) + "\n" + ascii_map(session.world)


@command("trace", "show or hide the trace lines (goal, plan, started, done) beside the replies (:trace on|off)")
def _trace(session: Session, arg: str) -> str:
    word = arg.strip().lower()
    if word not in ("", "on", "off"):
        return f"Say :trace on or :trace off, not {arg.strip()!r}."
    session.show_trace = (not session.show_trace) if not word else word == "on"
    return "Trace lines on." if session.show_trace else "Trace lines off: the robot's replies only (:trace on shows them)."


@command("view", "show or hide the live view: the world from above, the plan beside it (:view on|off)")
def _view(session: Session, arg: str) -> str:
    from repl.live_view import set_view

    return set_view(session, arg)


@command("world", "the places and things the robot knows")
def _world(session: Session, arg: str) -> str:
    lines = [f"world {session.world_name}: {session.world.spec.description}"]
    lines += [f"  {e.label:<20} {e.sem_type:<9} {e.symbol}" for e in session.entities]
    return "\n".join(lines)


@command("words", "every word the robot understands")
def _words(session: Session, arg: str) -> str:
    # numbers as numbers: 2 before 10
    return " ".join(sorted(session.lexicon.vocabulary(), key=lambda w: (0, int(w), "") if w.isdigit() else (1, 0, w)))


@command("scripts", "the action scripts the robot knows")
def _scripts(session: Session, arg: str) -> str:
    if not session.scripts:
        return "I know no scripts."
    taught = session.known.store.scripts  # the lessons, said in words too; the rest are built in
    return "\n".join(f"  {s.name}({', '.join(s.params)}) = {', '.join(map(str, s.steps))}"
                     + (f"   (taught: {in_words(s, session.scripts, session.known.labels)})" if s.name in taught else "")
                     for s in session.scripts.values())


@command("show", "draw a script as a tree, e.g. ':show retrieveFrom'")
def _show(session: Session, arg: str) -> Tree | str:
    script = session.scripts.get(arg)
    if script is None:
        known = ", ".join(session.scripts) or "none"
        return f"No script named '{arg}'. Known: {known}."
    return script_tree(script, session.scripts)


@command("why", "how the last utterance was heard, parsed and resolved")
def _why(session: Session, arg: str) -> str:
    from repl.speech.feed import heard_lines

    heard = heard_lines(session)  # speech: the confidence, whether it was asked about
    if not session.readings:
        return "\n".join(heard) or "Nothing has been said yet."
    r = session.readings[-1]
    lines = [*heard, f"said:      {r.said!r}"]
    if r.skipped:
        lines.append(f"skipped:   {', '.join(repr(w) for w in r.skipped)}")
    if r.guessed:
        lines.append(f"guessed:   {', '.join(f'{typed!r} as {taken!r}' for typed, taken in r.guessed)}")
    if r.utterance is not None:
        u = r.utterance
        lines.append(f"parsed:    {' '.join(u.words)}")
        if u.edit_terms:
            lines.append(f"editing:   {', '.join(u.edit_terms)}")
        lines.append(f"as:        {_parsed_as(u)}")
    if r.corrects is not None:
        lines.append(f"corrects:  {r.corrects}")
    if r.steps:
        lines.append(f"steps:     {' → '.join(map(str, r.steps))}")
    elif r.resolved is not None:
        lines.append(f"resolved:  {r.resolved}")
    if r.negated is not None:
        lines.append(f"not to do: {r.negated}")
    if r.talk:
        lines.append("as:        talk, not an instruction" if not r.question else "as:        a question I cannot answer")
    if r.halt:
        lines.append("halted:    a correction not understood in full; asked what to do instead")
    lines += [f"note:      {n}" for n in r.notes if not n.startswith("corrects ")]
    if r.problem is not None:
        lines.append(f"problem:   {r.problem.reply}")
    return "\n".join(lines)


def _parsed_as(u: Utterance) -> str:
    """What `:why` says the parser made of an utterance: its instruction, the part said, or its kind."""
    match u:
        case Instruct(instruction=ins):
            return str(ins)
        case Fragment(part=part) | SwapFoods(meal=Arg() as part):
            return f"part of an instruction: {part.ref.words}"
        case _:
            return label(u)


@command("pddl", "write the current task as PDDL: domain.pddl and problem.pddl in a directory (:pddl DIR)")
def _pddl(session: Session, arg: str) -> Text:
    from repl.pddl_export import write

    return Text(write(session, arg.strip().strip("'\"")))


@command("wait", "let time pass: ':wait 2s', ':wait until idle', ':wait until done goTo(alpha_desk)'")
def _wait(session: Session, arg: str) -> str:
    from repl.waiting import wait_now

    return wait_now(session, arg)  # the interactive REPL waits on its ticker instead (repl/app.py)


@command("hear", "decode a WAV recording (one or more utterances) and say what was heard")
def _hear(session: Session, arg: str) -> Text:
    from repl.speech import SpeechError, speech_for

    if not arg:
        return Text("Usage: :hear FILE.wav")
    try:
        return Text(speech_for(session).hear_file(arg.strip().strip("'\"")))
    except SpeechError as err:  # an unreadable recording, no engine: said, and the session goes on
        return Text(str(err))


@command("snapshot", "write a picture of the world as it is now (:snapshot FILE.png)")
def _snapshot(session: Session, arg: str) -> Text:
    from repl.pictures import snapshot

    return Text(snapshot(session, arg))
