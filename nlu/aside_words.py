"""The table of words said around an instruction that no slot needs: vocatives, interjections, politeness."""
from __future__ import annotations

ASIDE = "ASIDE"  # the kind of token of a word of this table, or of one found by its position below

# Calling the person or the robot: endearments, address terms. "be a dear and ..." is politeness around them.
VOCATIVES = (
    "sweetie", "sweetheart", "sweety", "honey", "hon", "hun", "dear", "dearie", "deary", "darling", "love", "luv",
    "lovey", "babe", "baby", "sugar", "pumpkin", "pal", "mate", "friend", "my friend", "bro", "bruh",
    "dude", "sir", "madam", "ma'am", "maam", "kiddo", "sunshine", "champ", "chief", "boss",
    "guys", "folks", "little guy", "little fella", "fella", "young man", "my dear", "my love", "old chap", "chap",
    "robo", "robby", "robbie", "bot", "little robot", "mister robot", "mr robot",
)
# Exclamations that carry no part of an instruction (none that starts one: "let's go", "come on", "hurry").
INTERJECTIONS = (
    "yay", "yippee", "hooray", "hurray", "hurrah", "woohoo", "woo", "whee", "wheee", "oops", "whoops", "oopsie",
    "whoopsie", "oops a daisy", "oopsy daisy", "oopsie daisy", "whoops a daisy", "upsy daisy", "ups a daisy",
    "gosh", "golly", "gee", "geez", "jeez", "goodness", "my goodness", "goodness me", "oh my", "oh dear", "dear me",
    "oh my goodness", "darn", "darn it", "gosh darn it", "dang", "dang it", "damn it", "drat", "phew",
    "whew", "ugh", "meh", "aw", "aww", "yo", "hehe", "heh", "ha", "haha", "lol", "chop chop",
    "quick quick", "hup", "voila", "ta da", "tada", "alrighty", "righto", "okey dokey", "okie dokie", "ahoy",
    "bingo", "attaboy", "atta boy", "whoa", "wow", "ooh la la", "hmph", "welp", "yikes",
    "oh boy", "boy oh boy",
)
# Politeness made of a vocative: "be a dear and go to the lab".
_POLITE = tuple(f"be {article} {v}{tail}" for v in ("dear", "love", "darling", "sweetie", "sweetheart", "doll",
                                                      "pal", "good robot", "good boy", "good girl", "star")
                for article in ("a",) for tail in ("", " and")) + ("be an angel", "be an angel and")
ASIDE_PHRASES: tuple[str, ...] = (*VOCATIVES, *INTERJECTIONS, *_POLITE)

# Quantifiers people put before the things they name ("all the blocks", "both boxes"): the robot acts on one
# thing at a time, so the phrase is read as naming one, and it asks which when several fit.
QUANTIFIERS = ("all", "both", "every", "each", "all of", "both of", "each of")
