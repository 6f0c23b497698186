"""One-shot teaching (Scenario 2): pruned, generalised, composed, edited by speech, kept across sessions."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from planner.scripts import parse_scripts
from planner.store import Store
from repl.commands import dispatch
from repl.session import Session
from repl.view import to_ansi

ROOT = Path(__file__).resolve().parents[2]

LESSON = [
    "Forget how to retrieve something.",
    "I will teach you how to retrieve something from the Alpha desk.",
    "First, approach the Beta desk.",
    "Actually, use the Alpha desk.",  # a teaching-time correction with a placeholder verb
    "Then, grab the block.",
    "That is how you retrieve the block from the Alpha desk.",
]


def finish(s: Session, limit: float = 90.0) -> None:
    s.run_until_idle(limit)


def taught(store: Store | None = None) -> Session:
    s = Session("office", store=store)
    for line in LESSON:
        assert s.say(line) == ["OK."], line
    return s


def test_script_is_pruned_and_generalised():
    s = taught()
    assert s.scripts["retrieveFrom"].render() == "retrieveFrom(?x, ?y):\n    approach(?y)\n    graspObject(?x)"


def test_generalised_script_goes_to_the_beta_desk():
    s = taught()
    assert s.say("Retrieve the block from the Beta desk.") == ["OK."]
    finish(s)
    assert s.holds(("holding", "robot", "blue_block")) and s.holds(("at", "robot", "beta_desk"))


def test_without_a_script_the_robot_says_it_does_not_know_how():
    s = Session("office")
    s.say("Forget how to retrieve something.")
    assert s.say("Retrieve the block from the Alpha desk.") == [
        "I cannot retrieve something from the Alpha desk because I do not know how to retrieve something "
        "from the Alpha desk."
    ]
    assert s.say("Forget how to retrieve something.") == ["I don't know how to retrieve something."]


def test_a_step_that_cannot_mean_anything_is_refused_during_teaching():
    s = Session("office")
    s.say("I will teach you how to retrieve something from the Alpha desk.")
    assert s.say("First, approach the flibber desk.") == ["I don't know the word 'flibber'."]
    assert s.say("First, approach the Alpha desk.") == ["OK."]


def test_scripts_and_show_commands():
    s = taught()
    assert "retrieveFrom(?x, ?y) = approach(?y), graspObject(?x)" in str(dispatch(s, ":scripts"))
    tree = to_ansi(dispatch(s, ":show retrieveFrom"), color=False)
    assert "retrieveFrom(?x, ?y)" in tree and "goTo(?y)" in tree and "driveUntilObstacle()" in tree


def test_edit_by_speech_replaces_a_step_or_says_there_is_none():
    s = Session("office")
    assert s.say("When you retrieve the block, replace approach the Alpha desk with approach the Beta desk.") == ["OK."]
    assert [str(x) for x in s.scripts["retrieveFrom"].steps] == ["approach(beta_desk)", "graspObject(?x)"]
    assert s.say("When you retrieve the block, replace approach the Alpha desk with approach the Beta desk.") == [
        "When I retrieve something, I do not approach the Alpha desk."
    ]
    s.say("Retrieve the block from the Alpha desk.")
    finish(s)
    assert ("started", "goTo(beta_desk)") in [(e.kind, e.text) for e in s.log]  # the edited step ran
    # and the block, which is not at the Beta desk, was then taken from where it lies (means-ends, issue 23)
    assert s.holds(("holding", "robot", "red_block"))


def test_only_actions_on_things_can_be_taught_forgotten_or_edited_and_the_scripts_stay():
    s = Session("office")
    before = {name: [str(x) for x in sc.steps] for name, sc in s.scripts.items()}
    replies = {said: s.say(said)[0] for said in [
        "Let me teach you how to stop.",
        "I will show you how to wait for me.",
        "Forget how to use the Beta desk.",
        "When you retrieve the block, replace stop with approach the Beta desk.",
    ]}
    assert replies["Let me teach you how to stop."].startswith("I can't be taught how to stop;")
    assert replies["I will show you how to wait for me."].startswith("I can't be shown how to wait for me;")
    assert replies["Forget how to use the Beta desk."] == (
        "I have no steps for how to use the beta desk, so there is nothing to forget.")
    assert '"stop" is not one' in replies["When you retrieve the block, replace stop with approach the Beta desk."]
    assert s.talk.lesson is None
    assert {name: [str(x) for x in sc.steps] for name, sc in s.scripts.items()} == before
    assert s.say("Retrieve the block from the Alpha desk.") == ["OK."]  # the built-in script still works


def test_what_the_robot_was_built_knowing_is_not_taught_or_forgotten_and_no_script_calls_itself():
    s = Session("office")
    assert s.say("Let me teach you how to go to the Beta desk.") == ["I know how to go to the beta desk already."]
    assert s.say("Forget how to go to the Beta desk.") == [
        "I cannot forget how to go to the beta desk: I was built knowing it."]
    for line in ["I will teach you how to approach the Beta desk.", "Approach the Alpha desk."]:
        assert s.say(line) == ["OK."]
    assert s.say("That is how you approach the Beta desk.") == [
        "I cannot learn that: to approach the beta desk I would first have to approach the beta desk, without end."]
    assert [str(x) for x in s.scripts["approach"].steps] == ["goTo(?y)", "raiseArm()", "driveUntilObstacle()"]
    assert s.say("When you retrieve the block, replace approach the Alpha desk with retrieve the block from "
                 "the Beta desk.")[0].startswith("I cannot do that: to retrieve something I would first have to")
    for line in ["I will teach you how to retrieve something from the Alpha desk.", "Retrieve the blue block."]:
        assert s.say(line) == ["OK."]
    assert s.say("That is how you retrieve the block from the Alpha desk.") == [
        "I cannot learn that: the step retrieveFrom(blue_block) needs 2 things, not 1."]
    for line in ["I will teach you how to approach the Beta desk.", "Grab something.", "Go to the Beta desk."]:
        assert s.say(line) == ["OK."]
    assert s.say("That is how you approach the Beta desk.") == [
        'I cannot learn that: a step says "something", and "approach the beta desk" names nothing it could be.']
    # shown, not told: a step that cannot be done is said so at once and is not learnt
    assert s.say("I will show you how to approach the Beta desk.") == ["OK."]
    assert s.say("Grab something.") == ['Which thing do you mean by "something"?']
    for line in ["Go to the Beta desk.", "That is how you approach the Beta desk."]:
        assert s.say(line) == ["OK."], line
    assert [str(x) for x in s.scripts["approach"].steps] == ["goTo(?x)"]
    assert s.say("Approach the Beta desk.") == ["OK, after I go to the Beta desk."]  # the shown step still runs
    finish(s)
    assert s.holds(("at", "robot", "beta_desk"))


def test_teaching_while_doing_learns_neither_the_wrong_step_nor_its_undo():
    s = Session("office")
    s.say("Forget how to retrieve something.")
    assert s.say("I will show you how to retrieve something from the Alpha desk.") == ["OK."]
    assert s.say("First, approach the Alpha desk.") == ["OK."]
    finish(s)
    assert s.say("Then, grab the blue block.") == ["OK."]
    finish(s)
    assert s.holds(("holding", "robot", "blue_block"))
    replies = s.say("Actually, grab the red block.")
    assert replies[0] == "OK." and any("undo" in r or "back" in r for r in replies)  # "First I'll put the blue block back."
    finish(s)
    assert s.holds(("holding", "robot", "red_block")) and s.holds(("on", "blue_block", "beta_desk"))
    assert s.say("That is how you retrieve the block from the Alpha desk.") == ["OK."]
    assert [str(x) for x in s.scripts["retrieveFrom"].steps] == ["approach(?y)", "graspObject(?x)"]


def test_taught_in_one_process_executed_in_a_fresh_one(tmp_path):
    store = tmp_path / "store.json"
    teach = "\n".join(LESSON) + "\n"
    first = subprocess.run([sys.executable, "-m", "repl", "--store", str(store)], input=teach, text=True,
                           capture_output=True, cwd=ROOT, timeout=120)
    assert first.returncode == 0 and "learned" in first.stdout
    second = subprocess.run([sys.executable, "-m", "repl", "--store", str(store)],
                            input="Retrieve the block from the Beta desk.\n:facts\n", text=True,
                            capture_output=True, cwd=ROOT, timeout=120)
    assert "done: retrieve the blue block from the Beta desk" in second.stdout
    # The built-in script stayed forgotten, so this can only be the taught one.
    assert "approach(?y)" in json.loads(store.read_text())["scripts"]


def test_taught_meals_are_kept(tmp_path):
    store, _ = Store.open(tmp_path / "store.json")
    s = Session("kitchen", store=store)
    assert s.say("Meal number four is soda, grapes and milk.") == ["OK."]
    again, _ = Store.open(tmp_path / "store.json")
    s2 = Session("kitchen", store=again)
    assert s2.say("Deliver meal number four.") == ["OK."]


def test_a_corrupt_store_is_moved_aside_not_overwritten(tmp_path):
    path = tmp_path / "store.json"
    path.write_text("{ not json")
    store, warning = Store.open(path)
    assert warning is not None and "could not be read" in warning and "moved to" in warning
    aside = list(tmp_path.glob("store.json.corrupt-*"))
    assert len(aside) == 1 and aside[0].read_text() == "{ not json"
    assert store.scripts == {} and not path.exists()


_SAVER = """
import sys
from pathlib import Path
from planner.scripts import parse_scripts
from planner.store import Store
store = Store(Path(sys.argv[1]))
store.scripts = parse_scripts("\\n\\n".join(f"s{i}(?x):\\n    goTo(?x)" for i in range(20000)))
print("saving", flush=True)
while True:  # nothing but saving, so the kill lands inside a save
    store.save()
