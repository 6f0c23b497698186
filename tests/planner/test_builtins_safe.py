"""Built-ins are safe (issue 23, item 6): a lesson never changes what a built-in action takes, and a stored lesson
that cannot be applied is reported, left out of use and kept in the store as it was."""
from __future__ import annotations

import json

from planner.lessons import unusable
from planner.scripts import parse_scripts
from planner.store import Store
from repl.session import Session

def finish(s: Session, limit: float = 90.0) -> None:
    s.run_until_idle(limit)


FETCH_REFUSED = ('I cannot learn that: "fetch" means retrieve something from somewhere, which I was built knowing, '
                 "and it takes 2 things, not 1. Teach it with a word of its own.")

# What an older version saved after "I will teach you how to fetch the red block." ... "That is how you fetch
# the red block.", beside a lesson that is fine and three that cannot be applied.
OLD_SCRIPTS = ("retrieveFrom(?x):\n    goTo(alpha_desk)\n    graspObject(?x)\n\n"
               "visit(?x):\n    goTo(?x)\n\n"
               "fly(?x):\n    flyTo(?x)\n\n"
               "flyThere(?x):\n    fly(?x)\n\n"
               "grabTwice(?x):\n    graspObject(?x, ?x)\n")


def old_store(tmp_path):
    path = tmp_path / "store.json"
    path.write_text(json.dumps({"version": 1, "scripts": OLD_SCRIPTS, "meals": {}}))
    return path


def test_a_synonym_of_a_built_in_taught_with_other_things_is_refused_when_the_lesson_starts():
    s = Session("office")
    assert s.say("I will teach you how to fetch the red block.") == [FETCH_REFUSED]
    assert s.talk.lesson is None  # no lesson began: the next steps are instructions
    assert s.say("I will show you how to retrieve the block.")[0].startswith(
        "I cannot learn that: I was built knowing how to retrieve something from somewhere, and it takes 2 things")
    assert [str(x) for x in s.scripts["retrieveFrom"].steps] == ["approach(?y)", "graspObject(?x)"]
    assert s.say("Retrieve the blue block from the Beta desk.") == ["OK."]
    finish(s)
    assert s.holds(("holding", "robot", "blue_block"))


def test_a_lesson_ended_under_a_built_in_with_other_things_is_not_learnt():
    s = Session("office")
    s.say("Forget how to retrieve something.")
    for line in ["I will teach you how to retrieve something from the Alpha desk.", "Go to the Alpha desk.",
                 "Grab the red block."]:
        assert s.say(line) == ["OK."], line
    assert s.say("That is how you fetch the red block.") == [FETCH_REFUSED]
    assert s.talk.lesson is not None and "retrieveFrom" not in s.scripts  # still learning; nothing broken
    assert s.say("That is how you retrieve the red block from the Alpha desk.") == ["OK."]
    assert s.scripts["retrieveFrom"].params == ("?x", "?y")


def test_a_lesson_that_cannot_be_applied_is_named_with_why():
    bad = unusable(parse_scripts(OLD_SCRIPTS))
    assert bad == {
        "retrieveFrom": "it is named like the built-in retrieveFrom, which takes 2 things, and it takes 1",
        "fly": "its step flyTo(?x) is nothing I know how to do",
        "flyThere": "its step fly(?x) is a lesson left out",
        "grabTwice": "its step graspObject(?x,?x) needs 1 thing, not 2",
    }
    assert unusable(parse_scripts("retrieveFrom(?a, ?b):\n    goTo(?b)\n    graspObject(?a)\n")) == {}  # taught anew


def test_an_old_store_with_a_bad_lesson_is_reported_at_start_up_and_left_out(tmp_path):
    path = old_store(tmp_path)
    store, warning = Store.open(path)
    assert warning is not None
    lines = warning.split("\n")
    assert len(lines) == 4  # one line a lesson: which, why, and the file
    assert lines[0] == (f"The store {path} has a lesson I cannot use, retrieveFrom(?x): it is named like the built-in "
                        "retrieveFrom, which takes 2 things, and it takes 1. I leave it out; the store keeps it as it is.")
    assert all(str(path) in line for line in lines)
    assert set(store.scripts) == {"visit"}
    s = Session("office", store=store)
    assert s.say("Retrieve the blue block from the Beta desk.") == ["OK."]  # the built-in, not the broken lesson
    finish(s)
    assert s.holds(("holding", "robot", "blue_block"))


def test_a_bad_lesson_is_never_saved_over(tmp_path):
    path = old_store(tmp_path)
    store, _ = Store.open(path)
    s = Session("office", store=store)
    assert s.say("Forget how to approach something.") == ["OK."]  # saves; the scripts' text is untouched
    assert json.loads(path.read_text())["scripts"] == OLD_SCRIPTS
    for line in ["Forget how to retrieve something.", "I will teach you how to retrieve something from the Alpha desk.",
                 "Go to the Alpha desk.", "Grab the red block.", "That is how you retrieve the block from the Alpha desk."]:
        s.say(line)
    # the lesson of its name was taught again, so it replaces the broken one; the file as it was is kept beside
    assert any("as it was is kept at" in e.text for e in s.log if e.kind == "reply")
    saved = parse_scripts(json.loads(path.read_text())["scripts"])
    assert saved["retrieveFrom"].params == ("?x", "?y")
    assert {"fly", "flyThere", "grabTwice", "visit"} <= set(saved)  # the other bad lessons are still there
    again, warning = Store.open(path)
    assert warning is not None and "retrieveFrom" not in warning and "grabTwice(?x)" in warning
    assert set(again.scripts) == {"retrieveFrom", "visit"}


def test_a_bad_lesson_survives_a_change_to_the_scripts(tmp_path):
    path = old_store(tmp_path)
    store, _ = Store.open(path)
    store.scripts["hop"] = parse_scripts("hop(?x):\n    goTo(?x)\n")["hop"]
    store.save()
    store.scripts.pop("hop")
    store.save()  # a save after a save: what was left out is still written back
    saved = parse_scripts(json.loads(path.read_text())["scripts"])
    assert set(saved) == {"retrieveFrom", "visit", "fly", "flyThere", "grabTwice"}
    assert saved["retrieveFrom"].params == ("?x",)  # as it was
