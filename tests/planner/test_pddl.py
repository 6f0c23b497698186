"""The task as PDDL (issue 14, interoperability): `:pddl DIR`, `doinstead pddl`, and Fast Downward as a second
planner. The files are checked for form in every world; pyperplan's own PDDL front end solves the plain-STRIPS
flavour to plans as long as doinstead's; Fast Downward (the `fd` extra) does the same for both flavours and
undo goals when it is installed, and those tests are skipped when it is not."""
from __future__ import annotations

import logging
import re
from pathlib import Path

import pytest

from planner import fd
from planner.belt import RECORD
from planner.actions import ActionSchema, ground_all
from planner.library import schemas_for
from planner.pddl_belt import STATIC
from planner.pddl import PddlError, PddlTask, export, type_tree
from planner.strips import Goal, plan
from repl.cli import main as cli_main
from repl.commands import dispatch
from repl.pddl_export import current_task, remaining, session_pddl, task_goal
from repl.session import Session
from repl.world_language import objects_by_type

# Each built-in world's typical instruction, and the length of doinstead's own plan for its goal.
TYPICAL = [
    ("office", "Go to the Beta desk.", 1),
    ("office", "Put the red block on the Beta desk.", 4),
    ("office", "Retrieve the blue block from the Beta desk.", 2),  # a script of 4 steps; the goal takes 2
    ("blocks", "Grab the square block.", 2),
    ("tools", "Turn the bolt with the socket.", 3),
    ("kitchen", "Deliver meal number three.", 12),
    ("building", "Go to the kitchen table.", 1),
    ("map", "Go to the lake.", 1),
]

needs_fd = pytest.mark.skipif(not fd.available(), reason="Fast Downward is not installed (the fd extra)")


# -- a small reader of s-expressions ---------------------------------------------------------------------------
def sexp(text: str) -> list:
    """The one top-level expression of a PDDL file, comments left out; fails on unbalanced parentheses."""
    tokens = re.findall(r"\(|\)|[^\s()]+", re.sub(r";[^\n]*", "", text))
    stack: list[list] = [[]]
    for tok in tokens:
        if tok == "(":
            stack.append([])
        elif tok == ")":
            assert len(stack) > 1, "a ')' closes nothing"
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(tok.lower())
    assert len(stack) == 1, "a '(' is never closed"
    assert len(stack[0]) == 1, "more than one expression at the top"
    return stack[0][0]


def sections(expr: list) -> dict[str, list]:
    return {x[0]: x[1:] for x in expr[2:] if isinstance(x, list) and x and x[0].startswith(":")}


def typed_list(items: list[str]) -> dict[str, str]:
    """'a b - place c' -> {a: place, b: place, c: object}."""
    out: dict[str, str] = {}
    pending: list[str] = []
    it = iter(items)
    for w in it:
        if w == "-":
            t = next(it)
            out.update({p: t for p in pending})
            pending = []
        else:
            pending.append(w)
    out.update({p: "object" for p in pending})
    return out


def atoms(formula: list) -> tuple[list[list[str]], list[list[str]]]:
    """The positive and negated atoms of a conjunction."""
    body = formula[1:] if formula and formula[0] == "and" else [formula]
    pos = [a for a in body if a[0] != "not"]
    neg = [a[1] for a in body if a[0] == "not"]
    return pos, neg


def check_well_formed(task: PddlTask) -> dict:
    """The domain and problem parse, have their sections, and every name, type and predicate they use is declared."""
    dom, prob = sexp(task.domain), sexp(task.problem)
    assert dom[0] == "define" and dom[1][0] == "domain"
    assert prob[0] == "define" and prob[1][0] == "problem"
    ds, ps = sections(dom), sections(prob)
    for key in (":requirements", ":types", ":predicates"):
        assert key in ds, f"the domain has no {key}"
    for key in (":domain", ":objects", ":init", ":goal"):
        assert key in ps, f"the problem has no {key}"
    assert ps[":domain"] == [dom[1][1]]
    types = typed_list(ds[":types"])
    declared_types = {"object", *types, *types.values()}
    predicates = {p[0]: len(p) - 1 for p in ds[":predicates"]}
    names = {**typed_list(ds.get(":constants", [])), **typed_list(ps[":objects"])}
    assert set(names.values()) <= declared_types
    actions = [x for x in dom[2:] if x[0] == ":action"]
    assert actions, "the domain has no actions"
    for a in actions:
        keys = dict(zip(a[2::2], a[3::2]))
        assert set(keys) == {":parameters", ":precondition", ":effect"}, a[1]
        params = typed_list(keys[":parameters"])
        assert set(params.values()) <= declared_types, a[1]

        def check_atom(atom: list[str], scope: dict[str, str]) -> None:
            assert predicates.get(atom[0]) == len(atom) - 1, f"{a[1]}: {atom}"
            for w in atom[1:]:
                assert w in scope or w in names, f"{a[1]}: {w} is not declared"

        for atom in atoms(keys[":precondition"])[0]:
            check_atom(atom, params)
        for eff in keys[":effect"][1:]:
            if eff[0] == "forall":
                bound = {**params, **typed_list(eff[1])}
                assert set(bound.values()) <= declared_types
                check_atom(eff[2][1], bound)
            else:
                check_atom(eff[1] if eff[0] == "not" else eff, params)
    init = ps[":init"]
    pos, neg = atoms(ps[":goal"][0])
    for atom in init + pos + neg:
        assert predicates.get(atom[0]) == len(atom) - 1, atom
        assert all(w in names for w in atom[1:]), atom
    if neg:
        assert ":negative-preconditions" in ds[":requirements"] + ps.get(":requirements", [])
    return {"types": types, "names": names, "init": init, "goal": (pos, neg), "actions": actions}


