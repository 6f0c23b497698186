"""Correction-aware language understanding: lexicon from the world, lark grammar, typed semantics."""
from nlu.lexicon import Entity, Lexicon
from nlu.semantics import Arg, Instruction, Problem, Reading, Ref, Utterance
from nlu.understand import understand

__all__ = ["Entity", "Lexicon", "Arg", "Instruction", "Problem", "Reading", "Ref", "Utterance", "understand"]
