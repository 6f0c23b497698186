"""The robot's fixed English: function words, editing terms, fillers and the verbs of each action frame."""
from typing import Literal

from sim2d.catalog import (  # noqa: F401  the robot's own words are nlu's too: one table
    CANCEL_TERMS, EDITING_TERMS, EVERYDAY_EDITING_TERMS, GRID_WORDS, HEADING_WORDS, INSTEAD, RESUME_WORDS, SMALL_NUMBERS,
    STOP_VERBS, TOOL_USES,
)
from nlu.colloquial_words import COLLOQUIAL_FORMS
from nlu.request_leads import REQUEST_LEADS

# Editing terms, everyday editing terms and cancel terms: the robot's own words, sim2d/catalog.py's tables.
# "I said X but I meant Y": what follows "I said" up to the next editing term is the part replaced.
SAID_TERMS = ("i said", "i told you", "i asked for", "i asked you to")
# Contrast: "not the Beta desk, the Alpha desk" / "the Alpha desk, not the Beta desk".
NOT_WORDS = ("not", "rather than")
BUT_WORDS = ("but",)
# A negative command names what not to do: "don't hit it".
DONT_WORDS = ("don't", "do not", "dont", "never")
# Editing terms that also begin other phrases ("wait for me", "well done", "no thanks") get their own
# terminal so the grammar can tell the two uses apart.
OWN_TERMINAL = {"wait": "WAIT", "well": "WELL", "no": "NO"}

# The terminals of the words that edit what was said, by what each does: the one table the parser, the
# repair, the interrupt check and the talk check draw their sets from (`editing_kinds`).
EditingRole = Literal["term", "instead", "cancel", "rejects"]
EDITING_KINDS: dict[str, EditingRole] = {
    "EDIT": "term", **{kind: "term" for kind in OWN_TERMINAL.values()},  # an editing term (§3.3)
    "INSTEAD": "instead",  # works like one, also inside substitutions
    "CANCEL": "cancel",  # drops the goal
    "NOT": "rejects", "DONT": "rejects", "SAID": "rejects",  # name what is rejected: "not the Beta desk"
}


def editing_kinds(*roles: EditingRole) -> tuple[str, ...]:
    """The terminals of editing words of these roles, in the table's order."""
    return tuple(kind for kind, role in EDITING_KINDS.items() if role in roles)


# Editing terms and the words that work like them, at an utterance's edge: "actually ...", "... instead".
EDIT_KINDS = editing_kinds("term", "instead", "cancel")

FILLERS = ("uh", "um", "uhm", "er", "ah", "erm", "hmm", "uhh", "umm", "mm", "eh", "oh", "ooh", "aha", "uh huh")

# Words around an instruction that carry no meaning of it: requests, politeness, calling the robot,
# hedges and adverbs of manner. They are skipped wherever they stand, and `:why` lists them.
SKIP_WORDS = (
    "could you", "can you", "would you", "will you", "could you please", "can you please", "would you please",
    "would you mind", "do you mind", "please", "pls", "plz", "kindly", "robot", "hey robot", "hey", "ok robot",
    "okay robot", "i'd like you to", "i would like you to", "i want you to", "i need you to", "i'd like",
    "i would like", "i want", "i need", "let's", "let us", "go ahead and", "now", "right now", "okay so", "ok so",
    "okay", "ok", "alright", "all right", "so", "just", "quickly", "slowly", "carefully", "gently", "again",
    "for me", "over", "please do", "if you can", "if you could", "if you would", "thank you please", "buddy",
    "then please", "also", "maybe", "perhaps", "you should", "you can", "you could", "try to", "i think",
    "shaped", "right away", "once", "that's right", "that is right", "exactly", "correct", "yes", "yeah", "yep",
    "sure", "sounds good", "cool", "perfect", "real quick", "as well", "too", "yourself",
) + REQUEST_LEADS
# Questions open with these: one not understood is answered shortly, never taken for a correction.
QUESTION_OPENERS = ("are", "is", "how", "where", "what", "when", "why", "who", "which", "do", "does", "did", "have",
                    "has", "am", "was", "were", "isn't", "aren't")