def adopted(world: str, instruction: str) -> Session:
    session = Session(world)
    session.say(instruction)
    assert current_task(session) is not None, f"{world}: '{instruction}' was not adopted"
    return session


def our_plan(session: Session) -> list:
    """doinstead's own plan (pyperplan, A* with LM-cut: optimal here) for the task's goal from the state now."""
    actions = ground_all(schemas_for(session.world.primitives()), objects_by_type(session.world.spec))
    task = current_task(session)
    assert task is not None
    found = plan(session.facts(), task_goal(task), actions)
    assert found is not None
    return found


# -- the files' form -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("strips", [False, True], ids=["forall", "strips"])
@pytest.mark.parametrize("world,instruction,length", TYPICAL, ids=[f"{w}:{i}" for w, i, _ in TYPICAL])
def test_export_is_well_formed(world: str, instruction: str, length: int, strips: bool) -> None:
    session = adopted(world, instruction)
    pddl, task = session_pddl(session, strips=strips)
    got = check_well_formed(pddl)
    # every object of the world is declared, with the smallest of its types; the observed facts are the start
    pddl_name = {ours: p for p, ours in pddl.names.items()}
    for n, t in type_tree(objects_by_type(session.world.spec))[1].items():
        assert got["names"][pddl_name[n]] == ("thing" if t == "object" else t), n
    # (with the belt's static facts: how counts and plates follow, each food's bin, where room is counted)
    observed = {tuple(a) for a in got["init"] if a[0] not in STATIC}
    # (less the belt's record of the service, which no action needs: planner/belt.py RECORD)
    assert observed == {(f[0], *(pddl_name[w] for w in f[1:])) for f in session.facts() if f[0] not in RECORD}
    pos, neg = got["goal"]
    assert {tuple(a) for a in pos} == {tuple(f) for f in task.goal.holds}
    assert not neg
    domain = pddl.domain.lower()
    assert ("(forall" in domain) != strips
    if strips:
        assert ":conditional-effects" not in domain
    assert len(our_plan(session)) == length


def test_a_meal_says_its_order_is_not_pddl() -> None:
    pddl, _ = session_pddl(adopted("kitchen", "Deliver meal number three."))
    assert "in order (on soda plate, then on fries plate, then on chicken plate)" in pddl.problem
    assert "PDDL has no order of goals" in pddl.problem


def test_names_that_are_not_pddl_names_are_renamed_and_read_back() -> None:
    """The map world's grid cell ('cell robot 0 0') uses numbers, which are not PDDL names."""
    session = adopted("map", "Go to the lake.")
    pddl, _ = session_pddl(session)
    assert re.search(r"\(cell robot n-?\d+ n-?\d+\)", pddl.problem)
    assert all(re.fullmatch(r"[a-z][a-z0-9_-]*", k) for k in pddl.names)
    steps = pddl.read_plan([("goto", "lake")], objects_by_type(session.world.spec), session.facts())
    assert [str(s) for s in steps] == ["goTo(lake)"]


def test_types_that_overlap_cannot_be_written() -> None:
    assert type_tree({"place": ["a"], "object": ["x", "y"], "tool": ["x"]})[1] == {"a": "place", "x": "tool", "y": "object"}
    with pytest.raises(PddlError, match="overlap"):
        type_tree({"red": ["x", "y"], "round": ["y", "z"]})


def test_a_read_back_plan_is_checked_from_the_state() -> None:
    session = adopted("office", "Put the red block on the Beta desk.")
    pddl, _ = session_pddl(session)
    objects = objects_by_type(session.world.spec)
    with pytest.raises(PddlError, match="cannot be taken"):
        pddl.read_plan([("graspobject", "red_block", "alpha_desk")], objects, session.facts())
    with pytest.raises(PddlError, match="does not have"):
        pddl.read_plan([("fly", "alpha_desk")], objects, session.facts())


