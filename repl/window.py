"""`doinstead --window`: the world mirrored in a pygame window beside the terminal (the `window` extra).

The window shows sim2d.picture's drawing of the world, redrawn a few times a second from the REPL's own event
loop; it only looks, so closing it (or never having pygame) changes nothing in the session.
"""
from __future__ import annotations

import asyncio
import os
from typing import Any, Callable

from sim2d.picture import Viewport, draw
from sim2d.render import describe

REFRESH = 0.1  # seconds between redraws: smooth enough to watch a drive, cheap beside the physics
SIZE = 640  # pixels along the map's longer side
NO_PYGAME = "No window: --window needs pygame (pip install 'doinstead[window]'). The REPL goes on without it."


class Window:
    """A pygame window showing one session's world."""

    def __init__(self, session: Any, pygame: Any) -> None:
        self.session, self.pygame = session, pygame
        self.viewport = Viewport.fit(session.world, SIZE)  # fitted once, so the picture does not rescale
        first = self._picture()
        self.screen = pygame.display.set_mode(first.size)
        pygame.display.set_caption(f"doinstead — {session.world_name}")
        self.open = True
        self._show(first)

    def _picture(self) -> Any:
        world = self.session.world
        return draw(world, self.viewport, caption=[f"{world.time:.1f} s", describe(world)], caption_lines=3)

    def _show(self, img: Any) -> None:
        surface = self.pygame.image.frombytes(img.tobytes(), img.size, "RGB")
        self.screen.blit(surface, (0, 0))
        self.pygame.display.flip()

    def update(self) -> bool:
        """Redraw the world as it is now; False once the person has closed the window."""
        if not self.open:
            return False
        if any(e.type == self.pygame.QUIT for e in self.pygame.event.get()):
            self.close()
            return False
        self._show(self._picture())
        return True

    def pixel(self, x: float, y: float) -> tuple[int, int, int]:
        """The colour shown at world point (x, y) (for tests: the window shows what the state says)."""
        px, py = self.viewport.to_pixel(x, y)
        return tuple(self.screen.get_at((int(px), int(py))))[:3]  # type: ignore[return-value]

    def close(self) -> None:
        if self.open:
            self.open = False
            self.pygame.display.quit()

    async def run(self, told: Callable[[str], None], busy: Callable[[], bool] = lambda: False) -> None:
        """Keep the window up to date until it is closed (then say so) or the task is cancelled. While `busy`
        (the REPL's worker thread has the world, planning), the world is not read."""
        try:
            while busy() or self.update():
                await asyncio.sleep(REFRESH)
            told("The window was closed; the REPL goes on.")
        finally:
            self.close()


def open_window(session: Any) -> tuple[Window | None, str | None]:
    """A window mirroring the session's world, or None and one line saying why there is none."""
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # pygame greets on import otherwise
    try:
        import pygame
    except ImportError:
        return None, NO_PYGAME
    try:
        pygame.display.init()
        return Window(session, pygame), None
    except pygame.error as err:  # no display (an ssh session without X): said, and the REPL goes on
        pygame.display.quit()
        return None, f"No window: {err}. The REPL goes on without it."


def start_window(session: Any, told: Callable[[str], None],
                 busy: Callable[[], bool] = lambda: False) -> Callable[[], None]:
    """Open the window and keep it up to date from the running event loop; returns what closes it.
    Without pygame or a display, `told` gets one line and the returned function does nothing."""
    window, problem = open_window(session)
    if window is None:
        told(problem or NO_PYGAME)
        return lambda: None
    told("The world is shown in a window; close it at any time.")
    task = asyncio.get_running_loop().create_task(window.run(told, busy))

    def stop() -> None:
        task.cancel()
        window.close()

    return stop
