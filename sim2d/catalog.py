"""The robot's fixed vocabulary, one frozen table per concept, which every layer derives from."""
# A leaf module: it imports nothing of the project, so nlu, planner, sim2d and repl may all read it. A new tool
# use, heading, grid step or motion is one row here; the lexicon's verbs, the planner's schemas and goal
# phrases, the fact vocabulary, the primitives, the world file's checks and the speech grammar follow from it.
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ToolUse:
    """Working on a thing with a tool in hand: "hit the bolt with the hammer" is hitWith(bolt, hammer)."""

    action: str  # the primitive and the instruction's action: "hitWith"
    verb: str  # "hit": said, listened for, and the world file's word for it in a tool's `affords`
    gerund: str  # "hitting": "the screwdriver is not for hitting"
    past: str  # "hit": the fact it leaves, (past, workpiece, tool)
    other_verbs: tuple[str, ...] = ()  # other verbs for it, understood when typed: "whack", "hammer in"
    heard_verbs: tuple[str, ...] = ()  # those of the other verbs common enough to be listened for too: "tap"
    results: tuple[str, ...] = ()  # what it leaves the thing, said with "make": "make it tight" is tighten it
    workpiece: str = "workpiece"  # the type of the thing worked on (a planner type and a sem type)
    tool: str = "tool"  # the type of the thing worked with

    def __post_init__(self) -> None:
        if not set(self.heard_verbs) <= set(self.other_verbs):
            raise ValueError(f"{self.action}: heard_verbs {self.heard_verbs} must be among its other_verbs")

    @property
    def verbs(self) -> tuple[str, ...]:
        """Every verb that names it, its own first."""
        return (self.verb, *self.other_verbs)

    @property
    def goal_fact(self) -> str:
        """The fact template it makes true, over its workpiece ?w and its tool ?t."""
        return f"{self.past} ?w ?t"

    @property
    def goal_phrase(self) -> str:
        """How the robot says it is asked to do it: "hit {0} with {1}"."""
        return f"{self.verb} {{0}} with {{1}}"


# The tool uses, each one row; the world file names them by verb in a tool's `affords`.
TOOL_USES: tuple[ToolUse, ...] = (
    ToolUse("turnWith", "turn", "turning", "turned", other_verbs=("screw", "twist")),
    ToolUse("hitWith", "hit", "hitting", "hit", other_verbs=("tap", "whack", "bang", "knock", "hammer in", "smack", "bonk"),
            heard_verbs=("tap",)),
    ToolUse("tightenWith", "tighten", "tightening", "tightened", results=("tight", "tighter", "snug", "secure")),
    ToolUse("loosenWith", "loosen", "loosening", "loosened", other_verbs=("unscrew",), results=("loose", "looser")),
)


def tool_use(action: str) -> ToolUse | None:
    """The tool use of this action ("hitWith"), or None when the action is none."""
    return next((u for u in TOOL_USES if u.action == action), None)


def tool_use_by_verb(verb: str) -> ToolUse | None:
    """The tool use the world file's word names ("hit"), or None."""
    return next((u for u in TOOL_USES if u.verb == verb), None)


@dataclass(frozen=True)
class Heading:
    """A compass heading: its word as the facts spell it, its bearing, and other ways of saying it."""

    word: str  # "northwest", as World.facts says which way the robot faces
    bearing: int  # compass degrees, 0 = north (+y, up in every picture), 90 = east (+x)
    spoken: tuple[str, ...] = ()  # other ways to say it: "north west"


HEADINGS: tuple[Heading, ...] = (
    Heading("north", 0), Heading("northeast", 45, ("north east",)), Heading("east", 90),
    Heading("southeast", 135, ("south east",)), Heading("south", 180), Heading("southwest", 225, ("south west",)),
    Heading("west", 270), Heading("northwest", 315, ("north west",)),
)
COMPASS_WORDS: tuple[str, ...] = tuple(h.word for h in HEADINGS)  # clockwise from north
BEARINGS: dict[str, int] = {h.word: h.bearing for h in HEADINGS}
# Every way of saying a heading -> its bearing, the spoken forms before the word ("north east", "northeast").
HEADING_WORDS: dict[str, int] = {w: h.bearing for h in HEADINGS for w in (*h.spoken, h.word)}


