"""How people say the arm's two moves ("raise your arm", "put your arm down", "arm up"): the words, one table."""
from __future__ import annotations

# The lexicon's phrase for each move, as the text is written before tagging, and the action it names.
ARM_MOVES = {"raise arm": "raiseArm", "lower arm": "lowerArm"}
ARM_KIND = "V_ARM"
# Verbs that say which way the arm goes by themselves ("lift your arm"), and verbs that need "up" or "down" to
# say it ("put your arm up", "get your arm down"); the particle said wins ("lift your arm down" is no move said).
ARM_VERBS_UP = ("raise", "lift", "hoist")
ARM_VERBS_DOWN = ("lower", "drop")
ARM_VERBS_NEUTRAL = ("put", "get", "move", "stick", "bring", "hold", "take", "let", "swing")
ARM_NOUNS = ("arm", "arms", "gripper arm", "robot arm")
ARM_DETERMINERS = ("your", "the", "my", "ur", "ya", "that")
# What may follow the arm and says only how far: "up high", "all the way up", "a bit".
ARM_EXTENTS = ("all the way up", "all the way down", "up high", "up in the air", "in the air", "high up", "higher",
               "high", "up", "down", "a bit", "a little", "a little bit", "all the way", "now", "again")
