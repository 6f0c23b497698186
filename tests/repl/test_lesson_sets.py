"""The lesson sets the helpers wrote before the code, each in several personas over the six worlds: every lesson
is taught, the world set up, the lesson used, and only the learned task makes the facts checked (one runner for
every set, the study's)."""
from __future__ import annotations

from pathlib import Path

import pytest

from repl.lessons_study import load, try_lesson

HERE = Path(__file__).parent
# Each set and the personas it must cover at least.
SETS = {"lesson_frames_people.toml": 6, "lessons_silent.toml": 8, "lessons_asides.toml": 6}
LESSONS = [(name, lesson) for name in SETS for lesson in load(HERE / name)]


@pytest.mark.parametrize("name, lesson", LESSONS, ids=[f"{n.split('.')[0]}:{x.id}" for n, x in LESSONS])
def test_a_lesson_of_each_set_is_learnt_and_its_use_does_it(name, lesson):
    outcome = try_lesson(lesson)
    assert outcome.learnt, (outcome.missing, outcome.replies)


@pytest.mark.parametrize("name", SETS)
def test_each_set_covers_six_worlds_and_several_personas(name):
    lessons = [x for n, x in LESSONS if n == name]
    assert {x.world for x in lessons} == {"office", "blocks", "kitchen", "tools", "map", "building"}
    assert len({x.persona for x in lessons}) >= SETS[name] and len(lessons) >= 12
