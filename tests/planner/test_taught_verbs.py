"""A verb never heard is learnt, used by name with other things, kept in the store and known in a new session."""
from planner.store import Store
from repl.session import Session


def finish(s: Session) -> None:
    assert s.run_until_idle(120)


def test_a_new_verb_is_learnt_used_with_another_place_and_kept(tmp_path):
    store, _ = Store.open(tmp_path / "store.json")
    s = Session("office", store=store)
    assert s.say("Tidy the Alpha desk.") == ["What should I do with the alpha desk?"]  # not yet a verb
    assert s.say("I will teach you how to tidy the Beta desk.") == ["OK."]
    assert s.say("Approach the Beta desk.") == ["OK."]
    assert s.say("Then go to the Alpha desk.") == ["OK."]
    assert s.say("That's it.") == ["OK."]
    assert [str(c) for c in s.scripts["tidy"].steps] == ["approach(?x)", "goTo(alpha_desk)"]
    again, _ = Store.open(tmp_path / "store.json")
    s2 = Session("office", store=again)
    assert s2.say("Tidy the Beta desk.") == ["OK."]
    finish(s2)
    assert s2.holds(("at", "robot", "alpha_desk"))


def test_several_steps_in_one_line_are_steps_of_the_lesson():
    s = Session("office")
    assert s.say("I'll teach you to shuffle.") == ["OK."]
    assert s.say("Go to the Beta desk and then go to the Alpha desk.") == ["OK."]
    assert s.say("Done.") == ["OK."]
    assert [str(c) for c in s.scripts["shuffle"].steps] == ["goTo(beta_desk)", "goTo(alpha_desk)"]


def test_do_it_again_repeats_what_was_just_taught():
    s = Session("office")
    assert s.say("Do it again.")[0].startswith("What should I do again")
    assert s.say("Roam means go to the Beta desk.") == ["OK."]
    assert s.say("Do it again.") == ["OK."]
    finish(s)
    assert s.holds(("at", "robot", "beta_desk"))


def test_a_lesson_ended_without_a_name_when_watched_asks_for_it():
    s = Session("office")
    assert s.say("Watch: go to the Beta desk.") == ["OK."]
    assert s.say("That's it.")[0].startswith("What is it called?")
    assert s.say("That's how you roam.") == ["OK."]
    assert "roam" in s.scripts