def test_a_move_on_the_map_and_no_task_are_not_written(tmp_path: Path) -> None:
    session = adopted("map", "Move up two steps.")
    with pytest.raises(PddlError, match="given steps, not planned"):
        session_pddl(session)
    assert "Nothing written: there is no task" in str(dispatch(Session("office"), f":pddl {tmp_path}"))
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("arg", ["", "'", "nonexistent", "../../etc/passwd", "\x00", "x" * 500, "a b c d e"])
def test_pddl_meta_command_makes_no_directory(arg: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A meta-command writes only into a directory that exists: `:pddl` with the fuzzer's arguments makes nothing."""
    monkeypatch.chdir(tmp_path)
    said = str(dispatch(adopted("office", "Go to the Beta desk."), f":pddl {arg}"))
    assert said.startswith(("Usage: :pddl DIR", "Nothing written: there is no directory")), said
    assert not list(tmp_path.iterdir())


# -- the REPL's :pddl and the CLI -----------------------------------------------------------------------------
def test_pddl_meta_command_writes_the_current_task(tmp_path: Path) -> None:
    session = adopted("office", "Go to the Beta desk.")
    (tmp_path / "out").mkdir()
    said = str(dispatch(session, f":pddl {tmp_path / 'out'}"))
    assert said.startswith("Wrote ") and "go to the Beta desk" in said and "1 step)" in said
    check_well_formed(PddlTask((tmp_path / "out" / "domain.pddl").read_text(), (tmp_path / "out" / "problem.pddl").read_text()))
    assert "(:goal (and (at robot beta_desk)))" in (tmp_path / "out" / "problem.pddl").read_text()
    assert ":pddl" in str(dispatch(session, ":help"))


def test_pddl_subcommand(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli_main(["pddl", "--world", "kitchen", "Deliver meal number three.", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "deliver meal number three" in out and "doinstead's plan, 12 steps" in out
    assert (tmp_path / "domain.pddl").is_file() and "(on soda plate)" in (tmp_path / "problem.pddl").read_text()
    assert cli_main(["pddl", "--world", "office", "Dance!", "--out", str(tmp_path / "no")]) == 1
    assert "adopted no task" in capsys.readouterr().err
    assert cli_main(["pddl", "--world", "office", "--strips", "Retrieve the blue block from the Beta desk.",
                     "--out", str(tmp_path / "s")]) == 0
    out = capsys.readouterr().out
    assert "doinstead's plan, 4 steps" in out and "for the same goal, 2 steps" in out
    assert "(forall" not in (tmp_path / "s" / "domain.pddl").read_text()


# -- another planner solves the files to plans as long as doinstead's --------------------------------------------
def _pyperplan_solve(directory: Path) -> list[str] | None:
    from pyperplan.heuristics.lm_cut import LmCutHeuristic
    from pyperplan.planner import search_plan
    from pyperplan.search.a_star import astar_search

    level = logging.getLogger().level
    try:
        found = search_plan(str(directory / "domain.pddl"), str(directory / "problem.pddl"), astar_search, LmCutHeuristic)
    finally:
        logging.getLogger().setLevel(level)
    return None if found is None else [op.name for op in found]


# A meal (12 steps) costs pyperplan's A* a minute of CPU on the kitchen's files: it runs in the thorough run;
# the daily run solves the kitchen's files for one food put on the plate (4 steps, a tenth of a second).
@pytest.mark.parametrize("world,instruction,length", [t for t in TYPICAL if t[0] != "kitchen"] +
                         [("kitchen", "Put the milk on the plate.", 4),
                          pytest.param("kitchen", "Deliver meal number one.", 12, marks=pytest.mark.thorough)],
                         ids=lambda x: str(x))
def test_pyperplan_solves_the_strips_files(world: str, instruction: str, length: int, tmp_path: Path) -> None:
    session = adopted(world, instruction)
    pddl, _ = session_pddl(session, strips=True)
    pddl.write(tmp_path)
    found = _pyperplan_solve(tmp_path)
    assert found is not None and len(found) == length == len(our_plan(session))
    words = [tuple(op.strip("()").split()) for op in found]
    steps = pddl.read_plan(words, objects_by_type(session.world.spec), session.facts())
    assert task_goal(current_task(session)).satisfied(_run(session.facts(), steps))  # type: ignore[arg-type]


def _run(state: frozenset, steps: list) -> frozenset:
    for s in steps:
        assert s.applicable(state), s
        state = s.apply(state)
    return state


def _corrected_meal(until: str, correction: str) -> Session:
    """Kitchen Scenario 5 and its kin: meal three under way, then a correction that needs an undo."""
    session = adopted("kitchen", "Deliver meal number three.")
    for _ in range(20000):
        if session.running() == until:
            break
        session.step()
    assert session.running() == until
    assert "OK." in session.say(correction)
    task = current_task(session)
    assert task is not None and task.undo_goal is not None and task.undo > 0
    return session


UNDO = [
    ("goTo(fries_bin)", "Deliver meal number one instead.", 15),  # the soda is on the plate: 3 steps undo it
    ("goTo(fries_bin)", "meal two", 15),
    ("placeObject(soda,plate)", "make it with milk instead of soda", 14),  # the soda in hand: 2 steps
]


@pytest.mark.parametrize("until,correction,length", UNDO, ids=[c for _, c, _ in UNDO])
def test_a_correction_with_an_undo_is_one_goal(until: str, correction: str, length: int) -> None:
    session = _corrected_meal(until, correction)
    pddl, task = session_pddl(session)
    got = check_well_formed(pddl)
    assert got["goal"][1], "the undo's negative goal is in the problem"
    assert "after undoing what the corrected task did" in pddl.problem
    assert len(remaining(task)) == length


# -- Fast Downward (the fd extra) ------------------------------------------------------------------------------
@needs_fd
@pytest.mark.parametrize("strips", [False, True], ids=["forall", "strips"])
@pytest.mark.parametrize("world,instruction,length", TYPICAL, ids=[f"{w}:{i}" for w, i, _ in TYPICAL])
def test_fast_downward_solves_the_files_as_short(world: str, instruction: str, length: int, strips: bool) -> None:
    session = adopted(world, instruction)
    pddl, _ = session_pddl(session, strips=strips)
    found = fd.solve_pddl(pddl, objects_by_type(session.world.spec), session.facts(), fd.OPTIMAL)
    assert found is not None and len(found) == length == len(our_plan(session))
    assert task_goal(current_task(session)).satisfied(_run(session.facts(), found))  # type: ignore[arg-type]


@needs_fd
@pytest.mark.parametrize("until,correction,length", UNDO, ids=[c for _, c, _ in UNDO])
def test_fast_downward_solves_a_correction_with_its_undo_as_short(until: str, correction: str, length: int) -> None:
    session = _corrected_meal(until, correction)
    pddl, task = session_pddl(session)
    found = fd.solve_pddl(pddl, objects_by_type(session.world.spec), session.facts(), fd.OPTIMAL)
    assert found is not None and len(found) == len(remaining(task)) == length
    assert task_goal(task).satisfied(_run(session.facts(), found))


@needs_fd
def test_solve_with_fd_is_a_second_planner() -> None:
    """`solve_with_fd` takes what `planner.strips.plan` takes and returns the robot's ground actions; a meal is
    planned in its order, as doinstead plans it."""
    session = adopted("kitchen", "Deliver meal number three.")
    schemas = schemas_for(session.world.primitives())
    objects = objects_by_type(session.world.spec)
    actions = ground_all(schemas, objects)
    goal = task_goal(current_task(session))  # type: ignore[arg-type]
    ours = plan(session.facts(), goal, actions)
    for kw in ({}, {"schemas": schemas, "objects": objects}):
        found = fd.solve_with_fd(session.facts(), goal, actions, **kw)  # type: ignore[arg-type]
        assert found is not None and [str(a) for a in found] == [str(a) for a in ours]  # type: ignore[union-attr]
        assert all(a in actions for a in found)
    assert fd.solve_with_fd(session.facts(), Goal(frozenset({("on", "soda", "soda")})), actions) is None
    assert fd.solve_with_fd(session.facts(), Goal(), actions) == []


@needs_fd
def test_pddl_check_runs_fast_downward(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli_main(["pddl", "--world", "tools", "Turn the bolt with the socket.", "--out", str(tmp_path), "--check"]) == 0
    out = capsys.readouterr().out
    assert "doinstead's plan, 3 steps" in out and "Fast Downward's plan, 3 steps" in out


def test_without_fast_downward_the_check_says_so(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(fd, "driver", lambda: None)
    assert cli_main(["pddl", "--world", "office", "Go to the Beta desk.", "--out", str(tmp_path), "--check"]) == 1
    assert "Fast Downward is not installed" in capsys.readouterr().err
    assert (tmp_path / "domain.pddl").is_file()


def test_an_empty_schema_is_written() -> None:
    pddl = export([ActionSchema("wait")], {"place": ["here"]}, frozenset(), Goal(frozenset({("at", "robot", "here")})))
    check_well_formed(pddl)
    assert "(:action wait" in pddl.domain and ":effect (and)" in pddl.domain