@dataclass(frozen=True)
class GridStep:
    """A direction on a grid map and the cell a step that way moves by."""

    word: str  # "left"
    dx: int
    dy: int  # +y is up
    compass: str  # the heading of a step this way on the map, as people say it: north is up, as in every picture


GRID_STEPS: tuple[GridStep, ...] = (GridStep("up", 0, 1, "north"), GridStep("down", 0, -1, "south"),
                                    GridStep("left", -1, 0, "west"), GridStep("right", 1, 0, "east"))
DIRECTIONS: dict[str, tuple[int, int]] = {s.word: (s.dx, s.dy) for s in GRID_STEPS}
# Every way of saying a grid step -> its word: "north" is "up". A world steered by compass reads these words as
# headings first (nlu/lexicon.py adds its motion words before), so they are grid steps only where there is no compass.
GRID_WORDS: dict[str, str] = {w: s.word for s in GRID_STEPS for w in (s.word, s.compass)}


@dataclass(frozen=True)
class Motion:
    """A continuous motion (the world has no grid): the primitives it is carried out by are planner/motion.py's."""

    action: str  # "driveHeading"
    goal_phrase: str  # how the robot says it: "go {0} {1}"
    relative: bool = False  # where it ends depends on where it starts, so undoing it matters (paper §5)
    primitive: bool = True  # the simulator carries it out as it is; False: planned into primitives (turn, drive)


MOTIONS: tuple[Motion, ...] = (
    Motion("turn", "turn {0} {1}", relative=True),
    Motion("drive", "move {0} {1}", relative=True),
    Motion("face", "face {0}"),
    Motion("driveHeading", "go {0} {1}", relative=True, primitive=False),
    Motion("goThrough", "go through {0}"),
    Motion("takePicture", "take a picture"),
)
MOTION_ACTIONS: tuple[str, ...] = tuple(m.action for m in MOTIONS)
RELATIVE_MOTIONS: tuple[str, ...] = tuple(m.action for m in MOTIONS if m.relative)
# A move by grid steps is relative too; it is planned as a goal cell, not as a motion's steps.
GRID_MOVE = "move"
# What the simulator carries out of the motions: a script step may name these (planner/store_contents.py).
MOTION_PRIMITIVES: tuple[str, ...] = (*(m.action for m in MOTIONS if m.primitive), GRID_MOVE)
# The belt's own step (the plate at the arm carried on, an empty one brought): built from the state by
# planner/belt.py, carried out by sim2d/primitives/belt.py, never the name of a taught script.
BELT_PRIMITIVES: tuple[str, ...] = ("nextPlate",)


# Number words: the words numbers are made of, read by text2num (nlu/numbers.py), said by the speech grammar
# and written back in words for small numbers ("meal number two").
ONES: tuple[str, ...] = tuple(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen "
    "seventeen eighteen nineteen".split())
TENS: dict[int, str] = dict(enumerate("twenty thirty forty fifty sixty seventy eighty ninety".split(), start=2))
SCALES: tuple[str, ...] = ("hundred", "thousand", "million")
NUMBER_WORDS: tuple[str, ...] = (*ONES, *TENS.values(), *SCALES)
SMALL_NUMBER_LIMIT = 10  # numbers up to this are written back in words; larger ones in digits
# word -> value of the small numbers, and the inversion: value -> word.
SMALL_NUMBERS: dict[str, int] = {ONES[n]: n for n in range(1, SMALL_NUMBER_LIMIT + 1)}
SMALL_NUMBER_WORDS: dict[int, str] = {n: w for w, n in SMALL_NUMBERS.items()}


def small_number(value: int | str) -> str:
    """How the robot writes a number back: a small one in words ("two"), any other as digits ("12")."""
    text = str(value)
    return SMALL_NUMBER_WORDS.get(int(text), text) if text.isdigit() else text


