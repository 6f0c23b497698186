"""Understanding people as they talk: requests, everyday editing terms, numbers in words, misspellings, unknown
words, small talk, negative commands, sequences, and a robot that halts when a correction is not understood."""
from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from thorough import examples

from nlu import Context, understand
from repl import paraphrases
from repl.session import Session


def said(world: str, *lines: str, gap: float = 1.5) -> tuple[Session, list[list[str]]]:
    s = Session(world)
    replies = []
    for i, line in enumerate(lines):
        if i:
            s.advance(gap)
        replies.append(s.say(line))
    return s, replies


def test_every_paraphrase_and_negative_agrees():
    result = paraphrases.run()
    wrong = [(r["say"], r["problems"]) for r in result["items"] + result["negatives"] if not r["agrees"]]
    assert not wrong


@pytest.mark.parametrize("text", [
    "Could you go to the Beta desk?", "can you go to the beta desk please", "Would you go to the Beta desk",
    "Will you go to the Beta desk?", "Robot, go to the Beta desk.", "Hey robot, go to the Beta desk.",
    "I'd like you to go to the Beta desk.", "I want you to go to the Beta desk.", "Let's go to the Beta desk.",
    "Go ahead and go to the Beta desk.", "Now go to the Beta desk.", "Okay so go to the Beta desk.",
    "Just go to the Beta desk.", "Please go to the Beta desk, please.", "Go over to the Beta desk.",
    "Head to beta desk", "Walk to the Beta table.", "Come to the Beta desk.",
])
def test_requests_and_politeness_carry_no_meaning(text):
    r = understand(text, Session("office").lexicon)
    assert r.problem is None and str(r.resolved) == "goTo(beta_desk)"


@pytest.mark.parametrize("term", [
    "I meant", "I meant to say", "I wanted", "make that", "rather", "or rather", "correction", "scratch that",
    "strike that", "no wait", "never mind", "cancel that", "sorry, I meant", "on second thought",
])
def test_everyday_editing_terms_correct_the_running_instruction(term):
    s, replies = said("office", "Go to the Beta desk.", f"{term}, go to the Alpha desk.")
    assert replies[1] == ["OK."] and s.readings[-1].corrects is not None
    assert s.running() == "goTo(alpha_desk)"


@pytest.mark.parametrize("text", [
    "Not the Beta desk, the Alpha desk.", "The Alpha desk, not the Beta desk.", "Not the Beta desk but the Alpha desk.",
    "I said the Beta desk but I meant the Alpha desk.", "The Alpha desk instead of the Beta desk.",
])
def test_contrast_corrects_what_it_rejects(text):
    s, _ = said("office", "Go to the Beta desk.", text)
    assert s.running() == "goTo(alpha_desk)" and s.readings[-1].corrects is not None


@pytest.mark.parametrize("gap", [0.0, 1.5, 30.0])
def test_a_bare_editing_term_halts_and_the_next_utterance_is_the_correction(gap):
    s, replies = said("office", "Go to the Beta desk.", "No!", gap=gap)
    assert replies[1] == ["What should I do instead?"]
    assert s.running() is None
    s.advance(1.0)  # braking
    pose = s.world.robot_pose
    s.advance(3.0)
    assert s.world.robot_pose[:2] == pytest.approx(pose[:2], abs=0.02)  # then it waits
    assert s.say("The Alpha desk.") == ["OK."]  # no editing term needed now
    s.run_until_idle(60)
    assert s.holds(("at", "robot", "alpha_desk"))


def test_go_on_after_a_halt_finishes_what_was_started():
    s, replies = said("map", "Move up three steps.", "Wait.", "Go on.")
    assert replies[1] == ["What should I do instead?"]
    s.run_until_idle(60)
    assert s.world.grid_position() == (0, 3)


@pytest.mark.parametrize("term", ["Never mind.", "Cancel that.", "Scratch that."])
def test_never_mind_alone_drops_the_goal(term):
    s, replies = said("office", "Go to the Beta desk.", term)
    assert replies[1] == ["OK."] and s.idle()
    s.advance(5)
    assert not s.holds(("at", "robot", "beta_desk"))


@pytest.mark.parametrize("gap", [0.0, 1.0, 4.0])
def test_a_correction_flagged_but_not_understood_halts_at_any_instant(gap):
    s, replies = said("office", "Go to the Beta desk.", "No, the flibber desk.", gap=gap)
    assert replies[1] == ["I don't know the word 'flibber'. What should I do instead?"]
    s.advance(10)
    assert not s.holds(("at", "robot", "beta_desk")) and s.running() is None


