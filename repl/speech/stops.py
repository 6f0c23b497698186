"""The stop pass: every utterance heard is searched a second time, with a grammar of the stop words alone
(nlu/words.py STOP_WORDS), beside the robot's grammar.

The robot's grammar weighs a whole sentence among thousands, so a short "Stop." in a voice it fits poorly
came out as another short sentence ("something"), and the robot kept moving. The stop pass asks only
whether the sounds are a stop: its sentence ("stop", "halt halt") is scored on the same sounds as the
grammar's, by the sounds alone, and when it fits them better by STOP_MARGIN, the utterance is taken as that
stop, whatever the grammar made of it: halting is safe, going on is not. A sentence that already halts the
robot is left as the grammar heard it ("no, wait!", "stop, go to the Alpha desk").

pocketsphinx's keyphrase search (kws) was tried first, on the espeak voices: it could not tell a stop from
other words. At threshold 1e-20 it spotted 4 of 14 recorded stops and fired on 38 of 174 other utterances;
at 1e-40, 14 of 14 and 158 of 174.
"""
from __future__ import annotations

from nlu.words import STOP_WORDS

# The stop pass on: every utterance heard is searched for a stop too.
SPOT_STOPS = True

# How much better the stop pass's sentence must fit the sounds than the grammar's to be taken: the
# difference of their acoustic scores (the sounds' fit alone: the grammar's own weights favour its many
# sentences over a stop), per frame, in thousandths of the decoder's log score. Scores with the weights
# were tried first: "sorry, use the Alpha desk" then beat the grammar's own hearing of it by more than any
# stop did. Chosen on the espeak-ng voices only, never on flite's: a stop said +1.5, the nearest other
# utterance ("no") -0.4, "thank you" -13, "go to the beta desk" -38; between them.
STOP_MARGIN = 0.5
# ... and only when the grammar is unsure of its own sentence (its confidence below this, as for asking:
# nlu/confirm.py ASK_BELOW): "yes" heard surely is never taken for "freeze", though by the sounds alone
# the stop pass fitted it better.
UNSURE_BELOW = 0.15


def stop_jsgf(words: tuple[str, ...]) -> str:
    """The stop pass's grammar: a stop word, perhaps said twice ("stop, stop!")."""
    stop = " | ".join(words)
    return f"#JSGF V1.0;\ngrammar stops;\npublic <s> = ({stop}) [{stop}];\n"


def has_stop(words: list[str]) -> bool:
    return any(w in STOP_WORDS for w in words)
