"""Step and command lines as people say them, in six worlds and several personas, each with what a listener expects.

Written before reading nlu/, from the worlds' files only: a command is checked by the facts after it (and what
was said before it), a lesson by the steps it learns and the facts after them."""
from __future__ import annotations

from dataclasses import dataclass, field

Fact = tuple[str, ...]


@dataclass(frozen=True)
class Command:
    """An instruction outside a lesson: after `before` and `line` are done, `holds` hold and `absent` do not."""

    world: str
    persona: str
    line: str
    holds: tuple[Fact, ...] = ()
    absent: tuple[Fact, ...] = ()
    before: tuple[str, ...] = ()
    ready: tuple[Fact, ...] = ()  # what `before` must leave, so that a fact `line` should remove was there


@dataclass(frozen=True)
class Lesson:
    """Step lines of a lesson with no arguments: the lesson learns `steps`, and its use afterwards leaves `holds`."""

    world: str
    persona: str
    lines: tuple[str, ...]
    steps: tuple[str, ...]
    holds: tuple[Fact, ...] = field(default=())


def f(*words: str) -> Fact:
    return tuple(words)


ARM = f("arm-up", "robot")


def fetch(food: str) -> tuple[str, ...]:
    """The steps of putting a food from its bin on the plate, as the planner makes them."""
    return (f"goTo({food}_bin)", f"graspObject({food})", "goTo(plate)", f"placeObject({food},plate)")

COMMANDS: tuple[Command, ...] = (
    # office: red block on the Alpha desk, blue block on the Beta desk
    Command("office", "engineer", "Raise your arm.", holds=(ARM,)),
    Command("office", "grandparent", "Could you lift your arm up high for me, dear?", holds=(ARM,)),
    Command("office", "child", "put your arm down", absent=(ARM,), before=("raise your arm",), ready=(ARM,)),
    Command("office", "teenager", "arm down", absent=(ARM,), before=("put your arm up",), ready=(ARM,)),
    Command("office", "non-native", "pick up the red block and raise your arm so I can see it",
            holds=(f("holding", "robot", "red_block"), ARM)),
    Command("office", "nurse", "Put the red block on the Beta desk and the blue block on the Alpha desk.",
            holds=(f("on", "red_block", "beta_desk"), f("on", "blue_block", "alpha_desk"))),
    Command("office", "grandparent", "Pop the blue block over on the Alpha desk, would you?",
            holds=(f("on", "blue_block", "alpha_desk"),)),
    Command("office", "teenager", "stick the red block on the beta desk", holds=(f("on", "red_block", "beta_desk"),)),
    Command("office", "non-native", "Take the red block and put him on the Beta desk.",
            holds=(f("on", "red_block", "beta_desk"),)),
    Command("office", "engineer", "Go all the way to the Beta desk.", holds=(f("at", "robot", "beta_desk"),)),
    # blocks
    Command("blocks", "engineer", "Put the red square block on the blue table, then the yellow arch block.",
            holds=(f("on", "red_square_block", "blue_table"), f("on", "yellow_arch_block", "blue_table"))),
    Command("blocks", "child", "put the green triangle block on the blue table and the orange star block on the white table",
            holds=(f("on", "green_triangle_block", "blue_table"), f("on", "orange_star_block", "white_table"))),
    Command("blocks", "grandparent", "Set the purple block down on the white table, please.",
            holds=(f("on", "purple_long_block", "white_table"),)),
    Command("blocks", "teenager", "chuck the blue box on the white table", holds=(f("on", "blue_box", "white_table"),)),
    Command("blocks", "non-native", "Take the red box off the white table.", holds=(f("holding", "robot", "red_box"),)),
    Command("blocks", "nurse", "The green box goes on the white table.", holds=(f("on", "green_box", "white_table"),)),
    Command("blocks", "grandparent", "And the purple block goes on the white table too.",
            holds=(f("on", "purple_long_block", "white_table"), f("on", "orange_star_block", "white_table")),
            before=("Put the orange star block on the white table.",)),
    Command("blocks", "non-native", "Grab the red square block and hold it there.",
            holds=(f("holding", "robot", "red_square_block"),)),
    # kitchen
    Command("kitchen", "nurse", "Put the fries on the plate and then the grapes.",
            holds=(f("on", "fries", "plate"), f("on", "grapes", "plate"))),
    Command("kitchen", "grandparent", "Pick up the fries and put them on the plate.", holds=(f("on", "fries", "plate"),)),
    Command("kitchen", "non-native", "Take the chicken and put her on the plate.", holds=(f("on", "chicken", "plate"),)),
    Command("kitchen", "teenager", "the cereal goes on the plate too",
            holds=(f("on", "cereal", "plate"), f("on", "milk", "plate")), before=("Put the milk on the plate.",)),
    Command("kitchen", "child", "take the soda off the plate", holds=(f("on", "soda", "soda_bin"),),  # back in its bin (issue 26)
            before=("Put the soda on the plate.",), ready=(f("on", "soda", "plate"),)),
    Command("kitchen", "grandparent", "Pop the peanut butter on the plate, nice and gentle.",
            holds=(f("on", "peanut_butter", "plate"),)),
    Command("kitchen", "teenager", "grab the orange juice, then stick it on the plate",
            holds=(f("on", "orange_juice", "plate"),)),
    Command("kitchen", "non-native", "Lift your arm.", holds=(ARM,)),
    # tools: bolt and tools on the workbench
    Command("tools", "engineer", "Pick up the hammer, then hit the bolt with it.", holds=(f("hit", "bolt", "hammer"),)),
    Command("tools", "grandparent", "Pick up the hammer and give the bolt a good hit with it.",
            holds=(f("hit", "bolt", "hammer"),)),
    Command("tools", "non-native", "With the wrench you tighten the bolt.", holds=(f("tightened", "bolt", "wrench"),)),
    Command("tools", "teenager", "hit the bolt with it, good and hard", holds=(f("hit", "bolt", "mallet"),),
            before=("Pick up the mallet.",), ready=(f("holding", "robot", "mallet"),)),
    Command("tools", "child", "bang bang! hit the bolt with the hammer!", holds=(f("hit", "bolt", "hammer"),)),
    Command("tools", "nurse", "Pick up the pliers, turn the bolt with them, and then put them back down on the bench.",
            holds=(f("turned", "bolt", "pliers"), f("on", "pliers", "bench"))),
    Command("tools", "grandparent", "Pick up the screwdriver and loosen the bolt with it, nice and gentle.",
            holds=(f("loosened", "bolt", "screwdriver"),)),
    Command("tools", "non-native", "Take the pliers, then tighten the bolt with them.",
            holds=(f("tightened", "bolt", "pliers"),)),
    # map
    Command("map", "teenager", "go to the lake, then the forest", holds=(f("at", "robot", "forest"),)),
    Command("map", "grandparent", "Go to the city and then you go to the farm.", holds=(f("at", "robot", "farm"),)),
    Command("map", "child", "go all the way to the mountain!", holds=(f("at", "robot", "mountain"),)),
    # building
    # "the kitchen" here asks "the kitchen doorway or the kitchen table?" (rooms are grounded so; not this part)
    Command("building", "engineer", "Go to the potted plant, and then you go to the kitchen table.",
            holds=(f("at", "robot", "kitchen_table"),)),
    Command("building", "grandparent", "Come back out to the office doorway, dear.",
            holds=(f("at", "robot", "office_doorway"),)),
    Command("building", "teenager", "go to the exit sign, the cone, then the potted plant",
            holds=(f("at", "robot", "plant"),)),
    Command("building", "non-native", "Go to the lab doorway, then to the filing cabinet.",
            holds=(f("at", "robot", "filing_cabinet"),)),
)