# Other forms of the world's descriptors: "the triangular block" is the triangle block.
WORD_FORMS = {"triangular": "triangle", "circular": "round", "rounded": "round", "arched": "arch",
              "squared": "square", "starred": "star", "longer": "long", "grey": "gray", "gray": "grey",
              "colour": "color", "color": "colour"}
# Nouns for any thing, standing for the head noun of the slot they fill, as "one" does: "the arch piece".
GENERIC_NOUNS = ("piece", "thing", "object", "item", "pieces", "things", "ones")
# Ordinals name meals ("the second meal"): read as "meal 2".
ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
            "ninth": 9, "tenth": 10}
# Words taken only where the world does not use them otherwise: "square" is a unit on the map and a shape
# among the blocks.
FALLBACK_WORDS = {"square": "STEP", "squares": "STEP", "space": "STEP", "spaces": "STEP", "block": "STEP",
                  "blocks": "STEP"}

from nlu.talk_words import SMALL_TALK, TALK_ACK, TALK_WORDS  # noqa: E402,F401  (small talk has its own table)

# Sequence words in teaching ("First, approach the Beta desk." "Then, grab the block.") carry no meaning here.
SEQUENCE_WORDS = ("first", "finally", "first of all", "to start", "lastly")

# Phrases that open and close teaching, forget a script, or edit one (paper §2.3, §3.4).
TEACHING_PHRASES = {
    "i will teach you how to": "TEACH", "i'll teach you how to": "TEACH", "let me teach you how to": "TEACH",
    "i will show you how to": "SHOW", "i'll show you how to": "SHOW", "let me show you how to": "SHOW",
    # More of people's openings of a lesson (nlu/lessons.py reads them, with the frames in LESSON_OPENINGS).
    **{phrase: kind for kind, phrases in (("TEACH", ("i'll teach you to", "i will teach you to",
                                                     "let me teach you to")),) for phrase in phrases},
    "that is how you": "TEACH_END", "that's how you": "TEACH_END", "this is how you": "TEACH_END",
    "forget how to": "FORGET",
    "what have i taught you": "LESSONS", "what did i teach you": "LESSONS", "what do you know how to do": "LESSONS",
    "what have you learned": "LESSONS", "what have you learnt": "LESSONS",
    "when you": "WHEN_YOU",
    "replace": "REPLACE",
    "something": "SOMETHING",
}

# Nouns for every thing of a semantic type, as well as for its own kind: "a different tool".
GENERAL_NOUNS = {"tool": "tool"}

# phrase -> terminal name in grammar.lark
FUNCTION_WORDS = {
    "the": "DET", "a": "DET", "an": "DET",
    "this": "DET", "that": "DET", "these": "DET", "those": "DET",
    "to": "TO", "into": "TO", "towards": "TO", "toward": "TO", "from": "FROM", "off": "FROM", "out of": "FROM",
    "with": "WITH", "using": "WITH", "by using": "WITH", "with the help of": "WITH", "of": "OF",
    "on": "ON", "onto": "ON", "on top of": "ON", "in": "ON", "at": "AT", "for": "FOR",
    "up": "UP", "down": "DOWN", "and": "AND", "then": "THEN", "and then": "THEN", "after that": "THEN",
    "afterwards": "THEN", "next": "THEN",
    "it": "PRONOUN",
    # "the other one", "a different desk", "another block": not the one meant before (paper §6)
    "other": "OTHER", "different": "OTHER", "another": "OTHER",
    "one": "ONE", **{w: "GENERIC" for w in GENERIC_NOUNS},
    "me": "ME", "you": "YOU",
    "meal": "MEAL", "number": "NUMBER",
    "step": "STEP", "steps": "STEP", "unit": "STEP", "units": "STEP", "metre": "STEP", "metres": "STEP",
    "meter": "STEP", "meters": "STEP", "cell": "STEP", "cells": "STEP",
    # The grid's directions, and their compass words ("north" is up); "up" and "down" are their own terminals, as
    # particles too ("pick up", "put it down").
    **{w: "DIRECTION" for w in GRID_WORDS if w not in ("up", "down")},
    "done": "DONE", "thanks": "THANKS", "thank you": "THANKS",
    "good job": "GOOD", "great": "GOOD", "nice": "GOOD", "good": "GOOD",
    "is": "IS",
    "where": "WHERE", "what": "WHAT", "are": "ARE", "doing": "DOING",
}