def test_an_editing_term_that_names_nothing_of_the_task_lets_it_go_on():
    s, replies = said("office", "Go to the Beta desk.", "Sorry, my phone rang.")
    assert replies[1] == ["No problem."]
    s.run_until_idle(60)
    assert s.holds(("at", "robot", "beta_desk"))


@pytest.mark.parametrize("gap", [0.0, 1.0, 3.0])
def test_dont_cancels_what_it_names_before_it_cannot_be_undone(gap):
    s, replies = said("tools", "Hit the bolt with the hammer.", "Never mind, don't hit it.", gap=gap)
    assert replies[1] == ["OK, I won't hit the grey bolt with the hammer."]
    s.run_until_idle(60)
    assert not s.holds(("hit", "bolt", "hammer"))


@pytest.mark.parametrize("text, action", [
    ("Put the red block on the Beta desk.", "placeObject(red_block,beta_desk)"),
    ("Place the blue block onto the Alpha table.", "placeObject(blue_block,alpha_desk)"),
    ("Bring the red block to the Beta desk.", "placeObject(red_block,beta_desk)"),
    ("Take the blue block to the Alpha desk.", "placeObject(blue_block,alpha_desk)"),
    ("Fetch the red block.", "retrieveFrom(red_block)"),
    ("Hand over the blue block.", "graspObject(blue_block)"),
    ("Get me the red block.", "graspObject(red_block)"),
])
def test_words_people_use_for_the_same_things(text, action):
    r = understand(text, Session("office").lexicon)
    assert r.problem is None and str(r.resolved) == action


def test_put_it_down_puts_it_where_the_robot_is():
    s, replies = said("office", "Pick up the red block.", "Now put it down.")
    assert replies[1] == ["OK, after I pick up the red block."]
    s.run_until_idle(90)
    assert s.holds(("on", "red_block", "alpha_desk")) and s.holds(("handempty", "robot"))


@pytest.mark.parametrize("text, cell", [
    ("Move up twelve steps.", (0, 12)), ("Move twenty five steps left.", (-25, 0)),
    ("Move one step down.", (0, -1)), ("Go two steps to the left.", (-2, 0)), ("Move right 3.", (3, 0)),
])
def test_numbers_in_words_and_word_order(text, cell):
    r = understand(text, Session("map").lexicon)
    direction, n = {(0, 1): "up", (0, -1): "down", (-1, 0): "left", (1, 0): "right"}[
        tuple(int(c / max(abs(c), 1)) for c in cell)], max(abs(cell[0]), abs(cell[1]))
    assert str(r.resolved) == f"move({direction},{n})"


def test_one_stays_the_anaphor():
    lex = Session("blocks").lexicon
    assert str(understand("Grab the red one.", lex).resolved) == "graspObject(red_square_block)" or \
        understand("Grab the red one.", lex).problem.candidates
    assert str(understand("Move up one step.", Session("map").lexicon).resolved) == "move(up,1)"
    assert str(understand("One hundred and eighty steps up.", Session("map").lexicon).resolved) == "move(up,180)"


@pytest.mark.parametrize("first, then, fact", [
    ("Move left three steps.", "No, four steps.", ("cell", "robot", "-4", "0")),
    ("Move left three steps.", "two", ("cell", "robot", "-2", "0")),
    ("Move left three steps.", "Right, sorry.", ("cell", "robot", "3", "0")),
])
def test_any_slot_can_be_the_fragment_of_a_correction(first, then, fact):
    s, _ = said("map", first, then)
    s.run_until_idle(90)
    assert s.holds(fact)


def test_meal_and_food_fragments():
    s, _ = said("kitchen", "Deliver meal number three.", "Oops, meal two.")
    assert str(s.readings[-1].resolved) == "deliver(meal_two)"
    s, _ = said("kitchen", "Deliver meal number two.", "Fries instead of grapes.")
    assert str(s.readings[-1].resolved) == "deliver(meal_two) [fries instead of grapes]"
    s, _ = said("kitchen", "Deliver meal number one.", "Make it with soda instead of milk and chicken instead of peaches.")
    assert str(s.readings[-1].resolved) == "deliver(meal_one) [soda instead of milk] [chicken instead of peaches]"
    assert str(understand("Deliver meal number, uh, four -- no, two.", Session("kitchen").lexicon).resolved) == \
        "deliver(meal_two)"


def test_a_tool_phrase_alone_corrects_the_tool():
    s, _ = said("tools", "Turn the bolt with the socket.", "With the wrench.")
    assert str(s.readings[-1].resolved) == "turnWith(bolt,wrench)"


