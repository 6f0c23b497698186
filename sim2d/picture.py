"""Pictures of a World from above, drawn with Pillow: places, objects, belt, walls and the robot.

Pure drawing from the world's state: nothing here changes the world. `Viewport` maps world metres to
pixels (y up in the world, down in the image); every drawing call, and a test reading pixels back, goes
through `Viewport.to_pixel`, so what is drawn is where the state says it is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable, Sequence

from PIL import Image, ImageColor, ImageDraw, ImageFont

from .physics import ROBOT_RADIUS
from .world import World
from .world_file import DOORWAY, ObjectSpec

RGB = tuple[int, int, int]

# One table of what things look like. Kinds not listed get SOLID_PLACE / SPOT, objects without a
# colour a tone drawn from their name (so the nine foods of the kitchen differ and stay the same).
FLOOR: RGB = (246, 244, 238)
GRID: RGB = (228, 226, 218)
WALL: RGB = (52, 52, 60)
ZONE: RGB = (120, 160, 205)
BELT: RGB = (92, 96, 104)
BELT_STRIPE: RGB = (132, 136, 144)
ROBOT: RGB = (214, 64, 44)
ROBOT_EDGE: RGB = (120, 28, 16)
HELD_EDGE: RGB = (255, 215, 0)
TEXT: RGB = (30, 30, 36)
CAPTION_BG: RGB = (255, 255, 255)
CAPTION_RULE: RGB = (200, 200, 200)
OBSTACLE: RGB = (150, 90, 40)  # a box put in the way (a fault)
SOLID_PLACE: RGB = (200, 161, 101)  # a desk's wood
SPOT: RGB = (170, 150, 200)
KIND_COLOURS: dict[str, RGB] = {
    "desk": SOLID_PLACE,
    "table": SOLID_PLACE,
    "bench": (170, 140, 100),
    "bin": (150, 150, 156),
    "plate": (255, 255, 255),
    DOORWAY: (120, 190, 120),
    "lake": (110, 160, 220),
    "forest": (70, 140, 70),
    "mountain": (150, 130, 110),
    "city": (150, 150, 160),
    "farm": (200, 190, 90),
    "bridge": (160, 120, 80),
}
OBJECT_TONES: tuple[RGB, ...] = (
    (230, 120, 40), (60, 160, 90), (150, 80, 170), (40, 140, 190), (200, 60, 100),
    (180, 150, 30), (90, 90, 200), (160, 100, 60), (40, 170, 160),
)
MARGIN = 0.5  # metres of floor shown around everything worth showing


@dataclass(frozen=True)
class Viewport:
    """Which part of the world a picture shows, and at what scale."""

    x0: float  # world x at the image's left edge
    y1: float  # world y at the image's top edge
    scale: float  # pixels per metre
    width: int  # pixels of the map (a caption goes below)
    height: int

    def to_pixel(self, x: float, y: float) -> tuple[float, float]:
        """World metres -> image pixels (column, row); the image's row grows downwards."""
        return (x - self.x0) * self.scale, (self.y1 - y) * self.scale

    def length(self, metres: float) -> float:
        return metres * self.scale

    @classmethod
    def fit(cls, world: World, size: int = 640, include_now: bool = True) -> Viewport:
        """A viewport whose longer side is `size` pixels, over everything the world file places (and, with
        `include_now`, wherever things are now). A replay fits once and keeps it, so frames do not rescale."""
        xs, ys = _extent(world, include_now)
        x0, x1, y0, y1 = min(xs) - MARGIN, max(xs) + MARGIN, min(ys) - MARGIN, max(ys) + MARGIN
        scale = size / max(x1 - x0, y1 - y0)
        return cls(x0, y1, scale, max(1, round((x1 - x0) * scale)), max(1, round((y1 - y0) * scale)))