# Number words are read by text2num (nlu/numbers.py) into digits before tagging; these names are only
# how the robot writes small numbers back in words ("meal number two"): the catalog's.
NUMBERS = SMALL_NUMBERS
# Digits are NUM whatever their size; these are listed so the speech grammar can say them.
for _d in range(0, 101):
    FUNCTION_WORDS[str(_d)] = "NUM"

# The words said to stop the robot: the parser reads them (VERBS), the speech grammar listens for them and
# the stop spotter (repl/speech/stops.py) listens for them alone in every utterance. ("cancel" stops too
# when typed, but "cancel that" is a cancel, so it is not spotted.)
STOP_WORDS = tuple(w for w in STOP_VERBS if w != "cancel")

# verb (or verb phrase) -> (frame terminal, action it names)
VERBS = {
    "go": ("V_GO", "goTo"), "drive": ("V_GO", "goTo"), "head": ("V_GO", "goTo"), "come": ("V_GO", "goTo"),
    "get going": ("V_GO", "goTo"), "roll": ("V_GO", "goTo"), "return": ("V_GO", "goTo"),
    "head for": ("V_GO", "goTo"), "make for": ("V_GO", "goTo"), "make your way to": ("V_GO", "goTo"),
    "go for": ("V_GO", "goTo"), "run to": ("V_GO", "goTo"), "proceed to": ("V_GO", "goTo"),
    "navigate": ("V_GO", "goTo"), "travel": ("V_GO", "goTo"), "walk": ("V_GO", "goTo"),
    "move": ("V_MOVE", "goTo"),
    **{v: ("V_STOP", "stop") for v in STOP_VERBS},
    "retrieve": ("V_RETRIEVE", "retrieveFrom"), "fetch": ("V_RETRIEVE", "retrieveFrom"),
    "pick": ("V_PICK", "graspObject"),
    "grab": ("V_GRASP", "graspObject"), "grasp": ("V_GRASP", "graspObject"), "take": ("V_GRASP", "graspObject"),
    "collect": ("V_GRASP", "graspObject"), "lift": ("V_GRASP", "graspObject"), "hold": ("V_GRASP", "graspObject"),
    "seize": ("V_GRASP", "graspObject"), "carry": ("V_GRASP", "graspObject"), "pick out": ("V_GRASP", "graspObject"),
    "pass": ("V_GIVE", "graspObject"), "get": ("V_GIVE", "graspObject"), "hand": ("V_GIVE", "graspObject"),
    "give": ("V_GIVE", "graspObject"), "bring": ("V_GIVE", "graspObject"), "hand over": ("V_GIVE", "graspObject"),
    # Putting down: "put the block on the Beta desk", "put it down".
    "put": ("V_PUT", "placeObject"), "place": ("V_PUT", "placeObject"), "set": ("V_PUT", "placeObject"),
    "drop": ("V_PUT", "placeObject"), "leave": ("V_PUT", "placeObject"), "lay": ("V_PUT", "placeObject"),
    "release": ("V_PUT", "placeObject"), "let go of": ("V_PUT", "placeObject"), "deposit": ("V_PUT", "placeObject"),
    # Tool uses, from the catalog: each one's own verb, then the others ("whack", "hammer in").
    **{u.verb: ("V_TOOL", u.action) for u in TOOL_USES},
    **{v: ("V_TOOL", u.action) for u in TOOL_USES for v in u.other_verbs},
    "use": ("V_USE", "use"), "try": ("V_USE", "use"), "go with": ("V_USE", "use"),
    # Changing a meal's food: "swap the grapes for fries" (the old food first).
    "swap": ("V_SWAP", "deliver"), "switch": ("V_SWAP", "deliver"), "exchange": ("V_SWAP", "deliver"),
    "change": ("V_SWAP", "deliver"), "substitute": ("V_SWAP", "deliver"), "trade": ("V_SWAP", "deliver"),
    "deliver": ("V_DELIVER", "deliver"), "make": ("V_DELIVER", "deliver"), "serve": ("V_DELIVER", "deliver"),
    "prepare": ("V_DELIVER", "deliver"), "cook": ("V_DELIVER", "deliver"), "fix": ("V_DELIVER", "deliver"),
    "approach": ("V_APPROACH", "approach"),
}
VERBS.update({said: VERBS[meant] for said, meant in COLLOQUIAL_FORMS.items() if said not in VERBS})  # "yeet", "snag"

