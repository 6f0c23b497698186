"""The `doinstead` command: the REPL by default, `replay` for transcripts, `worlds` to list worlds, `help` for the guide."""
from __future__ import annotations

import argparse
import asyncio
import os
import sys
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING

from platformdirs import user_data_dir

from planner.fd import FDError

if TYPE_CHECKING:
    from repl.config import Config
    from repl.session import Session
from sim2d import WorldError, list_worlds


def _version() -> str:
    try:
        return metadata.version("doinstead")
    except metadata.PackageNotFoundError:  # run from a checkout that was never installed
        return "(not installed)"


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="doinstead", description="A robot that takes instructions and their corrections.")
    p.add_argument("--version", action="version", version=f"doinstead {_version()}")
    p.add_argument("--world", default=None, help="a shipped world name or a world .toml file (default: office)")
    p.add_argument("--planner", choices=("pyperplan", "fd"), default="pyperplan",
                   help="pyperplan in process (default), or Fast Downward (pip install -e '.[fd]')")
    p.add_argument("--history", type=Path, default=None, help="history file (default: in the user's data directory)")
    p.add_argument("--plain", action="store_true", help="read lines from standard input without a prompt")
    p.add_argument("--window", action="store_true",
                   help="mirror the world in a window as well (pip install -e '.[window]' for pygame)")
    p.add_argument("--speed", type=_speed, default=None, metavar="N",
                   help="run the world N times as fast as the wall clock (0.5: half as fast; default 1)")
    p.add_argument("--view", action=argparse.BooleanOptionalAction, default=None,
                   help="start with the live view on (:view on|off switches it)")
    p.add_argument("--quiet", "-q", action="store_true",
                   help="the robot's replies only, without the trace lines (goal, plan, started, done; :trace on|off)")
    p.add_argument("--config", type=Path, default=None, metavar="FILE",
                   help="the config file (default: config.toml in the user's config directory, or $DOINSTEAD_CONFIG)")
    _add_speech_options(p.add_argument_group("speech"))
    p.add_argument("--store", type=Path, default=None,
                   help="where taught scripts and meals are kept (default: in the user's data directory)")
    sub = p.add_subparsers(dest="command")
    _add_run_commands(sub)
    _add_measuring_commands(sub)
    _add_pddl_command(sub)
    return p


def _add_speech_options(sp: argparse._ArgumentGroup) -> None:
    sp.add_argument("--speech", action="store_true", help="listen on the default microphone as well as reading typing")
    sp.add_argument("--wav", metavar="FILE", help="say the utterances of a WAV recording, in order")
    sp.add_argument("--asr", choices=("pocketsphinx", "vosk"), default=None,
                    help="speech engine (default: vosk when a Vosk model is given, else pocketsphinx)")
    sp.add_argument("--vosk-model", metavar="DIR", default=None, help="Vosk model directory (or VOSK_MODEL_PATH)")
    sp.add_argument("--open-vocabulary", action="store_true",
                    help="let the engine hear any word, not only the robot's (much less accurate)")
    sp.add_argument("--say", action="store_true", help="speak the robot's replies with espeak-ng (when installed)")


