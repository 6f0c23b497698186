"""A taught script used in another state: what makes each step possible is filled in (means-ends), its places
tied to its things follow the thing it is used with, and a step nothing makes possible is said before "OK."."""
from __future__ import annotations

from planner.scripts import Call, Script, expand, parse_scripts
from planner.script_ties import tie_places
from repl.session import Session


def _run(s: Session, line: str) -> list[str]:
    said = s.say(line)
    s.run_until_idle(120)
    return said


def test_a_place_that_was_the_taught_things_own_is_tied_to_it_and_the_store_reads_it_back():
    steps = (Call("goTo", ("plate",)), Call("graspObject", ("?x",)), Call("placeObject", ("?x", "soda_bin")))
    tied = tie_places(Script("tidyAway", ("?x",), steps), ("soda",), {"soda": "plate"}.get, {"soda": "soda_bin"})
    # going to where it lies right before taking it is left as it was (the planner goes where it lies then)
    assert [str(c) for c in tied.steps] == ["goTo(plate)", "graspObject(?x)", "placeObject(?x,?x_home)"]
    assert parse_scripts(tied.render() + "\n") == {"tidyAway": tied}
    assert [str(e.call) for e in expand(Call("tidyAway", ("fries",)), {"tidyAway": tied}, {"goTo", "graspObject",
            "placeObject"})][-1] == "placeObject(fries,fries.home)"


def test_a_place_the_phrase_names_stays_its_parameter_and_another_place_stays_fixed():
    steps = (Call("graspObject", ("?x",)), Call("placeObject", ("?x", "beta_desk")))
    script = Script("stash", ("?x",), steps)
    assert tie_places(script, ("red_block",), {"red_block": "alpha_desk"}.get, {"red_block": "alpha_desk"}) == script


def test_tidy_away_taught_with_the_soda_puts_the_fries_in_the_fries_bin():
    s = Session("kitchen")
    for line in ("Put the soda on the plate.", "Let me show you how to tidy away the soda.", "Pick up the soda.",
                 "Put it back in the soda bin.", "That's how you tidy away the soda.", "Put the fries on the plate."):
        _run(s, line)
    assert _run(s, "Tidy away the fries.") == ["OK."]
    assert s.holds(("on", "fries", "fries_bin")) and not s.holds(("on", "fries", "soda_bin"))


def test_a_lesson_used_while_holding_something_first_puts_it_down():
    s = Session("tools")
    for line in ("Let me show you how to check the bolt with the screwdriver.", "Pick up the screwdriver.",
                 "Turn the bolt with the screwdriver.", "Put the screwdriver back on the workbench.",
                 "That's how you check the bolt with the screwdriver.", "Pick up the hammer."):
        _run(s, line)
    assert _run(s, "Check the bolt with the pliers.") == ["OK."]
    assert s.holds(("turned", "bolt", "pliers")) and s.holds(("on", "pliers", "bench"))

