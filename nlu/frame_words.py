"""The table of words said around a lesson's frame: asides, praise and filler at its ending, loose namings."""
from __future__ import annotations

from nlu.aside_words import VOCATIVES

# How "that's" is written: without its apostrophe, or in full.
ENDING_SPELLINGS = {"thats": "that's", "thts": "that's", "tht's": "that's", "heres": "here's", "theres": "there's",
                    "its": "it's", "whats": "what's", "ez": "easy", "pz": "peasy", "ezpz": "easy peasy",
                    "eazy": "easy", "ezy": "easy", "fin": "finished", "finito": "finished", "fini": "finished"}
# What points at what was shown, in its tenses and pointers ("this is all", "that was everything", "it was
# all"): as "that's", so each ending's table says it once.
ENDING_PHRASINGS = {"that is": "that's", "it is": "it's", "there is": "there's", "here is": "here's",
                    "this is": "that's", "this was": "that's", "that was": "that's", "it was": "it's",
                    "this's": "that's", "it's all": "that's all", "that be": "that's", "it be": "it's"}
# Words that fill an ending and change nothing: "that's basically it", "that's pretty much all".
ENDING_FILLERS = ("basically", "really", "pretty", "much", "just", "kind", "sort", "of", "actually", "literally",
                  "um", "uh", "erm", "like", "all in all", "honestly", "lol", "haha", "hehe", "xd", "innit")
# Words that may open a part of an ending: "and that's it", "ok that's all", "so, this is how to ...".
ENDING_LEADS = ("and", "so", "ok", "okay", "well", "oh", "right", "now", "alright", "yes", "yeah", "yep", "then",
                "great", "cool", "voila", "lol")
# Said with an ending, or after it: praise, thanks, a check the person was followed.
ENDING_TAILS = ("well done", "good job", "good work", "nice work", "thanks", "thank you", "thank you very much",
                "thanks a lot", "thanks so much", "got it", "get it", "you get it", "understand", "understood",
                "ok", "okay", "see", "you see", "easy", "easy peasy", "simple", "simple as that", "good boy",
                "good girl", "good robot", "clever robot", "clever", "great", "perfect", "brilliant",
                "lovely", "wonderful", "excellent", "awesome", "sweet", "yay", "cheers", "ta", "and that's that",
                "any questions", "questions", "alright", "right", "all right", "yes", "yeah", "cool",
                "no more", "nothing else", "that's the lesson", "clear", "is that clear", "ok then", "you did it",
                "did you get that", "did you get it", "can you remember that", "remember that", "remember it",
                "got that", "you got that", "have you got it", "you've got it", "makes sense", "make sense",
                "you understand", "do you understand", "understand me", "you follow", "you get it", "get it",
                "capisce", "comprende", "savvy", "yes", "you know")
VOCATIVE_PARTS = VOCATIVES
# "When I say X, I mean ...", in more of people's tenses and words (nlu/words.py's LESSON_SAY has the rest).
MORE_SAY = ("when i am saying", "when i'm saying", "if i'm saying", "if i am saying", "whenever i'm saying",
            "every time i say", "each time i say", "anytime i say", "any time i say", "when you hear me say",
            "if you hear me say", "whenever you hear me say", "when i tell you", "if i tell you", "when i ask for",
            "if i ask for", "when i ask you for", "if i ever say", "when i said", "when i will say", "when i says",
            "if i said", "when i do say", "when i talk about", "once i say")
# A label that names the lesson after it: "Lesson: retire the red block.", "New task - tidy the desk".
LABELS = ("lesson", "new lesson", "task", "new task", "skill", "new skill", "trick", "new trick", "procedure",
          "new procedure", "next lesson", "today's lesson", "lesson one", "lesson two", "exercise", "new exercise",
          "routine", "new routine", "job", "new job", "how to", "lesson time", "next task", "next trick")
# Said after a name never heard, pointing at the steps to come: "Patrol the bridge. Here's how."
AFTER_NAME = ("here's how", "here's how you do it", "here's how it's done", "here's how it goes", "this is how",
              "this is how you do it", "this is how it's done", "like this", "do it like this", "like so",
              "let me show you", "i'll show you", "i'll show you how", "let me show you how", "watch",
              "watch me", "watch how", "it goes like this", "it's like this", "goes like this", "you do it like this",
              "you do this", "do this", "here goes", "this way", "i'll teach you", "let me teach you",
              "i will show you", "i will show you how", "i will teach you", "here is how", "here is how you do it")
