"""The live view (`:view on`): the world from above with the plan beside it, redrawn while the robot moves; and
the map legend it shares with `:where`, where every place and object has its own mark."""
from __future__ import annotations

import re

import pytest

from repl.commands import dispatch
from repl.live_view import ARROWS, panel_rows, render, view_of
from repl.session import Session
from screen import Terminal
from sim2d import list_worlds
from sim2d.render import ascii_map, map_grid, marks
from sim2d.world_file import DOORWAY


@pytest.mark.parametrize("name", list_worlds())
def test_every_place_and_object_has_its_own_mark(name: str) -> None:
    s = Session(name)
    spec = s.world.spec
    given = marks(spec)
    shown = [given[p.name] for p in spec.places if p.kind != DOORWAY] + [given[o.name] for o in spec.objects]
    assert len(shown) == len(set(shown)), given
    # and each is drawn: a place's letter is not hidden under what stands on it
    drawn = "".join("".join(row) for row in map_grid(s.world, 120, 30).chars)
    assert all(mark in drawn for mark in shown), (sorted(shown), drawn)


def test_the_kitchen_legend_no_longer_clashes() -> None:
    legend = ascii_map(Session("kitchen").world).splitlines()[-1]
    for entry in ("P plate", "B peanut_butter_bin", "E peaches_bin", "p peanut_butter", "e peaches", "s soda"):
        assert entry in legend
    rows = ascii_map(Session("kitchen").world).splitlines()
    bins = next(r for r in rows if "B" in r and "p" in r)
    assert all(m in bins for m in "BOGFSCERM"), bins  # every bin's capital, beside its food's small letter


def _robot_cell(grid) -> tuple[int, int]:  # type: ignore[no-untyped-def]
    return next((c, r) for r, row in enumerate(grid.what) for c, w in enumerate(row) if w == "robot")


def test_the_view_shows_the_world_the_plan_and_the_step_under_way() -> None:
    s = Session("office")
    s.say("Go to the Beta desk.")
    s.advance(2.0)
    lines = render(s, 80, 24, color=False).splitlines()
    assert len(lines) <= panel_rows(24) and all(len(line) <= 80 for line in lines)
    text = "\n".join(lines)
    assert "goal: go to the Beta desk" in text and "▶  goTo(beta_desk)" in text
    assert "A Alpha desk" in text and "r red block" in text and "b blue block" in text
    # the robot is drawn where it is, with its heading: up and to the right, toward the Beta desk
    assert any(arrow in text for arrow in "↗→↑")
    s.run_until_idle(30)
    text = render(s, 80, 24, color=False)
    assert "at Beta desk" in text and "no goal" in text


def test_undo_steps_are_marked_and_what_is_held_is_said() -> None:
    s = Session("kitchen")
    s.say("Deliver meal number three.")
    while not any(e.kind == "finished" and e.text.startswith("placeObject(soda,plate)") for e in s.log):
        s.step()
    s.say("Deliver meal number one instead.")
    s.advance(1.0)
    text = render(s, 80, 24, color=False)
    assert "holding soda" in text
    assert re.search(r"▶↶ graspObject\(soda\)", text) and re.search(r" ↶ goTo\(soda_bin\)", text)
    assert re.search(r"   goTo\(peaches_bin\)", text)  # not an undo step


def test_a_bigger_terminal_gets_a_bigger_map() -> None:
    s = Session("building")
    small, big = render(s, 80, 24, color=False).splitlines(), render(s, 160, 50, color=False).splitlines()
    assert len(big) > len(small) + 10 and max(map(len, big)) > 150
    assert all(len(line) <= 160 for line in big)


def test_view_on_outside_a_terminal_says_where_to_look() -> None:
    s = Session("office")
    assert "here :where draws the map" in str(dispatch(s, ":view on"))
    assert not view_of(s).on
    view_of(s).interactive = True
    assert str(dispatch(s, ":view on")).startswith("Live view on")
    assert str(dispatch(s, ":view sideways")) == "Usage: :view on|off"
    assert str(dispatch(s, ":view off")) == "Live view off." and not view_of(s).on


@pytest.mark.parametrize("rows, columns", [(24, 80), (50, 160)])
def test_the_live_view_in_a_terminal_follows_the_robot(tmp_path, rows: int, columns: int) -> None:
    term = Terminal(["--speed", "2", "--history", str(tmp_path / "h")], tmp_path, rows=rows, columns=columns,
                    env={"NO_COLOR": "1"})
    whole = (r"╭─ office", r"A Alpha desk  B Beta desk .* robot", r"robot \(")  # the view drawn to its last line
    try:
        term.wait_for("you>")
        term.type(":view on")
        term.wait_for(*whole)
        term.type("Go to the Beta desk.")
        term.wait_for(r"▶  goTo\(beta_desk\)", r"goal: go to the Beta desk", *whole)
        lines = term.lines()
        top = next(i for i, line in enumerate(lines) if "╭─ office" in line)
        assert "plan" in lines[top] and lines[-1].startswith("robot (")
        assert len(lines[top:]) <= panel_rows(rows) + 1  # the view, then the status line
        where = _arrow_at(lines[top:])
        moved = False  # redrawn while the robot drives
        for _ in range(50):
            term.read(0.1)
            moved = _arrow_at(term.lines()[top:]) not in (where, None)
            if moved:
                break
        assert moved
        term.wait_for(r"done: go to the Beta desk")
        term.wait_for(r"at Beta desk", *whole)
        if rows == 50:  # more room: a map twice as wide
            assert max(len(line) for line in term.lines()) > 150
        term.type(":view off")
        term.wait_for("Live view off.")
        term.read(0.5)
        assert "╭─ office" not in term.text()
    finally:
        term.close()


def _arrow_at(lines: list[str]) -> tuple[int, int] | None:
    """Where the robot's arrow is in the map box (the rows before the legend)."""
    box = [line for line in lines if line.startswith(("│", "╭", "╰"))]
    return next(((r, c) for r, line in enumerate(box) for c, ch in enumerate(line) if ch in ARROWS), None)
