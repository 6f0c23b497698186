"""A plan can be stopped part way (the REPL plans off its loop, and a correction said meanwhile stops it), and
stopping it changes nothing the person would notice but the reply."""
from __future__ import annotations

import asyncio
import re
import threading
import time

import pytest

from nlu.interrupt import interrupts
from planner import fd
from planner.strips import OPTIMAL_UP_TO, Stopped, plan
from repl.bench import _meal_problem
from repl.session import Session
from repl.worker import Worker


def _asked_after(n: int):  # type: ignore[no-untyped-def]
    """A check that says 'stop' the n-th time it is asked."""
    asked = [0]

    def check() -> bool:
        asked[0] += 1
        return asked[0] >= n

    return check, asked


@pytest.mark.parametrize("foods, plates, meal", [(20, 1, 3), (80, 3, 4)])
def test_a_search_stops_when_asked_and_plans_in_full_when_not(foods: int, plates: int, meal: int) -> None:
    domain, state, goal = _meal_problem(foods, plates, meal)
    actions = domain.ground(state, goal)
    check, asked = _asked_after(1)
    with pytest.raises(Stopped):
        plan(state, goal, actions, check)
    assert asked[0] == 1
    never, asked = _asked_after(10**9)
    found = plan(state, goal, actions, never)
    assert found is not None and len(found) == 4 * meal and asked[0] > 0  # asked along the way, never stopped


def test_the_big_searches_stop_too() -> None:
    """Beyond breadth-first search (more operators than OPTIMAL_UP_TO), the heuristic search is stopped."""
    domain, state, goal = _meal_problem(80, 3, 4)
    actions = domain.everything() if hasattr(domain, "everything") else domain.ground(state, goal)
    assert len(actions) > OPTIMAL_UP_TO
    check, _ = _asked_after(3)
    with pytest.raises(Stopped):
        plan(state, goal.__class__(goal.holds), actions, check)


def test_a_stopped_instruction_is_said_and_changes_nothing() -> None:
    s = Session("kitchen")
    before = s.facts()
    s.goals.interrupt.set()  # a correction was typed while this was planned
    assert s.say("Deliver meal number three.") == ["I stopped planning deliver meal number three."]
    assert s.goals.idle() and s.facts() == before
    s.goals.interrupt.clear()
    assert s.say("Deliver meal number one.") == ["OK."]  # the next utterance is planned as ever
    assert s.goals.current is not None and s.goals.current.plan


# Said while "Go to the Beta desk." is being planned, written by someone who had not read the parser.
STOPPERS = [
    'stop!',
    'Stop.',
    'STOP',
    'stpo',
    'wait',
    'no no, wait',
    'hold on',
    'cancel',
    'cancle that',
    'forget it',
    'never mind',
    'actually, go to the Alpha desk instead',
    'I said the Alpha desk, not Beta',
    'not beta, alpha',
    'change of plan, go to the Alpha desk',
    'Sorry, I meant the Alpha desk.',
    'uh, hmm, actually make that the alpha desk',
    'no wait, rather the Alpha desk',
    'scratch that, alpha desk',
    'oops, wrong desk - the Alpha one',
    "hang on a sec, I've changed my mind",
    "Could you please stop? I'd rather you went to the Alpha desk.",
    "Hold on, don't go to Beta, go to Alpha instead.",
    'no no no... the ALPHA desk',
    'Hmm, on second thoughts, cancel that and head to the Alpha desk please.',
]
NOT_STOPPERS = [
    'and then pick up the red block',
    'thanks',
    'after that go to the Alpha desk',
    'what are you doing?',
    'Thank you!',
    'ok',
    'great, then come back here',
    'also grab the blue cup on the way',
    'when you get there, put the box down',
    'how long will that take?',
    'cheers',
    'and after that, go to the Alpha desk too',
    'next, pick up the green block',
    'then wait there for me',
    'nice one, keep going',
]


def test_a_correction_stops_a_plan_under_way_and_a_stop_does_too() -> None:
    """Read as every layer reads words: typos repaired ("stpo"), fillers passed over, a contrast a correction."""
    lexicon = Session("office").lexicon
    assert [t for t in STOPPERS if not interrupts(t, lexicon)] == []
    assert [t for t in NOT_STOPPERS if interrupts(t, lexicon)] == []


def test_the_worker_says_in_a_thread_and_a_correction_typed_meanwhile_stops_it() -> None:
    s = Session("office")
    worker = Worker(s)

    async def run() -> tuple[bool, bool, bool]:
        said = asyncio.create_task(worker.say("Go to the Beta desk."))
        await asyncio.sleep(0)  # it starts: the line is being said
        busy = worker.busy
        quiet = worker.typed("Go to the Alpha desk.")  # waits its turn, stops nothing
        stopping = worker.typed(":facts") is False and worker.typed("Actually, go to the Alpha desk.") \
            and worker.typed(":quit")
        await said
        return busy, quiet, stopping

    busy, quiet, stopping = asyncio.run(run())
    assert busy and not quiet and stopping
    assert not worker.busy and worker.progress() is None
    # The plan was quick, or it was stopped; either way the reply says which, and the session goes on.
    replies = [e.text for e in s.log if e.kind == "reply"]
    assert replies in (["OK."], ["I stopped planning go to the Beta desk."])
    asyncio.run(worker.say("Actually, go to the Alpha desk."))  # the line typed meanwhile: the stop is cleared first
    assert s.goals.current is not None and "alpha_desk" in str(s.goals.current.goal)


