"""What users of ptpython, pgcli and IPython take for granted, each tried as a person would: --speed, --version,
a config file, auto-suggestion, completion that knows where it is, `help`, NO_COLOR, Ctrl-D while the robot
moves, piped output, :words, and world names in any case."""
from __future__ import annotations

import asyncio
import subprocess
import sys
from pathlib import Path

import pytest
from prompt_toolkit.document import Document
from rich.text import Text

from repl.app import EventPrinter, _tick, run_plain
from repl.cli import main
from repl.commands import COMMANDS, dispatch
from repl.completion import LiveCompleter
from repl.config import load_config
from repl.session import Session
from screen import ROOT, Terminal, colour_codes

RIGHT = "\x1b[C"  # the right-arrow key: takes the suggestion shown after the cursor


def _complete(session: Session, text: str) -> list[str]:
    return [c.text for c in LiveCompleter(session, COMMANDS).get_completions(Document(text), None)]


def _run(args: list[str], stdin: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "repl", *args], input=stdin, capture_output=True, text=True,
                          cwd=ROOT, timeout=60, env={"PATH": "/usr/bin:/bin", "HOME": "/nonexistent"} | (env or {}))


# -- pace ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("speed, at_least, at_most", [(10.0, 2.0, 8.0), (0.1, 0.0, 0.2)])
def test_speed_runs_the_world_faster_or_slower_than_the_wall_clock(speed: float, at_least: float, at_most: float) -> None:
    s = Session("office")
    s.say("Go to the Beta desk.")

    async def half_a_second() -> None:
        task = asyncio.create_task(_tick(s, EventPrinter(s, color=False), speed=speed))
        await asyncio.sleep(0.5)
        task.cancel()

    asyncio.run(half_a_second())
    assert at_least <= s.time <= at_most  # half a second of wall clock is 5 s of the world at 10x, 0.05 s at 0.1x


@pytest.mark.parametrize("bad", ["0", "-2", "fast", "inf"])
def test_a_bad_speed_is_a_one_line_error(bad: str, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit:
        main([f"--speed={bad}"])
    assert exit.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert err.startswith("doinstead: error: argument --speed: speed must be")


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["--version"])
    assert capsys.readouterr().out.startswith("doinstead 0.")


# -- the config file -----------------------------------------------------------------------------

def test_the_config_file_sets_the_world_and_a_flag_overrides_it(tmp_path: Path) -> None:
    config = tmp_path / "config.toml"
    config.write_text('world = "kitchen"\nspeed = 2\nview = true\nhistory = false\ncolours = false\n')
    env = {"DOINSTEAD_CONFIG": str(config)}
    assert "world kitchen:" in _run(["--plain"], ":world\n", env).stdout
    assert "world blocks:" in _run(["--plain", "--world", "blocks"], ":world\n", env).stdout
    loaded = load_config(config)
    assert (loaded.world, loaded.speed, loaded.view, loaded.history, loaded.colours) == ("kitchen", 2.0, True, False, False)


def test_a_malformed_config_file_is_named_by_line_and_the_repl_starts(tmp_path: Path) -> None:
    config = tmp_path / "config.toml"
    config.write_text('# mine\nspeed = 2\nworld = "kitchen\n')
    run = _run(["--plain"], ":world\n", {"DOINSTEAD_CONFIG": str(config)})
    assert f"doinstead: {config}:3: " in run.stderr and "using the defaults" in run.stderr
    assert "world office:" in run.stdout and run.returncode == 0
    config.write_text('speed = "fast"\nview = true\ncolours = { robot = "bold nocolour" }\nworlds = "x"\n')
    loaded = load_config(config, styles=frozenset({"robot"}))
    assert loaded.view is True and loaded.speed is None  # the good key is kept, the bad ones left out
    assert [w.split(": ")[0] for w in loaded.warnings] == [f"{config}:{n}" for n in (1, 3, 4)]
    assert "unknown key 'worlds'" in loaded.warnings[2]


def test_a_config_file_given_that_is_missing_is_said_and_the_repl_starts(tmp_path: Path) -> None:
    run = _run(["--config", str(tmp_path / "nope.toml"), "--plain"], ":world\n")
    assert f"doinstead: {tmp_path / 'nope.toml'}: no such file; using the defaults" in run.stderr
    assert "world office:" in run.stdout


