"""Words of a line before it is parsed: the misspellings taken as words (said once), and the words the robot does
not know: an action it cannot do, a word in a slot it cannot fill, or a word that fills no slot (skipped)."""
from __future__ import annotations

from nlu import talk
from nlu import words as W
from nlu.context import Context
from nlu.lexicon import Token
from nlu.semantics import Problem, Reading
from nlu.unknown_activities import unknown_activity
from nlu.unknown_things import unknown_thing


def note_guesses(reading: Reading, tokens: list[Token], ctx: Context) -> None:
    """'(I took 'dsek' as 'desk'.)', once per word and session; `:why` lists every guess."""
    for t in tokens:
        if t.said and t.kind not in ("UNKNOWN", "ASIDE"):
            reading.guessed.append((t.said, t.text))
            if (t.said, t.text) not in ctx.told:
                ctx.told.add((t.said, t.text))
                reading.remarks.append(f"(I took '{t.said}' as '{t.text}'.)")


def drop_unknown(reading: Reading, tokens: list[Token]) -> list[Token]:
    """Unknown words: the action the robot does not know, a word in a slot it cannot fill, or a word that
    fills no slot ("the Beta desk pronto"), which is skipped and listed by `:why`. Talk that names nothing of
    the task gets a short reply."""
    unknown = [i for i, t in enumerate(tokens) if t.kind == "UNKNOWN"]
    if not unknown:
        return tokens
    activity = unknown_activity(tokens)
    if activity is not None:  # "do 2 bunny hops": an activity it has no word for, named with how to teach it
        reading.problem, reading.question = Problem(activity), False  # "Could you do a dance?" asks it done
        return tokens
    verb = talk.unknown_verb(tokens)
    if verb is not None:
        reading.problem = Problem(f"I don't know how to {verb.text}.")
        return tokens
    if not talk.names_task(tokens, talk.flags_correction(tokens)):
        if talk.sounds_like_talk(tokens):
            reading.talk = True  # the words it does not know are kept, so the reply never says "OK." to them
            reading.unknown = [tokens[i].said or tokens[i].text for i in unknown if tokens[i].text not in W.TALK_WORDS]
        else:  # "flibber jabber", "机器人去桌子": nothing it knows at all
            reading.problem = Problem(f"I don't know the word '{tokens[unknown[0]].said or tokens[unknown[0]].text}'.")
        return tokens
    slot = next((i for i in unknown if talk.in_slot(tokens, i)), None)
    if slot is not None:  # a thing or place the world has not is asked about; a word in one is named
        reading.problem = Problem(unknown_thing(tokens, slot) or
                                  f"I don't know the word '{tokens[slot].said or tokens[slot].text}'.")
        return tokens
    reading.skipped += [tokens[i].text for i in unknown]
    reading.unknown = [tokens[i].said or tokens[i].text for i in unknown]
    return [t for t in tokens if t.kind != "UNKNOWN"]
