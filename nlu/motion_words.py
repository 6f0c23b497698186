"""The words of everyday motion forms (nlu/motion_forms.py reads them): how much an amount left unsaid is, what
reverses a motion, and the frames that say facing, spinning and going on in other words."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Amount:
    """How far a motion goes when its amount is said only as a size ("a little", "a bit more"): the words
    written in, for a drive and for a turn."""

    drive: str
    turn: str


# One table of the amounts people leave unsaid: every everyday form reads its default here.
AMOUNTS = {
    "small": Amount("50 centimetres", "15 degrees"),  # "back up a little", "a bit more", "a little to the left"
    "large": Amount("3 metres", "90 degrees"),  # "a lot more", "go a good bit further"
}
# A full spin ("do a 360", "do a full circle") in degrees; "spin around", as people mostly mean it, is a half
# turn, as "turn around" is ("spin around twice" comes back to where it faced).
FULL_TURN = 360
HALF_SPINS = ("spin around", "spin round", "spin", "do a spin", "twirl around", "swing around", "swing round")
SIZE_WORDS = {
    "a little bit": "small", "a little": "small", "a bit": "small", "a tiny bit": "small", "a tad": "small",
    "slightly": "small", "a touch": "small", "a smidge": "small", "a hair": "small", "little bit": "small",
    "little": "small", "bit": "small", "a few inches": "small", "just a bit": "small", "a wee bit": "small",
    "a lot": "large", "a good bit": "large", "a long way": "large", "a lot more": "large", "much": "large",
}
# "a bit more", "a little further": the same motion again, by the size said.
MORE_WORDS = ("more", "further", "farther", "again", "extra")
# What reverses the last motion's sense, as a correction of it.
REVERSE_PHRASES = (
    "the other way", "other way", "the opposite way", "opposite way", "the opposite direction", "opposite direction",
    "the other direction", "other direction", "the reverse direction", "the wrong way", "wrong way",
    "back the way you came", "the way you came", "the way you came from", "back the way you came from",
    "the other way round", "the other way around", "in the other direction", "in the opposite direction",
    "the opposite", "reverse it", "reverse that", "the other side",
)
# Verbs a reversal may be said with ("turn the other way", "go back the way you came").
REVERSE_VERBS = ("turn", "go", "head", "move", "drive", "spin", "rotate", "swing", "try", "look", "face", "i meant",
                 "i mean", "it's", "its", "it was", "that was", "you went", "you're going", "you are going", "you turned",
                 "you're turning", "go back", "come back", "turn back", "head back", "turn around and go")
# Frames that say "face X": "turn to face north", "face due south", "turn towards the kitchen".
FACE_FRAMES = ("turn around to face", "turn round to face", "turn to face", "turn and face", "turn so you face",
               "turn so you're facing", "turn so that you face", "turn until you face", "rotate to face",
               "spin to face", "turn until you look", "turn until you face", "turn until you're facing",
               "turn till you face", "turn till you look", "turn so you look", "face towards", "face toward", "turn towards", "turn toward", "look towards",
               "look toward", "look at", "point at", "point towards", "point toward", "turn to look at",
               "turn and look at", "orient towards", "orient yourself towards", "orient to", "face")
# "face due south", "head due north": "due" adds nothing.
DUE = ("due",)
# Going on in a sense said ("proceed forward", "continue straight", "keep going forward"): a drive that way.
GO_ON_VERBS = ("advance", "proceed", "continue", "keep going", "keep moving", "carry on", "keep driving", "keep rolling",
               "move on", "go on", "keep on going", "keep heading")
# A spin, and how many times: "spin around twice", "spin around 3 times", "do a 360", "do a full circle".
SPIN_FRAMES = ("spin around", "spin round", "spin in a circle", "do a 360", "do a full circle", "do a full turn",
               "turn all the way around", "turn all the way round", "turn a full circle", "make a full turn",
               "do a complete turn", "do a circle", "turn in a circle", "rotate all the way around",
               "do a full rotation", "do a full spin", "spin all the way around", "spin", "do a spin",
               "turn 360", "turn around completely", "go all the way around", "pirouette", "twirl")
TIMES = {"once": 1, "twice": 2, "two times": 2, "three times": 3, "thrice": 3, "four times": 4, "2 times": 2,
         "3 times": 3, "4 times": 4}
# A picture of something: the thing is what the person hopes to see; the picture reports what is in view.
PICTURE_OF = ("take a picture of", "take a photo of", "take a photograph of", "snap a picture of", "snap a photo of",
              "take a pic of", "get a picture of", "get a photo of", "take a snapshot of", "photograph",
              "take a picture showing", "grab a picture of", "grab a photo of", "shoot a picture of")
# Leaving a room: through the doorway of the room the robot is in.
LEAVE_FRAMES = ("leave", "exit", "get out of", "go out of", "walk out of", "head out of", "step out of", "come out of",
                "drive out of", "move out of", "back out of", "go out of", "get out", "go out", "head out")
ROOM_WORDS = ("the room", "this room", "that room", "the area", "here", "this place", "room")
# Going back to where the last task began.
BACK_WHERE = ("go back where you were", "go back to where you were", "return to where you were", "go back to where you started",
              "go back where you started", "return to where you started", "go back to your starting point",
              "go back to the start", "return to the start", "go back to where you came from", "go back where you came from",
              "go back to where you were before", "go back where you were before", "back to where you were",
              "back where you were", "go back to the last place", "return to your last position",
              "return to where you came from", "go back to your last spot", "go back to where you just were",
              "head back to where you were", "come back to where you were", "go back to your previous position",
              "go back to the previous spot", "return to your previous position", "go back to the spot you were at")
