"""The robot's fixed English: function words, editing terms, fillers and the verbs of each action frame."""

# Editing terms that flag a fresh-start correction (paper §3.3, pruned from Heeman and Allen).
EDITING_TERMS = (
    "no", "sorry", "i'm sorry", "wait", "excuse me", "oops",
    "i mean", "that is", "well", "actually", "i guess",
)
# Editing terms that also begin other phrases ("wait for me", "well done", "no thanks") get their own
# terminal so the grammar can tell the two uses apart.
OWN_TERMINAL = {"wait": "WAIT", "well": "WELL", "no": "NO"}
# "instead" works like an editing term but also appears inside substitutions ("fries instead of grapes").
INSTEAD = "instead"

FILLERS = ("uh", "um", "uhm", "er", "ah", "erm", "hmm", "uhh", "umm")

# Sequence words in teaching ("First, approach the Beta desk." "Then, grab the block.") carry no meaning here.
SEQUENCE_WORDS = ("first", "then", "next", "after that", "finally", "and then")

# Phrases that open and close teaching, forget a script, or edit one (paper §2.3, §3.4).
TEACHING_PHRASES = {
    "i will teach you how to": "TEACH", "i'll teach you how to": "TEACH", "let me teach you how to": "TEACH",
    "i will show you how to": "SHOW", "i'll show you how to": "SHOW", "let me show you how to": "SHOW",
    "that is how you": "TEACH_END", "that's how you": "TEACH_END", "this is how you": "TEACH_END",
    "forget how to": "FORGET",
    "when you": "WHEN_YOU",
    "replace": "REPLACE",
    "something": "SOMETHING",
}

# Nouns for every thing of a semantic type, as well as for its own kind: "a different tool".
GENERAL_NOUNS = {"tool": "tool"}

# phrase -> terminal name in grammar.lark
FUNCTION_WORDS = {
    "the": "DET", "a": "DET", "an": "DET",
    "to": "TO", "from": "FROM", "with": "WITH", "of": "OF", "on": "ON", "at": "AT", "for": "FOR",
    "up": "UP", "and": "AND",
    "please": "PLEASE",
    "it": "PRONOUN",
    # "the other one", "a different desk", "another block": not the one meant before (paper §6)
    "other": "OTHER", "different": "OTHER", "another": "OTHER",
    "one": "ONE",
    "me": "ME", "you": "YOU",
    "meal": "MEAL", "number": "NUMBER",
    "step": "STEP", "steps": "STEP", "unit": "STEP", "units": "STEP", "metre": "STEP", "metres": "STEP",
    "down": "DIRECTION", "left": "DIRECTION", "right": "DIRECTION",
    "done": "DONE", "thanks": "THANKS", "thank you": "THANKS",
    "good job": "GOOD", "great": "GOOD", "nice": "GOOD", "good": "GOOD",
    "is": "IS",
    "where": "WHERE", "what": "WHAT", "are": "ARE", "doing": "DOING",
}

NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10}
for _w in NUMBERS:
    if _w != "one":  # "one" stays ONE: it is also the anaphor ("the red one")
        FUNCTION_WORDS[_w] = "NUM"
for _d in range(1, 100):
    FUNCTION_WORDS[str(_d)] = "NUM"

# verb (or verb phrase) -> (frame terminal, action it names)
VERBS = {
    "go": ("V_GO", "goTo"), "drive": ("V_GO", "goTo"), "head": ("V_GO", "goTo"),
    "navigate": ("V_GO", "goTo"), "travel": ("V_GO", "goTo"), "walk": ("V_GO", "goTo"),
    "move": ("V_MOVE", "goTo"),
    "stop": ("V_STOP", "stop"), "halt": ("V_STOP", "stop"), "cancel": ("V_STOP", "stop"), "freeze": ("V_STOP", "stop"),
    "retrieve": ("V_RETRIEVE", "retrieveFrom"), "fetch": ("V_RETRIEVE", "retrieveFrom"),
    "pick": ("V_PICK", "graspObject"),
    "grab": ("V_GRASP", "graspObject"), "grasp": ("V_GRASP", "graspObject"), "take": ("V_GRASP", "graspObject"),
    "pass": ("V_GIVE", "graspObject"), "get": ("V_GIVE", "graspObject"), "hand": ("V_GIVE", "graspObject"),
    "give": ("V_GIVE", "graspObject"), "bring": ("V_GIVE", "graspObject"),
    "turn": ("V_TOOL", "turnWith"), "hit": ("V_TOOL", "hitWith"), "tighten": ("V_TOOL", "tightenWith"),
    "loosen": ("V_TOOL", "loosenWith"), "tap": ("V_TOOL", "hitWith"),
    "use": ("V_USE", "use"), "try": ("V_USE", "use"),
    "deliver": ("V_DELIVER", "deliver"), "make": ("V_DELIVER", "deliver"), "serve": ("V_DELIVER", "deliver"),
    "approach": ("V_APPROACH", "approach"),
}

# Directions on the map: (dx, dy) per step.
DIRECTIONS = {"up": (0, 1), "down": (0, -1), "left": (-1, 0), "right": (1, 0)}
