"""Faults injected into running plans (issue 12): the robot notices, says what happened, and recovers or asks
for help; it never says "done" when the world disagrees; reach is geometry, so a correction at any instant of
a drive still ends holding the right object."""
from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from thorough import examples

from repl.session import Session
from sim2d.faults import FaultError, parse_fault

LIMIT = 120.0


def replies(s: Session, start: int = 0) -> list[str]:
    return [e.text for e in s.log[start:] if e.kind == "reply"]


def run_until_running(s: Session, action: str, limit: float = 30.0) -> None:
    end = s.time + limit
    while s.running() != action and s.time < end:
        s.step()
    assert s.running() == action, f"{action} never ran (running: {s.running()})"


def test_a_block_that_slips_while_carried_is_noticed_picked_up_again_and_delivered() -> None:
    s = Session("office")
    assert s.say("Put the red block on the Beta desk.") == ["OK."]
    run_until_running(s, "goTo(beta_desk)")
    assert s.inject("slip").startswith("Fault:")
    assert not s.holds(("holding", "robot", "red_block"))  # read off the physics at once
    start = len(s.log)
    assert s.run_until_idle(LIMIT)
    said = replies(s, start)
    assert said[0].startswith("The red block slipped out of my hand; it is on the floor at")
    assert s.holds(("on", "red_block", "beta_desk"))
    assert any(e.kind == "achieved" for e in s.log[start:])


def test_a_tool_that_slips_before_it_is_used_does_no_work_and_is_picked_up_again() -> None:
    s = Session("tools")
    s.say("Turn the bolt with the socket.")
    run_until_running(s, "turnWith(bolt,socket)")
    s.inject("slip")
    s.step()
    assert not s.holds(("turned", "bolt", "socket"))
    assert s.run_until_idle(LIMIT)
    assert "The socket slipped out of my hand" in " ".join(replies(s))
    assert s.holds(("turned", "bolt", "socket")) and s.holds(("holding", "robot", "socket"))


def test_an_object_moved_before_the_grasp_is_followed_to_where_it_is() -> None:
    s = Session("office")
    s.say("Pick up the red block.")
    s.advance(1.0)
    s.inject("move red_block beta_desk")
    assert s.run_until_idle(LIMIT)
    assert "The red block is not on the Alpha desk any more; it is on the Beta desk." in replies(s)
    assert s.holds(("holding", "robot", "red_block")) and s.holds(("at", "robot", "beta_desk"))


def test_a_removed_object_ends_in_a_request_for_help_not_a_done() -> None:
    s = Session("office")
    s.say("Pick up the red block.")
    s.advance(1.0)
    s.inject("remove red_block")
    assert s.run_until_idle(LIMIT)
    said = replies(s)
    assert "The red block is not there any more." in said
    assert said[-1] == "I cannot find the red block. Can you help me?"
    assert not any(e.kind == "achieved" for e in s.log)


def test_a_blocked_path_is_noticed_and_driven_round() -> None:
    s = Session("office")
    s.say("Go to the Beta desk.")
    s.advance(1.0)
    assert "a box" in s.inject("block beta_desk")
    assert s.run_until_idle(LIMIT)
    assert any(r.startswith("A box is in the way") for r in replies(s))
    assert s.holds(("at", "robot", "beta_desk"))


def test_bad_faults_are_refused_and_change_nothing() -> None:
    s = Session("office")
    before = s.facts()
    assert s.inject("slip") == "No fault injected: the gripper holds nothing."
    assert s.inject("remove unicorn").startswith("No fault injected: no object 'unicorn'")
    assert s.inject("move red_block nan nan").startswith("No fault injected:")
    assert s.inject("explode").startswith("No fault injected: unknown fault")
    assert s.inject("push 0 0").startswith("No fault injected:")
    assert s.facts() == before
    with pytest.raises(FaultError):
        parse_fault("move red_block")


# -- never a false "done" ------------------------------------------------------------------------

SCENARIOS = [
    ("office", "Put the red block on the Beta desk.", ["red_block"], ["alpha_desk", "beta_desk"]),
    ("office", "Pick up the blue block.", ["blue_block"], ["alpha_desk", "beta_desk"]),
    ("tools", "Turn the bolt with the socket.", ["socket", "bolt"], ["bench"]),
    ("kitchen", "Put the soda on the plate.", ["soda"], ["fries_bin", "plate"]),
    # the paper's Scenario 3 (a script: its steps are given, not planned) and Scenario 5 (a meal)
    ("office", "Retrieve the block from the Alpha desk.", ["red_block"], ["beta_desk", "alpha_desk"]),
    ("kitchen", "Deliver meal number three.", ["soda", "fries", "chicken"], ["plate", "grapes_bin"]),
]


def _fault(kind: str, objects: list[str], places: list[str], pick: int) -> str:
    obj, place = objects[pick % len(objects)], places[pick % len(places)]
    return {"slip": "slip", "move": f"move {obj} {place}", "remove": f"remove {obj}", "push": "push 0.6 -0.4",
            "block": f"block {place}"}[kind]