# Moving by distance and heading where the world is continuous (no grid): one table each, which the lexicon,
# the grammar's terminals and the planner's steps all read.
COMPASS = HEADING_WORDS  # word -> compass bearing in degrees, 0 = north (up in every picture), 90 = east
UNITS = {  # word -> metres
    "foot": 0.3048, "feet": 0.3048, "ft": 0.3048, "yard": 0.9144, "yards": 0.9144, "inch": 0.0254,
    "inches": 0.0254, "metre": 1.0, "metres": 1.0, "meter": 1.0, "meters": 1.0, "m": 1.0,
    "centimetre": 0.01, "centimetres": 0.01, "centimeter": 0.01, "centimeters": 0.01, "cm": 0.01,
}
SENSES = {"forward": 1, "forwards": 1, "ahead": 1, "straight": 1, "straight ahead": 1, "back": -1,
          "backward": -1, "backwards": -1, "in reverse": -1}
DEGREE_WORDS = ("degree", "degrees", "deg")
# Words of motion heard only where the world is continuous: "turn" names a tool use elsewhere too.
MOTION_WORDS = {
    "turn": "V_TURN", "rotate": "V_TURN", "pivot": "V_TURN", "spin": "V_TURN", "swing": "V_TURN",
    "face": "V_FACE", "look": "V_FACE", "point": "V_FACE", "head": "V_FACE",
    "back up": "V_BACKUP", "reverse": "V_BACKUP", "back off": "V_BACKUP",
    "through": "THROUGH", "thru": "THROUGH", "around": "AROUND", "round": "AROUND", "your": "DET",
    "take a picture": "V_PICTURE", "take a photo": "V_PICTURE", "take a photograph": "V_PICTURE",
    "snap a picture": "V_PICTURE", "take a snapshot": "V_PICTURE", "take a pic": "V_PICTURE",
    "photograph": "V_PICTURE", "snap a photo": "V_PICTURE",
    **{w: "COMPASS" for w in COMPASS}, **{w: "UNIT" for w in UNITS}, **{w: "SENSE" for w in SENSES},
    **{w: "DEG" for w in DEGREE_WORDS},
}

# A verb taught at run time is tagged with this terminal; the lexicon's table of them is made from the scripts
# taught (nlu/taught.py), so the grammar, the speech grammar and the completion know one as soon as it is learnt.
TAUGHT_KIND = "V_TAUGHT"