def number_in_words(n: int) -> str:
    """25 -> 'twenty five', for 0 <= n <= 100."""
    if not 0 <= n <= 100:
        raise ValueError(f"{n} is not a number from 0 to 100")
    if n == 100:
        return f"one {SCALES[0]}"
    if n < len(ONES):
        return ONES[n]
    tens, ones = divmod(n, 10)
    return TENS[tens] + ("" if ones == 0 else " " + ONES[ones])


# The robot's own words: what the person steers it by, never the name of a thing. nlu reads them
# (nlu/words.py takes these tables as they are); the world file refuses a label or synonym made of them, which
# could never be reached: "go to the stop" stops, "the wait" halts.
# Editing terms that flag a fresh-start correction (paper §3.3, pruned from Heeman and Allen), then the
# everyday variants people use: past tense ("I meant"), "make that", "rather", "scratch that" ...
EDITING_TERMS: tuple[str, ...] = (
    "no", "sorry", "i'm sorry", "wait", "excuse me", "oops", "i mean", "that is", "well", "actually", "i guess",
)
EVERYDAY_EDITING_TERMS: tuple[str, ...] = (
    "i meant", "i meant to say", "i mean to say", "i wanted", "i wanted to say", "make that", "rather", "or rather",
    "correction", "no wait", "wait no", "no no", "nope", "oh no", "my mistake", "my bad", "sorry i meant",
    "on second thought", "on second thoughts", "change of plan", "change that to", "let me rephrase", "i mean it",
    "hang on", "hold on", "whoops", "err no", "no sorry", "sorry no", "no actually", "actually no", "not quite",
    "i misspoke", "nah", "wait a second", "wait a minute", "wait a moment", "wait a sec", "hold on a second",
    "hang on a second", "hold on a sec", "one second", "just a second", "just a moment", "hold it",
    "let me correct myself", "let me correct that", "amend", "amendment", "change that", "correction to that",
    "correction to the previous command", "error on my part", "let me change that", "ooh or", "or maybe",
)
# Editing terms that, said alone, drop the goal instead of asking what to do instead.
CANCEL_TERMS: tuple[str, ...] = (
    "never mind", "nevermind", "cancel that", "scratch that", "strike that", "forget it", "forget that",
    "forget about it", "don't bother", "belay that", "don't do that", "don't do it", "do not do that",
    "ignore that", "disregard that", "never mind that", "cancel it", "cancel the last one", "scrap that",
    "scrap it", "forget what i said", "forget i said that", "forget i said anything", "cancel the last instruction",
    "abort", "abort that",
)
# Going on after a halt ("Wait." ... "Go on.").
RESUME_WORDS: tuple[str, ...] = (
    "go on", "continue", "carry on", "keep going", "resume", "as you were", "proceed", "go ahead", "okay go on",
    "you can go on", "that's fine go on", "keep on", "don't stop", "do not stop", "never mind go on", "keep at it",
)
STOP_VERBS: tuple[str, ...] = ("stop", "halt", "cancel", "freeze")  # "Stop.": halt now and drop every goal
# "instead" works like an editing term but also appears inside substitutions ("fries instead of grapes").
INSTEAD = "instead"
# Each of the robot's own words or phrases -> what it is to the robot, for the world file's messages.
OWN_WORDS: dict[str, str] = {
    **{w: "a word that stops the robot" for w in STOP_VERBS},
    **{w: "a word that resumes a halted task" for w in RESUME_WORDS},
    **{w: "a word that cancels an instruction" for w in CANCEL_TERMS},
    **{w: "a word that corrects an instruction" for w in (*EDITING_TERMS, *EVERYDAY_EDITING_TERMS, INSTEAD)},
}


def own_words_in(name: str) -> str | None:
    """The robot's own word or phrase inside `name` ("stop sign" -> "stop"), or None: a name holding one is
    read as steering the robot, not as the thing."""
    words = name.lower().split()
    for n in range(len(words), 0, -1):
        for i in range(len(words) - n + 1):
            if (said := " ".join(words[i:i + n])) in OWN_WORDS:
                return said
    return None