# More endings that do not name the lesson.
MORE_DONE = ("is like this", "it is like this", "it's like this", "that's like this", "is like that",
             "it's like that", "that's how it is", "is so", "it's so", "like that", "is all", "is finish", "is finished", "is ready", "is end", "finish now", "is over", "it's finish", "that's all", "it's all", "that's it", "this is it", "that's everything",
             "finish", "finished", "done", "that's it for that", "that's all there is", "that's it then",
             "that's all then", "that's it really", "end of", "and that is all", "that will do", "that'll do",
             "that's enough", "all good", "there you are", "there we are", "there we go", "there you go",
             "there it is", "simple as that", "and that's that", "it's done", "now it's done", "is done",
             "that's it for today", "that's it i think", "i think that's it", "i think that's all", "complete",
             "that's all you need", "that's all you do", "that's all you need to do", "lesson's over",
             "that's that done", "that's how it goes", "it's that easy", "that's how simple it is",
             "it's as easy as that", "and there you go", "and there you have it", "all done now", "done done",
             "finished now", "that's the end of it", "that's all for this one", "that's all for that one",
             # handing over to the learner ends the showing: "Ok your turn.", "Now you try."
             "your turn", "now your turn", "now it's your turn", "it's your turn", "you try", "now you try",
             "now you try it", "you try it", "your go", "now your go", "over to you", "now over to you",
             "now you do it", "you do it now", "now you", "your turn now", "let's see you do it", "try it yourself")
# How easy the whole was, said alone after the steps ("ez", "easy peasy", "piece of cake"): it ends the lesson;
# said after a step in the same line ("put it down, easy") it is only a tail of that step.
EVALUATION_ENDS = ("easy", "easy peasy", "simple", "simple as that", "easy as that", "as easy as that",
                   "piece of cake", "nothing to it", "nothing more to it", "no big deal", "that's easy", "so easy",
                   "super easy", "too easy", "very easy", "that's simple", "so simple", "easy enough", "not hard",
                   "not so hard", "see easy", "that's easy enough", "nothing to it really", "a piece of cake",
                   "that's a piece of cake", "child's play", "easy stuff", "easy as pie", "simple enough", "easy peasy lemon squeezy",
                   "easy breezy", "super simple", "that's that easy", "see how easy", "see how easy that is")
# Frames that point at what was just shown; the lesson's own words after them name it loosely.
LOOSE_ENDS = ("that's", "this is", "that was", "this was", "there's", "here's", "there you have",
              "and that's", "so that's", "now that's", "so this is", "now you've got", "you've got",
              "now you know", "now you can", "you can now", "now you've done", "you've done", "that's how to",
              "this is how to", "so this is how to", "that's how we", "this is how we", "that's how you",
              "that's how i", "that's what i call", "that's what we call", "that's what it means to",
              "that's what i mean by", "that's how")
ENDING_ARTICLES = ("a", "an", "the", "your", "my", "our", "some", "it", "all", "done", "ready", "is", "now", "how",
                   "to", "we", "you", "i")
# How many words an aside before an opening may have ("Quick,", "Watch closely,", "Right then, listen,").
LEAD_ASIDE_WORDS = 4
# Asides after an opening's name: "..., if you would", "..., it's ever so easy", "..., like my dad used to".
OPENING_ASIDES = ("if you would", "if you could", "if you don't mind", "if you do not mind", "if you please",
                  "if you like", "please", "it's", "it is", "this is", "like", "just like", "as", "the way",
                  "okay", "ok", "alright", "right", "because", "'cause", "cause", "so", "since", "which", "who",
                  "that", "you'll", "you will", "you'll see", "you see", "i", "we", "my", "our", "it", "for",
                  "while", "when", "with me", "thanks", "thank you", "ready", "are you ready", "yeah", "sweetheart",
                  "would you", "could you", "will you", "can you", "won't you", "in case", "promise", "trust me",
                  "honestly", "really", "now", "then", "okay")
# Said inside a lesson to the learner, not a step: answered briefly.
LESSON_ASIDES = ("are you ready", "ready", "you ready", "listen carefully", "listen", "listen up", "listen closely",
                 "pay attention", "pay attention now", "attention", "watch closely", "watch carefully", "watch this",
                 "watch", "look", "look here", "look carefully", "now watch", "watch me", "see", "observe",
                 "concentrate", "focus", "here we go", "ok here we go", "are you watching", "are you listening",
                 "you watching", "you listening", "are you with me", "you with me", "still with me",
                 "are you following", "follow me", "keep up", "stay with me", "this is important", "important",
                 "careful now", "careful", "carefully now", "this part is important", "now this is important",
                 "this bit is tricky", "this is the tricky bit", "this is the tricky part", "tricky bit", "next bit",
                 "hmm", "let me think", "let's see", "where was i",
                 "are you getting this",
                 "got that so far", "so far so good", "with me so far", "don't forget", "remember this",
                 "remember", "pay close attention", "eyes on me", "look at this", "check this out", "ready now")
