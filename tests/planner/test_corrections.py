"""The sentence table of issue 3: editing terms at both ends, negatives that are not corrections,
in-utterance repairs and every kind of substitution, read by the real nlu against real worlds."""
from __future__ import annotations

import pytest

from nlu import Context, Entity, Lexicon, understand
from nlu.words import EDITING_TERMS
from repl.session import Session
from repl.world_language import entities, locations


def _context(session: Session) -> Context:
    return Context(where=lambda sym: locations(session.facts()).get(sym))


def conversation(world: str, *utterances: str) -> list:
    """Each utterance read in turn; an instruction understood becomes what the next one may correct."""
    s = Session(world)
    ctx = _context(s)
    out = []
    for text in utterances:
        r = understand(text, s.lexicon, ctx)
        out.append(r)
        if r.resolved is not None:
            ctx.last = r.resolved
    return out


TERMS = [*EDITING_TERMS, "instead"]


@pytest.mark.parametrize("term", TERMS)
def test_editing_term_at_the_start_corrects(term):
    first, second = conversation("blocks", "Grab the square block.", f"{term.capitalize()}, grab the arch block.")
    assert second.corrects is not None and str(second.resolved) == "graspObject(yellow_arch_block)"


@pytest.mark.parametrize("term", TERMS)
def test_editing_term_at_the_end_corrects(term):
    first, second = conversation("blocks", "Grab the square block.", f"Grab the arch block, {term.upper()}!")
    assert second.corrects is not None and str(second.resolved) == "graspObject(yellow_arch_block)"


# Utterances with an editing term that share no structure with the instruction before: not corrections.
NEGATIVES = [
    ("Wait for me to give you the block", "OK, I'll wait."),
    ("Well done", "Thank you."),
    ("No thanks", "You're welcome."),
    ("Sorry, where are you?", None),
    ("Wait, what are you doing?", None),
    ("Well, thank you.", "You're welcome."),
    ("Sorry, go to the white table.", "OK, after I pick up the red square block."),  # done after, not instead
    ("Could you go to the white table, please?", "OK, after I pick up the red square block."),
    ("Sorry, my phone rang.", "No problem."),  # talk that names nothing of the task: the task goes on
    ("Oops, I spilled my coffee.", "No problem."),
    ("Thanks!", "You're welcome."),
    ("Hello there.", "Hello."),
    ("Okay.", "Mm-hm."),
    ("Great, thanks.", None),
    ("How are you?", "I'm fine, thank you."),
    ("I'm back.", "Welcome back."),
    ("Well, it is a nice day.", None),
    ("Sorry, what are you doing?", None),
    ("No problem.", None),
]


@pytest.mark.parametrize("text, reply", NEGATIVES)
def test_negatives_are_not_corrections_and_keep_the_goal(text, reply):
    s = Session("blocks")
    s.say("Grab the square block.")
    replies = s.say(text)
    if reply is not None:
        assert replies == [reply]
    assert s.readings[-1].corrects is None
    assert "cancelled" not in [e.kind for e in s.log]
    assert s.goals.current is not None and "square" in s.goals.current.description


@pytest.mark.parametrize(
    "text, meant",
    [
        ("Pass me the green, ah, no, ah, red box.", "graspObject(red_box)"),
        ("Get me the red, uhm, no the blue box.", "graspObject(blue_box)"),
        ("Grab the the uh yellow block.", "graspObject(yellow_arch_block)"),
        ("Um, grab the, er, star block.", "graspObject(orange_star_block)"),
    ],
)
def test_repairs_inside_one_utterance(text, meant):
    (r,) = conversation("blocks", text)
    assert str(r.resolved) == meant and r.corrects is None


SUBSTITUTIONS = [
    ("office", "Retrieve the block from the Alpha desk.", "Actually, use the Beta desk.", "retrieveFrom(blue_block,beta_desk)"),
    ("blocks", "Grab the square block.", "Actually, try the arch one.", "graspObject(yellow_arch_block)"),
    ("tools", "Turn it with the socket.", "I mean, try the pliers.", "turnWith(bolt,pliers)"),
    ("blocks", "Pick up a box from the white table.", "Actually, from the blue table.", "retrieveFrom(green_box,blue_table)"),
    ("blocks", "Pick up a box from the white table.", "Actually, pick one up from the blue table.", "retrieveFrom(green_box,blue_table)"),
    ("map", "Move down.", "Move up instead.", "move(up,1)"),
    ("map", "Go to the lake.", "Actually, go to the city.", "goTo(city)"),
    ("office", "Go to the Beta desk.", "Actually, go to the Alpha desk.", "goTo(alpha_desk)"),
    # beyond the paper (§6): "the other one" is not what was meant before; the place follows the object
    ("office", "Go to the Beta desk.", "No, the other desk.", "goTo(alpha_desk)"),
    ("office", "Go to the Beta desk.", "Sorry, go to the other one.", "goTo(alpha_desk)"),
    ("office", "Retrieve the block from the Alpha desk.", "No, the other one.", "retrieveFrom(blue_block,beta_desk)"),
    ("office", "Retrieve the red block from the Alpha desk.", "Actually, the blue one.", "retrieveFrom(blue_block,beta_desk)"),
    ("blocks", "Grab the red box.", "Actually, a different box.", "graspObject(green_box)"),
]


@pytest.mark.parametrize("world, first, correction, meant", SUBSTITUTIONS)
def test_substitutions(world, first, correction, meant):
    a, b = conversation(world, first, correction)
    assert a.resolved is not None
    assert str(b.resolved) == meant
    assert b.corrects == a.resolved


