"""`doinstead fuzz --n N --seed S`: hostile and random input at random instants in every world, with the
invariants a person relies on checked throughout. Prints figures; exits 1 with the findings if any.

Each of the N cases is one of: a sentence the grammar allows, word salad from the world's own words, hostile
text (control characters, other scripts, huge numbers, very long lines), a meta-command with bad arguments,
an injected fault, a malformed transcript or world file. Between cases simulated time passes (0 to 3 s), so
input arrives while the robot acts. Invariants:
- nothing raises (a finding is the case that raised, with its traceback's last line);
- every utterance with words gets at least one reply, each a non-empty sentence;
- the robot's pose is finite and inside the world's bounds;
- every "done" is said while the goal holds (read off the world at that instant);
- "OK." is said only when goals or actions changed (repl/honesty.py), above all to the near-misses: commands
  that look doable but are not, sentences with a word changed, fragments, questions and talk (repl/near_misses.py);
- a malformed file gets its own error (TranscriptError, WorldError), never another exception."""
from __future__ import annotations

import math
import random
from importlib import resources
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from repl.commands import COMMANDS, Quit, dispatch
from repl.fuzz_cases import HOSTILE_KINDS, hostile_cases
from repl.honesty import said_honestly
from repl.near_misses import NearMisses, of_lexicon
from repl.sentences import Sentences
from repl.session import Session
from repl.transcript import TranscriptError, parse
from sim2d import WorldError, list_worlds
from sim2d.faults import FAULTS
from sim2d.world_file import parse_world

HOSTILE = [
    "\x00", "\x1b[2J", "\t\t", "\u202egnirts", "🤖🤖🤖", "机器人去桌子", "Geh zum Schreibtisch", "ٱذهب",
    "move up 99999999999999999999999", "turn 1e308 degrees", "go nan metres north", "drive -inf feet",
    "no " * 150, "wait " * 60, "and then " * 40, ", ".join(["the"] * 100), "'" * 50, "(((((", "::::",
    "Go to the Beta desk" + "!" * 500, "x" * 2000, "no, no, no, NO!", "UNDO UNDO UNDO", "teach teach teach",
    "forget everything", "I will teach you how to go to the Beta desk.", "That is how you goTo.",
]
SAMPLE_TRANSCRIPT = """# world: office
> Go to the Beta desk.
< OK.
+ goTo(beta_desk)
~ 2s
> Actually, go to the Alpha desk.
< OK.
~ until idle
? (at robot alpha_desk)
"""
BAD_ARGS = ["", " ", "nonexistent", "../../etc/passwd", "\x00", "x" * 500, "-1", "1e999", "'", "a b c d e"]


@dataclass
class Figures:
    cases: int = 0
    utterances: int = 0
    commands: int = 0
    faults: int = 0
    files: int = 0
    simulated: float = 0.0
    findings: list[str] = field(default_factory=list)


