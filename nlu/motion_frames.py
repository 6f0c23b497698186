"""Frames of motion by distance, angle and compass, and the helpers every frame reads its children with."""
from __future__ import annotations

from typing import Any

from lark import Token as LarkToken

from nlu import words as W
from nlu.decimals import is_number, number_value
from nlu.semantics import Arg, Instruction, Ref

# A drive without its distance goes a metre; the empty words say it was not said, so a refinement can add it.
METRE = Arg("distance", Ref("", head="metre"), symbol="1")


def verb_of(c: list[Any]) -> str:
    return next(str(t) for t in c if isinstance(t, LarkToken) and t.type.startswith("V_"))


def action_of(c: list[Any]) -> str:
    verb = verb_of(c)
    if verb in W.VERBS:
        return W.VERBS[verb][1]
    # a word of turning heard only in a compass world ("swing", "pivot": MOTION_WORDS) used on a thing
    return W.VERBS["turn"][1]


def refs_in(c: list[Any]) -> list[Any]:
    return [x for x in c if isinstance(x, (Ref, Arg))]


def as_arg(x: Ref | Arg, sem_type: str) -> Arg:
    """A bare noun phrase becomes a direct-object slot; a prepositional phrase keeps its role and gets a type."""
    if isinstance(x, Arg):
        return Arg(sem_type, x.ref, x.role)
    return Arg(sem_type, x)


class MotionFrames:
    """The Transformer's methods for motion: "turn right ninety degrees", "go west ten feet", "back up"."""

    def angle(self, c: list[LarkToken]) -> Arg:
        n = self.amount(c[:1])
        return Arg("angle", Ref(f"{n} degrees"), symbol=str(n))

    def distance(self, c: list[LarkToken]) -> Arg:
        unit = str(c[-1])
        n = 1 if c[0].type == "DET" else self.amount(c[:1])  # "a foot"
        metres = n * W.UNITS[unit]
        return Arg("distance", Ref(f"{n} {unit}", head=unit, mods=(str(n),)), symbol=f"{metres:g}")

    def compass(self, c: list[LarkToken]) -> Arg:
        word = next(str(t) for t in c if t.type == "COMPASS")
        return Arg("heading", Ref(word), symbol=str(W.COMPASS[word]))

    def sense(self, c: list[Any]) -> Arg:
        word = str(c[0])
        return Arg("sense", Ref("backwards" if W.SENSES[word] < 0 else "forward"), symbol=str(W.SENSES[word]))

    def turn(self, c: list[Any]) -> Instruction:
        side = next((x for x in c if isinstance(x, Arg) and x.sem_type == "direction"), None)
        angle = next((x for x in c if isinstance(x, Arg) and x.sem_type == "angle"), None)
        bare = next((t for t in c if isinstance(t, LarkToken) and t.type == "NUM"), None)
        if bare is not None:  # "turn right ninety": degrees, said or not
            angle = self.angle([bare])
        if any(isinstance(t, LarkToken) and t.type == "AROUND" for t in c):
            angle = Arg("angle", Ref("180 degrees"), symbol="180")
        # "turn left" is a quarter turn; "turn 90 degrees" without a side turns right, as people mostly mean
        side = side or Arg("direction", Ref(""), symbol="right")
        angle = angle or Arg("angle", Ref(""), symbol="90")
        return Instruction("turn", (side, angle), verb=verb_of(c))

    def drive(self, c: list[Any]) -> Instruction:
        sense = next((x for x in c if isinstance(x, Arg) and x.sem_type == "sense"), None)
        if sense is None:
            word = next(str(t) for t in c if isinstance(t, LarkToken) and t.type in ("SENSE", "V_BACKUP"))
            sign = -1 if W.SENSES.get(word, -1) < 0 else 1
            sense = Arg("sense", Ref("backwards" if sign < 0 else "forward"), symbol=str(sign))
        distance = next((x for x in c if isinstance(x, Arg) and x.sem_type == "distance"), None)
        return Instruction("drive", (sense, distance or METRE), verb=verb_of(c))

    def face(self, c: list[Any]) -> Instruction:
        return Instruction("face", (self.compass([t for t in c if isinstance(t, LarkToken)]),), verb=verb_of(c))

    def face_bearing(self, c: list[Any]) -> Instruction:
        """"face 237 degrees": the compass bearing said in degrees (a place's bearing is said so, planner/facing.py)."""
        angle = next(x for x in c if isinstance(x, Arg))
        return Instruction("face", (Arg("heading", Ref(f"{angle.symbol} degrees"), symbol=angle.symbol),),
                           verb=verb_of(c))

    def heading(self, c: list[Any]) -> Instruction:
        distance = next((x for x in c if isinstance(x, Arg) and x.sem_type == "distance"), None)
        return Instruction("driveHeading", (self.compass([t for t in c if isinstance(t, LarkToken)]),
                                            distance or METRE), verb=verb_of(c))

    def through(self, c: list[Any]) -> Instruction:
        (np,) = refs_in(c)
        return Instruction("goThrough", (Arg("location", np, role="through"),), verb=verb_of(c))

    def picture(self, c: list[Any]) -> Instruction:
        return Instruction("takePicture", (), verb="take")

    def amount_part(self, c: list[LarkToken]) -> Arg:
        n = self.amount(c)
        return Arg("distance", Ref(str(n)), symbol=str(n))

    def amount(self, c: list[LarkToken]) -> int | float:
        word = str(c[0])
        return number_value(word) if is_number(word) else W.NUMBERS[word]