LESSONS: tuple[Lesson, ...] = (
    Lesson("office", "engineer", ("Pick up the red block.", "Go to the Beta desk and put it down there."),
           ("goTo(alpha_desk)", "graspObject(red_block)", "goTo(beta_desk)", "placeObject(red_block,beta_desk)"),
           holds=(f("on", "red_block", "beta_desk"),)),
    Lesson("office", "child", ("first you pick up the blue block and you put it on the Alpha desk",),
           ("goTo(beta_desk)", "graspObject(blue_block)", "goTo(alpha_desk)", "placeObject(blue_block,alpha_desk)"), holds=(f("on", "blue_block", "alpha_desk"),)),
    Lesson("office", "nurse", ("Lift up the arm.", "Then lower your arm."), ("raiseArm()", "lowerArm()")),
    Lesson("office", "non-native", ("Pick up the red block and raise the arm.", "Lower the arm and put him on the Beta desk."),
           ("goTo(alpha_desk)", "graspObject(red_block)", "raiseArm()", "lowerArm()", "goTo(beta_desk)",
            "placeObject(red_block,beta_desk)"),
           holds=(f("on", "red_block", "beta_desk"),)),
    Lesson("blocks", "engineer",
           ("Pick up the arch block, put it on the blue table, pick up the star block, put it on the white table.",),
           ("goTo(white_table)", "graspObject(yellow_arch_block)", "goTo(blue_table)", "placeObject(yellow_arch_block,blue_table)",
            "graspObject(orange_star_block)", "goTo(white_table)", "placeObject(orange_star_block,white_table)"),
           holds=(f("on", "yellow_arch_block", "blue_table"), f("on", "orange_star_block", "white_table"))),
    Lesson("blocks", "child", ("pick up the round block", "put it on the blue table", "then raise your arm"),
           ("goTo(white_table)", "graspObject(blue_round_block)", "goTo(blue_table)", "placeObject(blue_round_block,blue_table)",
            "raiseArm()"),
           holds=(f("on", "blue_round_block", "blue_table"), ARM)),
    Lesson("kitchen", "engineer", ("Put the peaches on the plate, the cereal on the plate, and the milk on the plate.",),
           (*fetch("peaches"), *fetch("cereal"), *fetch("milk")),
           holds=(f("on", "peaches", "plate"), f("on", "cereal", "plate"), f("on", "milk", "plate"))),
    Lesson("kitchen", "nurse", ("Put the grapes on the plate and then the fries.",),
           (*fetch("grapes"), *fetch("fries")),
           holds=(f("on", "grapes", "plate"), f("on", "fries", "plate"))),
    Lesson("kitchen", "grandparent", ("Pick up the grapes.", "Now put them on the plate."),
           fetch("grapes"), holds=(f("on", "grapes", "plate"),)),
    Lesson("tools", "engineer", ("Pick up the socket, turn the bolt with it, then put it back on the workbench.",),
           ("goTo(bench)", "graspObject(socket)", "turnWith(bolt,socket)", "placeObject(socket,bench)"),
           holds=(f("turned", "bolt", "socket"), f("on", "socket", "bench"))),
    Lesson("tools", "teenager", ("grab the hammer", "hit the bolt with it", "put it down on the bench"),
           ("goTo(bench)", "graspObject(hammer)", "hitWith(bolt,hammer)", "placeObject(hammer,bench)"),
           holds=(f("hit", "bolt", "hammer"), f("on", "hammer", "bench"))),
    Lesson("map", "engineer", ("Go to the bridge, then the mountain, then the lake.",),
           ("goTo(bridge)", "goTo(mountain)", "goTo(lake)"), holds=(f("at", "robot", "lake"),)),
    Lesson("map", "non-native", ("First you go to the farm.", "After that you go to the city."),
           ("goTo(farm)", "goTo(city)"), holds=(f("at", "robot", "city"),)),
    Lesson("building", "nurse", ("Go to the exit sign.", "At the end you go to the front door."),
           ("goTo(exit_sign)", "goTo(front_door)"), holds=(f("at", "robot", "front_door"),)),
    Lesson("building", "child", ("go to the potted plant and then the office chair", "after that you go to the filing cabinet"),
           ("goTo(plant)", "goTo(office_chair)", "goTo(filing_cabinet)"), holds=(f("at", "robot", "filing_cabinet"),)),
)