class _Fuzz:
    def __init__(self, rnd: random.Random, figures: Figures) -> None:
        self.rnd, self.f = rnd, figures
        self.worlds = list_worlds()
        self.sentences = {w: Sentences(Session(w).lexicon) for w in self.worlds}
        self.near: dict[str, NearMisses] = {w: of_lexicon(Session(w).lexicon) for w in self.worlds}
        # the checkout's transcripts when run inside it, else one written here: files to damage
        self.transcripts = [p.read_text(encoding="utf-8") for p in sorted(Path("transcripts").rglob("*.transcript"))][:40]
        self.transcripts = self.transcripts or [SAMPLE_TRANSCRIPT]
        self.world_texts = [resources.files("sim2d").joinpath("worlds", f"{w}.toml").read_text(encoding="utf-8")
                            for w in self.worlds]
        self.session = self._new_session()

    def _new_session(self) -> Session:
        s = Session(self.rnd.choice(self.worlds))
        emit = s.goals.emit

        def watched(kind: str, text: str) -> None:
            task = s.goals.current
            if kind == "achieved" and task is not None and not task.goal.satisfied(s.facts()):
                self.finding(f"said done but the goal does not hold: {text} (world {s.world_name})")
            emit(kind, text)

        s.goals.emit = watched
        return s

    def finding(self, what: str) -> None:
        self.f.findings.append(f"case {self.f.cases}: {what}")

    def case(self) -> None:
        self.f.cases += 1
        if self.rnd.random() < 0.02:
            self.session = self._new_session()  # a fresh world now and then, so every world is visited
        self.said = ""  # what this case said or ran, for a finding
        kind = self.rnd.choices(["grammar", "salad", "hostile", "command", "fault", "file", "near", *HOSTILE_KINDS],
                                [40, 20, 15, 10, 10, 5, 20, *HOSTILE_KINDS.values()])[0]
        try:
            {"grammar": self._grammar, "salad": self._salad, "hostile": self._hostile, "command": self._command,
             "fault": self._fault, "file": self._file, "near": self._near, **hostile_cases(self)}[kind]()
        except Quit:
            pass
        except Exception as err:
            frame = traceback.extract_tb(err.__traceback__)[-1]
            last = traceback.format_exception_only(err)[-1].strip()
            self.finding(f"{kind} {self.said[:100]!r} raised {last} at {Path(frame.filename).name}:{frame.lineno} "
                         f"in {frame.name} (world {self.session.world_name})")
            self.session = self._new_session()
        self._advance()

    def _say(self, text: str) -> None:
        self.said = text
        self.f.utterances += 1
        replies, dishonest = said_honestly(self.session, text)
        if dishonest is not None:
            self.finding(dishonest)
        if text.strip() and not (replies and all(isinstance(r, str) and r.strip() for r in replies)):
            if any(ch.isalnum() for ch in text) or replies:
                self.finding(f"no reply to {text[:80]!r}: {replies!r} (world {self.session.world_name})")

    def _grammar(self) -> None:
        self._say(self.sentences[self.session.world_name].sample(self.rnd))

    def _near(self) -> None:
        self._say(self.near[self.session.world_name].sample(self.rnd))

    def _salad(self) -> None:
        words = sorted(self.session.lexicon.words)
        self._say(" ".join(self.rnd.choice(words) for _ in range(self.rnd.randint(1, 12))))

    def _hostile(self) -> None:
        text = self.rnd.choice(HOSTILE)
        if self.rnd.random() < 0.5:
            text = self.sentences[self.session.world_name].sample(self.rnd) + " " + text
        self._say(text)

    def _command(self) -> None:
        self.f.commands += 1
        name = self.rnd.choice([c for c in COMMANDS if c not in ("quit", "hear")] + ["nosuch"])
        self.said = f":{name} {self.rnd.choice(BAD_ARGS)}"
        out = dispatch(self.session, self.said)
        if out is None or (isinstance(out, str) and not out.strip()):
            self.finding(f":{name} gave nothing")

    def _fault(self) -> None:
        self.f.faults += 1
        s = self.session
        kind = self.rnd.choice(list(FAULTS))
        things = list(s.world.object_bodies) or ["nothing"]
        places = list(s.world.places)
        arg = {"slip": "", "move": f"{self.rnd.choice(things)} {self.rnd.choice(places)}", "push": "0.5 0.3",
               "block": self.rnd.choice(places), "remove": self.rnd.choice(things), "grip": ""}[kind]
        self.said = f"{kind} {arg}"
        s.inject(self.said)

    def _file(self) -> None:
        self.f.files += 1
        if self.rnd.random() < 0.5:
            text = _mutate(self.rnd, self.rnd.choice(self.transcripts))
            try:
                parse(text, "fuzz.transcript")
            except TranscriptError:
                pass
        else:
            text = _mutate(self.rnd, self.rnd.choice(self.world_texts))
            try:
                parse_world(text, "fuzz.toml")
            except WorldError:
                pass

    def _advance(self) -> None:
        s = self.session
        seconds = self.rnd.choice([0.0, 0.0, 0.1, 0.5, 1.0, 3.0])
        s.advance(seconds)
        self.f.simulated += seconds
        x, y, heading = s.world.robot_pose
        broken = None
        if not all(math.isfinite(v) for v in (x, y, heading)):
            broken = f"the robot's pose is not finite: {(x, y, heading)}"
        elif not s.world.within_bounds(x, y, margin=0.0):
            broken = f"the robot left the world in {s.world_name}"
        if broken is not None:
            self.finding(f"{broken} (after {self.said[:100]!r})")
            self.session = self._new_session()  # said once: a broken world is not checked again


def _mutate(rnd: random.Random, text: str) -> str:
    """A file damaged the ways files are: cut short, a line dropped or repeated, bytes flipped, junk spliced in."""
    lines = text.splitlines(keepends=True)
    how = rnd.choice(["truncate", "drop", "repeat", "flip", "junk", "swap"])
    if how == "truncate":
        return text[: rnd.randint(0, len(text))]
    if how == "drop" and lines:
        del lines[rnd.randrange(len(lines))]
    elif how == "repeat" and lines:
        i = rnd.randrange(len(lines))
        lines[i:i] = [lines[i]] * rnd.randint(1, 5)
    elif how == "flip" and text:
        i = rnd.randrange(len(text))
        return text[:i] + chr(rnd.randint(0, 0x2FF)) + text[i + 1:]
    elif how == "junk":
        i = rnd.randint(0, len(lines))
        lines[i:i] = [rnd.choice(["x = nan\n", "[[place]]\n", "> \x00\n", "~ until\n", "! slip slip\n",
                                  "y = 1e400\n", "= = =\n", "name = 7\n", "? (at)\n"])]
    elif how == "swap" and len(lines) > 1:
        i, j = rnd.randrange(len(lines)), rnd.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    return "".join(lines)


def run(n: int, seed: int, progress: Callable[[Figures], None] | None = None) -> Figures:
    figures = Figures()
    fuzz = _Fuzz(random.Random(seed), figures)
    for i in range(n):
        fuzz.case()
        if progress is not None and (i + 1) % 1000 == 0:
            progress(figures)
    return figures


def main(n: int, seed: int) -> int:
    start = time.perf_counter()
    figures = run(n, seed, progress=lambda f: print(f"  {f.cases:,} cases, {len(f.findings)} findings", flush=True))
    wall = time.perf_counter() - start
    print(f"doinstead fuzz, {time.strftime('%Y-%m-%d')}, seed {seed}: {figures.cases:,} cases in {wall:.1f} s "
          f"({figures.utterances:,} utterances, {figures.commands:,} meta-commands, {figures.faults:,} faults, "
          f"{figures.files:,} damaged files; {figures.simulated:,.0f} s simulated)")
    kinds: dict[str, list[str]] = {}  # the same finding in many cases is shown once, with its first case
    for f in figures.findings:
        kinds.setdefault(f.split(": ", 1)[1], []).append(f.split(":", 1)[0])
    for what, cases in list(kinds.items())[:30]:
        print(f"  {cases[0]}{f' (and {len(cases) - 1} more)' if len(cases) > 1 else ''}: {what}")
    print(f"{len(figures.findings)} findings")
    return 1 if figures.findings else 0
