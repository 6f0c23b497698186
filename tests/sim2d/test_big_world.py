"""A world of 1,000 places and 1,000 objects (issue 29's bench building) loads, is checked and is driven in;
the checks that bodies are apart find an overlap among a thousand as they do among two."""
from __future__ import annotations

import pytest

from repl.bench_scale import big_world_text, label
from repl.session import Session
from sim2d.world_file import parse_world
from sim2d.world_file.table import WorldError


@pytest.fixture(scope="module")
def big(tmp_path_factory):
    path = tmp_path_factory.mktemp("big") / "big.toml"
    path.write_text(big_world_text(1000, 1000))
    return path


def test_a_building_of_a_thousand_desks_loads_and_the_robot_drives_to_one_by_its_name(big):
    s = Session(str(big))
    assert s.say(f"Go to the {label(1)} desk.") == ["OK."]
    s.run_until_idle(60)
    assert ("at", "robot", "desk1") in s.facts()
    asked = s.say("Pick up the block.")  # of a thousand: asked, without a list of a thousand "the block"s
    assert asked == ["Which block do you mean? There are 1,000 of them and their names do not tell them apart."]
    assert s.say(f"Pick up the block from the {label(1)} desk.") == ["OK."]
    s.run_until_idle(60)
    assert ("holding", "robot", "block1") in s.facts()


@pytest.mark.parametrize("where", [0, 500, 999])
def test_an_overlap_among_a_thousand_desks_is_found_and_named_at_its_line(where):
    text = big_world_text(1000, 0)
    x, y = (where % 25) * 3.0, (where // 25) * 3.0
    extra = (f'\n[[place]]\nname = "intruder"\nlabel = "intruder desk"\nkind = "desk"\nx = {x + 0.5}\ny = {y}\nwidth = 1.2\ndepth = 0.6\n'
             f"zone = {{ x = {x + 0.5}, y = {y - 0.9}, radius = 0.4 }}\n")
    with pytest.raises(WorldError) as err:
        parse_world(text + extra, "big.toml")
    assert f"overlaps place 'desk{where}'" in str(err.value)
    assert (text + extra).splitlines()[err.value.line - 1] == f"x = {x + 0.5}"  # the intruder's own line
