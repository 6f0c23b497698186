"""Lines with words the robot does not need, or said in telegraphic form, or with everyday verbs for its actions, in
six worlds and several personas: commands checked by the facts after them, lessons by the steps they learn. Other
wordings than the development sets'; one reading serves both (tests/repl/test_lenient_lines.py)."""
from __future__ import annotations

from tests.repl.step_lines import ARM, Command, Lesson, f, fetch

ON, HOLDING, AT = "on", "holding", "at"

COMMANDS: tuple[Command, ...] = (
    # words that fill no slot, left out when every slot is still grounded
    Command("office", "chatty", "go to the Beta desk at once, quick as a flash", holds=(f(AT, "robot", "beta_desk"),)),
    Command("office", "teenager", "grab the red block real fast lol", holds=(f(HOLDING, "robot", "red_block"),)),
    Command("building", "engineer", "Head to the exit sign at maximum velocity.", holds=(f(AT, "robot", "exit_sign"),)),
    Command("building", "nurse", "Go to the potted plant by the window, please.", holds=(f(AT, "robot", "plant"),)),
    Command("kitchen", "grandparent", "Put the grapes on the plate for my little grandson.",
            holds=(f(ON, "grapes", "plate"),)),
    Command("map", "child", "go to the farm to see the cows", holds=(f(AT, "robot", "farm"),)),
    Command("tools", "engineer", "Hit the bolt with the hammer one more time this afternoon.",
            holds=(f("hit", "bolt", "hammer"),)),
    Command("blocks", "non-native", "Put the red box on the blue table this morning.",
            holds=(f(ON, "red_box", "blue_table"),)),
    # chat spellings of function words
    Command("tools", "teenager", "tighten the bolt w the wrench pls", holds=(f("tightened", "bolt", "wrench"),)),
    Command("office", "teenager", "go 2 the alpha desk n grab the red block", holds=(f(HOLDING, "robot", "red_block"),)),
    Command("blocks", "teenager", "can u put the green box on the white table plz",
            holds=(f(ON, "green_box", "white_table"),)),
    # telegraphic: a thing and a place, several things, the thing left out, no article
    Command("kitchen", "nurse", "Peaches on the plate, then cereal.",
            holds=(f(ON, "peaches", "plate"), f(ON, "cereal", "plate"))),
    Command("kitchen", "non-native", "put soda and fries on the plate",
            holds=(f(ON, "soda", "plate"), f(ON, "fries", "plate"))),
    Command("blocks", "engineer", "Blue box on the white table.", holds=(f(ON, "blue_box", "white_table"),)),
    Command("blocks", "non-native", "take yellow arch block, put on blue table",
            holds=(f(ON, "yellow_arch_block", "blue_table"),)),
    Command("office", "nurse", "Put down on the Beta desk.", holds=(f(ON, "red_block", "beta_desk"),),
            before=("Pick up the red block.",), ready=(f(HOLDING, "robot", "red_block"),)),
    Command("kitchen", "non-native", "Give me milk.", holds=(f(HOLDING, "robot", "milk"),)),
    Command("map", "engineer", "Lake, then mountain, then bridge.", holds=(f(AT, "robot", "bridge"),)),
    # everyday verbs for the robot's actions
    Command("tools", "child", "smack the bolt with the mallet", holds=(f("hit", "bolt", "mallet"),)),
    Command("tools", "grandparent", "Make the bolt nice and tight with the wrench, dear.",
            holds=(f("tightened", "bolt", "wrench"),)),
    Command("tools", "engineer", "Make the bolt loose with the pliers.", holds=(f("loosened", "bolt", "pliers"),)),
    Command("office", "chatty", "Go on over to the Alpha desk for me.", holds=(f(AT, "robot", "alpha_desk"),)),
    Command("building", "grandparent", "Drive on over to the orange cone.", holds=(f(AT, "robot", "cone"),)),
    Command("blocks", "teenager", "go get the purple long block", holds=(f(HOLDING, "robot", "purple_long_block"),)),
    Command("blocks", "chatty", "Carry the red box over to the blue table and set it down.",
            holds=(f(ON, "red_box", "blue_table"),), absent=(f(HOLDING, "robot", "red_box"),)),
    Command("office", "child", "grab the blue block and drop it off at the alpha desk",
            holds=(f(ON, "blue_block", "alpha_desk"),)),
    Command("kitchen", "nurse", "Take the chicken from the chicken bin and put on the plate.",
            holds=(f(ON, "chicken", "plate"),)),
    Command("office", "chatty", "Hold it up really high!", holds=(ARM, f(HOLDING, "robot", "red_block")),
            before=("Pick up the red block.",), ready=(f(HOLDING, "robot", "red_block"),)),
)

