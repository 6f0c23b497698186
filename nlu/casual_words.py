"""How people say a lesson's words casually: spellings written as they sound, and a lesson named with a light verb."""

# Casual spellings of a lesson's frame words, said as they are written out: "lemme show you", "gonna teach you".
CASUAL_FORMS = {"lemme": "let me", "gonna": "going to", "wanna": "want to", "gotta": "got to", "imma": "i'm going to",
                "ima": "i'm going to", "i'ma": "i'm going to", "u": "you", "ur": "your", "hafta": "have to",
                "im": "i'm", "ya": "you", "ill": "i'll", "yall": "you all", "gimme": "give me", "lets": "let's",
                "finna": "going to",
                # chat spellings of function words: "loosen it w the wrench", "night check pls", "chicken n fries"
                "w": "with", "n": "and", "pls": "please", "plz": "please", "thx": "thanks", "ty": "thank you",
                "bc": "because", "abt": "about", "tho": "though", "rn": "right now"}
# "2" for "to" before what a verb goes to ("go 2 the lab"); before a unit or a thing it is a number.
CHAT_TO = ("2",)
CHAT_TO_BEFORE = ("the", "a", "an", "my", "your", "its", "this", "that")
# A lesson named with a light verb ("do a dogleg", "make a fruit plate", "have a look around the lab"): its use
# may leave the article out or say another ("do the dogleg"), and name who it is for ("make me a fruit plate").
LIGHT_VERBS = ("do", "make", "have", "take", "give", "go for", "run")
LIGHT_ARTICLES = ("a", "an", "the", "some", "my", "your", "our")
LIGHT_FOR = ("me", "us")
