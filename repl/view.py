"""How session events and state look in the terminal: rich renderables with semantic styles."""
from __future__ import annotations

import io
import shutil
import sys

from rich.console import Console
from rich.text import Text
from rich.tree import Tree
from rich.theme import Theme

from planner.scripts import Script
from repl.session import Event, Session

THEME = Theme(
    {
        "robot": "bold green",
        "problem": "bold yellow",
        "goal": "cyan",
        "plan": "cyan",
        "started": "blue",
        "finished": "green",
        "halted": "magenta",
        "cancelled": "magenta",
        "failed": "bold red",
        "achieved": "bold green",
        "undo": "yellow",
        "dim": "dim",
        "current": "reverse",
    }
)

# kind -> (marker, style); kinds not listed are not shown.
_EVENTS = {
    "reply": ("robot:", "robot"),
    "goal": ("  goal", "goal"),
    "undo-goal": ("  ↶ undo goal", "undo"),
    "undo": ("  ↶ undo first", "undo"),
    "plan": ("  plan", "plan"),
    "queued": ("  queued", "plan"),
    "started": ("  ▶ started", "started"),
    "finished": ("  ✓ finished", "finished"),
    "halted": ("  ■ halted", "halted"),
    "cancelled": ("  ✗ cancelled", "cancelled"),
    "failed": ("  ✗ failed", "failed"),
    "replan": ("  ↻ replanning", "plan"),
    "noticed": ("  ! noticed", "failed"),
    "fault": ("  ⚡ fault", "halted"),
    "achieved": ("  ★ done:", "achieved"),
    "learned": ("  learned", "finished"),
    "forgot": ("  forgot", "cancelled"),
}


def event_text(e: Event) -> Text | None:
    shown = _EVENTS.get(e.kind)
    if shown is None:
        return None
    marker, style = shown
    line = Text(f"{marker} ", style=style)
    line.append(e.text, style="robot" if e.kind == "reply" else "")
    if e.kind != "reply":
        line.append(f"  t={e.time:.1f}s", style="dim")
    return line


def plan_text(session: Session) -> Text:
    """The current goal and its plan, with the step under way highlighted."""
    gm = session.goals
    task = gm.current
    if task is None:
        out = Text("No goal.", style="dim")
    else:
        out = Text(f"goal: {task.description}  {task.goal}\n", style="goal")
        for i, step in enumerate(task.plan):
            style = "current" if i == task.index else ("dim" if i < task.index else "")
            mark = "undo " if i < task.undo else ""
            out.append(f"  {i + 1}. {mark}{step}\n", style=style or ("undo" if mark else ""))
    for t in gm.queue:
        out.append(f"\nthen: {t.description}", style="plan")
    return out


def to_ansi(renderable: object, color: bool = True, width: int | None = None) -> str:
    """Render through one themed rich Console into a string that prompt-toolkit can print. In a terminal, long
    lines wrap at its width; piped output is not wrapped (each line stays whole for a script or a file)."""
    piped = width is None and not _is_terminal(sys.stdout)
    width = width or shutil.get_terminal_size((100, 24)).columns
    buf = io.StringIO()
    Console(file=buf, theme=THEME, force_terminal=color, no_color=not color, width=width,
            highlight=False).print(renderable, soft_wrap=piped)
    return buf.getvalue()


def _is_terminal(stream: object) -> bool:
    try:
        return bool(stream.isatty())  # type: ignore[attr-defined]
    except (AttributeError, ValueError):  # no isatty, or closed
        return False


def script_tree(script: Script, scripts: dict[str, Script]) -> Tree:
    """A script drawn as the tree of the scripts and primitives it calls, with its parameters."""
    tree = Tree(Text(f"{script.name}({', '.join(script.params)})", style="goal"))
    _grow(tree, script, scripts, depth=0)
    return tree


def _grow(node: Tree, script: Script, scripts: dict[str, Script], depth: int) -> None:
    for step in script.steps:
        inner = scripts.get(step.name)
        label = f"{step.name}({', '.join(step.args)})"
        if inner is None or depth > 10:
            node.add(Text(label))
        else:
            binding = dict(zip(inner.params, step.args))
            _grow(node.add(Text(label, style="plan")), Script(inner.name, inner.params, tuple(
                s.bind(binding) for s in inner.steps)), scripts, depth + 1)