# More openings, with the kind of lesson each opens (nlu/words.py's LESSON_OPENINGS has the rest).
MORE_OPENINGS = {
    **{p: "define" for p in ("this is how we", "here's how we", "here is how we", "this is how i", "here's how i",
                             "heres how we", "so this is how you", "so here's how you", "this is the way to",
                             "this is the way you", "here's the way to")},
    **{p: "teach" for p in ("i'll teach you how", "let me teach you how",
                            "i will learn you how to", "i'm going to teach you", "we're going to learn how to",
                            "we are going to learn how to", "we're going to learn to", "let's learn how to",
                            "let's learn to", "time to learn to", "you're going to learn to")},
    # said in the present, the lesson is taught as it is done
    **{p: "show" for p in ("now i teach you to", "i teach you", "i learn you how to", "i learn you to",
                           "i'm teaching you to", "i'm teaching you how to", "let me show you how", "i'll show you how", "i'm going to show you", "i'm showing you how to",
                           "i will show you", "let's see if you can learn to", "i'll show ya", "lemme show you")},
}
# More endings that name the lesson, after which its name follows ("this is how we tidy up").
MORE_ENDS = ("this is how we", "this is how to", "this is how i", "that's how we", "and this is how we",
             "so this is how to", "so this is how we", "so this is how you", "that's the way we", "that's the way you",
             "that's how one", "so now you know how to", "and now you know how to", "now you know how we",
             "you now know how to", "this is how one", "you know how to", "you know how we", "you now know how we")
# Endings that also acknowledge what the robot said: with no lesson going on they are no ending.
ACKNOWLEDGEMENTS = ("got it", "understood", "got that", "you got it", "do you understand", "ok done", "end",
                    "i'm done", "i am done", "we're done", "we are done", "done now", "stop learning")
# Said where a lesson's steps would be, pointing at those to come: "When I say X, I mean this:", "To X, do this:".
STEPS_TO_COME = ("this", "like this", "like so", "the following", "as follows", "the following steps", "these steps",
                 "do this", "you do this", "do the following", "do it like this", "you do it like this", "it like this",
                 "what i do", "what i'm doing", "what i am doing", "what i show you", "watch", "watch me", "watch this",
                 "here's how", "here goes", "this way", "it this way", "the way i show you", "i'll show you",
                 "let me show you", "i will show you", "listen", "listen carefully", "something like this",
                 "several things", "a few things", "a few steps", "some steps", "two things", "three things",
                 "two steps", "three steps", "this here", "these things", "the steps i tell you")

# "Watch ..." and its kin open a lesson whose steps follow and whose ending names it: the verb, and what people
# put after it ("Watch me closely.", "Now watch carefully.", "Just watch what I do.").
_WATCH_VERBS = ("watch", "now watch", "just watch", "ok watch", "okay watch", "so watch", "right watch")
_WATCH_AFTER = ("", "me", "this", "closely", "carefully", "me closely", "me carefully", "this closely",
                "this carefully", "now", "me now", "this now", "here", "what i do", "what i'm doing",
                "how it's done", "how i do it", "and see", "and learn", "me do this", "me do it", "this one")
_SHOW_OPENERS = ("let me", "lemme", "i'll", "i will", "i want to", "i wanna", "i'd like to", "i would like to",
                 "i'm going to", "i'm gonna", "i am going to", "gonna", "i", "now i", "i can", "let's", "i'm")
_SHOWN_THINGS = ("something", "a thing", "one thing", "something new", "a new thing", "something cool", "a trick",
                 "a little trick", "something else", "something now", "now something", "now one thing", "now",
                 "one thing now", "a new trick", "something fun", "a fun thing", "something useful", "a little thing",
                 "a cool trick", "a cool thing", "how it's done", "how i do it", "what i do", "this", "it")
WATCH_OPENINGS = {
    **{f"{v} {a}".strip(): "watch" for v in _WATCH_VERBS for a in _WATCH_AFTER},
    **{p: "watch" for p in ("let me show you something", "let me show you how it's done", "let me demonstrate",
                            "i'll demonstrate", "let me show you how it is done", "i'll show you something",
                            "yo watch this", "yo watch", "look watch me", "look at this", "look at me", "see this",
                            "check this out", "follow me", "copy me",
                            "do as i do", "do what i do", "observe me", "observe closely", "observe carefully",
                            "see how i do it", "watch how i do it", "look how i do it", "see how it's done",
                            "watch how it's done", "see what i do", "see what i'm doing")},
    # "I want to show you something.", "I'm gonna teach you a thing", "Let me teach you something new."
    **{f"{o} {v} you {t}".replace("  ", " ").strip(): "watch" for o in _SHOW_OPENERS for v in ("show", "teach")
       for t in _SHOWN_THINGS},
    # "See how I'd stow a block": named as it opens, only when who does it follows (nlu/ending_frames.how_frame)
    **{p: "how" for p in ("see how", "look how", "observe how", "now see how", "just see how", "look at how",
                          "see here how")}}
# "I'd like to show you my morning walk", "I wanna teach you the coffee run": a name follows (the tables above
# say the same words first where they have them).
SHOW_OPENINGS = {f"{o} {v} you": v for o in _SHOW_OPENERS for v in ("show", "teach") if o not in ("i", "let's", "i'm")}