def test_progress_is_shown_once_a_plan_takes_longer_than_a_frame() -> None:
    worker = Worker(Session("office"))
    worker.line, worker.since = "Go to the Beta desk.", time.monotonic() - 2.1
    shown = worker.progress()
    assert shown is not None and shown.startswith("planning \u201cGo to the Beta desk.\u201d \u2026 2.1 s")


@pytest.mark.skipif(not fd.available(), reason="Fast Downward is not installed (the fd extra)")
def test_fast_downward_is_stopped_when_asked() -> None:
    domain, state, goal = _meal_problem(20, 1, 3)
    objects = {t: list(n) for t, n in domain.objects}
    check, _ = _asked_after(2)
    start = time.monotonic()
    with pytest.raises(Stopped):
        fd.solve_with_fd(state, goal, [], schemas=list(domain.schemas), objects=objects, check=check)
    assert time.monotonic() - start < 5  # killed, not waited for (FD takes seconds here)


def test_what_is_heard_waits_for_the_plan_under_way_and_a_stop_heard_meanwhile_stops_it(
        capsys: pytest.CaptureFixture[str]) -> None:
    from repl.app import EventPrinter, _tick, say_heard_in
    from repl.speech.feed import Item, speech_for

    s = Session("office")
    worker = Worker(s)
    printer = EventPrinter(s, color=False)
    handed: list[Item] = []  # what the ticker hands on to be said, in the REPL with the typed lines

    async def run() -> tuple[float, list[Item]]:
        ticker = asyncio.create_task(_tick(s, printer, worker, heard=handed.append))
        # a plan that goes on until it is stopped (as Fast Downward's does in a big world)
        planning = asyncio.create_task(worker.run("Go to the Beta desk.", lambda: s.goals.interrupt.wait(10)))
        await asyncio.sleep(0.1)
        began = time.monotonic()
        speech_for(s).queue.append(Item("heard", "stop", confidence=0.9))  # heard from the microphone
        await planning
        took = time.monotonic() - began
        during = list(handed)
        await asyncio.sleep(0.2)  # the worker is free: the ticker hands the stop on
        ticker.cancel()
        return took, during

    took, during = asyncio.run(run())
    assert took < 2 and during == []  # stopped at the next tick; said only once the planning had ended
    assert [i.text for i in handed] == ["stop"]
    # what is heard is understood and planned in the worker, as a typed line is
    asyncio.run(say_heard_in(worker, Item("heard", "go to the alpha desk", confidence=0.9), printer))
    assert "you (heard)> go to the alpha desk" in capsys.readouterr().out
    assert not worker.busy and s.goals.current is not None and "alpha_desk" in str(s.goals.current.goal)


def test_a_stop_heard_always_stops_the_planning_and_a_correction_only_when_heard_surely() -> None:
    # A correction that would be asked about ("Did you say ...?") leaves the plan be: a "no" to the question
    # would otherwise have lost the instruction under way. A stop is never asked about.
    from nlu.interrupt import heard_interrupts

    lexicon = Session("office").lexicon
    for stop in ("stop", "halt", "wait", "no no", "hold on", "freeze"):
        assert heard_interrupts(stop, 0.01, lexicon), stop
    for correction in ("actually go to the alpha desk", "i meant the alpha desk", "go to the alpha desk instead"):
        assert heard_interrupts(correction, 0.9, lexicon) and heard_interrupts(correction, None, lexicon)
        assert not heard_interrupts(correction, 0.2, lexicon), correction
    assert not heard_interrupts("go to the alpha desk", 0.95, lexicon)  # a new instruction waits its turn


def test_a_long_plan_announced_above_the_prompt_is_closed_once_it_ends() -> None:
    """The "planning …" line above the prompt must not stand as if it still went on: its end is said, once."""
    worker = Worker(Session("office"))
    release = threading.Event()

    async def run() -> tuple[str | None, str | None]:
        said = asyncio.create_task(worker.run("Go to the Beta desk.", lambda: release.wait(30)))
        while not worker.busy:
            await asyncio.sleep(0)
        worker.since -= 1.0  # as if it had planned for a second: longer than SAY_AFTER, so announced
        announced = worker.announce()
        release.set()
        await said
        return announced, worker.ended()

    announced, ended = asyncio.run(run())
    assert announced == "planning … (a correction or “stop” stops it)"
    assert ended is not None and re.fullmatch(r"planning done after [0-9]+\.[0-9] s", ended)
    assert worker.ended() is None  # said once
    asyncio.run(worker.run("Go to the Alpha desk.", lambda: None))  # quick: never announced, so nothing to close
    assert worker.ended() is None
