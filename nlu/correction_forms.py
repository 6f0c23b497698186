"""Corrections people make in forms the grammar does not have, said again in one it does: "no need to go to the
desk" is "don't go to the desk"; "that should have been the Alpha desk" and "I gave you the wrong desk, the Alpha
desk" are "no, the Alpha desk"; "no, the milk from the milk bin" names the milk by where it lies."""
from __future__ import annotations

import re


from nlu.past_reports import reported

# Negative commands in other words: what follows is what not to do.
_NOT_TO = re.compile(r"^(?:(?:no|oh|wait|actually|sorry)[, ]+)*(?:there is |there's |theres )?(?:no need to|you (?:do not|don't|dont) "
                     r"(?:need|have) to|you need not|(?:don't|do not|dont) bother(?: to)?)"
                     r" (?P<rest>.+)$")
_SKIP = re.compile(r"^(?:(?:no|oh|wait|actually|sorry)[, ]+)*(?:skip|leave out|drop|forget) (?:the )?(?P<verb>[a-z]+)(?P<rest>.*)$")
# Reports of a mistake in the past tense: what follows is the right value.
_WAS_WRONG = re.compile(r"^(?:(?:no|oh|sorry|oops|wait|actually|hmm)[, ]+)*(?:(?:that|it|this) (?:should have been|should be|"
                        r"was meant to be|ought to be|needed to be)|i (?:gave|told|said) (?:you )?the wrong \w+(?: ,)?"
                        r"(?: (?:it should be|it is|it's|i meant|use|take))?|(?:you have|you've) got the wrong \w+(?: ,)?|"
                        r"wrong \w+(?: ,)?)[, ]+(?P<rest>.+)$")
# A correction naming a thing by where it lies: "no, the milk from the milk bin" is the milk.
_THING_FROM = re.compile(r"^(?P<lead>(?:(?:no|sorry|actually|wait|i mean|i meant)[, ]+)+)(?P<thing>(?:the |a )?[a-z ]+?) "
                         r"(?:from|off of|off) (?:the |a )?[a-z ]+$")


def _base(verb: str) -> str:
    """A verb's plain form: "going" is "go"."""
    if not (verb.endswith("ing") and len(verb) > 4):
        return verb
    from lemminflect import getLemma  # its tables take 0.15 s to load: not before a gerund needs them

    return getLemma(verb, upos="VERB")[0]


def said_plainly(text: str, known: frozenset[str]) -> str | None:
    """`text` in a form the grammar reads, or None when it needs none. `known`: the words that name things, so
    a thing said by where it lies keeps its name."""
    said = " ".join(re.findall(r"[a-z0-9']+|,", text.lower().replace("’", "'")))
    m = _NOT_TO.match(said)
    if m:
        verb, _, rest = m["rest"].partition(" ")
        return f"don't {_base(verb)} {rest}".strip()
    m = _SKIP.match(said)
    if m and m["verb"].endswith("ing") and len(m["verb"]) > 4:
        return f"don't {_base(m['verb'])}{m['rest']}"  # "skip going to the desk"
    plain = reported(said)  # "I gave you the wrong place. It should have been the bridge."
    if plain is not None:
        return plain
    m = _WAS_WRONG.match(said)
    if m:
        return f"no, {m['rest']}"
    m = _THING_FROM.match(said)
    if m and m["thing"].split()[-1] in known:
        return f"{m['lead']}{m['thing']}"
    return None