def test_the_config_file_colours_the_robots_replies(tmp_path: Path) -> None:
    from repl.cli import _configure, _parser
    from repl.view import THEME, to_ansi

    config = tmp_path / "config.toml"
    config.write_text('[colours]\nrobot = "bold magenta"\n')
    before = THEME.styles["robot"]
    try:
        _configure(_parser().parse_args(["--config", str(config)]))
        assert "\x1b[1;35m" in to_ansi(Text("OK.", style="robot"), color=True, width=40)
    finally:
        THEME.styles["robot"] = before


def test_a_config_world_that_does_not_exist_starts_the_office(tmp_path: Path) -> None:
    config = tmp_path / "config.toml"
    config.write_text('\nworld = "nowhere"\n')
    run = _run(["--plain"], ":world\n", {"DOINSTEAD_CONFIG": str(config)})
    assert f"{config}:2: no world named 'nowhere'" in run.stderr and "world office:" in run.stdout


def test_the_config_file_is_found_in_the_users_config_directory(tmp_path: Path) -> None:
    where = tmp_path / ".config" / "doinstead"
    where.mkdir(parents=True)
    (where / "config.toml").write_text('world = "tools"\n')
    run = subprocess.run([sys.executable, "-m", "repl", "--plain"], input=":world\n", capture_output=True, text=True,
                         cwd=ROOT, timeout=60, env={"PATH": "/usr/bin:/bin", "HOME": str(tmp_path)})
    assert "world tools:" in run.stdout


# -- in the terminal -----------------------------------------------------------------------------

@pytest.fixture
def term(tmp_path: Path):  # type: ignore[no-untyped-def]
    (tmp_path / "history").write_text("\n# 2026-01-01 10:00:00\n+Go to the Beta desk.\n")
    t = Terminal(["--speed", "3", "--history", str(tmp_path / "history")], tmp_path, env={"NO_COLOR": "1"})
    t.wait_for("you>")
    yield t
    t.close()


def test_a_line_from_history_is_suggested_and_taken_with_the_right_arrow(term: Terminal) -> None:
    term.child.send("Go to the B")
    term.wait_for(r"you> Go to the Beta desk\.")  # the rest of the line shown after the cursor
    term.child.send(RIGHT + "\r")
    term.wait_for(r"started goTo\(beta_desk\)")


def test_tab_after_go_to_the_offers_the_worlds_places_as_it_spells_them(term: Terminal) -> None:
    term.child.send("go to the Be\t")
    term.wait_for(r"you> go to the Beta desk")
    term.child.send("\r")
    term.wait_for(r"started goTo\(beta_desk\)")


def test_ctrl_d_while_the_robot_moves_asks_once(term: Terminal) -> None:
    term.type("Go to the Beta desk.")
    term.wait_for(r"started goTo\(beta_desk\)")
    term.child.sendcontrol("d")
    term.wait_for(r"The robot is still busy \(goTo\(beta_desk\)\)\. Press Ctrl-D again to leave")
    assert term.child.isalive()
    term.child.sendcontrol("d")
    assert term.child.wait() == 0  # leaving is behaviour too: exit 0
    assert not term.child.isalive()


def test_ctrl_d_when_the_robot_is_idle_leaves_at_once(term: Terminal) -> None:
    term.child.sendcontrol("d")
    assert term.child.wait() == 0  # leaving is behaviour too: exit 0
    assert not term.child.isalive()


def _toolbar_session(tmp_path: Path, env: dict[str, str]) -> str:
    t = Terminal(["--speed", "3", "--view", "--history", str(tmp_path / "h")], tmp_path, env=env)
    try:
        t.wait_for(r"╭─ office")
        t.type("Go to the Beta desk.")
        t.wait_for(r"▶  goTo\(beta_desk\)")
        t.child.send("go to the \t")  # the completion menu too
        t.read(1.0)
        return "".join(t.raw)
    finally:
        t.close()


def test_no_color_reaches_the_toolbar_and_the_live_view(tmp_path: Path) -> None:
    assert colour_codes(_toolbar_session(tmp_path, {})), "with colour, the view is in colour"
    assert not colour_codes(_toolbar_session(tmp_path, {"NO_COLOR": "1"}))
    config = tmp_path / "config.toml"
    config.write_text("colours = false\n")
    assert not colour_codes(_toolbar_session(tmp_path, {"DOINSTEAD_CONFIG": str(config)}))


# -- completion ----------------------------------------------------------------------------------