def _add_run_commands(sub: argparse._SubParsersAction) -> None:
    """The commands that run the robot without the REPL: replay, worlds, fuzz, study."""
    r = sub.add_parser("replay", help="replay transcripts headless and report any that differ")
    r.add_argument("paths", nargs="+", help="transcript files or directories")
    r.add_argument("--update", action="store_true", help="rewrite the < and + lines from the run")
    r.add_argument("--frames", metavar="DIR", default=None, help="write a PNG of the world after each step into DIR")
    r.add_argument("--gif", metavar="FILE", default=None, help="write an animated GIF of the run, captioned with what was said")
    sub.add_parser("worlds", help="list the shipped worlds, each with its description and size")
    h = sub.add_parser("help", help="the guide: every topic of the reference (doinstead help TOPIC; :help TOPIC in the REPL)")
    h.add_argument("topic", nargs="?", default=None, help="a topic; none: the list")
    fz = sub.add_parser("fuzz", help="hostile and random input at random instants in every world, invariants checked")
    fz.add_argument("--n", type=int, default=1000, help="how many cases (default: 1000)")
    fz.add_argument("--seed", type=int, default=0, help="the random seed (default: 0)")
    sk = sub.add_parser("soak", help="long simulated mixed use of every world, invariants and memory checked")
    sk.add_argument("--minutes", type=float, default=10.0, help="wall minutes, shared among the worlds (default: 10)")
    sk.add_argument("--seed", type=int, default=0, help="the random seed (default: 0)")
    sk.add_argument("--soak-world", action="append", dest="soak_worlds", metavar="WORLD",
                    help="only this world (repeatable)")
    st = sub.add_parser("study", help="run the paper's user study through the session and compare")
    st.add_argument("--json", action="store_true", help="print the results as JSON")
    st.add_argument("--verbose", "-v", action="store_true", help="show every question, not only disagreements")
    st.add_argument("--paraphrases", nargs="?", const="", default=None, metavar="FILE",
                    help="the questions and the paper's scenarios in other words, and things that are not corrections "
                         "(default: the committed set; FILE: another set in the same format)")
    st.add_argument("--lessons", nargs="?", const="", default=None, metavar="FILE",
                    help="lessons of verbs the robot has never heard, taught and then used (default: the committed set)")


def _add_measuring_commands(sub: argparse._SubParsersAction) -> None:
    """bench and bench-speech. Their options have dests of their own: a subcommand's default would
    overwrite the global option of the same name given before it."""
    b = sub.add_parser("bench", help="measure physics, parsing, planning and replay speed")
    b.add_argument("--transcripts", default="transcripts", help="directory of transcripts to time (default: transcripts)")
    b.add_argument("--json", action="store_true", dest="bench_json", help="print the figures as JSON")
    bs = sub.add_parser("bench-speech", help="word error rate and real-time factor per speech engine on recordings")
    bs.add_argument("--audio", default="tests/audio", help="directory with recordings.tsv and its WAV files (default: tests/audio)")
    bs.add_argument("--vosk-model", metavar="DIR", dest="bench_vosk_model", default=None,
                    help="also measure Vosk with this model (or VOSK_MODEL_PATH)")
    bs.add_argument("--open-vocabulary", action="store_true", dest="bench_open_vocabulary",
                    help="measure without the grammar too")
    bs.add_argument("--voice", action="append", dest="bench_voices", metavar="VOICE",
                    help="only this voice's recordings (repeatable), e.g. --voice en-gb")
    bs.add_argument("--set", action="append", dest="bench_sets", metavar="SET",
                    help="only this set's recordings (repeatable): paper, more, tolerant")
    bs.add_argument("--noise", action="append", type=float, dest="bench_noise", metavar="DB",
                    help="also measure mixed with room noise at this SNR in dB (repeatable), e.g. --noise 20 --noise 10")
    bs.add_argument("--no-stops", action="store_false", dest="bench_stops",
                    help="leave out the stop words' table (every voice at several speeds and noise levels)")


def _add_pddl_command(sub: argparse._SubParsersAction) -> None:
    pd = sub.add_parser("pddl", help="say an instruction to a fresh session and write its task as PDDL domain and problem files")
    pd.add_argument("instruction", help='what to say, e.g. "Deliver meal number three."')
    # its own dest: the global --world is for the REPL
    pd.add_argument("--world", dest="pddl_world", metavar="WORLD", default=None, help="a shipped world name or a world .toml file (default: office)")
    pd.add_argument("--out", metavar="DIR", default=".", help="directory for domain.pddl and problem.pddl (default: the current one)")
    pd.add_argument("--strips", action="store_true",
                    help="plain STRIPS: a delete of every object of a type is listed out, not a forall")
    pd.add_argument("--check", action="store_true",
                    help="solve the files with Fast Downward (the fd extra) and show its plan beside doinstead's")
    pd.add_argument("--search", default=None,
                    help="with --check: an FD alias or search (default: astar(lmcut()), optimal; or lama-first)")