"""


def test_killed_in_the_middle_of_a_save_leaves_the_previous_store(tmp_path):
    path = tmp_path / "store.json"
    Store(path, scripts=parse_scripts("old(?x):\n    goTo(?x)\n")).save()
    for delay in (0.05, 0.13, 0.21, 0.37):
        proc = subprocess.Popen([sys.executable, "-c", _SAVER, str(path)], cwd=ROOT, stdout=subprocess.PIPE, text=True)
        assert proc.stdout is not None and proc.stdout.readline() == "saving\n"
        time.sleep(delay)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        store, warning = Store.open(path)
        assert warning is None, warning
        assert store.scripts  # the old store, or a complete new one: never half of one
        assert list(tmp_path.glob(".store.json.*")) == []  # the killed save's temporary file is cleaned up


def test_a_temporary_file_of_a_save_still_running_is_left_alone(tmp_path):
    path = tmp_path / "store.json"
    live = tmp_path / f".store.json.{os.getpid()}.abc123.tmp"  # this process is alive
    dead = tmp_path / ".store.json.999999999.abc123.tmp"  # no such pid
    other = tmp_path / ".notes.txt.999999999.abc.tmp"  # not the store's
    for f in (live, dead, other):
        f.write_text("{")
    Store.open(path)
    assert live.exists() and other.exists() and not dead.exists()


def test_a_hand_edited_store_with_a_script_that_calls_itself_gets_a_reply(tmp_path):
    path = tmp_path / "store.json"
    path.write_text(json.dumps({"version": 1, "scripts": "approach(?x):\n    approach(?x)\n", "meals": {}}))
    store, warning = Store.open(path)
    assert warning is None
    s = Session("office", store=store)
    assert s.say("Retrieve the blue block from the Beta desk.") == [
        "I cannot retrieve the blue block from the Beta desk: my script for approach calls itself."]
    assert s.say("Go to the Beta desk.") == ["OK."]
    finish(s)
    assert s.holds(("at", "robot", "beta_desk"))
