"""The live view: the world from above in colour and unicode, the goal and plan beside it, redrawn while the
robot moves (`:view on`). Drawn with rich from the same map cells and marks as `:where` (sim2d/render.py), and
shown by the REPL in its bottom toolbar, which prompt-toolkit redraws below everything printed."""
from __future__ import annotations

import io
import time
from dataclasses import dataclass
from functools import lru_cache
from weakref import WeakKeyDictionary

from rich import box
from rich.color import Color, ColorParseError
from rich.console import Console, Group
from rich.panel import Panel
from rich.table import Table
from rich.text import Text
from rich.theme import Theme

from repl.session import Session
from repl.view import THEME
from sim2d.render import MapGrid, describe, map_grid

# What a map cell shows -> its glyph and style in the live view (the ASCII map's `#`, `.`, `=`, walls ...).
GLYPHS = {"desk": ("▒", "view.desk"), "zone": ("·", "view.zone"), "belt": ("═", "view.belt")}
WALLS = {"-": "─", "|": "│", "/": "╱", "\\": "╲", ":": "┊"}  # a wall's direction; `:` a doorway in its gap
ARROWS = "→↗↑↖←↙↓↘"  # the robot's heading in eighths of a turn, from 0° (+x, right)
KEYS = (("▒", "view.desk", "desk"), ("·", "view.zone", "zone"))  # a zone: where the robot stands to be at a place
STYLES = {"view.desk": "grey50", "view.zone": "cyan", "view.belt": "blue", "view.wall": "bold",
          "view.place": "bold", "view.robot": "bold green", "view.title": "bold", "view.held": "bold"}
REFRESH = 0.1  # seconds between redraws while the view is on (10 a second)


@dataclass
class LiveView:
    """Whether the view is on, for one REPL session; kept beside the session, which needs no change."""

    on: bool = False
    interactive: bool = False  # the REPL draws it; a piped run has no toolbar to draw it in
    drawn_at: float = 0.0
    shown: tuple[object, str] | None = None  # (what it was drawn from, the drawing): unchanged, not redrawn

    def due(self) -> bool:
        """Whether to redraw now (at most REFRESH apart)."""
        now = time.monotonic()
        if self.on and now - self.drawn_at >= REFRESH:
            self.drawn_at = now
            return True
        return False


_VIEWS: WeakKeyDictionary[Session, LiveView] = WeakKeyDictionary()


def view_of(session: Session) -> LiveView:
    return _VIEWS.setdefault(session, LiveView())


def set_view(session: Session, arg: str) -> str:
    """`:view on|off` (alone: toggles)."""
    view = view_of(session)
    word = arg.strip().lower()
    if word not in ("", "on", "off"):
        return "Usage: :view on|off"
    if not view.interactive:
        return "The live view is drawn below the prompt in a terminal; here :where draws the map."
    view.on = (not view.on) if word == "" else word == "on"
    return "Live view on: the world below, the plan beside it. :view off hides it." if view.on else "Live view off."


# -- drawing -------------------------------------------------------------------------------------

@lru_cache(maxsize=None)
def _colour_style(colour: str) -> str:
    """A block's colour word as a rich style: "red" -> "bold red"; a colour rich does not know is plain bold."""
    for name in (colour, f"{colour}1", f"dark_{colour}"):
        try:
            Color.parse(name)
            return f"bold {name}"
        except ColorParseError:
            continue
    return "bold"


def map_text(session: Session, grid: MapGrid) -> Text:
    """The map cells as rich Text: walls in box-drawing lines, desks shaded, marks in their object's colour."""
    colours = {o.name: o.colour for o in session.world.spec.objects}
    arrow = ARROWS[round(grid.heading % 360 / 45) % 8]
    out = Text(no_wrap=True, overflow="crop")
    for r, row in enumerate(grid.chars):
        runs: list[tuple[str, str]] = [("\n" if r else "", "")]
        for c, ch in enumerate(row):
            what = grid.what[r][c]
            if what in GLYPHS:
                cell = GLYPHS[what]
            elif what == "wall":
                cell = (WALLS.get(ch, ch), "view.wall")
            elif what == "robot":
                cell = (arrow, "view.robot")
            elif what in colours:
                cell = (ch, _colour_style(colours[what]) if colours[what] else "bold")
            elif what:
                cell = (WALLS.get(ch, ch), "view.place")
            else:
                cell = (" ", "")
            if cell[1] == runs[-1][1]:  # one span per run of a style: rich draws it many times faster
                runs[-1] = (runs[-1][0] + cell[0], cell[1])
            else:
                runs.append(cell)
        for text, style in runs:
            out.append(text, style)
    return out


def legend_text(session: Session, grid: MapGrid) -> Text:
    """Every place and object with its own mark, then what the glyphs mean."""
    spec = session.world.spec
    colours = {o.name: o.colour for o in spec.objects}
    labels = {e.symbol: e.label.removeprefix("the ") for e in session.entities}
    out = Text()
    entries: list[tuple[str, str, str]] = []
    for p in spec.places:
        entries.append((WALLS.get(grid.marks[p.name], grid.marks[p.name]), "view.place", labels.get(p.name, p.name)))
    for name in grid.drawn:
        entries.append((grid.marks[name], _colour_style(colours[name]) if colours[name] else "bold",
                        labels.get(name, name)))
    entries += [(g, s, what) for g, s, what in KEYS]
    if spec.conveyor is not None:
        entries.append(("═", "view.belt", "belt"))
    if spec.walls:
        entries.append(("─│", "view.wall", "wall"))
    entries.append((ARROWS[2], "view.robot", "robot"))
    for i, (glyph, style, label) in enumerate(entries):
        if i:
            out.append("  ")
        out.append(glyph, style)
        out.append(f" {label}")
    return out