# -- lessons in people's words (nlu/lessons.py) ------------------------------------------------------------
# How a lesson opens, longest first where one phrase starts another: phrase -> how it teaches. "teach": the
# steps follow, one an utterance or several in one, and an ending closes it; "show": the same, and each step
# is carried out as it is taught; "define": the steps follow in the same utterance, which is the whole
# lesson ("to tidy the desk, first ..., then ..."); "watch": the steps follow and the ending names the lesson.
LESSON_OPENINGS = {
    **{p: "teach" for p in (
        "i will teach you how to", "i'll teach you how to", "let me teach you how to", "i'll teach you to",
        "i will teach you to", "let me teach you to", "i'm going to teach you how to", "i am going to teach you how to",
        "i'm gonna teach you how to", "i'm going to teach you to", "i want to teach you how to",
        "i want to teach you to", "i'd like to teach you how to", "i would like to teach you how to",
        "let me explain how to", "i'll explain how to", "learn how to", "you'll learn to", "you will learn how to",
        "i will teach you", "i'll teach you", "let me teach you", "teach you how to", "time to learn how to",
        "here's a new task", "new task", "new skill", "a new trick")},
    **{p: "show" for p in (
        "i will show you how to", "i'll show you how to", "let me show you how to", "let me show you to",
        "i'm going to show you how to", "i am going to show you how to", "i'm gonna show you how to",
        "let me demonstrate how to", "i'll demonstrate how to", "i will demonstrate how to", "watch me",
        "watch how i", "let me show you how you", "i'll show you", "let me show you")},
    **{p: "define" for p in (
        "here's how you", "here is how you", "here's how to", "here is how to", "heres how you", "heres how to",
        "this is how you", "this is how to", "the way to", "the way you", "how to", "in order to", "to")},
    **{p: "watch" for p in ("watch", "watch this", "watch me do this", "watch carefully", "observe",
                            "pay attention", "watch and learn")},
}
# "tidy means ...", "tidying the desk means ...": the lesson's name before, its steps after.
LESSON_MEANS = ("means", "is when you", "is where you", "is done by", "consists of", "involves", "is to", "is like")
# "when I say tidy, I mean ...": the name between, the steps after.
LESSON_SAY = ("when i say", "if i say", "whenever i say", "when i tell you to", "if i tell you to",
              "whenever i tell you to", "when i ask you to", "if i ask you to", "whenever i ask you to")
LESSON_MEAN = ("i mean", "i want you to", "that means", "it means", "you should", "i mean you should",
               "i mean that you")
# How a lesson ends with its name: "that's how you tidy the desk".
LESSON_ENDS = ("that's how you", "that is how you", "this is how you", "that's how to", "that is how to",
               "and that's how you", "so that's how you", "now you know how to", "now you can", "that's the way to",
               "and that is how you", "that's how i", "that's how we", "and that's how to", "now you know to")
# How a lesson ends without its name (only while one is taught).
LESSON_DONE = ("that's it", "that is it", "done", "i'm done", "i am done", "all done", "got it", "that's all",
               "that is all", "finished", "the end", "end of lesson", "that's everything", "and that's it",
               "that's how", "lesson over", "end lesson", "we're done", "we are done", "you got it",
               "that's the lesson", "that's all there is to it", "and done", "and that's all", "that's it done",
               "that's it for the lesson", "that's how it's done", "that is how it's done", "that's how it is done",
               "that's how you do it", "that is how you do it", "that's how to do it", "and that's it done",
               "understood", "do you understand", "got that", "end", "stop learning", "ok done", "done teaching",
               "that's the whole thing", "that's it that's how you do it", "and we're done", "thats it")
# Words a lesson's name is never made of: what names the lesson before it (a generic ending's "do it").
LESSON_NOT_NAMES = ("do it", "do that", "do this", "it", "that", "this", "it's done", "do")
# Words that mark where the steps begin after a lesson's name ("to tidy the desk, first ..."); a comma does too.
LESSON_STEP_MARKS = ("first", "first of all", "first you", "you first", "start by", "by", "firstly", "step one",
                     "you have to", "you need to", "you must", "you should", "just", "simply")
# Step words that only order the steps ("first", "then", ...): a step may open with one.
LESSON_STEP_WORDS = ("first", "firstly", "then", "next", "after that", "afterwards", "finally", "lastly", "and then",
                     "and", "second", "secondly", "third", "thirdly", "last", "step one", "step two", "step three",
                     "to start", "to begin", "first of all", "now", "after", "and finally", "once there")
# "Do it again": what was last done, or taught, once more.
AGAIN_PHRASES = ("do it again", "do that again", "do this again", "again", "same again", "do the same again",
                 "repeat that", "repeat it", "do it one more time", "do that one more time", "one more time",
                 "once more", "do it once more", "do that once more", "repeat", "do the same thing again",
                 "do that thing again", "again please", "do it", "do that", "do the same")
