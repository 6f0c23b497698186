"""The verbs taught at run time, as a table: a taught script's name and the words that say it, one from the other."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Callable, Iterable, Mapping

from nlu import words as W

# The actions the robot's own words name: a script of one of these names is no new verb.
_OWN_ACTIONS = frozenset(action for _, action in W.VERBS.values())


@dataclass(frozen=True)
class TaughtVerb:
    """A verb (or phrase) taught: "tidy", "swap the blocks"; the script it names, and how many things it takes."""

    phrase: str  # "swap the blocks"
    action: str  # "swapTheBlocks"
    arity: int


def action_name(words: Iterable[str]) -> str:
    """The script name of a phrase, in the script format's letters: "swap the blocks" -> "swapTheBlocks"."""
    parts = [re.sub(r"[^a-z0-9]", "", w.lower()) for w in words]
    parts = [p for p in parts if p]
    name = parts[0] + "".join(p[:1].upper() + p[1:] for p in parts[1:]) if parts else "taught"
    # a verb whose name is one of the robot's own actions ("deliver a block" where "deliver" serves meals) is a
    # variant of its own, so the built-in is never changed
    return name if re.match(r"[a-z_]", name) and name not in _OWN_ACTIONS else f"{VARIANT}{name}"


VARIANT = "taught_"


def phrase_of(action: str) -> str:
    """The words of a script's name: "swapTheBlocks" -> "swap the blocks", "taught_deliver" -> "deliver"."""
    return " ".join(w.lower() for w in re.findall(r"[A-Za-z][a-z]*|[0-9]+", action.removeprefix(VARIANT)))


def taught_verbs(arities: Mapping[str, int]) -> tuple[TaughtVerb, ...]:
    """The verbs the scripts known name (script name -> number of parameters), but for the robot's own actions
    ("retrieveFrom", "approach"), whose words it has already."""
    return tuple(TaughtVerb(phrase_of(name), name, n) for name, n in sorted(arities.items())
                 if name not in _OWN_ACTIONS and phrase_of(name))


# What may come right before a food's word in its own phrase ("the fries", "cold milk"): no article is wanted there.
_LEADS_A_FOOD = ("DET", "ADJ", "NAME", "OTHER", "FOOD", "ONE", "NUM")


def with_articles(kinds_and_texts: list, make: Callable, always: bool = False) -> list:  # type: ignore[type-arg]
    """A taught verb's tokens with an article before each food said bare ("pair the chicken with soda", "double
    up on milk and cereal", "garnish with grapes"): people leave a food's article out, and the grammar's thing
    takes a food only after one (a bare food is a meal's swap elsewhere). Only with a taught verb said, or
    `always` (the things a taught task is done again with: "do the same with grapes and peaches")."""
    if not always and not any(t.kind == W.TAUGHT_KIND for t in kinds_and_texts):
        return kinds_and_texts
    out = []
    for k, t in enumerate(kinds_and_texts):
        before = kinds_and_texts[k - 1].kind if k else ""
        if t.kind == "FOOD" and before not in _LEADS_A_FOOD:
            out.append(make("DET", "the"))
        out.append(t)
    return out


# What opens more things after a taught phrase: said with them, a phrase that begins with a built-in verb may be
# the built-in ("tighten the bolt" taught, "tighten the bolt with the socket" said).
_MORE_THINGS = ("WITH", "FROM", "TO", "ON", "AT")


def built_in_words(tokens: list, tag: Callable[[str], list]) -> list | None:  # type: ignore[type-arg]
    """`tokens` with a taught phrase that begins with a built-in verb ("tighten the bolt") said word by word, when
    more things follow it than the phrase has: the built-in may read the line whole, and a lesson named with its
    words never takes its uses away (issue 23, item 6). None when there is no such phrase."""
    for k, t in enumerate(tokens):
        words = t.text.split()
        if t.kind == W.TAUGHT_KIND and len(words) > 1 and words[0] in W.VERBS \
                and any(x.kind in _MORE_THINGS for x in tokens[k + 1:]):
            return [*tokens[:k], *(x for w in words for x in tag(w)), *tokens[k + 1:]]
    return None


def said_in_part(unknown: Iterable[str], taught: Iterable[str]) -> str | None:
    """What to say when a word skipped as unknown is one of a taught verb's phrase ("go wave hello to the Alpha desk",
    taught "wave hello to someone"): the line meant that verb, said otherwise, so doing the rest would be doing
    something else ("OK." is a promise); None when no skipped word opens one."""
    skipped = [w.lower() for w in unknown]
    for phrase in taught:
        # a word skipped as unknown is known nowhere else: here it can only be the taught phrase's
        word = next((w for w in phrase.split(" ") if w in skipped), None)
        if word is not None:
            return f"I don't know '{word}' said that way; I was taught how to {phrase}: say it as you taught me."
    return None
