"""`doinstead soak --minutes N`: long simulated mixed use of every world, with the invariants a person relies on
checked throughout. Prints figures; exits 1 with the findings if any.

Mixed use is made of the shipped conversations (every transcript's utterances, lessons and corrections in their
order), played with other timing: what is said comes at random instants, faults are injected at random moments
(a slip, a push, a box in the way, a broken grip), and talk, halts and answers come at odd moments ("Thanks.",
"Wait.", "Go on.", an instruction while the robot waits on its own question). Invariants:
- nothing raises;
- every utterance with words gets a reply;
- no silent stall: after each conversation the robot comes to rest within STALL simulated seconds, or waits on a
  question it asked (which is then answered with "Stop.", and must then rest);
- every "done" is said while its goal holds, read off the world at that instant;
- memory stays flat: the traced memory at the end of a world's soak is within MEMORY_SLACK of what it was after
  its warm-up, one whole round of its conversations and a fifth of its time (tracemalloc); a world whose run
  is too short for that is not judged on memory."""
from __future__ import annotations

import random
import time
import traceback
import tracemalloc
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from repl.session import Session
from repl.transcript import TranscriptError, parse
from sim2d import list_worlds

STALL = 300.0  # simulated seconds the robot may take to come to rest after a conversation
MEMORY_SLACK = 8 * 2**20  # bytes a world's soak may grow by after its warm-up
WARM_UP = 0.2  # the least share of a world's time (and one whole round of its conversations) before the baseline
ODD_MOMENTS = ["Thanks.", "Wait.", "Go on.", "Stop.", "thank u", "hmm", "Where are you?", "What are you doing?",
               "yes", "no", "Never mind.", "Actually, stop."]
FAULTS = ["slip", "push 0.4 0.2", "push -0.3 0.5", "grip"]


@dataclass
class Figures:
    worlds: int = 0
    conversations: int = 0
    utterances: int = 0
    faults: int = 0
    odd: int = 0
    done: int = 0
    simulated: float = 0.0
    memory: dict[str, tuple[int, int]] = field(default_factory=dict)  # world -> (after the warm-up, at the end) bytes
    findings: list[str] = field(default_factory=list)


def conversations(root: Path = Path("transcripts")) -> dict[str, list[list[str]]]:
    """world -> each shipped transcript's typed lines ("say" steps), in order."""
    out: dict[str, list[list[str]]] = defaultdict(list)
    for path in sorted(root.rglob("*.transcript")):
        try:
            t = parse(path.read_text(encoding="utf-8"), str(path))
        except (TranscriptError, OSError):
            continue
        said = [s.line.text for s in t.steps if s.line.kind == "say" and s.line.text.strip()]
        if said and t.world in list_worlds():
            out[t.world].append(said)
    return out


class _Soak:
    def __init__(self, world: str, rnd: random.Random, figures: Figures) -> None:
        self.world, self.rnd, self.f = world, rnd, figures
        self.s = Session(world)
        emit = self.s.goals.emit

        def watched(kind: str, text: str) -> None:
            task = self.s.goals.current
            if kind == "achieved":
                self.f.done += 1
                if task is not None and not task.goal.satisfied(self.s.facts()):
                    self.finding(f"said done but the goal does not hold: {text}")
            emit(kind, text)

        self.s.goals.emit = watched
        self.said = ""
        self.history: list[str] = []  # what this conversation said and did, in order: a finding's reproduction

    def finding(self, what: str) -> None:
        self.f.findings.append(f"{self.world}, conversation {self.f.conversations}: {what} (after {self.said[:80]!r})")

    def say(self, text: str) -> None:
        self.said = text
        self.history.append(text)
        self.f.utterances += 1
        replies = self.s.say(text)
        if not (replies and all(r.strip() for r in replies)):
            self.finding(f"no reply to {text[:80]!r}")

    def conversation(self, lines: list[str]) -> None:
        self.f.conversations += 1
        self.history = []
        for line in lines:
            self.pause()
            if self.rnd.random() < 0.08:
                self.fault()
            if self.rnd.random() < 0.1:
                self.f.odd += 1
                self.say(self.rnd.choice(ODD_MOMENTS))
                self.pause()
            self.say(line)
        self.rest()
        if self.s.world.gripper.broken:
            self.s.inject("grip")  # mended before the next conversation

    def pause(self) -> None:
        seconds = self.rnd.choice([0.0, 0.1, 0.5, 1.0, 2.0, 5.0, 12.0])
        self.history.append(f":wait {seconds:g}s")
        self.s.advance(seconds)
        self.f.simulated += seconds

    def fault(self) -> None:
        self.f.faults += 1
        fault = self.rnd.choice(FAULTS)
        self.history.append(f":fault {fault}")
        self.s.inject(fault)

    def rest(self) -> None:
        """The conversation is over: the robot must come to rest, or wait on its own question."""
        start = self.s.time
        while not self.s.idle() and self.s.waiting_on() is None and self.s.time - start < STALL:
            self.s.step()
        if self.s.waiting_on() is not None and not self.s.idle():
            self.say("Stop.")
            self.s.run_until_idle(STALL)
        if not self.s.idle():
            self.finding(f"still busy {STALL:g} s after the conversation ({self.s.running() or 'no action running'}),"
                         f" with no question asked; said: {' / '.join(self.history)}")
            self.s.say("Stop.")
            self.s.run_until_idle(STALL)
        self.f.simulated += self.s.time - start