# Edits of the lesson being taught, said alone (nlu/lesson_edits.py): the last step taken back (and undone
# when it was shown), dropped, or done again; "no, before that ..." corrects the step before the last.
LESSON_EDITS = {
    "scratch": (
        "scratch that last step", "scratch that step", "scratch the last step", "scratch that", "scratch it",
        "undo that", "undo it", "undo that step", "undo the last step", "undo that last step", "undo",
        "take that back", "take it back", "take that step back", "take back that step", "take back the last step",
        "take the last step back", "forget that step", "forget the last step", "forget that last step",
        "forget that", "never mind that step", "never mind the last step", "never mind that last step",
        "strike that step", "strike the last step", "delete that step", "delete the last step",
        "remove that step", "remove the last step", "cancel that step", "cancel the last step",
        "that step was wrong", "the last step was wrong", "go back a step", "go back one step",
    ),
    "skip": (
        "skip that", "skip that step", "skip the last step", "skip that last step", "skip it", "skip that one",
        "leave that step out", "leave that out", "leave out that step", "leave out the last step",
        "drop that step", "drop the last step", "we don't need that step", "you don't need that step",
        "don't do that step", "no need for that step",
    ),
    "again": (
        "again", "and again", "do that again", "do it again", "do that step again", "one more time",
        "do that one more time", "do it one more time", "do that step one more time", "once more",
        "do that once more", "do it once more", "repeat that", "repeat that step", "repeat it",
        "repeat the last step", "same again", "the same again", "do the same again",
    ),
}
# "No, before that, approach the Beta desk.": what follows corrects the step before the last.
BEFORE_THAT = ("the step before that", "the one before that", "the step before the last one",
               "the step before the last", "the step before last", "before that one", "before that",
               "before the last step", "the step before")
# Words between "before that" and the correction that carry nothing of it: "... should be ...".
BEFORE_THAT_LINKS = ("should have been", "should be", "i meant", "i mean", "was meant to be", "was", "is",
                     "make it", "make that")
# "do that twice", "do it three times": how often the last step is done in all.
TIMES_WORDS = {"twice": 2, "two times": 2, "thrice": 3}

# -- steps in people's words (nlu/step_forms.py) ----------------------------------------------------------
from nlu.casual_words import CASUAL_FORMS, LIGHT_ARTICLES, LIGHT_FOR, LIGHT_VERBS  # noqa: E402,F401
# A step said with its doer first ("you pick up the block", "then we go to the lab"): the doer carries nothing.
STEP_SUBJECTS = ("you", "we", "you'll", "we'll", "you will", "we will", "you then", "we then", "you just",
                 "we just", "you can", "we can", "you need to", "we need to", "you have to", "we have to",
                 "you must", "we must", "you want to", "we want to", "you got to", "you gotta", "you're going to",
                 "we're going to", "you are going to", "we are going to", "you go and", "we go and", "you should",
                 "we should", "the robot", "robot", "let's", "let us", "i", "i'll", "i will")
# How a step is numbered before it is said: "step one, ...", "step 2: ...", "the first step is to ...".
STEP_NUMBERING = ("step", "the first step is to", "the first step is", "first step", "next step", "the next step is to",
                  "the next step is", "last step", "final step", "the last step is to", "the last step is",
                  "the final step is to", "then the next step is to")
# A step said as where a thing ends up ("the grapes go on the plate"): the thing is put there.
STEP_PLACINGS = ("goes", "go", "belongs", "belong", "should go", "needs to go", "need to go", "has to go",
                 "have to go", "must go", "gets put", "get put", "is put", "are put", "goes back", "go back",
                 "should be", "needs to be", "has to be", "must be", "is placed", "are placed", "gets placed")
# Words a place follows in such a step.
STEP_PLACE_WORDS = ("on", "onto", "on top of", "in", "into", "to", "at")
# A step said as where it ends or how it begins ("end at the door", "finish by putting it down"): the going there,
# or the doing said after (an -ing form read as the verb).
STEP_ENDS_AT = ("end at", "end up at", "finish at", "finish up at", "end by the", "end up by", "end at the",
                "start at", "begin at", "stop off at", "and end at", "and finish at", "finally end at")
STEP_BY = ("finish by", "start by", "begin by", "end by", "finish off by", "end up by", "and finish by",
           "start off by", "then finish by", "and end by", "first by", "you start by", "you finish by")
