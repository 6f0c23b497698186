"""The frames that end a lesson by naming it, in the many ways people put them together: "that's how you X",
"and so that was how we X", "this is how I'd X", "that's exactly how you'd X", "and that, my friend, is how
you X". A table of each part, and one reader of their order, instead of a list of every whole phrase."""
from __future__ import annotations

# Said before the frame: "and", "so", "okay so", "right, and"
LEADS = ("and", "so", "now", "ok", "okay", "right", "well", "there", "see", "yep", "yes", "yeah", "alright", "then",
         "yo", "look")
# What points at what was shown: "that's", "that is", "this was"; "that, my friend, is": an aside between
POINTERS = ("that's", "thats", "this's", "that", "this")
BE = ("is", "was", "'s")
# Between the pointer and "how": "that's exactly how", "that is basically how", "that's just how"
DEGREES = ("exactly", "basically", "just", "really", "precisely", "simply", "pretty much", "more or less", "all")
# Who does it: "how you", "how we'd", "how I would", "how to", "how one", "how people"
SUBJECTS = ("you", "we", "i", "one", "people", "ya", "u", "to", "y'all", "you all", "folks", "somebody", "someone",
            "a robot", "robots")
CONTRACTED = {"you'd": "you", "we'd": "we", "i'd": "i", "you'll": "you", "we'll": "we", "i'll": "i", "ya'd": "ya"}
# How they do it: "how you would", "how we usually", "how I like to"
# ("do" and "get to" are not among them: "that's how you do the tidying", "that's how you get to the farm")
MODALS = ("would", "should", "can", "could", "will", "might", "must", "may", "usually", "always", "normally",
          "generally", "like to", "want to", "have to", "need to", "are going to", "am going to", "gonna", "ought to",
          "tend to", "are supposed to", "am supposed to", "is supposed to", "are to")
# An aside a pointer may take before its verb: "that, my friend, is how you ..."
ASIDE_WORDS = 4


def _phrase_at(words: list[str], i: int, phrases: tuple[str, ...]) -> int:
    """How many words of the longest of `phrases` stand at words[i:] (0: none)."""
    return max((len(p.split()) for p in phrases if words[i: i + len(p.split())] == p.split()), default=0)


def _after_pointer(words: list[str], i: int) -> int | None:
    """Where "how" may stand after the pointer at words[i] ("that's" / "that is" / "that, my friend, is")."""
    word = words[i]
    if word in ("that's", "thats", "this's"):
        return i + 1
    if i + 1 < len(words) and words[i + 1] in BE:
        return i + 2
    if i + 1 < len(words) and words[i + 1] == ",":  # "that, my friend, is how ..."
        rest = words[i + 2:]
        if "," in rest[:ASIDE_WORDS + 1]:
            j = i + 2 + rest.index(",") + 1
            if j < len(words) and words[j] in BE:
                return j + 1
    return None


def named_end(words: list[str]) -> int:
    """How many words at the start of `words` are a frame that ends a lesson with its name ("and so that's
    how we'd" in "and so that's how we'd tidy away"); 0 when they are none, or when no name follows."""
    i = 0
    while i < len(words) and (words[i] in LEADS or words[i] == ","):
        i += 1
    if i >= len(words) or words[i] not in POINTERS:
        return 0
    j = _after_pointer(words, i)
    if j is None:
        return 0
    j += _phrase_at(words, j, DEGREES)
    n = how_frame(words[j:]) or _called(words, j)
    return j + n if n else 0


# The name said outright: "that's called red shuffle", "this is named red sweep", "that is what I call ..."
CALLED = ("called", "named", "known as", "what i call", "what we call", "what you call", "what i'd call",
          "what i would call", "what we'd call", "what we would call")


def _called(words: list[str], j: int) -> int:
    n = _phrase_at(words, j, CALLED)
    return n if n and j + n < len(words) and words[j + n] != "," else 0


def how_frame(words: list[str]) -> int:
    """How many words at the start of `words` are "how" with who does it and how they do ("how we'd", "how I
    would", "how to", "how you"), when a name follows: "watch how I'd store a block"; 0 otherwise."""
    if not words or words[0] != "how":
        return 0
    j = 1
    if j < len(words) and words[j] in CONTRACTED:
        j += 1
    else:
        j += _phrase_at(words, j, SUBJECTS)
    j += _phrase_at(words, j, MODALS)
    return j if j < len(words) and words[j] != "," else 0


# What points at the name before "how ...": "Watch me, this is how I'd ...", "Watch me do this, it's how we ..."
HOW_POINTERS = ("this is", "it's", "it is", "here's", "here is", "that's", "that is", "this's", "thats", "heres",
                "this is just", "it's just", "this is exactly")


def before_how(rest: list[str]) -> list[str]:
    """An opening's words from their "how ..." when only a comma and a pointer come before it ("Watch me, this
    is how I'd store a block"); else `rest` as it is."""
    bare = list(rest)
    while bare[:1] == [","]:
        bare = bare[1:]
    bare = bare[_phrase_at(bare, 0, HOW_POINTERS):]
    return bare if how_frame(bare) else rest


def modal_at(words: list[str], i: int) -> int:
    """How many words at words[i:] say how they do it ("would", "usually", "like to"), when a name follows."""
    n = _phrase_at(words, i, MODALS)
    return n if i + n < len(words) and words[i + n] != "," else 0


# What names the lesson just shown outright, the name after it ("that's a red run", "call that the red drop",
# "this one we call it red carry", "that procedure is called red handoff"): the pointer, a word for what was
# shown, its verb, and a naming word.
_SHOWN = ("procedure", "route", "one", "thing", "move", "trick", "routine", "bit", "part", "task", "job", "dance",
          "sequence", "lesson", "little", "whole")
_CALL = ("call that", "call it", "call this", "we call it", "we call this", "we call that", "i call it", "i call this",
         "i call that", "let's call it", "let's call this", "let's call that", "we'll call it", "i'll call it",
         "you can call it", "name it", "call this one", "we call", "i call", "they call it", "people call it")


def pointer_at(words: list[str]) -> int:
    """How many words at the start of `words` point at what was just shown to name it ("that's", "this was",
    "that procedure is called", "call it", "this one we call it"), when a name follows; 0 otherwise."""
    j = _phrase_at(words, 0, _CALL)
    if not j:
        i = 0
        while i < len(words) and words[i] in LEADS:
            i += 1
        if i >= len(words) or words[i] not in POINTERS:
            return 0
        shown = _phrase_at(words, i + 1, _SHOWN) if words[i] in ("that", "this") else 0
        at = _after_pointer(words, i + shown)
        if at is None and shown:  # "this one we call it red carry"
            n = _phrase_at(words, i + shown + 1, _CALL)
            at = i + shown + 1 + n if n else None
        if at is None:
            return 0
        j = at + _phrase_at(words, at, DEGREES)
        j += _phrase_at(words, j, CALLED) or _phrase_at(words, j, _CALL)
    return j if j < len(words) and words[j] != "," else 0
