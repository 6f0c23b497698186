"""What a question asks about, as frozen values: nlu/questions.py reads them, planner/answers.py answers each
from the world's facts and the conversation (one `match` over `Topic`)."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Holding:
    """"What are you holding?" / "Are you holding the red block?" (`thing`: the one asked about, if any) / "Is
    your hand empty?" (`empty`: yes means nothing is held)."""

    thing: str | None = None
    yes_no: bool = False
    empty: bool = False


@dataclass(frozen=True)
class WhereIs:
    """"Where is the red block?" / "Where are the boxes?": the things the words fit."""

    things: tuple[str, ...]


@dataclass(frozen=True)
class WhereAmI:
    """"Where are you?"."""


@dataclass(frozen=True)
class OnPlace:
    """"What's on the Alpha desk?" / "Is the plate empty?" (`asks` "empty") / "Anything on the farm?" ("any")."""

    place: str
    asks: str = "what"
    only: tuple[str, ...] = ()  # "what tools are on the bench?": only these count


@dataclass(frozen=True)
class HowMany:
    """"How many blocks are on the Alpha desk?" (`things`: those the noun fits; `place` None: anywhere);
    yes_no: "Is there a box on the blue table?"."""

    things: tuple[str, ...]
    noun: str  # the noun as said, for the answer ("blocks")
    place: str | None = None
    yes_no: bool = False


@dataclass(frozen=True)
class IsOn:
    """"Is the red block on the Alpha desk?" / "Are you at the Beta desk?" (`thing` "robot")."""

    thing: str
    place: str


@dataclass(frozen=True)
class Doing:
    """"What are you doing?"."""


@dataclass(frozen=True)
class Next:
    """"What will you do next?"."""


@dataclass(frozen=True)
class Asked:
    """"What did I ask you to do?"."""


@dataclass(frozen=True)
class MealFoods:
    """"What's in meal two?" / "Does meal two include grapes?" (`food`)."""

    meal: str
    food: str | None = None


@dataclass(frozen=True)
class Reachable:
    """"Where can you go?" / "Which tables can you go to?"."""

    places: tuple[str, ...]


@dataclass(frozen=True)
class Abilities:
    """"What can you do?"."""


@dataclass(frozen=True)
class WhyStopped:
    """"Why did you stop?"."""


@dataclass(frozen=True)
class Facing:
    """"Which way are you facing?" / "What direction are you pointing?": the robot's heading."""


@dataclass(frozen=True)
class NotSeen:
    """A question about something the world does not have: the reply says so ("I don't see a green desk.")."""

    reply: str


@dataclass(frozen=True)
class Menu:
    """"What meals do you know?" / "What's on the menu?": every meal the robot can deliver, with its foods."""


@dataclass(frozen=True)
class Served:
    """"What have you served?" / "Which meals are done?" / "Have you served meal two?" (`meal`) / "What was on
    the first plate?" (`plate`: its number along the belt, 1 first; 0: the last carried on)."""

    meal: str | None = None
    plate: int | None = None


@dataclass(frozen=True)
class AtArm:
    """"Which plate is at the arm?" / "How many plates are left?" (`count`)."""

    count: bool = False


@dataclass(frozen=True)
class Stock:
    """"What's left in the bins?" / "How many grapes are left?" (`food`) / "Is the grapes bin empty?" (`empty`)."""

    food: str | None = None
    empty: bool = False


Topic = (Served | AtArm | Stock | Menu | Holding | WhereIs | WhereAmI | OnPlace | HowMany | IsOn | Doing | Next | Asked | MealFoods | Abilities
         | Reachable | WhyStopped | NotSeen | Facing)
