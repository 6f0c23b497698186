"""An ending that names the lesson just shown by pointing at it: "That's a red run.", "thats the loop lol",
"There you go, that's rounds.", "Done. Call that the red drop.", "boom. thats escaping", "And there you have it,
the coffee run!". The name is a thing's name (nlu/noun_names.py) or an -ing form of a verb never heard."""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

from nlu.context import Context
from nlu.ending_frames import pointer_at
from nlu.lesson_frames import comma_parts, is_done, is_tail, plain_part
from nlu.lexicon import Lexicon
from nlu.noun_names import noun_name
from nlu.semantics import Instruction, TeachEnd
from nlu.step_forms import base_verb

Steps = Callable[[list[str]], tuple[tuple[str, ...], bool, list[str]]]
Reading = Callable[..., object]
UNNAMED = "do this"  # what a lesson shown with no name is called till its ending names it (planner/teaching.py)
# What may lead a name said right after an ending: "there you have it, the coffee run".
_ARTICLES = ("the", "a", "an", "my", "our", "your")


def pointed_ending(words: list[str], lexicon: Lexicon, ctx: Context, steps_of: Steps,
                   phrase_reading: Reading) -> TeachEnd | None:
    """The ending `words` say by pointing at the lesson with its name, any steps said before it kept; None when
    they say none (its last part, praise and the like left out, points at no name)."""
    parts = comma_parts(words)
    while parts and is_tail(parts[-1]):
        parts = parts[:-1]
    if not parts:
        return None
    last = plain_part(parts[-1])
    n = pointer_at(last)
    after_done = len(parts) > 1 and is_done(parts[-2]) and last[:1] and last[0] in _ARTICLES
    if not n and not after_done:
        return None
    name = _name(last[n:], lexicon, ctx, phrase_reading)
    if name is None:
        return None
    before = parts[:-2] if after_done else parts[:-1]
    before = [p for p in before if not is_done(p) and not is_tail(p)]
    steps = steps_of([w for p in before for w in (*p, ",")][:-1])[0] if before else ()
    # a lesson named as it opened is only pointed at again, in other words: "That's my little walk."
    return TeachEnd(None if _named_before(ctx) else name, steps=steps)


def _named_before(ctx: Context) -> bool:
    """Whether the lesson going on was named as it opened (one shown with no name is "do this" till it ends)."""
    return bool(ctx.lesson_words) and set(ctx.lesson_words) != set(UNNAMED.split())


def _name(words: list[str], lexicon: Lexicon, ctx: Context, phrase_reading: Reading) -> Instruction | None:
    """A verb never heard said in its -ing form ("escaping", "yeeting the block"), or a thing's name."""
    if words and words[0].endswith("ing") and base_verb(words[0]) != words[0]:
        got = phrase_reading([base_verb(words[0]), *words[1:]], lexicon, ctx, "TEACH_END")
        if isinstance(got, Instruction):
            return got
    return noun_name(words, lexicon)
