"""The table of colloquial verbs: slang and everyday verbs whose meaning is one of the robot's own ("yeet the block
onto the desk" is putting it there, "snag the red block" taking it). Each is read as the verb it means, in every
form a person says it ("yeeting", "chucked", "stuck"); the lexicon (nlu/words.py's VERBS), and from it the
speech grammar and the completion, take them from here. Taught under one of these words, a lesson is a verb of
its own (the person teaches it because they think the robot does not know it), which is then used by that name."""
from __future__ import annotations

# said -> the robot's own verb it means (a key of nlu/words.py's VERBS)
COLLOQUIAL_VERBS = {
    # putting a thing somewhere
    "yeet": "put", "chuck": "put", "toss": "put", "plop": "put", "plonk": "put", "stick": "put", "pop": "put",
    "shove": "put", "bung": "put", "dump": "put", "sling": "put", "fling": "put", "lob": "put",
    # taking hold of a thing
    "snag": "grab", "nab": "grab", "yoink": "grab", "swipe": "grab", "grab ahold of": "grab",
    "grab hold of": "grab", "get ahold of": "grab", "get hold of": "grab", "take hold of": "grab",
    "snatch": "grab", "scoop": "grab", "scoop up": "grab",
    # going somewhere
    "scoot": "go", "mosey": "go", "zoom": "go", "trundle": "go", "wander": "go", "pop over": "go", "nip": "go",
    "nip over": "go", "scoot over": "go", "head over": "go", "hop over": "go", "shoot over": "go",
}
# Past forms no rule makes.
# ("stuck", "shot" are left out: "the drawer is stuck" says how a thing is, and does nothing to it.)
_PAST = {"stick": (), "fling": ("flung",), "sling": ("slung",), "get": ("got",), "take": ("took", "taken"),
         "shoot": ()}
_VOWELS = "aeiou"


def _doubles(verb: str) -> bool:
    """A short verb that ends consonant, vowel, consonant doubles its last letter ("plop" -> "plopped")."""
    return len(verb) <= 4 and len(verb) >= 3 and verb[-1] not in _VOWELS + "wxy" and verb[-2] in _VOWELS \
        and verb[-3] not in _VOWELS


def forms(verb: str) -> tuple[str, ...]:
    """The forms of a verb a person says: "yeet" -> yeet, yeets, yeeted, yeeting; "plop" -> plopped, plopping."""
    stem = verb + verb[-1] if _doubles(verb) else verb[:-1] if verb.endswith("e") else verb
    plural = verb + "es" if verb.endswith(("s", "sh", "ch", "x", "z")) else verb + "s"
    return verb, plural, *_PAST.get(verb, (stem + "ed",)), stem + "ing"


def colloquial_forms() -> dict[str, str]:
    """Every form of every colloquial verb, a phrase's first word inflected -> the robot's verb it means."""
    out: dict[str, str] = {}
    for said, meant in COLLOQUIAL_VERBS.items():
        head, *rest = said.split()
        for form in forms(head):
            out.setdefault(" ".join([form, *rest]), meant)
    return out


COLLOQUIAL_FORMS = colloquial_forms()


def base_of(word: str) -> str | None:
    """The colloquial verb an inflected form is of ("yoinking" -> "yoink"); None when it is of none."""
    for said in COLLOQUIAL_VERBS:
        if " " not in said and word in forms(said):
            return said
    return None