def soak_world(world: str, talks: list[list[str]], seconds: float, rnd: random.Random, figures: Figures) -> None:
    """Play the world's conversations in random order, again and again, for `seconds` of wall time."""
    figures.worlds += 1
    soak = _Soak(world, rnd, figures)
    begun = time.perf_counter()
    end, first, rounds, after = begun + seconds, None, 0, 0
    while time.perf_counter() < end:
        for lines in rnd.sample(talks, len(talks)):
            try:
                soak.conversation(lines)
            except Exception as err:
                frame = traceback.extract_tb(err.__traceback__)[-1]
                soak.finding(f"raised {traceback.format_exception_only(err)[-1].strip()} at "
                             f"{Path(frame.filename).name}:{frame.lineno} in {frame.name}")
                soak = _Soak(world, rnd, figures)
            after += first is not None
            if time.perf_counter() >= end:
                break
        rounds += 1
        if first is None and rounds >= 1 and time.perf_counter() - begun >= seconds * WARM_UP:
            first = tracemalloc.get_traced_memory()[0]  # every conversation had once: caches filled, the baseline
    last = tracemalloc.get_traced_memory()[0]
    if first is None or not after:
        return  # too short to judge memory: no conversation after a whole round
    figures.memory[world] = (first, last)
    if last - first > MEMORY_SLACK:
        figures.findings.append(f"{world}: memory grew {(last - first) / 2**20:.1f} MB after the warm-up "
                                f"({first / 2**20:.1f} -> {last / 2**20:.1f} MB)")


def run(minutes: float, seed: int, worlds: list[str] | None = None, root: Path = Path("transcripts")) -> Figures:
    """Soak each world for an equal share of `minutes` of wall time."""
    figures, rnd = Figures(), random.Random(seed)
    talks = conversations(root)
    chosen = [w for w in (worlds or list_worlds()) if talks.get(w)]
    tracemalloc.start()
    try:
        for world in chosen:
            soak_world(world, talks[world], minutes * 60 / len(chosen), rnd, figures)
    finally:
        tracemalloc.stop()
    return figures


def main(minutes: float, seed: int, worlds: list[str] | None = None) -> int:
    start = time.perf_counter()
    f = run(minutes, seed, worlds)
    wall = time.perf_counter() - start
    print(f"doinstead soak, {time.strftime('%Y-%m-%d')}, seed {seed}: {f.worlds} world(s) in {wall:.0f} s wall, "
          f"{f.simulated:,.0f} s simulated: {f.conversations:,} conversations, {f.utterances:,} utterances "
          f"({f.odd:,} at odd moments), {f.faults:,} faults, {f.done:,} tasks done")
    for world in sorted(set(f.memory) ^ set(worlds or list_worlds())):
        print(f"  {world}: too short a soak to judge its memory")
    for world, (first, last) in f.memory.items():
        print(f"  {world}: traced memory {first / 2**20:.1f} MB after the warm-up, {last / 2**20:.1f} MB at the end")
    for what in f.findings[:30]:
        print(f"  {what}")
    print(f"{len(f.findings)} findings")
    return 1 if f.findings else 0