def _extent(world: World, include_now: bool) -> tuple[list[float], list[float]]:
    spec = world.spec
    r = spec.robot
    xs = [r.x - ROBOT_RADIUS, r.x + ROBOT_RADIUS]
    ys = [r.y - ROBOT_RADIUS, r.y + ROBOT_RADIUS]
    if spec.conveyor is not None:  # it spans every position a carried place can have
        b = spec.conveyor
        xs += [b.x0, b.x1]
        ys += [b.y - b.width / 2, b.y + b.width / 2]
    for p in spec.places:
        xs += [p.x - p.width / 2, p.x + p.width / 2, p.zone.x - p.zone.radius, p.zone.x + p.zone.radius]
        ys += [p.y - p.depth / 2, p.y + p.depth / 2, p.zone.y - p.zone.radius, p.zone.y + p.zone.radius]
    for o in spec.objects:
        xs.append(o.x)
        ys.append(o.y)
    for w in spec.walls:
        xs += [w.x0, w.x1]
        ys += [w.y0, w.y1]
    if include_now:
        for x, y, _ in world.body_positions().values():
            xs.append(x)
            ys.append(y)
    return xs, ys


def colour_of(word: str) -> RGB | None:
    """A colour word the world uses ("red", "grey", "purple") as RGB, or None when it is not one."""
    try:
        return ImageColor.getrgb(word.strip().lower())[:3] if word.strip() else None
    except ValueError:
        return None


def object_colour(name: str, colour: str) -> RGB:
    return colour_of(colour) or OBJECT_TONES[sum(map(ord, name)) % len(OBJECT_TONES)]


def place_colour(kind: str, label: str, solid: bool) -> RGB:
    """The kind's colour; a colour word in a solid place's label ("blue table") tints it, lightly, so a
    blue block on it still shows ("orange juice bin" is not orange)."""
    base = KIND_COLOURS.get(kind, SOLID_PLACE if solid else SPOT)
    tint = next((c for c in map(colour_of, label.split()) if c is not None), None) if solid else None
    return base if tint is None else _mix(base, tint, 0.35)


def _mix(a: RGB, b: RGB, t: float) -> RGB:
    return tuple(round(x + (y - x) * t) for x, y in zip(a, b))  # type: ignore[return-value]


@lru_cache(maxsize=8)
def font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """Pillow's own font (Aileron, shipped inside Pillow): no font file to find on the machine."""
    return ImageFont.load_default(size=size)


