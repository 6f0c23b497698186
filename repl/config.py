"""The REPL's config file: `~/.config/doinstead/config.toml` (the user's config directory, via platformdirs;
DOINSTEAD_CONFIG names another file). Flags given on the command line override it. A file that cannot be
read, or a key that is wrong, is a warning naming file:line, and the REPL starts with the defaults.

    world = "kitchen"          # a shipped world's name or a world file
    speed = 2                  # the world runs twice as fast as the wall clock
    colours = false            # or a table of styles: [colours] robot = "bold blue"
    speech_engine = "vosk"     # "pocketsphinx" or "vosk"
    vosk_model = "~/models/vosk-model-small-en-us-0.15"
    history = "~/.doinstead_history"   # or false: keep no history
    view = true                # start with the live view on
    trace = false              # replies only: no goal/plan/started/done lines (as --quiet; :trace on|off)
"""
from __future__ import annotations

import os
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from platformdirs import user_config_dir
from rich.errors import StyleSyntaxError
from rich.style import Style

from repl.pace import parse_speed
from sim2d.files import loads_toml, read_text, shown, why_unread

ENV = "DOINSTEAD_CONFIG"
ENGINES = ("pocketsphinx", "vosk")
MAX_BYTES = 1 << 20  # a config file is a few lines; a megabyte is no config file


@dataclass
class Config:
    world: str | None = None
    speed: float | None = None
    colours: bool | None = None  # None: colour unless NO_COLOR is set
    styles: dict[str, str] = field(default_factory=dict)  # theme name -> rich style, from a [colours] table
    speech_engine: str | None = None
    vosk_model: str | None = None
    history: Path | bool | None = None  # a file, False for none, None for the default file
    view: bool | None = None
    trace: bool | None = None  # False: replies only (--quiet)
    path: Path | None = None  # the file read, if any
    warnings: list[str] = field(default_factory=list)  # "file:line: what is wrong"
    lines: dict[str, int] = field(default_factory=dict)  # key -> the line it is set on

    def where(self, key: str) -> str:
        """"config.toml:3", where `key` is set, for a message about its value."""
        line = self.lines.get(key)
        return f"{self.path}{f':{line}' if line else ''}"


def config_path() -> Path:
    """Where the config file is: $DOINSTEAD_CONFIG, else config.toml in the user's config directory."""
    given = os.environ.get(ENV)
    return Path(given).expanduser() if given else Path(user_config_dir("doinstead")) / "config.toml"


def load_config(path: Path | None = None, styles: frozenset[str] = frozenset()) -> Config:
    """The config file's settings. No file is no settings; a broken file is warnings and no settings; a
    wrong key is a warning and the others are kept. `styles`: the theme names a [colours] table may set."""
    path = path or config_path()
    config = Config()
    try:
        text = read_text(path, MAX_BYTES)  # bounded and non-blocking: /dev/zero or a named pipe is refused at once
    except FileNotFoundError:
        return config
    except (OSError, UnicodeDecodeError) as err:
        config.warnings.append(f"{shown(path)}: {why_unread(path, err)}; using the defaults")
        return config
    config.path = path
    try:
        data = loads_toml(text)  # nesting bounded: 3,000 brackets deep is a syntax error, not a RecursionError
    except tomllib.TOMLDecodeError as err:
        line = re.search(r"at line (\d+)", str(err))
        where = f"{path}:{line.group(1)}" if line else str(path)
        reason = re.sub(r"\s*\(at line \d+, column \d+\)", "", str(err))
        config.warnings.append(f"{where}: {reason}; using the defaults")
        return config
    lines = text.splitlines()

    for key, value in data.items():
        at = next((i + 1 for i, ln in enumerate(lines) if re.match(rf"\s*(\[\s*)?{re.escape(key)}\s*[=\]]", ln)), None)
        if at:
            config.lines[key] = at
        try:
            _set(config, key, value, styles)
        except ValueError as err:
            config.warnings.append(f"{config.where(key)}: {err}; ignored")
    return config


def _set(config: Config, key: str, value: object, styles: frozenset[str]) -> None:
    """One key of the file into the config; ValueError says what is wrong with it."""
    if key == "world":
        config.world = _string(key, value)
    elif key == "speed":
        if isinstance(value, bool) or not isinstance(value, (int, float, str)):
            raise ValueError("speed must be a number, e.g. speed = 2")
        config.speed = parse_speed(value)
    elif key == "colours" or key == "colors":
        if isinstance(value, bool):
            config.colours = value
        elif isinstance(value, dict):
            for name, style in value.items():
                if styles and name not in styles:
                    raise ValueError(f"no style named {name!r} to colour (known: {', '.join(sorted(styles))})")
                try:
                    Style.parse(_string(f"{key}.{name}", style))
                except StyleSyntaxError as err:
                    raise ValueError(f"{key}.{name}: {err}") from None
                config.styles[name] = style  # type: ignore[assignment]
        else:
            raise ValueError("colours must be true, false, or a table of styles ([colours] robot = \"bold blue\")")
    elif key == "speech_engine":
        engine = _string(key, value)
        if engine not in ENGINES:
            raise ValueError(f"speech_engine must be one of {', '.join(ENGINES)}, not {engine!r}")
        config.speech_engine = engine
    elif key == "vosk_model":
        config.vosk_model = str(Path(_string(key, value)).expanduser())
    elif key == "history":
        if value is False:
            config.history = False
        elif isinstance(value, str) and value.strip():
            config.history = Path(value).expanduser()
        else:
            raise ValueError("history must be a file name in quotes, or false to keep none")
    elif key == "view":
        if not isinstance(value, bool):
            raise ValueError("view must be true or false")
        config.view = value
    elif key == "trace":
        if not isinstance(value, bool):
            raise ValueError("trace must be true or false (false: the robot's replies only)")
        config.trace = value
    else:
        raise ValueError(f"unknown key {key!r} (known: world, speed, colours, speech_engine, vosk_model, history, view, "
                         "trace)")


def _string(key: str, value: object) -> str:
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"{key} must be a string in quotes")
    return value