def _speed(text: str) -> float:
    from repl.pace import parse_speed

    try:
        return parse_speed(text)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def run() -> None:
    """The `doinstead` command: main, and its exit code. pymunk's spaces are emptied at exit while its
    callbacks still work (sim2d/space_lifetime.py), so the interpreter's last garbage collection, which
    crashed every exit with 139 and a screen of cffi warnings, frees them cleanly."""
    sys.exit(main())


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(argv)
    except BrokenPipeError:
        # The reader of our output went away (`doinstead ... | head`): stop quietly, as other tools do. Python
        # would report the pipe again when it flushes stdout at exit, so stdout is pointed at /dev/null first.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141  # 128 + SIGPIPE, the shell's code for a writer whose reader left


def _main(argv: list[str] | None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command == "pddl":
        from repl.pddl_export import main as pddl_main

        return pddl_main(args.pddl_world or args.world or "office", args.instruction, args.out, strips=args.strips,
                         check=args.check, search=args.search)
    if args.command is not None and args.world is not None:
        parser.error(f"--world is for the REPL; `{args.command}` does not use it"
                     + (" (a transcript names its world in `# world:`)" if args.command == "replay" else ""))
    if args.command is not None:
        return _run_command(args)
    return _run_repl(args)


def _run_command(args: argparse.Namespace) -> int:
    """A subcommand other than pddl; each is imported only when asked for, to keep start-up quick."""
    if args.command == "replay":
        from repl.replay import replay_main

        return replay_main(args.paths, update=args.update, frames=args.frames, gif=args.gif)
    if args.command == "study":
        if args.lessons is not None:
            from repl.lessons_study import main as lessons_main

            return lessons_main(args.lessons or None, as_json=args.json, verbose=args.verbose)
        if args.paraphrases is not None:
            from repl.paraphrases import main as paraphrases_main

            return paraphrases_main(args.paraphrases or None, as_json=args.json, verbose=args.verbose)
        from repl.study import main as study_main

        return study_main(as_json=args.json, verbose=args.verbose)
    if args.command == "bench":
        from repl.bench import main as bench_main

        return bench_main(args.transcripts, as_json=args.bench_json)
    if args.command == "bench-speech":
        from repl.bench_speech import main as bench_speech_main

        return bench_speech_main(args.audio, vosk_model=args.bench_vosk_model or args.vosk_model,
                                 open_vocabulary=args.bench_open_vocabulary or args.open_vocabulary,
                                 voices=args.bench_voices, sets=args.bench_sets, noise=args.bench_noise,
                                 stops=args.bench_stops)
    if args.command == "help":
        from repl.guide import main as guide_main

        return guide_main(args.topic)
    if args.command == "fuzz":
        from repl.fuzz import main as fuzz_main

        return fuzz_main(args.n, args.seed)
    if args.command == "soak":
        from repl.soak import main as soak_main

        return soak_main(args.minutes, args.seed, args.soak_worlds)
    assert args.command == "worlds", args.command  # argparse allows no other
    print(worlds_table())
    return 0


def worlds_table() -> str:
    """Each shipped world: its name (what --world takes), its one-line description and its size."""
    from sim2d import load_world_spec

    rows = []
    for name in list_worlds():
        spec = load_world_spec(name)
        counts = [(len(spec.places), "place"), (len(spec.objects), "thing"), (len(spec.meals), "meal")]
        size = ", ".join(f"{n} {word}{'' if n == 1 else 's'}" for n, word in counts if n or word != "meal")
        rows.append((name, spec.description.strip().rstrip("."), size))
    width = max(len(r[0]) for r in rows)
    return "\n".join(f"{n:<{width}}  {d} ({z})" for n, d, z in rows)


def _run_repl(args: argparse.Namespace) -> int:
    """The REPL: interactive at a terminal, else line by line (piped input, or a --wav recording)."""
    from repl.app import run_interactive, run_plain

    config = _configure(args)
    session = _open_session(args, config)
    if session is None:
        return 2
    plain = args.plain or not (sys.stdin.isatty() and sys.stdout.isatty())
    session.show_trace = not args.quiet and config.trace is not False
    if args.say:
        from repl.speech.speak import start_saying

        if (message := start_saying(session)) is not None:
            print(message)
    if args.speech or args.wav or args.asr or args.vosk_model or args.open_vocabulary:
        if not _start_speech(session, args, plain):
            return 2
    if plain and args.window:
        print("doinstead: --window mirrors the interactive REPL; piped input runs without it.", file=sys.stderr)
    if plain:
        # A prompt needs a terminal; scripted runs get plain line-by-line mode. A recording given with
        # --wav is the script: standard input is not read then.
        return run_plain(session, [] if args.wav else None)
    history = args.history or Path(user_data_dir("doinstead")) / "history"
    if args.history is None and config.history is not None:
        history = config.history or None  # false in the file: keep none
    asyncio.run(run_interactive(session, history, listen=args.speech, window=args.window, speed=args.speed or 1.0,
                                view=bool(args.view), color=config.colours))
    return 0


def _open_session(args: argparse.Namespace, config: "Config") -> "Session | None":
    """The session on the store and the world asked for; None (said why) when it cannot start."""
    from planner.store import Store
    from repl.session import Session

    store, warning = Store.open(args.store or Path(user_data_dir("doinstead")) / "store.json")
    for line in warning.split("\n") if warning else ():  # one line a problem, each saying it is ours
        print(f"doinstead: {line}", file=sys.stderr)
    try:
        return Session(world=args.world or "office", store=store, planner=args.planner)
    except WorldError as err:
        if not args.world_from_config:
            print(f"doinstead: {err}", file=sys.stderr)
            return None
        # the config file's world: a warning naming its line, and the REPL starts in the default world
        print(f"doinstead: {config.where('world')}: {err}; using the office", file=sys.stderr)
        return Session(world="office", store=store, planner=args.planner)
    except FDError as err:
        print(f"doinstead: {err}", file=sys.stderr)
        return None


def _configure(args: argparse.Namespace) -> "Config":
    """The config file's settings under the flags given: each flag left out takes the file's value. A
    problem with the file is a warning, and the REPL starts with the defaults for what it could not use."""
    from repl.config import config_path, load_config
    from repl.live_view import STYLES
    from repl.view import THEME

    config = load_config(args.config or config_path(), styles=frozenset(THEME.styles) | frozenset(STYLES))
    if args.config is not None and config.path is None and not config.warnings:
        config.warnings.append(f"{args.config}: no such file; using the defaults")
    for warning in config.warnings:
        print(f"doinstead: {warning}", file=sys.stderr)
    args.world_from_config = args.world is None and config.world is not None
    args.world = args.world or config.world
    args.speed = args.speed or config.speed
    args.view = config.view if args.view is None else args.view
    args.asr = args.asr or config.speech_engine
    args.vosk_model = args.vosk_model or config.vosk_model
    if config.styles:
        from rich.style import Style

        THEME.styles.update({name: Style.parse(style) for name, style in config.styles.items()})
    return config


def _start_speech(session: object, args: argparse.Namespace, plain: bool) -> bool:
    """Set up the session's speech; decode --wav. Problems are messages; False only when a scripted
    run's recording cannot be used at all (there is nothing else to run)."""
    from repl.speech import SpeechError, speech_for

    speech = speech_for(session, asr=args.asr, vosk_model=args.vosk_model, open_vocabulary=args.open_vocabulary)
    if args.speech and plain:
        speech.tell("speech: listening needs a terminal; give a recording with --wav FILE instead.")
    if args.wav:
        try:
            speech.hear_file(args.wav, announce=True)
        except SpeechError as err:
            if plain:
                print(f"doinstead: {err}", file=sys.stderr)
                return False
            speech.tell(str(err))
    return True


if __name__ == "__main__":
    sys.exit(main())