# an unknown word that would change which thing is meant is still asked about
ASKED: tuple[tuple[str, str, str], ...] = (
    ("office", "Go to the shiny desk.", "I don't know the word 'shiny'."),
    ("blocks", "Pick up the wobbly box.", "I don't know the word 'wobbly'."),
    # a place the world has not is asked about as one (nlu/unknown_things.py)
    ("kitchen", "Put the milk on the sprocket.", "I don't know a 'sprocket' here. Where should I put it?"),
)

LESSONS: tuple[Lesson, ...] = (
    Lesson("kitchen", "grandparent", ("Soda on the plate first, dear.", "Then chicken and peaches on the plate."),
           (*fetch("soda"), *fetch("chicken"), *fetch("peaches")),
           holds=(f(ON, "soda", "plate"), f(ON, "chicken", "plate"), f(ON, "peaches", "plate"))),
    Lesson("kitchen", "non-native", ("You put milk on the plate.", "After, cereal on plate."),
           (*fetch("milk"), *fetch("cereal")), holds=(f(ON, "milk", "plate"), f(ON, "cereal", "plate"))),
    Lesson("building", "nurse", ("Kitchen doorway, then the potted plant.",), ("goTo(kitchen_doorway)", "goTo(plant)"),
           holds=(f(AT, "robot", "plant"),)),
    Lesson("building", "teenager", ("go all the way to the exit sign super duper fast", "then head on over to the cone"),
           ("goTo(exit_sign)", "goTo(cone)"), holds=(f(AT, "robot", "cone"),)),
    Lesson("tools", "teenager", ("grab the hammer", "bonk the bolt w it"), ("goTo(bench)", "graspObject(hammer)", "hitWith(bolt,hammer)"),
           holds=(f("hit", "bolt", "hammer"),)),
    Lesson("tools", "engineer", ("Pick up the wrench.", "Make the bolt tight with it."),
           ("goTo(bench)", "graspObject(wrench)", "tightenWith(bolt,wrench)"), holds=(f("tightened", "bolt", "wrench"),)),
    Lesson("blocks", "non-native", ("Take green box.", "Place on white table."),
           ("goTo(blue_table)", "graspObject(green_box)", "goTo(white_table)", "placeObject(green_box,white_table)"), holds=(f(ON, "green_box", "white_table"),)),
    Lesson("blocks", "chatty", ("go grab the orange star one", "then carry it over to the white table and set it down"),
           ("goTo(blue_table)", "graspObject(orange_star_block)", "goTo(white_table)",
            "placeObject(orange_star_block,white_table)"),
           holds=(f(ON, "orange_star_block", "white_table"),)),
    Lesson("office", "child", ("pick up the red block", "hold it up super high with ur arm"),
           ("goTo(alpha_desk)", "graspObject(red_block)", "raiseArm()"), holds=(ARM,)),
    Lesson("map", "grandparent", ("First we go to the lake to feed the ducks.", "Then up one more."),
           ("goTo(lake)", "move(up,1)")),
    Lesson("tools", "chatty", ("Pick up the screwdriver.", "Give the bolt a quick twist w it, easy peasy."),
           ("goTo(bench)", "graspObject(screwdriver)", "turnWith(bolt,screwdriver)"), holds=(f("turned", "bolt", "screwdriver"),)),
    Lesson("office", "nurse", ("Take the blue block from the Beta desk.", "Put on the Alpha desk this time."),
           ("retrieveFrom(blue_block,beta_desk)", "goTo(alpha_desk)", "placeObject(blue_block,alpha_desk)"),
           holds=(f(ON, "blue_block", "alpha_desk"),)),
)