def test_completion_offers_what_fits_where_the_cursor_is() -> None:
    office = Session("office")
    assert _complete(office, "go to the ") == ["Alpha desk", "Beta desk"]
    assert _complete(office, "Go to the be") == ["Beta desk"]
    assert _complete(office, "drive to ") == ["the Alpha desk", "the Beta desk"]
    assert _complete(office, "pick up the ") == ["red block", "blue block"]
    assert _complete(office, "put the red block on the B") == ["Beta desk"]
    assert _complete(office, "go to the Alpha desk and then grab the b") == ["blue block"]
    assert ":view" in _complete(office, ":v") and "actually" in _complete(office, "actu")
    kitchen = Session("kitchen")
    assert _complete(kitchen, "deliver ")[:2] == ["meal number one", "meal number two"]
    assert _complete(kitchen, "grab the pea") == ["peanut butter", "peaches"]
    tools = Session("tools")
    assert "hammer" in _complete(tools, "hit the bolt with the ") and "grey bolt" not in _complete(tools, "hit the bolt with the ")


# -- replies and output --------------------------------------------------------------------------

def test_help_typed_as_an_instruction_points_to_the_help_command(capsys: pytest.CaptureFixture[str]) -> None:
    s = Session("office")
    assert run_plain(s, ["help", "?", "Help!"]) == 0
    out = capsys.readouterr().out
    assert out.count("Type :help for the meta-commands") == 3
    assert "'Go to the Beta desk.'" in out and not s.readings  # nothing was said to the robot


def test_piped_output_is_not_wrapped() -> None:
    out = _run(["--plain", "--world", "kitchen"], ":words\n:where\n").stdout.splitlines()
    words = out[out.index("you> :words") + 1]
    assert len(words) > 500 and words.endswith(words.split()[-1])  # one line, however long
    assert any(len(line) > 200 and "P plate" in line for line in out)  # the map's legend, whole


def test_words_sorts_numbers_as_numbers() -> None:
    words = str(dispatch(Session("office"), ":words")).split()
    numbers = [w for w in words if w.isdigit()]
    assert numbers == sorted(numbers, key=int) and words.index("9") < words.index("10") < words.index("100")


def test_world_names_on_the_command_line_ignore_case() -> None:
    run = _run(["--plain", "--world", "KITCHEN"], ":world\n")
    assert "world kitchen:" in run.stdout and run.returncode == 0
    assert "no world named 'Nowhere'" in _run(["--plain", "--world", "Nowhere"], "").stderr


@pytest.mark.parametrize("typed, meant", [(":hlep", ":help"), (":fcats", ":facts"), (":wrold", ":world"),
                                          (":Plan_", ":plan")])
def test_a_mistyped_meta_command_is_answered_with_the_one_meant(typed: str, meant: str) -> None:
    s = Session("office")
    reply = dispatch(s, typed)
    assert f"Did you mean {meant}?" in str(reply) and s.idle()


def test_a_meta_command_like_none_gets_no_guess() -> None:
    assert "Did you mean" not in str(dispatch(Session("office"), ":xyzzyq"))


def test_quiet_shows_the_robots_replies_only_and_trace_on_brings_the_lines_back(tmp_path: Path) -> None:
    said = "Go to the Beta desk.\nActually, go to the Alpha desk.\n:wait until idle\n:trace on\nGo to the Beta desk.\n"
    out = _run(["--quiet", "--store", str(tmp_path / "s.json")], said)
    assert out.returncode == 0, out.stderr
    before, _, after = out.stdout.partition(":trace on")
    assert before.count("robot: OK.") == 2 and "started" not in before and "halted" not in before
    assert "started goTo(beta_desk)" in after and "done: go to the Beta desk" in after
    # the config key does the same, and a flag-less run shows the trace as before
    config = tmp_path / "config.toml"
    config.write_text("trace = false\n")
    quiet = _run(["--config", str(config), "--store", str(tmp_path / "s.json")], "Go to the Beta desk.\n")
    assert quiet.returncode == 0 and "robot: OK." in quiet.stdout and "started" not in quiet.stdout
    loud = _run(["--store", str(tmp_path / "s.json")], "Go to the Beta desk.\n")
    assert "started goTo(beta_desk)" in loud.stdout


def test_a_wrong_trace_setting_is_named_and_the_session_goes_on(tmp_path: Path) -> None:
    config = tmp_path / "config.toml"
    config.write_text('trace = "sometimes"\n')
    out = _run(["--config", str(config), "--store", str(tmp_path / "s.json")], ":trace maybe\nGo to the Beta desk.\n")
    assert out.returncode == 0
    assert "config.toml:1: trace must be true or false" in out.stderr
    assert "Say :trace on or :trace off, not 'maybe'." in out.stdout and "started goTo(beta_desk)" in out.stdout
