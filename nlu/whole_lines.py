"""The readings of a whole line, before its words are parsed: a lesson's frame, ending or edit, a question about
the world, a taught verb asked for in a frame of its own, and the forms said again plainly (an order picking from
a list, a correction in the past tense)."""
from __future__ import annotations

import re
from dataclasses import replace

from nlu.by_content import by_content
from nlu.answering import by_order, picks_by_order
from nlu.context import Context
from nlu.correction_forms import said_plainly
from nlu.thing_from import thing_by_place
from nlu.located_things import by_location
from nlu.fronted_things import fronted_said_plainly
from nlu.lesson_edits import as_correction, lesson_edit
from nlu.lessons import read_lesson
from nlu.opening_forms import mention_named
from nlu.lexicon import Lexicon
from nlu.going_forms import plain_going
from nlu.presented import presented_then_said
from nlu.commander_words import everyday_said
from nlu.route_forms import nouns_of, plain_route
from nlu.motion_forms import MORE, plain_motion
from nlu.questions import read_question
from nlu.service_questions import read_service_question
from nlu.semantics import Problem, Question, Reading, Teach, TeachEnd
from nlu.skipping import ending_steps_known, ending_without
from nlu.use_frames import says_taught, taught_use
from nlu.use_changes import again_changed
from nlu.taught_counts import repeated_use


def whole_line(text: str, lexicon: Lexicon, ctx: Context, reading: Reading) -> str | None:
    """The line to parse, said plainly; None when the line is read whole here (`reading` then holds it)."""
    edit = lesson_edit(text) if ctx.teaching else None
    corrected = as_correction(edit, lexicon) if edit is not None else None
    if corrected is not None:  # "scratch that, on the white table": the step's part replaced, as a correction
        text, edit, reading.said = corrected, None, corrected
        reading.notes.append(f"said as '{corrected}'")
    if edit is not None:  # "scratch that last step": the policy edits the lesson (and undoes what it did)
        reading.utterance = edit
        return None
    text = by_order(text, ctx.question, lexicon) or text  # "the second": of the things just offered, by its name
    text = by_content(text, ctx.question, lexicon, ctx) or text  # "the one with the peaches in it": the peaches bin
    text = thing_by_place(" ".join(re.findall(r"[a-z0-9']+|,", text.lower().replace("’", "'"))), lexicon, ctx) or text
    text = fronted_said_plainly(text, lexicon) or text  # "Also cereal, put it on the plate.": put the cereal on it
    located = by_location(text, lexicon, ctx)  # "the block on the Alpha desk": the red block, the one lying there
    if located is not None and located.reply is not None:  # none lies there, or several of those just offered
        reading.problem = replace(ctx.question, reply=located.reply, candidates=located.narrowed) \
            if located.narrowed and ctx.question is not None else Problem(located.reply)
        return None
    text = located.text if located is not None and located.text else text
    text = said_plainly(text, frozenset(w for e in lexicon.entities for w in (e.kind, *e.synonyms, *e.label.split()))) or text
    if picks_by_order(text):
        reading.problem = Problem("I did not offer a choice: which one do you mean? Say its name.")
        return None
    text = presented_then_said(text) or text  # "There's a crate in the lab, go to it": go to the crate in the lab
    taught = says_taught(text, lexicon)  # "Twirl." once taught: the lesson, not a spin
    text = (None if taught else everyday_said(text, lexicon.motion)) or text  # "do a u-turn", "look to your left"
    route = None if taught else plain_route(text, lexicon.motion, nouns_of(lexicon.entities) if lexicon.motion else None)
    text = route or text  # "keep going until the lab doorway", "go two doors down"
    text = (None if taught else plain_going(text, lexicon.motion)) or text  # "pop over to the lounge"
    motion = None if taught else plain_motion(text, lexicon.motion, ctx)  # "the other way", "sorry, metres"
    if motion is not None:
        text = motion[0]
        reading.notes += [f"said as '{text}'", *((MORE,) if motion[1] else ())]
    text = taught_use(text, lexicon)  # "Now you try: tidy the desk.", "Would you mind tidying ...?"
    text = repeated_use(text, lexicon) or text  # "do 2 bunny hops": "bunny hop, then bunny hop"
    frame = read_lesson(text, lexicon, ctx) or read_service_question(text, lexicon) or read_question(text, lexicon, ctx) \
        or again_changed(text, lexicon, ctx)
    ending = ending_without(text, lexicon, ctx, read_lesson) if frame is None else None
    if ending is not None:  # "That's his lunch": the lesson's end, with words that fill no slot
        frame, reading.skipped = ending[0], ending[1]
    if isinstance(frame, TeachEnd) and frame.steps:  # "ez thats it": no step said before the end
        frame, reading.skipped = ending_steps_known(frame, lexicon)
    if isinstance(frame, Teach) and not ctx.teaching:
        mention_named(frame, lexicon, ctx)  # "You put it on the white table.": it is the lesson's thing
    if isinstance(frame, Teach) and frame.skipped:  # "... for Sam": who it is for is no part of the lesson
        said = [as_typed_in(text, w) for w in frame.skipped]
        reading.skipped += said
        reading.asides += said  # said back as an aside is: "(I skipped 'for Sam'.)"
    if frame is not None:  # a lesson opened, ended or said whole, "do it again", a question: the policy acts on it
        reading.utterance = replace(frame, text=text, words=tuple(t.text for t in lexicon.tag(text)))
        reading.question = isinstance(frame, Question)
        return None
    return text


def as_typed_in(text: str, words: str) -> str:
    """`words` as `text` has them typed ("for Sam" for "for sam")."""
    found = re.search(r"\s+".join(map(re.escape, words.split())), text, re.IGNORECASE)
    return found.group(0) if found else words
