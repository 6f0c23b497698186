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

# Clauses said around a step that add none: a reason, a purpose, a memory, a remark ("..., because the patient is
# waiting", "... so Grandma can see it", "..., that's where my grandson sits", "He won't eat anything else!").
# Subordinators that open such a clause wherever they stand after the step, typed together or not.
REASON_LEADS = ("because", "cause", "'cause", "cuz", "coz", "cos", "bc", "since", "so that", "just like", "just as",
                "the way", "same as", "like", "as", "so", "when", "whenever", "while", "for when")
# Of those, the ones that open an aside only with a subject after them ("so Grandma can see it", "like I used to",
# "as you can see", "when the plate comes by"): "so then ...", "as well", "like this" are no asides.
NEED_SUBJECT = frozenset({"like", "as", "so", "when", "whenever", "while", "since", "for when", "where", "the way"})
# Leads that open an aside only after a comma or as a sentence of its own ("..., where the post comes in").
REMARK_LEADS = ("that's where", "that's why", "that's because", "that's what", "that's when", "that's who",
                "thats where", "thats why", "thats because", "that is where", "that is why", "which", "who",
                "whose", "where", "it's", "its", "it is", "it was", "there's", "theres", "there is", "there are",
                "there was", "you know", "you see", "i think", "i guess", "i used to", "we used to", "i always",
                "i love", "i like", "i hope", "i remember")
# Of those, leads after which a thing named may be what the person corrects ("it's the blue one"): a clause that
# names a thing of the world is then no aside.
MAY_NAME = frozenset({"it's", "its", "it is", "it was", "there's", "theres", "there is", "there are", "there was",
                      "i think", "i guess", "i like", "i love"})
# Who may be said to do something in an aside: a pronoun, a possessive before a person ("my grandson"), anyone.
SUBJECTS = frozenset({"i", "you", "u", "ya", "we", "he", "she", "they", "it", "everyone", "everybody", "someone",
                      "somebody", "people", "nobody", "anyone", "ur", "you're", "youre", "ure", "he's", "she's",
                      "they're", "theyre", "we're", "i'm", "im", "it's", "i've", "we've", "they've", "there's",
                      "my", "your", "his", "her", "our", "their", "the", "a", "an", "this", "that", "these", "those"})
# Subjects that open a sentence said about someone, not to the robot: "He won't eat anything else!".
TELLING_SUBJECTS = frozenset({"he", "she", "they", "we", "he's", "she's", "they're", "theyre", "we're", "hes",
                              "shes", "my", "your", "his", "her", "our", "their", "everyone", "everybody"})
# Words that say a clause corrects or takes back rather than remarks: such a clause is never left out.
CORRECTING = frozenset({"no", "not", "nope", "nah", "actually", "instead", "meant", "rather", "wait", "sorry",
                        "oops", "whoops", "correction", "don't", "dont", "undo", "scratch", "skip", "twice"})
# What may open an aside before its lead, left out with it: "..., and they loved it", "Oh, they loved that."
OPENERS = frozenset({"and", "oh", "ah", "aw", "aww", "well", "yeah", "yep", "ya"})