# Other wordings, written after the code (so not blind): the same phenomena said otherwise.
MORE_COMMANDS: tuple[Command, ...] = (
    Command("office", "child", "hoist your arm up in the air", holds=(ARM,)),
    Command("office", "nurse", "get your arm down", absent=(ARM,), before=("raise the arm",), ready=(ARM,)),
    Command("office", "grandparent", "Kindly bring the red block to the Beta desk and then lift your arm.",
            holds=(f("on", "red_block", "beta_desk"), ARM)),
    Command("blocks", "teenager", "plonk the star block onto the white table",
            holds=(f("on", "orange_star_block", "white_table"),)),
    Command("blocks", "engineer", "put the red box on the blue table, the green box on the white table",
            holds=(f("on", "red_box", "blue_table"), f("on", "green_box", "white_table"))),
    Command("kitchen", "teenager", "grab the grapes, stick them on the plate, then raise your arm",
            holds=(f("on", "grapes", "plate"), ARM)),
    Command("kitchen", "non-native", "Pick up the soda and put her down on the plate, thank you",
            holds=(f("on", "soda", "plate"),)),
    Command("tools", "engineer", "take the wrench and give the bolt a quick tighten with it",
            holds=(f("tightened", "bolt", "wrench"),)),
    Command("tools", "teenager", "with the mallet, you hit the bolt, good and hard", holds=(f("hit", "bolt", "mallet"),)),
    Command("tools", "child", "pick up the hammer, whack the bolt with it, then put it back on the workbench",
            holds=(f("hit", "bolt", "hammer"), f("on", "hammer", "bench"))),
    Command("map", "nurse", "go to the farm, the bridge, and then the city", holds=(f("at", "robot", "city"),)),
    Command("building", "grandparent", "head all the way over to the front door", holds=(f("at", "robot", "front_door"),)),
    Command("building", "non-native", "go to the exit sign and after that you go to the blue sofa",
            holds=(f("at", "robot", "sofa"),)),
)
