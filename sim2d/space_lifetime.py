"""Every pymunk space the simulator makes, emptied in a defined order before the interpreter tears down.

pymunk frees a space, its bodies and its shapes through cffi finalizers that walk them with callbacks
(`ext_cpSpaceShapeIteratorFunc` and kin). In the interpreter's last garbage collection those callbacks
may already be gone: the walk then skips what it should remove ('extern "Python": function ... called,
but @ffi.def_extern() was not called'), a body outlives its freed space, and `cpSpaceRemoveBody` reads
freed memory (exit 139). Emptying each space at exit, while the callbacks still work -- constraints, then
shapes, then bodies (the space's own static body too), the reverse of how they were joined -- leaves the finalizers nothing to walk, so the
order the collector frees things in no longer matters."""
from __future__ import annotations

import atexit
import weakref

import pymunk
from pymunk._chipmunk import lib

_LIVE: weakref.WeakSet[pymunk.Space] = weakref.WeakSet()


def new_space() -> pymunk.Space:
    """A space that is emptied at exit (and by `empty`)."""
    space = pymunk.Space()
    _LIVE.add(space)
    return space


def empty(space: pymunk.Space) -> None:
    """Take everything out of the space: constraints first (they join bodies), shapes (they hang on
    bodies), then bodies. Each removal unlinks the part from its body in Chipmunk too, so freeing any
    of them afterwards walks empty lists."""
    if space.constraints:
        space.remove(*space.constraints)
    if space.shapes:
        space.remove(*space.shapes)
    if space.bodies:
        space.remove(*space.bodies)
    # pymunk adds the space's own static body to Chipmunk's lists by hand, not through `add`, so it is
    # taken out the same way (the only call here below pymunk's Python surface)
    static = space._static_body
    if static is not None and static._space is not None:
        lib.cpSpaceRemoveBody(space._space, static._body)
        static._space = None


@atexit.register
def _empty_all() -> None:
    for space in list(_LIVE):
        try:
            empty(space)
        except Exception:  # a space mid-step cannot be changed; nothing better can be done at exit
            pass
