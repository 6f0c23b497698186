"""The headless session: replies, goals and state survive bad input; corrections replace, others queue."""
from __future__ import annotations

from repl.session import Session


def run_until_idle(s: Session, limit: float = 60.0) -> None:
    assert s.run_until_idle(limit)


def test_bad_input_leaves_the_goal_running():
    s = Session()
    assert s.say("Go to the Beta desk.") == ["OK."]
    s.advance(1)
    for bad in ["flibber", "Go to the flibber desk", "Go to.", "Go to the desk", ",,,", "'"]:
        replies = s.say(bad)
        assert len(replies) == 1 and replies[0] not in ("OK.", "") and replies[0][-1] in ".?!", (bad, replies)
    for silent in ["", "   "]:
        assert s.say(silent) == []  # saying nothing gets no reply
    assert s.say("Go to the desk") == ["Which desk do you mean: the Alpha desk or the Beta desk?"]
    assert s.running() == "goTo(beta_desk)"
    run_until_idle(s)
    assert s.holds(("at", "robot", "beta_desk"))


def test_correction_replans_from_where_the_robot_is():
    s = Session()
    s.say("Go to the Beta desk.")
    s.advance(2.5)
    x_before, _, _ = s.world.robot_pose
    assert x_before > 0.5  # it really was on its way to the right-hand desk
    assert s.say("Actually, go to the Alpha desk.") == ["OK."]
    kinds = [e.kind for e in s.log]
    assert "halted" in kinds and "cancelled" in kinds
    run_until_idle(s)
    assert s.holds(("at", "robot", "alpha_desk"))
    assert not s.holds(("at", "robot", "beta_desk"))


def test_editing_term_alone_asks_what_instead():
    s = Session()
    s.say("Go to the Beta desk.")
    assert s.say("Sorry.") == ["What should I do instead?"]
    assert s.running() is None and s.goals.paused  # halted: the person is about to say what instead
    assert s.say("The Alpha desk.") == ["OK."]  # the next utterance is the correction
    assert s.running() == "goTo(alpha_desk)"


def test_stop_halts_without_teleporting():
    s = Session()
    s.say("Go to the Beta desk.")
    s.advance(2)
    x, y, _ = s.world.robot_pose
    assert s.say("Stop.") == ["OK."]
    s.advance(2)
    x2, y2, _ = s.world.robot_pose
    assert s.idle()
    assert abs(x2 - x) < 1.0 and abs(y2 - y) < 1.0  # it brakes, it does not jump
    assert not s.holds(("at", "robot", "beta_desk"))


def test_halting_keeps_a_held_object_held_and_nothing_teleports():
    s = Session("office")
    s.say("Retrieve the block from the Alpha desk.")
    end = s.time + 60
    while not s.holds(("holding", "robot", "red_block")) and s.time < end:
        s.step()
    assert s.say("Go to the Beta desk.") == ["OK, after I retrieve the red block from the Alpha desk."]  # queued
    s.advance(1.5)
    x, y, _ = s.world.robot_pose
    assert s.say("Stop.") == ["OK."]
    s.advance(2)
    x2, y2, _ = s.world.robot_pose
    assert s.holds(("holding", "robot", "red_block"))
    assert abs(x2 - x) < 1.0 and abs(y2 - y) < 1.0


def test_plan_view_marks_undo_steps_and_the_current_one():
    from repl.view import plan_text

    s = Session("kitchen")
    s.say("Deliver meal number three.")
    end = s.time + 60
    while not s.holds(("on", "soda", "plate")) and s.time < end:
        s.step()
    assert s.say("Deliver meal number one instead.") == ["OK.", "First I'll put the soda back."]
    shown = plan_text(s)
    assert "1. undo graspObject(soda)" in shown.plain and "undo placeObject(soda,soda_bin)" in shown.plain
    assert any(span.style == "current" for span in shown.spans)
    kinds = [e.kind for e in s.log]
    assert kinds.index("cancelled") < kinds.index("undo-goal") < kinds.index("undo")


def test_retrieve_without_a_place_takes_the_thing_from_where_it_is():
    s = Session("office")
    assert s.say("Retrieve the blue block.") == ["OK."]
    assert s.goals.current is not None and s.goals.current.description == "retrieve the blue block from the Beta desk"
    s.advance(2)
    assert s.say("Actually, the red one.") == ["OK."]  # looked for again where the red one is
    run_until_idle(s)
    assert s.holds(("holding", "robot", "red_block"))
    assert s.say("Retrieve the red block.") == ["I am holding the red block already."]


def test_something_outside_teaching_asks_which_thing_and_the_goal_runs_on():
    s = Session("office")
    assert s.say("Go to the Beta desk.") == ["OK."]
    s.advance(1)
    for said in ["Approach something.", "Retrieve something.", "Go to something.", "Grab something from the Alpha desk."]:
        assert s.say(said) == ['Which thing do you mean by "something"?'], said
    assert s.running() == "goTo(beta_desk)"
