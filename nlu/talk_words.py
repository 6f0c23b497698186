"""The words of small talk: what the robot answers when nothing of the task is named, and the common words that
make talk, not an instruction."""
from __future__ import annotations

# Small talk: what the robot answers when nothing of the task is named; the task goes on. The first row
# whose phrase occurs in the utterance answers it.
TALK_ACK = "Mm-hm."  # "OK." is a promise (a goal taken, a correction applied, a stop done): talk gets this
SMALL_TALK = (
    (("sorry", "excuse me", "oops", "my bad", "pardon", "apologies", "whoops"), "No problem."),
    (("thank you", "thanks", "cheers", "ta"), "You're welcome."),
    (("good morning", "good afternoon", "good evening", "good day"), "Hello."),  # a greeting before "good" as praise
    (("well done", "good job", "great", "nice", "good", "perfect", "awesome", "excellent", "brilliant", "cool"),
     "Thank you."),
    (("hello", "hi", "hey", "good morning", "good afternoon", "good evening", "howdy"), "Hello."),
    (("how are you", "how's it going", "how are things"), "I'm fine, thank you."),
    (("bye", "goodbye", "see you", "good night"), "Goodbye."),
    (("i'm back", "i am back"), "Welcome back."),
    (("yes", "yeah", "yep", "sure", "right", "okay", "ok", "alright", "fine", "no problem"), TALK_ACK),
)

# Common words of small talk that are no instruction of their own: an utterance made only of these (and
# unknown words) is talk, not an unknown action ("my phone rang" is not "I don't know how to my").
TALK_WORDS = (
    "i", "i'm", "im", "me", "my", "mine", "you", "your", "you're", "it", "it's", "its", "is", "was", "were", "am",
    "are", "be", "been", "we", "we're", "they", "he", "she", "this", "that", "that's", "there", "there's",
    "here", "oh", "ah", "whatever", "yes", "yeah", "what", "how", "who", "why", "when", "did", "have", "has", "had", "do",
    "does", "a", "an", "the", "of", "in", "on", "at", "to", "for", "and", "or", "but", "so", "very", "really",
    "just", "ok", "okay", "well", "hi", "hello", "bye", "thanks", "sorry", "phone", "rang", "back", "sec",
    "second", "minute", "moment", "something", "someone", "somebody", "door", "coffee", "lunch", "weather",
    "today", "tomorrow", "got", "get", "go", "going", "gonna", "let", "need", "want", "like", "think", "know",
    "see", "look", "looks", "nice", "good", "great", "fine", "cool", "hmm", "lol", "haha", "wow", "bad", "not",
    "someone", "anyone", "no", "worries", "worry", "about", "way", "rush", "wrong", "right",
)