def test_a_new_instruction_without_editing_term_is_queued_and_says_after_what():
    s, replies = said("office", "Go to the Beta desk.", "Go to the Alpha desk.")
    assert replies[1] == ["OK, after I go to the Beta desk."] and s.readings[-1].corrects is None


def test_the_same_instruction_again_is_not_done_twice():
    s, replies = said("office", "Go to the Beta desk.", "Go to the Beta desk.")
    assert replies[1] == ["I'm already doing that."] and not s.goals.queue


@pytest.mark.parametrize("text, reply", [
    ("Go to the Beta dsek.", ["OK.", "(I took 'dsek' as 'desk'.)"]),
    ("Go to the désk.", ["I don't know the word 'désk'."]),
    ("Go to the дeск.", ["I don't know the word 'дeск'."]),
    ("Go to the 机器 desk.", ["I don't know the word '机器'."]),
    ("Frobnicate the red block.", ["I don't know how to frobnicate."]),
    ("I don't know how to could.", None),
])
def test_unknown_and_misspelt_words(text, reply):
    replies = Session("office").say(text)
    if reply is not None:
        assert replies == reply
    assert not any(r.startswith("I don't know how to") and r.split()[-1].rstrip(".") in ("i", "could", "my")
                   for r in replies)


def test_a_guess_is_said_once_and_a_word_that_fills_no_slot_is_skipped():
    s = Session("office")
    assert s.say("Go to the Beta dsek.") == ["OK.", "(I took 'dsek' as 'desk'.)"]
    assert s.say("Stop.") == ["OK."]
    assert s.say("Go to the Beta dsek.") == ["OK."]
    assert s.say("Go to the Alpha desk pronto, sorry.") == ["OK."]
    assert s.readings[-1].skipped == ["pronto"]


@pytest.mark.parametrize("text, reply", [
    ("Sorry, my phone rang.", "No problem."), ("Hello!", "Hello."), ("Thanks a lot.", "You're welcome."),
    ("How are you?", "I'm fine, thank you."), ("Okay.", "Mm-hm."),
])
def test_small_talk_gets_a_short_reply_and_the_task_goes_on(text, reply):
    s, replies = said("office", "Go to the Beta desk.", text)
    assert replies[1] == [reply]
    s.run_until_idle(60)
    assert s.holds(("at", "robot", "beta_desk"))


def test_several_instructions_in_one_utterance_are_one_task_of_several_steps():
    s, replies = said("office", "Go to the Alpha desk and pick up the red block.")
    assert replies[0] == ["OK."]
    assert any(e.kind == "sequence" for e in s.log)
    s.run_until_idle(90)
    assert s.holds(("holding", "robot", "red_block"))
    s, _ = said("office", "Grab the blue block, then bring it to the Alpha desk.")
    s.run_until_idle(120)
    assert s.holds(("on", "blue_block", "alpha_desk"))


def test_a_correction_reaches_any_part_of_a_sequence():
    s, _ = said("office", "Go to the Alpha desk and pick up the red block.", "No, the blue one.")
    s.run_until_idle(120)
    assert s.holds(("holding", "robot", "blue_block"))
    s, _ = said("office", "Go to the Alpha desk and pick up the block.", "Actually, the Beta desk.")
    s.run_until_idle(120)
    assert s.holds(("holding", "robot", "blue_block")) and s.holds(("at", "robot", "beta_desk"))


_WORDS = sorted(Session("kitchen").lexicon.vocabulary() + Session("office").lexicon.vocabulary())
_NOISE = ["flibber", "désk", "机器", ",", "?", "!", "--", "'", "don't", "not", "but", "instead", "of", "and", "then",
          "twenty", "five", "hundred", "a", "one", "never mind", "i said", "i meant", "could you", "dsek", "blok"]


@settings(max_examples=examples(150, 3000), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(_WORDS + _NOISE), min_size=0, max_size=14), st.booleans())
def test_the_tolerant_parser_never_raises(words, after_an_instruction):
    lex = _LEXICONS["kitchen" if "meal" in words else "office"]
    ctx = Context()
    if after_an_instruction:
        first = understand("Deliver meal number two." if "meal" in words else "Go to the Alpha desk and pick up "
                           "the red block.", lex, ctx)
        ctx.last = first.resolved
        ctx.recent = tuple(first.steps)
    r = understand(" ".join(words), lex, ctx)
    assert r.problem is None or r.problem.reply


_LEXICONS = {w: Session(w).lexicon for w in ("kitchen", "office")}
