"""A taught meal is served like a meal of the world file (issue 26): `(served meal_four)` once a plate carried
"meal four is chicken and soda" on; a meal changed is served by its new foods, not its old ones."""
from __future__ import annotations

from repl.session import Session


def served(s: Session) -> set[str]:
    return {f[1] for f in s.facts() if f[0] == "served"}


def test_a_taught_meal_is_served_once_its_plate_is_carried_on() -> None:
    s = Session("kitchen")
    assert s.say("Meal four is chicken and soda.") == ["OK."]
    s.say("Deliver meal four.")
    s.run_until_idle(300)
    assert "meal_four" not in served(s)  # still at the arm
    s.say("Deliver meal one, please.")
    s.run_until_idle(300)
    assert "meal_four" in served(s)


def test_a_meal_changed_is_served_by_its_new_foods() -> None:
    s = Session("kitchen")
    assert s.say("meal two is peaches and soda") == ["I already know meal number two. Shall I replace it?"]
    assert s.say("yes") == ["OK."]
    s.say("deliver meal two")
    s.run_until_idle(300)
    s.say("deliver meal one")
    s.run_until_idle(300)
    assert "meal_two" in served(s) and ("on", "peaches", "plate") in s.facts()