def test_the_other_one_among_several_asks_which_and_takes_the_answer():
    s = Session("blocks")
    assert s.say("Grab the red box.") == ["OK."]
    assert s.say("No, the other box.") == ["Which box do you mean: the green box or the blue box?"]
    assert s.say("The blue one.") == ["OK."]
    assert s.goals.current is not None and s.goals.current.description == "pick up the blue box"
    assert Session("office").say("Go to the other desk.") == ["Which desk do you mean: the Alpha desk or the Beta desk?"]


def test_relative_moves_are_marked_relative_and_a_corrected_one_counts_from_where_it_began():
    a, b = conversation("map", "Move down.", "Move up instead.")
    assert a.resolved.relative and b.resolved.relative
    s = Session("map")
    assert s.say("Move down.") == ["OK."]
    s.advance(2.5)  # part of the way down
    assert s.say("Move up instead.") == ["OK."]
    assert s.run_until_idle(60)
    assert s.holds(("cell", "robot", "0", "1"))  # one up from where the move down began, not from where it got to


def _kitchen_lexicon() -> Lexicon:
    """Meals and foods as the kitchen world will give them (the kitchen world itself is a later issue)."""
    foods = ["peanut butter", "orange juice", "grapes", "fries", "soda", "chicken", "peaches", "cereal", "milk"]
    ents = [Entity(f.replace(" ", "_"), f, "food", label=f"the {f}") for f in foods]
    meals = {"one": ("peaches", "cereal", "milk"), "two": ("peanut_butter", "orange_juice", "grapes"),
             "three": ("soda", "fries", "chicken")}
    ents += [Entity(f"meal_{n}", "meal", "meal", (n,), (), f"meal number {n}", parts) for n, parts in meals.items()]
    return Lexicon(ents)


def test_meal_substitutions():
    lex, ctx = _kitchen_lexicon(), Context()
    first = understand("Deliver meal number two.", lex, ctx)
    ctx.last = first.resolved
    swap = understand("Deliver meal number two with fries instead of grapes.", lex, ctx)
    assert str(swap.resolved) == "deliver(meal_two) [fries instead of grapes]" and swap.corrects == first.resolved
    ctx.last = swap.resolved
    other = understand("Deliver meal number one instead.", lex, ctx)
    assert str(other.resolved) == "deliver(meal_one)" and other.corrects is not None
    # a correction not understood in full halts and asks (it names the meal, so it is about the task)
    assert understand("Deliver meal number one with fries instead of grapes.", lex, ctx).problem.reply == \
        "Meal number one has no grapes. What should I do instead?"


def test_ambiguous_description_asks_and_takes_the_answer():
    s = Session("blocks")
    assert s.say("Grab the red one.") == ["Which one do you mean: the red square block or the red box?"]
    assert s.say("The box.") == ["OK."]
    assert s.goals.current is not None and "red box" in s.goals.current.description


def test_description_that_fits_nothing_says_so():
    assert Session("blocks").say("Grab the green arch block.") == ["I don't see a green arch block."]


def test_entities_carry_semantic_types():
    types = {e.symbol: e.sem_type for e in entities(Session("tools").world.spec)}
    assert types["pliers"] == "tool" and types["bolt"] == "workpiece" and types["bench"] == "location"


def test_a_tool_not_for_the_use_said_is_refused_and_one_corrected_to_does_what_it_is_for():
    s = Session("tools")
    assert s.say("Hit the bolt with the screwdriver.") == [
        "The screwdriver is not for hitting; I can turn, tighten or loosen with it."]
    assert s.goals.current is None
    assert s.say("Hit the bolt with the hammer.") == ["OK."]
    assert s.say("Actually, use the screwdriver.") == [
        "OK.", "The screwdriver is not for hitting, so I will turn the grey bolt with it."]
    assert s.goals.current is not None and s.goals.current.description == "turn the grey bolt with the screwdriver"
    assert s.say("No, try the mallet.") == ["OK.", "The mallet is not for turning, so I will hit the grey bolt with it."]
    # the study's substitutions keep their verb: each tool is for it
    assert s.say("Tighten it with the pliers.")[0].startswith("OK")  # queued after the hitting
    assert s.say("No, try the wrench.") == ["OK."]


def test_another_tool_is_one_for_the_same_use_and_the_other_one_widens_to_the_tools():
    s = Session("tools")
    assert s.say("Hit the bolt with the hammer.") == ["OK."]
    assert s.say("No, another tool.") == ["OK."]  # any other will do: the one that is for hitting
    assert s.goals.current is not None and s.goals.current.description == "hit the grey bolt with the mallet"
    s = Session("tools")
    assert s.say("Turn the bolt with the socket.") == ["OK."]
    assert s.say("Actually, use the other one.") == [  # there is no other socket: another tool, then
        "Which tool do you mean: the pliers, the hammer, the screwdriver, the wrench or the mallet?"]
    assert s.say("The wrench.") == ["OK."]
    assert s.goals.current is not None and s.goals.current.description == "turn the grey bolt with the wrench"
    assert Session("tools").say("Grab the tool.")[0].startswith("Which tool do you mean: the socket, the pliers")
    s = Session("tools")  # an answer to "which tool" keeps the verb said: an unfit one is refused, the question stays
    assert s.say("Hit the bolt with the tool.")[0].startswith("Which tool do you mean:")
    assert s.say("The screwdriver.") == ["The screwdriver is not for hitting; I can turn, tighten or loosen with it."]
    assert s.say("The hammer.") == ["OK."]
    assert s.goals.current is not None and s.goals.current.description == "hit the grey bolt with the hammer"

