"""The menu (issue 26): "what meals do you know?" in many wordings lists each meal with its foods, in the
kitchen; a world without meals says it knows none; a question about one meal still answers that meal."""
from __future__ import annotations

import pytest

from repl.session import Session

MENU = ("I know meal number one: the peaches, the cereal and the milk; meal number two: the peanut butter, "
        "the orange juice and the grapes; meal number three: the soda, the fries and the chicken.")


@pytest.mark.parametrize("said", ["What meals do you know?", "what's on the menu?", "which meals can you make",
                                  "hey, what meals are there?", "Tell me the meals please.",
                                  "so um what meals you got"])
def test_the_menu_lists_every_meal(said: str) -> None:
    session = Session("kitchen")
    assert session.say(said) == [MENU]
    assert session.idle()  # a question starts nothing


def test_a_world_without_meals_knows_none() -> None:
    assert Session("office").say("What meals do you know?") == ["I know no meals here."]


def test_one_meal_is_still_that_meal() -> None:
    assert Session("kitchen").say("what is in meal two?") == [
        "Meal number two is the peanut butter, the orange juice and the grapes."]
