"""The robot's fixed English: function words, editing terms, fillers and the verbs of each action frame."""

# Editing terms that flag a fresh-start correction (paper §3.3, pruned from Heeman and Allen).
EDITING_TERMS = (
    "no", "sorry", "i'm sorry", "wait", "excuse me", "oops",
    "i mean", "that is", "well", "actually", "i guess",
)
# "instead" works like an editing term but also appears inside substitutions ("fries instead of grapes").
INSTEAD = "instead"

FILLERS = ("uh", "um", "uhm", "er", "ah", "erm", "hmm")

# word -> terminal name in grammar.lark
FUNCTION_WORDS = {
    "the": "DET", "a": "DET", "an": "DET",
    "to": "TO", "from": "FROM", "with": "WITH", "of": "OF", "on": "ON", "at": "AT",
    "please": "PLEASE",
    "it": "PRONOUN",
    "one": "ONE",
}

# verb -> frame (a terminal of grammar.lark); the frame fixes the argument structure.
VERBS = {
    "go": "V_GO", "drive": "V_GO", "head": "V_GO", "navigate": "V_GO", "travel": "V_GO",
    "stop": "V_STOP", "halt": "V_STOP", "cancel": "V_STOP", "freeze": "V_STOP",
}

# frame -> the action it names, and the semantic type of each argument slot in order.
FRAME_ACTIONS = {
    "V_GO": ("goTo", ("location",)),
}

# Kind nouns whose things are places the robot can be at.
LOCATION_KINDS = ("desk", "table", "place", "bin", "station", "room")
