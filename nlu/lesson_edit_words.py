"""Words of lesson edits said in people's own ways (nlu/lesson_edits.py): the verbs and pointers of taking a
step back, the lead-ins and asides around an edit, and the words of putting steps in another order."""
from __future__ import annotations

# "revert that", "forget that one", "ignore the last one": a verb of taking back and what it points at.
TAKE_BACK_VERBS = {
    "scratch": ("scratch", "undo", "revert", "forget", "cancel", "delete", "remove", "strike", "erase", "ignore",
                "take back", "unsay", "scrap", "nix", "disregard"),
    "skip": ("skip", "leave out", "omit"),
}
TAKE_BACK_POINTERS = ("that", "it", "this", "that one", "this one", "the last one", "that last one", "the last",
                      "that step", "this step", "the last step", "that last step", "that last bit", "that bit",
                      "the last bit", "the last thing", "that last thing", "that last", "the previous step",
                      "the previous one", "what you just did", "what i just said", "that move", "the last move",
                      "that last part", "the last part", "that part", "this part", "that last piece", "that piece",
                      "what i said", "what i just told you", "the last thing i said", "that last instruction")
# "take it back", "take that one back": the pointer said between the two words.
SPLIT_VERBS = {"take back": "scratch", "leave out": "skip"}
# Said as a whole: "don't do that", "that was wrong", "wrong step".
WHOLE = {
    "scratch": ("don't do that", "don't do that one", "do not do that", "do not do that one", "don't do this",
                "that was wrong", "that one was wrong", "that's wrong", "that is wrong", "wrong step", "not that step",
                "that was a mistake", "that was not right", "that wasn't right", "i got that wrong",
                "i got that one wrong", "undo undo", "back up a step"),
    "skip": ("we don't need that", "we do not need that", "no need for that", "don't need that", "not needed"),
}
# Clauses around an edit that carry nothing of it: "oh dear", "silly me", "my mistake", "lol".
LEAD_INS = ("oh dear", "dear me", "oh dear me", "silly me", "my mistake", "my bad", "ugh", "nah", "lol", "oh man",
            "oh boy", "dear", "oh well", "whoops", "oopsie", "uh oh", "damn", "darn", "no no", "no no no", "wait",
            "wait wait", "hold on", "hang on", "yikes", "hmm", "sorry about that", "my fault", "i made a mistake",
            "i make mistake", "i make a mistake", "i am wrong", "i'm wrong", "i was wrong", "wrong", "wrong one",
            "excuse me", "pardon", "sorry sorry", "argh", "meh", "bruh", "omg", "oh god", "goodness", "oh goodness",
            "wrong verb", "wrong word", "wrong place", "wrong thing", "my english", "sorry my english", "negative",
            "correction", "scratch", "nope nope", "i mean", "i meant", "not this one", "not that one", "please",
            "let me correct myself", "correct myself", "let me correct that", "i misspoke", "i mis-spoke",
            "let me rephrase", "let me rephrase that", "slip of the tongue", "i said it wrong", "i said that wrong",
            "wait a second", "wait a minute", "wait a sec", "hold up", "one second", "one moment", "ah no",
            "oh no", "hmm no", "no sorry", "sorry no", "ah sorry", "oh sorry")
# Who the person speaks to, said around an edit ("undo that last part, class"): no part of it.
VOCATIVES = ("class", "kids", "children", "everyone", "everybody", "folks", "guys", "dear", "honey", "sweetie",
             "sweetheart", "love", "buddy", "pal", "mate", "friend", "robot", "little one", "my friend", "son")
# "the bridge first, then the forest": the steps just said, in another order.
FIRST = ("first", "comes first", "goes first", "is first", "come first", "go first", "first of all")
THEN = ("then", "and then", "after that", "and after that", "next", "and next", "second", "and")
OTHER_WAY = ("the other way round", "the other way around", "other way round", "other way around",
             "the other way", "swap them", "swap those", "swap the order", "reverse that", "reverse them",
             "reverse the order", "in the other order", "the other order", "backwards")