@settings(max_examples=examples(40, 200), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenario=st.sampled_from(range(len(SCENARIOS))), when=st.floats(0.0, 9.0),
       kind=st.sampled_from(["slip", "move", "remove", "push", "block"]), pick=st.integers(0, 5))
def test_random_faults_at_random_instants_never_end_in_a_false_done(scenario: int, when: float, kind: str,
                                                                   pick: int) -> None:
    world, said, objects, places = SCENARIOS[scenario]
    s = Session(world)
    assert s.say(said) == ["OK."]
    task = s.goals.current
    assert task is not None
    done_when: list[bool] = []  # whether the goal held at each "done", read off the world at that instant
    emit = s.goals.emit
    s.goals.emit = lambda kind, text: (done_when.append(task.goal.satisfied(s.facts())) if kind == "achieved" else None,
                                       emit(kind, text))[-1]
    s.advance(when)
    s.inject(_fault(kind, objects, places, pick))  # may be refused (nothing held to slip): the run goes on
    assert s.run_until_idle(LIMIT), f"still busy: {s.running()}"
    assert all(done_when), "said done, but the goal did not hold"
    if not done_when:
        assert any(r.startswith(("I could not", "I cannot")) for r in replies(s)), replies(s)


# -- reach is geometry --------------------------------------------------------------------------

@pytest.mark.parametrize("instant", [0.25 * k for k in range(0, 33, 2)])
def test_a_correction_at_any_instant_of_the_drive_to_a_table_still_ends_holding_the_right_object(instant: float) -> None:
    s = Session("blocks")
    assert s.say("Pick up the red square block.") == ["OK."]
    s.advance(instant)
    assert s.say("No, the blue round block.")[0] == "OK."
    assert s.run_until_idle(LIMIT), s.running()
    assert s.holds(("holding", "robot", "blue_round_block")), replies(s)
    assert not s.holds(("holding", "robot", "red_square_block"))
    assert not any(r.startswith(("I could not", "I cannot")) for r in replies(s))


# -- the REPL's :fault and the transcript's ! line ------------------------------------------------

def test_the_fault_command_lists_the_faults_and_injects_one() -> None:
    from repl.commands import dispatch

    s = Session("office")
    listing = str(dispatch(s, ":fault"))
    for kind in ("slip", "move", "push", "block", "remove"):
        assert f":fault {kind}" in listing
    assert dispatch(s, ":fault remove red_block") == "Fault: red_block removed."
    assert s.locate("red_block") is None and not s.holds(("on", "red_block", "alpha_desk"))
    assert str(dispatch(s, ":fault remove red_block")).startswith("No fault injected: no object 'red_block'")


def test_a_bad_fault_line_is_reported_with_its_file_and_line(tmp_path) -> None:
    from repl.replay import replay_file
    from repl.transcript import TranscriptError, parse

    with pytest.raises(TranscriptError, match=r"t.transcript:3: bad ! line: unknown fault 'explode'"):
        parse("# world: office\n> Go to the Beta desk.\n! explode\n", "t.transcript")
    path = tmp_path / "slip.transcript"
    path.write_text("# world: office\n> Go to the Beta desk.\n! slip\n~ until idle\n")
    result = replay_file(str(path))
    assert not result.passed
    assert f"{path}:3: No fault injected: the gripper holds nothing." in "\n".join(result.messages)


# -- the world's bounds --------------------------------------------------------------------------

def test_a_move_off_the_map_is_refused_with_how_far_it_can_go_and_not_attempted() -> None:
    s = Session("map")
    assert s.say("Move up 99.") == ["I cannot move up 99: that would take me off the map (I can go 29.7 squares that way)."]
    assert s.idle() and not any(e.kind == "started" for e in s.log)
    assert s.say("Move up twenty five.") == ["OK."]  # the map goes on past its landmarks
    assert s.run_until_idle(LIMIT) and s.holds(("cell", "robot", "0", "25"))


def test_a_wall_before_the_edge_stops_the_drive_instead() -> None:
    s = Session("building")
    assert s.say("Drive forward 99 metres.") == ["OK."]  # a wall of the building comes first
    assert s.run_until_idle(LIMIT)
    assert any("a wall is in the way after" in r for r in replies(s))


def test_pushed_against_the_edge_the_robot_stays_in_the_world() -> None:
    s = Session("office")
    for _ in range(12):
        s.inject("push -3 0")
        s.advance(1.0)
    x0, y0, x1, y1 = s.world.spec.bounds
    x, y, _ = s.world.robot_pose
    assert x0 < x < x1 and y0 < y < y1


def test_the_map_is_drawn_without_an_object_taken_away() -> None:
    from repl.commands import dispatch

    s = Session("blocks")
    s.inject("remove yellow_arch_block")
    drawn = str(dispatch(s, ":where"))
    assert "yellow_arch_block" not in drawn and "red_square_block" in drawn