def draw(
    world: World,
    viewport: Viewport | None = None,
    caption: str | Sequence[str] | None = None,
    size: int = 640,
    caption_lines: int | None = None,
    labels: bool = True,
) -> Image.Image:
    """The world now, from above, as an RGB image; `caption` lines (wrapped to the width) go in a strip below.
    `caption_lines` fixes the strip's height (frames of one GIF must be one size)."""
    vp = viewport or Viewport.fit(world, size)
    small = font(max(9, min(14, round(vp.scale * 0.22))))
    cap_font = font(max(11, min(15, vp.width // 40)))
    lines = _wrap([caption] if isinstance(caption, str) else list(caption or ()), cap_font, vp.width - 12)
    if caption_lines is not None:
        lines = (lines + [""] * caption_lines)[:caption_lines]
    line_h = cap_font.size + 5 if isinstance(cap_font, ImageFont.FreeTypeFont) else 14
    strip = line_h * len(lines) + (8 if lines else 0)
    img = Image.new("RGB", (vp.width, vp.height + strip), FLOOR)
    d = ImageDraw.Draw(img)
    _grid(d, world, vp)
    _belt(d, world, vp)
    _places(d, world, vp, small if labels else None)
    _served(d, world, vp)
    _walls(d, world, vp)
    _obstacles(d, world, vp)
    held = world.held
    _objects(d, world, vp, [o for o in world.spec.objects if o.name != held])
    _robot(d, world, vp)
    _objects(d, world, vp, [o for o in world.spec.objects if o.name == held])  # in the hand, over the arm
    if world.spec.compass:
        _north(d, vp, small)
    if lines:
        top = vp.height
        d.rectangle([0, top, vp.width, top + strip], fill=CAPTION_BG)
        d.line([0, top, vp.width, top], fill=CAPTION_RULE)
        for i, text in enumerate(lines):
            d.text((6, top + 4 + i * line_h), text, fill=TEXT, font=cap_font)
    return img


def _north(d: ImageDraw.ImageDraw, vp: Viewport, f: object) -> None:
    """North is up in a compass world: an arrow and an N in the top right corner."""
    x, top = vp.width - 12, 4
    d.polygon([x, top, x - 5, top + 9, x + 5, top + 9], fill=TEXT)
    d.text((x, top + 10), "N", fill=TEXT, font=f, anchor="ma")  # type: ignore[arg-type]


def _wrap(lines: Iterable[str], f: ImageFont.FreeTypeFont | ImageFont.ImageFont, width: int) -> list[str]:
    out: list[str] = []
    for line in lines:
        words, cur = line.split(" "), ""
        for w in words:
            trial = f"{cur} {w}" if cur else w
            if cur and f.getlength(trial) > width:
                out.append(cur)
                cur = w
            else:
                cur = trial
        out.append(cur)
    return out


def _box(vp: Viewport, x: float, y: float, w: float, h: float) -> list[float]:
    (ax, ay), (bx, by) = vp.to_pixel(x - w / 2, y + h / 2), vp.to_pixel(x + w / 2, y - h / 2)
    return [ax, ay, bx, by]


def _disc(vp: Viewport, x: float, y: float, r: float) -> list[float]:
    px, py = vp.to_pixel(x, y)
    rp = vp.length(r)
    return [px - rp, py - rp, px + rp, py + rp]


def _grid(d: ImageDraw.ImageDraw, world: World, vp: Viewport) -> None:
    """A map world's squares, one per map unit."""
    g = world.spec.grid
    if not g or vp.length(g) < 6:
        return
    x_right, y_bottom = vp.x0 + vp.width / vp.scale, vp.y1 - vp.height / vp.scale
    x = math.ceil(vp.x0 / g) * g
    while x <= x_right:
        px, _ = vp.to_pixel(x, 0)
        d.line([px, 0, px, vp.height], fill=GRID)
        x += g
    y = math.ceil(y_bottom / g) * g
    while y <= vp.y1:
        _, py = vp.to_pixel(0, y)
        d.line([0, py, vp.width, py], fill=GRID)
        y += g


def _belt(d: ImageDraw.ImageDraw, world: World, vp: Viewport) -> None:
    b = world.spec.conveyor
    if b is None:
        return
    d.rectangle(_box(vp, (b.x0 + b.x1) / 2, b.y, b.x1 - b.x0, b.width), fill=BELT)
    # slats across the belt, so it reads as a belt and not a wall
    x = b.x0 + 0.25
    while x < b.x1:
        (px, top), (_, bottom) = vp.to_pixel(x, b.y + b.width / 2), vp.to_pixel(x, b.y - b.width / 2)
        d.line([px, top + 2, px, bottom - 2], fill=BELT_STRIPE)
        x += 0.25


def _places(d: ImageDraw.ImageDraw, world: World, vp: Viewport, label_font: object) -> None:
    now = [world.place_now(p.name) for p in world.spec.places]  # a carried plate is drawn where the belt has it
    for p in now:  # the zones first: a zone's outline never crosses another place's name
        d.ellipse(_disc(vp, p.zone.x, p.zone.y, p.zone.radius), outline=ZONE)
    for p in now:
        fill = place_colour(p.kind, p.label, p.solid)
        if p.kind == DOORWAY:
            d.ellipse(_disc(vp, p.x, p.y, 0.12), fill=fill)
            continue  # the gap in the wall is the doorway: its name would only crowd the picture
        edge = _mix(fill, (0, 0, 0), 0.35)
        if p.width > 0 and p.depth > 0:
            box = _box(vp, p.x, p.y, p.width, p.depth)
            if p.kind == "plate":
                d.ellipse(box, fill=fill, outline=edge, width=2)
            elif p.solid:
                d.rectangle(box, fill=fill, outline=edge, width=2)
            else:  # a bin the arm reaches into, or a spot: light, with its own edge
                d.rectangle(box, fill=_mix(fill, FLOOR, 0.55), outline=edge, width=2)
            above, below = box[1], box[3]
        else:  # a spot on a map, or a room known by its name
            d.ellipse(_disc(vp, p.x, p.y, 0.18), fill=fill, outline=edge)
            above, below = vp.to_pixel(p.x, p.y)[1] - vp.length(0.18), vp.to_pixel(p.x, p.y)[1] + vp.length(0.18)
        if label_font is not None:
            _label(d, vp, p.x, (above - 2, below + 2), _short_label(p.label, p.kind), max(vp.length(p.width), 40.0),
                   label_font)


def _served(d: ImageDraw.ImageDraw, world: World, vp: Viewport) -> None:
    """Plates the belt has carried on, each with the food it carries, where the belt has them; paler."""
    plate = next((p for p in world.spec.places if p.carried), None)
    if plate is None:
        return
    fill = _mix(place_colour(plate.kind, plate.label, plate.solid), FLOOR, 0.3)
    specs = {o.name: o for o in world.spec.objects}
    for x, y, riding in world.served_plates():
        d.ellipse(_box(vp, x, y, plate.width, plate.depth), fill=fill, outline=_mix(fill, (0, 0, 0), 0.35), width=2)
        _objects(d, world, vp, [specs[n] for n, *_ in riding if n in specs], {n: (a, b, t) for n, a, b, t in riding})


def _label(d: ImageDraw.ImageDraw, vp: Viewport, x: float, edges: tuple[float, float], text: str, room: float,
           f: object) -> None:
    """A place's name under it (above it at the picture's foot): a word a line when it is wider than the
    place (bins side by side), and kept inside the picture."""
    if f.getlength(text) > room * 1.2:  # type: ignore[attr-defined]
        text = "\n".join(text.split())
    px, _ = vp.to_pixel(x, 0.0)
    half = max(f.getlength(line) for line in text.split("\n")) / 2  # type: ignore[attr-defined]
    px = min(max(px, half + 2), vp.width - half - 2)
    above, top = edges
    left, up, right, down = d.multiline_textbbox((px, top), text, font=f, anchor="ma", spacing=1)  # type: ignore[arg-type]
    if down > vp.height:
        top = above - (down - up)
    d.multiline_text((px, top), text, fill=TEXT, font=f, anchor="ma", align="center", spacing=1,  # type: ignore[arg-type]
                     stroke_width=1, stroke_fill=FLOOR)  # a rim of floor, so a wall or belt under it does not hide it


def _short_label(label: str, kind: str) -> str:
    """'soda bin' -> 'soda': the box already says it is a bin; 'Alpha desk' stays as it is."""
    words = label.split()
    if kind == "bin" and len(words) > 1 and words[-1].lower() == kind:
        return " ".join(words[:-1])
    return label


def _walls(d: ImageDraw.ImageDraw, world: World, vp: Viewport) -> None:
    for w in world.spec.walls:
        d.line([*vp.to_pixel(w.x0, w.y0), *vp.to_pixel(w.x1, w.y1)], fill=WALL, width=max(2, round(vp.length(w.thickness))))


def _obstacles(d: ImageDraw.ImageDraw, world: World, vp: Viewport) -> None:
    """Boxes a fault put in the way: static polygons, drawn from their own vertices."""
    for shape, _ in world.scene.blocks:
        verts = [shape.body.local_to_world(v) for v in shape.get_vertices()]
        d.polygon([c for v in verts for c in vp.to_pixel(v.x, v.y)], fill=OBSTACLE, outline=_mix(OBSTACLE, (0, 0, 0), 0.4))


def _objects(d: ImageDraw.ImageDraw, world: World, vp: Viewport, objects: Iterable[ObjectSpec],
             riding: dict[str, tuple[float, float, float]] | None = None) -> None:
    """Objects where their bodies are (`riding`: those on a plate carried on, where it has them)."""
    held = world.held if riding is None else None
    poses = world.body_positions() if riding is None else riding
    for o in objects:
        if o.name not in poses or o.name == "robot":
            continue  # taken out of the world (a fault): not drawn
        x, y, angle = poses[o.name]
        fill = object_colour(o.name, o.colour)
        edge = HELD_EDGE if o.name == held else _mix(fill, (0, 0, 0), 0.45)
        # drawn at least 5 px across, so a 10 cm block in a big room is still a dot one can see
        half = max(o.size / 2, 2.5 / vp.scale)
        shape = o.shape.lower()
        if shape in ("round", "ball", "circle", "cylinder"):
            d.ellipse(_disc(vp, x, y, half), fill=fill, outline=edge)
        elif shape in ("triangle", "pyramid", "wedge"):
            pts = [_turn(x, y, half * 1.15, angle + a) for a in (90, 210, 330)]
            d.polygon([c for px, py in pts for c in vp.to_pixel(px, py)], fill=fill, outline=edge)
        else:  # the physics' own square, turned as the body is
            pts = [_turn(x, y, half * math.sqrt(2), angle + a) for a in (45, 135, 225, 315)]
            d.polygon([c for px, py in pts for c in vp.to_pixel(px, py)], fill=fill, outline=edge,
                      width=2 if o.name == held else 1)


def _turn(x: float, y: float, r: float, degrees: float) -> tuple[float, float]:
    a = math.radians(degrees)
    return x + r * math.cos(a), y + r * math.sin(a)


def _robot(d: ImageDraw.ImageDraw, world: World, vp: Viewport) -> None:
    x, y, heading = world.robot_pose
    r = max(ROBOT_RADIUS, 4 / vp.scale)
    px, py = vp.to_pixel(x, y)
    nose = vp.to_pixel(*_turn(x, y, r * 1.25, heading))
    if world.spec.robot.overhead:  # an arm's gripper above the work: a ring one sees the work through
        d.ellipse(_disc(vp, x, y, r), outline=ROBOT, width=max(2, round(vp.length(0.05))))
        d.line([px, py, *nose], fill=ROBOT, width=2)
    else:
        d.ellipse(_disc(vp, x, y, r), fill=ROBOT, outline=ROBOT_EDGE, width=2)
        d.line([px, py, *nose], fill=ROBOT_EDGE, width=max(2, round(vp.length(0.04))))
    held = world.held
    where = world.where(held) if held else None
    if where is not None:  # the arm: from the robot to what it holds
        d.line([px, py, *vp.to_pixel(*where)], fill=HELD_EDGE, width=2)


def gif_palette(colours: int = 96) -> Image.Image:
    """One palette for every frame of a GIF, so colours do not flicker from frame to frame: the colours
    drawn here, the objects' tones, and greys for the antialiased text."""
    named = [FLOOR, GRID, WALL, ZONE, BELT, BELT_STRIPE, ROBOT, ROBOT_EDGE, HELD_EDGE, TEXT, CAPTION_BG, CAPTION_RULE,
             OBSTACLE, SOLID_PLACE, SPOT, *KIND_COLOURS.values(), *OBJECT_TONES]
    for word in ("red", "blue", "green", "yellow", "orange", "purple", "grey", "white", "black", "brown", "pink"):
        c = colour_of(word)
        assert c is not None
        named.append(c)
    edges = [_mix(c, (0, 0, 0), t) for c in list(named) for t in (0.35, 0.45)]
    greys = [(v, v, v) for v in range(0, 256, 17)]
    seen: list[RGB] = []
    for c in [*named, *greys, *edges]:
        if c not in seen:
            seen.append(c)
    seen = seen[:colours]
    pal = Image.new("P", (1, 1))
    pal.putpalette([v for c in seen for v in c] + [0, 0, 0] * (256 - len(seen)))
    return pal
