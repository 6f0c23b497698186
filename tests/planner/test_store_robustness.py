"""The store never loses a lesson and never stops start-up (issue 13, item 5, and the store's rows of the
table of bad files): sessions sharing it merge their saves under a lock; a file it cannot use is moved
aside or left alone with one message naming it; a wrong entry is left out by name; a script cannot take
a primitive's name; a big store opens fast.

Run as a script for the open-time benchmark (not a test: timings flake):
    python tests/planner/test_store_robustness.py [MEGABYTES]
"""
from __future__ import annotations

import fcntl
import json
import os
import subprocess
import sys
import time
from importlib import resources
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedInput
from thorough import examples

from planner import store as store_module
from planner.scripts import Call, Script, ScriptError, parse_scripts
from planner.store import MAX_BYTES, Store, StoreError
from repl.session import Session



def _permissions_enforced() -> bool:
    """False for root (who reads a file of mode 000), unless it runs without the capabilities for that."""
    if os.geteuid() != 0:
        return True
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        probe = Path(folder) / "probe"
        probe.write_text("x")
        probe.chmod(0)
        try:
            probe.read_text()
        except PermissionError:
            return True
        return False


ROOT = Path(__file__).resolve().parents[2]
needs_permissions = pytest.mark.skipif(not _permissions_enforced(), reason="permission bits are not enforced for root")


def write(path: Path, data: object) -> Path:
    path.write_text(json.dumps(data))
    return path


def script(name: str, *steps: str) -> Script:
    return Script(name, ("?x",), tuple(Call(s, ("?x",)) for s in steps))


# -- two sessions sharing a store ------------------------------------------------------------------
_TEACHER = r"""
import random, sys, time
from pathlib import Path
from planner.scripts import Call, Script
from planner.store import Store
path, me, rounds, go = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]), Path(sys.argv[4])
store, warning = Store.open(path)
assert warning is None, warning
print("ready", flush=True)
while not go.exists():
    time.sleep(0.002)
old = sorted(n for n in store.scripts if n.startswith("old_" + me))
for i in range(rounds):
    store.scripts[f"{me}{i}"] = Script(f"{me}{i}", ("?x",), (Call("goTo", ("?x",)),))
    store.meals[f"{me}{i}"] = ("soda", "grapes")
    if i < len(old):  # and forget one taught before both started
        store.scripts.pop(old[i])
        store.forgotten.add(old[i])
    store.save()
    time.sleep(random.random() * 0.004)  # as people teach: not a save straight after a save
print("done", flush=True)
"""

ROUNDS = 150


