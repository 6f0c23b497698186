"""The readers of a whole line tried before the grammar reads it, in order: each knows one kind of utterance
that the grammar's reading would get wrong ("no, the first one was right", "skip the milk", "clear the
plate", "don't go to the Beta desk"), and gives its Reading, or None to pass the line on.

One table, so a new kind is a row here and not another `if` in nlu/understand.py."""
from __future__ import annotations

from typing import Callable

from nlu.context import Context
from nlu.first_choice import named_as_right, read_first_choice
from nlu.lexicon import Lexicon
from nlu.meal_omissions import read_left_out
from nlu.meal_series import read_another, read_meal_series
from nlu.negatives import read_negative
from nlu.plate_clearing import read_clearing
from nlu.semantics import Reading
from nlu.several_instead import read_several_instead
from nlu.undo_reading import read_undo

Read = Callable[[str], Reading]  # the grammar's reading of a line, as nlu.understand gives it


def _first_choice(text: str, lexicon: Lexicon, ctx: Context, read: Read) -> Reading | None:
    return read_first_choice(text, ctx)  # "no, the first one was right"


def _named_as_right(text: str, lexicon: Lexicon, ctx: Context, read: Read) -> Reading | None:
    right = named_as_right(text, ctx)  # "No, scratch that, the hammer was right."
    if right is None:
        return None
    again = read(right)
    if again.problem is not None or again.talk:
        return None
    again.said = text
    return again


LINE_READERS: tuple[Callable[[str, Lexicon, Context, Read], Reading | None], ...] = (
    _first_choice,
    _named_as_right,
    read_undo,  # "undo that", in every world
    read_clearing,  # "clear the plate", "take the soda off the plate" (before the next: "take off the grapes")
    read_left_out,  # "skip the milk", "no fries, thanks"
    read_meal_series,  # "serve meals one and three"
    read_another,  # "another one", "serve the next meal"
    read_negative,  # "don't go to the Beta desk", "skip the socket"
    read_several_instead,  # "Actually, both blocks.", "No, the red block and the blue block."
)


def read_whole_line(text: str, lexicon: Lexicon, ctx: Context, read: Read) -> Reading | None:
    """The first reader's Reading of the line that knows its kind; None when none does."""
    for reader in LINE_READERS:
        found = reader(text, lexicon, ctx, read)
        if found is not None:
            return found
    return None