# Words after a step that carry nothing of it: thanks, an interjection, a check the person is followed. Said
# after a comma (or a sentence's end); the first group also without one ("pick it up thanks").
STEP_TAILS = ("thanks", "thank you", "thanks a lot", "thank you very much", "cheers", "ta", "boom", "pow",
              "wham", "bam", "crash", "zoom", "vroom", "beep", "ding", "tada", "ta da", "voila", "yay",
              "woo", "woohoo", "there you go", "there we go", "there", "like that", "like so", "just like that",
              "easy", "easy peasy", "simple", "nice", "good", "great", "perfect", "cool", "okay", "ok", "alright",
              "all right", "yeah", "yep", "yes", "see", "got it", "you see", "understand", "good job",
              "well done", "nice one", "sweet", "awesome", "excellent", "lovely", "brilliant", "super", "fine",
              "please", "ok then", "okay then", "right then", "and so on", "and stuff", "no problem", "done", "all done",
              "and done", "that's it", "that's all", "finished")
STEP_TAILS_BARE = ("thanks", "thank you", "thanks a lot", "cheers", "please", "boom", "pow", "voila")
# Small talk before a lesson's opening in the same line ("Can I teach you something? Let me show you how to ...").
LESSON_PREAMBLES = ("can i teach you something", "can i show you something", "want to learn something",
                    "do you want to learn something", "i have something to teach you", "i've got something to teach you",
                    "i want to show you something", "let me show you something", "are you ready", "ready",
                    "listen up", "listen", "pay attention", "here we go", "new lesson", "lesson time",
                    "time for a lesson", "ok here goes", "here goes", "right then", "so", "okay", "ok", "alright",
                    "hey", "hi", "hello", "good morning", "robot", "so listen", "now then", "this is important",
                    "something new", "here's something new", "i have a new task for you", "new task for you")
# Words that make a verb a phrase of its own ("tidy up", "chill out", "check on"): a use may leave one out or add one.
PARTICLES = ("up", "out", "on", "off", "down", "away", "around", "over", "in", "back")
# "Go hiking", "do the tidying": a verb said as its -ing form after these is the verb.
GERUND_FRAMES = ("go", "do the", "do some", "do", "go and do the", "go do the", "start", "start the", "do a bit of")
# More of people's openings and endings of a lesson: a learner's English ("I teach you how to"), the casual
# spellings written out ("lemme" is "let me"), an offer first ("can I show you how to").
LESSON_OPENINGS.update({
    **{p: "teach" for p in (
        "i going to teach you how to", "going to teach you how to",
        "going to teach you to", "i'm going to teach you", "can i teach you how to", "i can teach you how to",
        "let me tell you how to", "i'll tell you how to", "i will tell you how to", "i want teach you how to",
        "i'll teach you how you", "want to learn how to", "do you want to learn how to", "you're going to learn how to",
        "today you learn how to", "today you'll learn how to", "now you learn how to", "i'll train you to",
        "let me train you to", "i will train you to", "i'll teach ya how to", "i'll teach ya to",
        "got to learn to", "got to learn how to", "you got to learn to", "you got to learn how to",
        "i'm going to teach you to", "i want to teach you how to", "i want to teach you to", "you need to learn how to", "you need to learn to")},
    # "I teach you how to ...", said in the present: taught as it is done, like "I show you how to ...".
    **{p: "show" for p in (
        "i teach you how to", "i teach you to", "i teach you", "i show you how to", "i show you to", "going to show you how to", "i want to show you how to",
        "i'd like to show you how to", "can i show you how to", "i can show you how to", "allow me to show you how to",
        "let me show ya how to", "i'll show ya how to", "i going to show you how to", "i'm going to show you how to")},
})
LESSON_DONE += ("finish", "and finish", "that's that", "and that's that", "there you have it", "there you go",
                "that was it", "that's the end", "lesson done", "that's it for now", "i'm finished", "we're finished",
                "finito", "that's the lot", "and that's all folks", "that's all folks", "the end of the lesson",
                "end of the lesson", "lesson finished", "lesson complete", "all finished", "done now", "ok that's it")