def side_text(session: Session, width: int, height: int) -> Text:
    """Where the robot is and what it holds, then the current goal and its plan: the running step
    highlighted (▶), steps done ticked, undo steps marked ↶; the goals queued after it."""
    world = session.world
    out = Text()
    if world.status == "running" or session.goals.current is not None:  # the clock, while there is something to time
        out.append(f"t {session.time:.1f} s  ", "dim")
    at = sorted(f[2] for f in world.facts() if f[:2] == ("at", "robot"))
    out.append(f"at {', '.join(session.name_of(a).removeprefix('the ') for a in at)}" if at
               else "on the way" if world.status == "running" else "at no place")
    held = world.held
    out.append("\nholding ")
    out.append(session.name_of(held).removeprefix("the ") if held else "nothing", "view.held" if held else "dim")
    lines = [out]
    gm = session.goals
    task = gm.current
    if task is None:
        lines.append(Text("no goal", "dim"))
    else:
        lines.append(Text(f"goal: {task.description}", "goal"))
        running = world.status == "running"
        for i, step in enumerate(task.plan):
            # marks first, so a long step cut at the panel's edge keeps them: ▶ running, ✓ done, ↶ undoing
            undo = "↶" if i < task.undo else " "
            if i < task.index:
                lines.append(Text(f"✓{undo} {step}", "dim"))
            elif i == task.index:
                lines.append(Text(f"{'▶' if running else '·'}{undo} {step}", "current"))
            else:
                lines.append(Text(f" {undo} {step}", "undo" if undo != " " else ""))
    lines += [Text(f"then: {t.description}", "plan") for t in gm.queue]
    room = max(1, height)
    if len(lines) > room:  # keep the running step in sight: drop done steps first, then the tail
        shown = lines[:room - 1] + [Text(f"… {len(lines) - room + 1} more", "dim")]
        lines = shown
    text = Text("\n").join(lines)
    text.no_wrap = True
    text.overflow = "ellipsis"
    return text


def panel_rows(rows: int) -> int:
    """How many rows of a terminal the view takes: most of a small one, leaving room to read replies."""
    return max(8, min(rows - 8, round(rows * 0.6)))


def render(session: Session, columns: int, rows: int, color: bool = True) -> str:
    """The live view for a terminal of `columns` x `rows`, as text with ANSI styles (none when not `color`)."""
    height = panel_rows(rows)
    side_w = max(28, min(60, round(columns * 0.38)))
    map_w = max(10, columns - side_w - 2)
    console = _console(columns, color)
    # the legend first: it takes what rows it needs at the full width, the map box the rest
    grid = map_grid(session.world, map_w, 4)
    legend = legend_text(session, grid)
    legend_rows = len(legend.wrap(console, columns))
    box_h = max(5, height - legend_rows)
    grid = map_grid(session.world, map_w, box_h - 2)
    title = f"{session.world_name}"
    left = Panel(map_text(session, grid), box=box.ROUNDED, title=title, title_align="left", width=map_w + 2,
                 height=box_h, padding=0)
    right = Panel(side_text(session, side_w - 2, box_h - 2), box=box.ROUNDED, title="plan", title_align="left",
                  width=side_w, height=box_h, padding=0)
    top = Table.grid(padding=0)
    top.add_row(left, right)
    buf = console.file
    console.print(Group(top, legend))
    return buf.getvalue()  # type: ignore[attr-defined]


def _console(width: int, color: bool) -> Console:
    return Console(file=io.StringIO(), theme=Theme(STYLES | THEME.styles), force_terminal=color, no_color=not color,
                   width=width, highlight=False)


SMALLEST = (50, 14)  # columns, rows: below this the view does not fit beside a prompt


def toolbar_text(session: Session, columns: int, rows: int, color: bool, busy: str | None = None) -> str:
    """The REPL's bottom toolbar: the live view when it is on, and the one-line status below it. Drawn
    again only when what it shows has changed (it is asked for at every key press). `busy`: what the
    planning worker is doing, for the status line; the view is not drawn from the world meanwhile (the
    worker has it), the last drawing stays."""
    status = (busy or describe(session.world))[:columns].ljust(columns)
    line = ("\x1b[7m" + status + "\x1b[0m") if color else status
    view = view_of(session)
    if not view.on:
        return line
    if columns < SMALLEST[0] or rows < SMALLEST[1]:
        return f"(the live view needs {SMALLEST[0]}×{SMALLEST[1]}; this terminal is {columns}×{rows})\n" + line
    if busy is not None:
        return (view.shown[1] if view.shown is not None else "") + line
    key = (_state(session), columns, rows, color)
    if view.shown is None or view.shown[0] != key:
        view.shown = (key, render(session, columns, rows, color))
    return view.shown[1] + line


def _state(session: Session) -> tuple[object, ...]:
    """What the view shows, to the precision it shows it: the same state draws the same view."""
    world = session.world
    poses = tuple((n, round(x, 2), round(y, 2), round(h)) for n, (x, y, h) in sorted(world.body_positions().items()))
    carried = tuple((p.name, round(world.place_now(p.name).x, 2)) for p in world.spec.places if p.carried)
    task = session.goals.current
    plan = None if task is None else (id(task), task.index, tuple(map(str, task.plan)), task.undo, task.description)
    busy = world.status == "running" or task is not None
    return (poses, carried, plan, tuple(t.description for t in session.goals.queue), world.status, world.held,
            round(session.time, 1) if busy else None, session.world_name)
