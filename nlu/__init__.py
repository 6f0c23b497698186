"""Correction-aware language understanding: lexicon from the world, lark grammar, typed semantics."""
from nlu.lexicon import Entity, Lexicon
from nlu.reference import Discourse
from nlu.semantics import Arg, Instruction, Problem, Reading, Ref, Utterance
from nlu.understand import Context, understand

__all__ = ["Entity", "Lexicon", "Discourse", "Context", "Arg", "Instruction", "Problem", "Reading", "Ref", "Utterance",
           "understand"]