def test_two_processes_teaching_at_once_lose_nothing(tmp_path):
    path = tmp_path / "store.json"
    before = Store(path)
    for me in "ab":
        for i in range(10):
            before.scripts[f"old_{me}{i}"] = script(f"old_{me}{i}", "goTo")
    before.meals["shared"] = ("milk",)
    before.save()
    go = tmp_path / "go"
    procs = [subprocess.Popen([sys.executable, "-c", _TEACHER, str(path), me, str(ROUNDS), str(go)], cwd=ROOT,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for me in "ab"]
    try:
        for p in procs:  # both have read the store before either saves
            assert p.stdout is not None and p.stdout.readline() == "ready\n", p.stderr.read() if p.stderr else ""
        go.touch()
        for p in procs:
            out, err = p.communicate(timeout=300)
            assert p.returncode == 0 and out == "done\n", err
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
    after, warning = Store.open(path)
    assert warning is None
    for me in "ab":
        assert {f"{me}{i}" for i in range(ROUNDS)} <= after.scripts.keys()
        assert {f"{me}{i}" for i in range(ROUNDS)} <= after.meals.keys()
        assert not [n for n in after.scripts if n.startswith(f"old_{me}")]  # what each forgot stays forgotten
        assert {f"old_{me}{i}" for i in range(10)} <= after.forgotten
    assert after.meals["shared"] == ("milk",)
    assert len(after.scripts) == len(after.meals) - 1 == 2 * ROUNDS


def test_meal_four_from_one_session_and_five_from_another_are_both_kept(tmp_path):
    path = tmp_path / "store.json"
    a = Session("kitchen", store=Store.open(path)[0])
    b = Session("kitchen", store=Store.open(path)[0])
    assert a.say("Meal number four is soda, grapes and milk.") == ["OK."]
    assert b.say("Meal number five is fries and chicken.") == ["OK."]
    kept, _ = Store.open(path)
    assert kept.meals == {"four": ("soda", "grapes", "milk"), "five": ("fries", "chicken")}
    fresh = Session("kitchen", store=kept)
    assert fresh.say("Deliver meal number four.") == ["OK."]
    assert fresh.say("Actually, deliver meal number five.") == ["OK."]


def test_a_forget_in_one_session_is_not_undone_by_another(tmp_path):
    path = tmp_path / "store.json"
    Store(path, scripts={"mine": script("mine", "goTo")}).save()
    a, _ = Store.open(path)
    b, _ = Store.open(path)
    del a.scripts["mine"]
    a.forgotten.add("retrieveFrom")
    a.save()
    b.meals["four"] = ("soda",)
    b.save()  # b never forgot 'mine': its save must not bring it back
    kept, _ = Store.open(path)
    assert "mine" not in kept.scripts and kept.forgotten == {"retrieveFrom"} and kept.meals == {"four": ("soda",)}


def test_a_save_waits_for_the_lock_and_gives_up_with_a_message(tmp_path, monkeypatch):
    path = tmp_path / "store.json"
    Store(path, meals={"four": ("soda",)}).save()
    with open(tmp_path / "store.json.lock", "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)  # another session in the middle of a save, and stuck there
        monkeypatch.setattr(store_module, "LOCK_TIMEOUT", 0.2)
        store, warning = Store.open(path)  # opening reads anyway: every save is atomic
        assert warning is None and store.meals == {"four": ("soda",)}
        store.meals["five"] = ("milk",)
        with pytest.raises(StoreError, match="locked by another session"):
            store.save()
    store.save()
    assert Store.open(path)[0].meals.keys() == {"four", "five"}


# -- start-up never stops ----------------------------------------------------------------------------
def test_a_corrupt_store_that_cannot_be_moved_aside_is_ignored_and_not_overwritten(tmp_path, monkeypatch):
    path = tmp_path / "store.json"
    path.write_text("{ not json")

    def refuse(src, dst):
        raise PermissionError(13, "Permission denied", str(src))

    monkeypatch.setattr(store_module.os, "rename", refuse)  # a read-only folder, even for root
    store, warning = Store.open(path)
    assert warning is not None and str(path) in warning and "nor moved aside (Permission denied)" in warning
    assert store.scripts == {} and path.read_text() == "{ not json"
    store.meals["four"] = ("soda",)
    with pytest.raises(OSError):
        store.save()
    assert path.read_text() == "{ not json"


@needs_permissions
def test_a_corrupt_store_in_a_read_only_folder(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    (folder / "store.json").write_text("{ not json")
    folder.chmod(0o555)
    try:
        store, warning = Store.open(folder / "store.json")
        assert warning is not None and str(folder / "store.json") in warning
        assert (folder / "store.json").read_text() == "{ not json"
        with pytest.raises(OSError):
            store.save()
    finally:
        folder.chmod(0o755)


def test_forgotten_of_the_wrong_type_is_left_out_and_the_rest_kept(tmp_path):
    path = write(tmp_path / "store.json", {"version": 1, "forgotten": 123, "meals": {"four": ["soda"]},
                                           "scripts": "mine(?x):\n    goTo(?x)\n"})
    store, warning = Store.open(path)
    assert warning is not None and str(path) in warning and "'forgotten'" in warning and "123" in warning
    assert store.forgotten == set() and store.meals == {"four": ("soda",)} and set(store.scripts) == {"mine"}
    assert path.exists()  # not moved: what could be read is used


def test_deeply_nested_brackets(tmp_path):
    path = tmp_path / "store.json"
    path.write_text("[" * 200_000)
    store, warning = Store.open(path)
    assert warning is not None and str(path) in warning and "nested too deeply" in warning
    assert store.scripts == {} and not path.exists() and len(list(tmp_path.glob("store.json.corrupt-*"))) == 1


def deny(monkeypatch, under: Path) -> None:
    """Opening or looking at anything under this path fails as the system says when permission is lacking
    (so the code for it runs as root too, for whom permission bits are not enforced)."""
    for name in ("open", "stat"):
        real = getattr(os, name)

        def denied(target, *args, real=real, **kwargs):
            if Path(target) == under or under in Path(target).parents:
                raise PermissionError(13, "Permission denied", str(target))
            return real(target, *args, **kwargs)

        monkeypatch.setattr(store_module.os, name, denied)


def test_a_folder_that_cannot_be_searched_does_not_stop_start_up(tmp_path, monkeypatch):
    folder = tmp_path / "locked"
    folder.mkdir()
    write(folder / "store.json", {"version": 1, "meals": {"four": ["soda"]}})
    deny(monkeypatch, folder)
    store, warning = Store.open(folder / "store.json")
    assert warning is not None and str(folder / "store.json") in warning
    assert "cannot be opened (Permission denied)" in warning and store.meals == {}
    monkeypatch.undo()
    assert (folder / "store.json").exists()


@needs_permissions
def test_a_folder_that_cannot_be_searched_for_real(tmp_path):
    folder = tmp_path / "locked"
    folder.mkdir()
    write(folder / "store.json", {"version": 1, "meals": {"four": ["soda"]}})
    folder.chmod(0o600)  # readable, but not searchable
    try:
        store, warning = Store.open(folder / "store.json")
        assert warning is not None and str(folder / "store.json") in warning
        assert store.meals == {}
        with pytest.raises(OSError):
            store.save()
    finally:
        folder.chmod(0o755)


@pytest.mark.parametrize("case", ["forgotten", "nested", "directory"])
def test_the_program_starts_with_one_message(tmp_path, case):
    path = tmp_path / "store.json"
    if case == "forgotten":
        write(path, {"version": 1, "forgotten": 123})
    elif case == "nested":
        path.write_text("[" * 100_000)
    else:
        path.mkdir()
    run = subprocess.run([sys.executable, "-m", "repl", "--store", str(path), "--plain"], input="What are you doing?\n",
                         text=True, capture_output=True, cwd=ROOT, timeout=120)
    assert run.returncode == 0 and "Traceback" not in run.stderr
    messages = [line for line in run.stderr.splitlines() if line.startswith("doinstead:")]
    assert len(messages) == 1 and str(path) in messages[0], run.stderr
    assert "robot:" in run.stdout


# -- a script named like a primitive -----------------------------------------------------------------
def test_a_stored_script_named_like_a_primitive_is_refused_by_name(tmp_path):
    text = "goTo(?x):\n    raiseArm()\n\nmine(?x):\n    goTo(?x)\n"
    path = write(tmp_path / "store.json", {"version": 1, "scripts": text})
    store, warning = Store.open(path)
    assert warning is not None and "script goTo" in warning and str(path) in warning
    assert set(store.scripts) == {"mine"}
    s = Session("office", store=store)
    assert s.say("Go to the Beta desk.") == ["OK."]
    s.run_until_idle(90)
    assert s.holds(("at", "robot", "beta_desk"))  # the primitive, not a script that only raises the arm


def test_every_primitive_name_is_refused(tmp_path):
    from sim2d.primitives import PRIMITIVES

    text = "\n\n".join(f"{name}(?x):\n    mine(?x)" for name in PRIMITIVES) + "\n\nmine(?x):\n    goTo(?x)\n"
    store, warning = Store.open(write(tmp_path / "store.json", {"version": 1, "scripts": text}))
    assert set(store.scripts) == {"mine"} and warning is not None
    assert all(f"script {name} " in warning for name in list(PRIMITIVES)[:6])  # the first six are named
    assert f"and {len(PRIMITIVES) - 6} more" in warning


# -- a big store --------------------------------------------------------------------------------------
def big_store(path: Path, megabytes: float) -> dict[str, Script]:
    """A store of about this size, of scripts like taught ones, written as a session would write it."""
    scripts: dict[str, Script] = {}
    size, i = 0, 0
    while size < megabytes * 2**20:
        name = f"lesson{i}"
        scripts[name] = Script(name, ("?x", "?y"), (Call("goTo", ("?y",)), Call("raiseArm", ()),
                                                     Call("driveUntilObstacle", ()), Call("graspObject", ("?x",)),
                                                     Call("goTo", (f"place{i % 7}",)), Call("placeObject", ("?x", f"place{i % 7}"))))
        size += len(scripts[name].render()) + 2
        i += 1
    Store(path, scripts=scripts, meals={f"meal{j}": ("soda", "milk") for j in range(500)}).save()
    return scripts


def test_an_8_mb_store_is_read_whole_and_saved_back_the_same(tmp_path):
    path = tmp_path / "store.json"
    written = big_store(path, 8)
    assert path.stat().st_size > 8 * 2**20
    store, warning = Store.open(path)
    assert warning is None and store.scripts == written and len(store.meals) == 500
    store.meals["four"] = ("soda",)
    store.save()  # only a meal changed: the scripts' text is written back as it was
    again, _ = Store.open(path)
    assert again.scripts == written and again.meals["four"] == ("soda",)


_GRAMMAR = Lark(resources.files("planner").joinpath("script.lark").read_text(), parser="lalr", propagate_positions=True)


def reference_parse(text: str, file: str) -> dict[str, Script]:
    """The reader the store had before (lark and the grammar), kept as the reference for the fast one."""
    try:
        tree = _GRAMMAR.parse(text if text.endswith("\n") else text + "\n")
    except UnexpectedInput as err:
        raise ScriptError("cannot read this line as a script head 'name(?x):' or a step 'name(?x)'",
                          file, err.line) from None
    scripts: dict[str, Script] = {}
    current: tuple[Call, int, list[Call]] | None = None

    def close() -> None:
        if current is None:
            return
        head, line, steps = current
        if not steps:
            raise ScriptError(f"script {head.name} has no steps", file, line)
        scripts[head.name] = Script(head.name, head.args, tuple(steps))

    for item in tree.children:
        assert isinstance(item, Tree) and isinstance(item.children[0], Tree)
        name, *args = [t for t in item.children[0].children if isinstance(t, Token)]
        call, line = Call(str(name), tuple(map(str, args))), item.meta.line
        if item.data == "head":
            close()
            if call.name in scripts:
                raise ScriptError(f"script {call.name} is defined twice", file, line)
            bad = [a for a in call.args if not a.startswith("?")]
            if bad:
                raise ScriptError(f"a script's parameters are variables like ?x, not {bad[0]}", file, line)
            current = (call, line, [])
        else:
            if current is None:
                raise ScriptError(f"step {call} comes before any script head", file, line)
            unknown = [a for a in call.args if a.startswith("?") and a not in current[0].args]
            if unknown:
                raise ScriptError(f"{unknown[0]} is not a parameter of {current[0].name}", file, line)
            current[2].append(call)
    close()
    return scripts


def outcome(read, text: str) -> object:
    try:
        return read(text, "F")
    except ScriptError as err:
        return str(err)


_PIECES = ["a", "B", "_", "0", "?", "?x", "?y1", "(", ")", ",", ":", " ", "\t", "\n", "\r", "\r\n", "#", "# c", "goTo",
           "\f", "\u00e9", "()", "(?x)", "(?x, y)", "):", "\n    ", "s(?x):\n", "    goTo(?x)\n"]
_LINES = ["s(?x):", "t(?x, ?y):", "u():", "s(a):", "v( ?y ) : # h", "    goTo(?x)", "    goTo(?y)", "  raiseArm()",
          "\tgraspObject(?x, blue)", "    goTo(?z)", "", "# c", "   ", "    bad line", "goTo(?x", "\r", "    s(?x)"]


@settings(max_examples=examples(500, 3000), deadline=None)
@given(st.lists(st.sampled_from(_PIECES), max_size=14).map("".join))
def test_the_fast_reader_reads_what_the_grammar_does(text):
    assert outcome(parse_scripts, text) == outcome(reference_parse, text)


@settings(max_examples=examples(500, 3000), deadline=None)
@given(st.lists(st.sampled_from(_LINES), max_size=10), st.sampled_from(["\n", "\r\n"]))
def test_the_fast_reader_finds_the_errors_lark_did(lines, newline):
    text = newline.join(lines)
    assert outcome(parse_scripts, text) == outcome(reference_parse, text)


# -- wrong entries, and the table of bad files -------------------------------------------------------
def test_wrong_entries_are_left_out_by_name_and_the_rest_kept(tmp_path):
    path = write(tmp_path / "store.json", {
        "version": 1,
        "scripts": "good(?x):\n    goTo(?x)\n\nbad(?x):\n    goTo(?x\n\nalso(?y):\n    raiseArm()\n",
        "meals": {"four": ["soda", "milk"], "five": "fries", "six": [1, 2], "seven": []},
        "forgotten": ["retrieveFrom", 5],
    })
    store, warning = Store.open(path)
    assert warning is not None and warning.count(str(path)) == 1
    for named in ("script bad", "scripts:5", "meal \"five\"", "meal \"six\"", "meal \"seven\"", "5 in 'forgotten'"):
        assert named in warning, named
    assert set(store.scripts) == {"good", "also"} and store.meals == {"four": ("soda", "milk")}
    assert store.forgotten == {"retrieveFrom"}
    store.meals["eight"] = ("milk",)
    store.save()  # what was left out goes from the file: the file as it was is kept beside it
    kept = list(tmp_path.glob("store.json.corrupt-*"))
    assert len(kept) == 1 and "goTo(?x\\n" in kept[0].read_text()
    again, warning = Store.open(path)
    assert warning is None and set(again.scripts) == {"good", "also"} and set(again.meals) == {"four", "eight"}


def test_scripts_of_the_wrong_type_are_left_out(tmp_path):
    path = write(tmp_path / "store.json", {"version": 1, "scripts": 123, "meals": {"four": ["soda"]}})
    store, warning = Store.open(path)
    assert warning is not None and "'scripts'" in warning and store.meals == {"four": ("soda",)}


def _huge(path: Path) -> None:
    path.write_bytes(b"{")
    os.truncate(path, MAX_BYTES + 1)  # sparse: big to look at, nothing on disk


BAD_FILES = {
    "truncated": lambda p: p.write_text(json.dumps({"version": 1, "scripts": "a(?x):\n    goTo(?x)\n"})[:-7]),
    "not a store": lambda p: p.write_text("[1, 2, 3]"),
    "another version": lambda p: write(p, {"version": 2}),
    "a version that is not a number": lambda p: write(p, {"version": True}),
    "binary": lambda p: p.write_bytes(bytes(range(256)) * 64),
    "empty": lambda p: p.write_bytes(b""),
    "a number too long": lambda p: p.write_text("1" * 10_000),
    "huge": _huge,
}
LEFT_ALONE = {"a directory": lambda p: p.mkdir(), "a named pipe": os.mkfifo}


@pytest.mark.parametrize("case", BAD_FILES)
def test_a_bad_file_is_moved_aside_with_a_message(tmp_path, case):
    path = tmp_path / "store.json"
    BAD_FILES[case](path)
    original = path.read_bytes() if case != "huge" else None
    store, warning = Store.open(path)
    assert warning is not None and str(path) in warning and "moved to" in warning
    assert "\n" not in warning and "Traceback" not in warning
    aside = list(tmp_path.glob("store.json.corrupt-*"))
    assert len(aside) == 1 and not path.exists() and (original is None or aside[0].read_bytes() == original)
    Session("office", store=store)
    store.meals["four"] = ("soda",)
    store.save()
    assert Store.open(path) == (store, None)


@pytest.mark.parametrize("case", LEFT_ALONE)
def test_what_is_not_a_file_is_left_alone_with_a_message(tmp_path, case):
    path = tmp_path / "store.json"
    LEFT_ALONE[case](path)
    store, warning = Store.open(path)  # a named pipe must not hang this
    assert warning is not None and str(path) in warning and "not a file" in warning
    assert os.path.lexists(path) and not list(tmp_path.glob("store.json.corrupt-*"))
    Session("office", store=store)
    store.meals["four"] = ("soda",)
    with pytest.raises(StoreError, match="not a file"):
        store.save()
    assert os.path.lexists(path) and not path.is_file()


def test_a_store_that_is_not_readable(tmp_path, monkeypatch):
    path = write(tmp_path / "store.json", {"version": 1, "meals": {"four": ["soda"]}})
    real_open = os.open

    def denied(name, *args, **kwargs):
        if Path(name) == path:
            raise PermissionError(13, "Permission denied", str(name))
        return real_open(name, *args, **kwargs)

    monkeypatch.setattr(store_module.os, "open", denied)  # a file of mode 000, as root
    store, warning = Store.open(path)
    assert warning is not None and str(path) in warning and "Permission denied" in warning and "moved to" in warning
    assert store.meals == {} and json.loads(next(tmp_path.glob("store.json.corrupt-*")).read_text())["meals"]


@needs_permissions
def test_a_store_that_is_not_readable_for_real(tmp_path):
    path = write(tmp_path / "store.json", {"version": 1, "meals": {"four": ["soda"]}})
    path.chmod(0)
    store, warning = Store.open(path)
    assert warning is not None and str(path) in warning and "Permission denied" in warning


def test_a_store_made_corrupt_by_hand_while_a_session_runs_is_moved_aside_on_save(tmp_path):
    path = write(tmp_path / "store.json", {"version": 1, "meals": {"four": ["soda"]}})
    store, _ = Store.open(path)
    path.write_text("{ half")
    store.meals["five"] = ("milk",)
    note = store.save()
    assert note is not None and "moved to" in note
    assert Store.open(path)[0].meals == {"four": ("soda",), "five": ("milk",)}


def test_a_store_with_entries_left_out_then_spoilt_by_hand_still_saves(tmp_path):
    path = write(tmp_path / "store.json", {"version": 1, "meals": {"four": ["soda"], "five": 5}})
    store, warning = Store.open(path)
    assert warning is not None and 'meal "five"' in warning
    path.write_bytes(b"\x00\xff")
    store.meals["six"] = ("milk",)
    assert "moved to" in (store.save() or "")
    assert Store.open(path) == (store, None) and store.meals == {"four": ("soda",), "six": ("milk",)}


def test_a_temporary_file_with_an_impossible_pid_does_not_stop_start_up(tmp_path):
    odd = tmp_path / f".store.json.{'9' * 200}.x.tmp"
    odd.write_text("{")
    assert Store.open(tmp_path / "store.json")[1] is None and not odd.exists()


# -- the benchmark: python tests/planner/test_store_robustness.py [MEGABYTES] -------------------------------------
def _benchmark(megabytes: float) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "store.json"
        big_store(path, megabytes)
        Store.open(path)  # imports and caches warmed
        wall, cpu = [], []
        for _ in range(5):
            t, c = time.perf_counter(), time.process_time()
            store, warning = Store.open(path)
            wall.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
        assert warning is None
        t = time.perf_counter()
        store.meals["four"] = ("soda",)
        store.save()
        meal_save = time.perf_counter() - t
        t = time.perf_counter()
        store.scripts["new"] = script("new", "goTo")
        store.save()
        script_save = time.perf_counter() - t
        print(f"{path.stat().st_size / 2**20:.1f} MB, {len(store.scripts)} scripts: open {min(wall):.3f}s "
              f"(median {sorted(wall)[2]:.3f}s, cpu {min(cpu):.3f}s); save after a meal {meal_save:.3f}s, "
              f"after a script {script_save:.3f}s")


if __name__ == "__main__":
    _benchmark(float(sys.argv[1]) if len(sys.argv) > 1 else 8)
