"""The stop pass: every utterance heard is searched a second time, with a grammar of the stop words alone
(nlu/words.py STOP_WORDS), beside the robot's grammar.

The robot's grammar weighs a whole sentence among thousands, so a short "Stop." in a voice it fits poorly
came out as another short sentence ("something"), and the robot kept moving. The stop pass asks only
whether the sounds are a stop: its sentence ("stop", "halt halt") is scored on the same sounds as the
grammar's, and when it fits them better by STOP_MARGIN (the robot's grammar spreads its weight over
thousands of sentences, the stop pass over a few), the utterance is taken as that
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

# How much better than the grammar's sentence the stop pass's must fit the sounds to be taken: the
# difference of their scores per frame, in thousandths of the decoder's log score (as the confidence is
# measured, grammar_engine.py). Chosen on the espeak-ng voices only, never on flite's: a stop said scored
# +1.3 and above, other utterances +0.4 and below.
STOP_MARGIN = 0.9


def stop_jsgf(words: tuple[str, ...]) -> str:
    """The stop pass's grammar: a stop word, perhaps said twice ("stop, stop!")."""
    stop = " | ".join(words)
    return f"#JSGF V1.0;\ngrammar stops;\npublic <s> = ({stop}) [{stop}];\n"


def has_stop(words: list[str]) -> bool:
    return any(w in STOP_WORDS for w in words)
