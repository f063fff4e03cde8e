"""A catalogue of parametric furniture built with trimesh, and its placement in rooms.

Every piece is built in a local frame: footprint centred on the origin, standing
on z = 0, its front facing +y and its back at -y (the side that goes against a
wall). A builder returns its parts grouped by material key and its size; sizes
and colours vary with the house's RNG. :func:`furnish_room` places the pieces
that suit a room type, against walls, in corners or in the middle, keeping door
approaches clear and pieces apart.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import trimesh
from shapely.geometry import Polygon, box as sbox

from .layout import House, Room
from .meshes import MeshData

# --------------------------------------------------------------------------- colours

WOOD = [(0.55, 0.38, 0.24), (0.70, 0.55, 0.38), (0.36, 0.24, 0.16), (0.82, 0.72, 0.58), (0.25, 0.18, 0.14)]
FABRIC = [(0.45, 0.50, 0.58), (0.62, 0.30, 0.28), (0.35, 0.45, 0.35), (0.70, 0.65, 0.55), (0.28, 0.30, 0.36), (0.80, 0.62, 0.30)]
WHITE = (0.93, 0.93, 0.91)
METAL = (0.62, 0.63, 0.65)
DARK = (0.08, 0.08, 0.09)
CERAMIC = (0.96, 0.96, 0.96)
PLANT = [(0.20, 0.45, 0.18), (0.30, 0.55, 0.22), (0.16, 0.38, 0.24)]
BOOKS = [(0.62, 0.15, 0.12), (0.15, 0.30, 0.55), (0.85, 0.70, 0.25), (0.20, 0.45, 0.30)]


@dataclass
class Piece:
    """A built piece of furniture in its local frame."""

    category: str
    size: tuple[float, float, float]  # (width along x, depth along y, height)
    parts: dict[str, list[trimesh.Trimesh]] = field(default_factory=dict)
    colors: dict[str, tuple[float, float, float, float]] = field(default_factory=dict)
    emission: dict[str, float] = field(default_factory=dict)  # parts lit from within (a lampshade, a screen)
    specular: dict[str, float] = field(default_factory=dict)  # glossy parts (enamel, steel, glass), else 0.1
    walkable: bool = False  # rugs: viewpoints may stand on them
    mounted: bool = False  # wall decor: hangs on a wall above the floor, keeps no floor space
    z0: float = 0.0  # bottom of the piece (mounted pieces hang above the floor)

    def add(self, key: str, mesh: trimesh.Trimesh, rgb, alpha: float = 1.0) -> None:
        self.parts.setdefault(key, []).append(mesh)
        self.colors[key] = (*(round(float(c), 4) for c in rgb), alpha)


def B(sx, sy, sz, cx=0.0, cy=0.0, z0=0.0) -> trimesh.Trimesh:
    """A box of size (sx, sy, sz) whose bottom face is centred at (cx, cy, z0)."""
    m = trimesh.creation.box([sx, sy, sz])
    m.apply_translation([cx, cy, z0 + sz / 2])
    return m


def C(r, h, cx=0.0, cy=0.0, z0=0.0, sections=16) -> trimesh.Trimesh:
    """A vertical cylinder standing on z0."""
    m = trimesh.creation.cylinder(radius=r, height=h, sections=sections)
    m.apply_translation([cx, cy, z0 + h / 2])
    return m


def S(r, cx=0.0, cy=0.0, cz=0.0) -> trimesh.Trimesh:
    m = trimesh.creation.icosphere(subdivisions=1, radius=r)
    m.apply_translation([cx, cy, cz])
    return m


def _pick(rng, options):
    return options[int(rng.integers(len(options)))]


def _legs(p: Piece, key, rgb, w, d, h, t=0.05, inset=0.04):
    for sx in (-1, 1):
        for sy in (-1, 1):
            p.add(key, B(t, t, h, sx * (w / 2 - inset - t / 2), sy * (d / 2 - inset - t / 2)), rgb)


# --------------------------------------------------------------------------- builders


def bed(rng):
    w = _pick(rng, [0.95, 1.4, 1.6, 1.8])
    d, wood, cloth = 2.05, _pick(rng, WOOD), _pick(rng, FABRIC)
    p = Piece("bed", (w, d + 0.06, 1.0))
    p.add("frame", B(w, d, 0.3, 0, 0.03), wood)
    p.add("frame", B(w, 0.06, 1.0, 0, -d / 2), wood)  # headboard at the back
    p.add("mattress", B(w - 0.06, d - 0.1, 0.22, 0, 0.05, 0.3), WHITE)
    p.add("cover", B(w - 0.02, d * 0.6, 0.05, 0, d * 0.2, 0.5), cloth)
    for k in range(1 if w < 1.2 else 2):
        cx = 0 if w < 1.2 else (k - 0.5) * w / 2
        p.add("mattress", B(min(0.6, w / 2 - 0.1), 0.35, 0.12, cx, -d / 2 + 0.3, 0.52), WHITE)
    return p


def wardrobe(rng):
    w, d, h, wood = rng.uniform(1.0, 1.6), 0.6, rng.uniform(1.9, 2.2), _pick(rng, WOOD)
    p = Piece("wardrobe", (w, d, h))
    p.add("body", B(w, d, h), wood)
    p.add("trim", B(0.02, 0.02, h * 0.85, 0, d / 2, 0.08), DARK)  # the gap between the doors
    for s in (-1, 1):
        p.add("trim", B(0.03, 0.04, 0.25, s * 0.07, d / 2, h * 0.45), METAL)
    return p


def nightstand(rng):
    w, wood = rng.uniform(0.4, 0.55), _pick(rng, WOOD)
    p = Piece("nightstand", (w, 0.42, 0.55))
    p.add("body", B(w, 0.4, 0.55), wood)
    p.add("trim", B(w * 0.8, 0.02, 0.15, 0, 0.2, 0.32), tuple(c * 0.7 for c in wood))
    return p


def sofa(rng, arm=True, seats=None):
    seats = seats or int(rng.integers(2, 4))
    w, d, cloth = 0.7 * seats + (0.4 if arm else 0), rng.uniform(0.85, 0.95), _pick(rng, FABRIC)
    p = Piece("sofa" if seats > 1 else "armchair", (w, d, 0.85))
    p.add("base", B(w, d, 0.25, 0, 0, 0.08), cloth)
    p.add("base", B(w, 0.2, 0.55, 0, -d / 2 + 0.1, 0.3), cloth)  # back
    for s in (-1, 1):
        p.add("base", B(0.2, d, 0.35, s * (w / 2 - 0.1), 0, 0.3), cloth)  # arms
        p.add("feet", B(0.06, 0.06, 0.08, s * (w / 2 - 0.1), d / 2 - 0.1), DARK)
        p.add("feet", B(0.06, 0.06, 0.08, s * (w / 2 - 0.1), -d / 2 + 0.1), DARK)
    lighter = tuple(min(1.0, c * 1.2) for c in p.colors["base"][:3])
    inner = w - 0.4
    for k in range(seats):
        cx = -inner / 2 + inner * (k + 0.5) / seats
        p.add("cushion", B(inner / seats - 0.03, d - 0.3, 0.12, cx, 0.08, 0.33), lighter)
    return p


def armchair(rng):
    return sofa(rng, seats=1)


def coffee_table(rng):
    w, d, wood = rng.uniform(0.9, 1.3), rng.uniform(0.5, 0.7), _pick(rng, WOOD)
    p = Piece("coffee_table", (w, d, 0.45))
    p.add("top", B(w, d, 0.05, z0=0.4), wood)
    _legs(p, "top", wood, w, d, 0.4)
    return p


def tv_stand(rng):
    w, wood = rng.uniform(1.3, 1.9), _pick(rng, WOOD)
    p = Piece("tv_stand", (w, 0.45, 1.25))
    p.add("body", B(w, 0.45, 0.5), wood)
    tv_w = min(w - 0.1, rng.uniform(1.0, 1.4))
    p.add("tv", B(tv_w, 0.05, tv_w * 0.56, 0, -0.05, 0.58), DARK)
    p.add("tv", B(0.3, 0.2, 0.08, 0, -0.05, 0.5), DARK)
    return p


def dining_table(rng):
    w, d, wood = rng.uniform(1.4, 1.9), rng.uniform(0.8, 1.0), _pick(rng, WOOD)
    p = Piece("dining_table", (w, d, 0.75))
    p.add("top", B(w, d, 0.05, z0=0.7), wood)
    _legs(p, "top", wood, w, d, 0.7, t=0.07)
    return p


def chair(rng):
    wood = _pick(rng, WOOD)
    p = Piece("chair", (0.45, 0.48, 0.95))
    p.add("frame", B(0.45, 0.45, 0.05, 0, 0.015, 0.45), wood)
    p.add("frame", B(0.45, 0.04, 0.5, 0, -0.22, 0.45), wood)
    _legs(p, "frame", wood, 0.45, 0.45, 0.45, t=0.04, inset=0.02)
    return p


def fridge(rng):
    w, h = rng.uniform(0.6, 0.8), rng.uniform(1.7, 1.95)
    col = _pick(rng, [WHITE, METAL])
    p = Piece("fridge", (w, 0.7, h))
    p.add("body", B(w, 0.68, h), col)
    p.add("trim", B(w, 0.02, 0.015, 0, 0.34, h * 0.62), DARK)
    p.add("trim", B(0.03, 0.04, 0.4, w / 2 - 0.08, 0.35, h * 0.68), DARK)
    return p


def stove(rng):
    w = _pick(rng, [0.6, 0.75])
    p = Piece("stove", (w, 0.62, 0.95))
    p.add("body", B(w, 0.6, 0.9), _pick(rng, [WHITE, METAL]))
    p.add("top", B(w, 0.6, 0.03, z0=0.9), DARK)
    for sx in (-1, 1):
        for sy in (-1, 1):
            p.add("burner", C(0.08, 0.02, sx * w / 4, sy * 0.14, 0.93), METAL)
    p.add("top", B(w * 0.8, 0.02, 0.45, 0, 0.3, 0.25), DARK)  # oven door window
    return p


def counter(rng, with_sink=False):
    w = rng.uniform(1.2, 2.2)
    body, top = _pick(rng, [WHITE, *WOOD[:2], (0.5, 0.55, 0.6)]), _pick(rng, [(0.2, 0.2, 0.22), (0.85, 0.82, 0.78), (0.45, 0.42, 0.40)])
    p = Piece("sink" if with_sink else "counter", (w, 0.62, 0.92))
    p.add("body", B(w, 0.6, 0.88), body)
    p.add("top", B(w, 0.62, 0.04, z0=0.88), top)
    if with_sink:
        p.add("basin", B(0.5, 0.38, 0.012, 0, 0.02, 0.92), METAL)
        p.add("basin", C(0.015, 0.3, 0, -0.22, 0.92), METAL)  # tap
    else:
        for k in range(int(w // 0.6)):
            p.add("trim", B(0.15, 0.02, 0.02, -w / 2 + 0.3 + 0.6 * k, 0.31, 0.75), METAL)
    return p


def kitchen_sink(rng):
    return counter(rng, with_sink=True)


def vanity(rng):
    w, body = rng.uniform(0.6, 1.0), _pick(rng, [WHITE, *WOOD])
    p = Piece("sink", (w, 0.5, 0.9))
    p.add("body", B(w, 0.48, 0.82), body)
    p.add("basin", B(w - 0.06, 0.46, 0.06, 0, 0, 0.82), CERAMIC)
    p.add("basin", C(0.015, 0.25, 0, -0.18, 0.88), METAL)
    p.add("mirror", B(w * 0.9, 0.02, 0.7, 0, -0.24, 1.15), (0.75, 0.82, 0.85))
    return p


def toilet(rng):
    p = Piece("toilet", (0.42, 0.7, 0.8))
    p.add("ceramic", C(0.17, 0.4, 0, 0.08), CERAMIC)
    p.add("ceramic", B(0.4, 0.2, 0.4, 0, -0.24, 0.4), CERAMIC)
    p.add("ceramic", B(0.36, 0.36, 0.4, 0, -0.12), CERAMIC)
    p.add("seat", C(0.18, 0.03, 0, 0.08, 0.4), _pick(rng, [CERAMIC, WOOD[3], DARK]))
    return p


def tub_shell(p: Piece, w: float, d: float, t: float = 0.08) -> float:
    """A bathtub's base and four walls (0.58 m high) as the ``tub`` part; returns the wall thickness."""
    p.add("tub", B(w, d, 0.1), CERAMIC)
    p.add("tub", B(w, t, 0.48, 0, -d / 2 + t / 2, 0.1), CERAMIC)
    p.add("tub", B(w, t, 0.48, 0, d / 2 - t / 2, 0.1), CERAMIC)
    p.add("tub", B(t, d - 2 * t, 0.48, -w / 2 + t / 2, 0, 0.1), CERAMIC)
    p.add("tub", B(t, d - 2 * t, 0.48, w / 2 - t / 2, 0, 0.1), CERAMIC)
    return t


def bathtub(rng):
    w, d = rng.uniform(1.5, 1.75), 0.75
    p = Piece("bathtub", (w, d, 0.58))
    t = tub_shell(p, w, d)
    p.add("water", B(w - 2 * t, d - 2 * t, 0.01, 0, 0, 0.35), (0.55, 0.75, 0.85))
    return p


def shower(rng):
    s = rng.uniform(0.85, 1.0)
    p = Piece("shower", (s, s, 2.05))
    p.add("tray", B(s, s, 0.06), CERAMIC)
    p.add("glass", B(s, 0.02, 1.9, 0, s / 2 - 0.01, 0.06), (0.70, 0.85, 0.90), 0.35)
    p.add("glass", B(0.02, s, 1.9, s / 2 - 0.01, 0, 0.06), (0.70, 0.85, 0.90), 0.35)
    p.add("metal", C(0.015, 1.95, 0, -s / 2 + 0.05, 0.06, 8), METAL)
    p.add("metal", C(0.1, 0.02, 0, -s / 2 + 0.2, 1.9), METAL)
    return p


def desk(rng):
    w, wood = rng.uniform(1.1, 1.6), _pick(rng, WOOD)
    p = Piece("desk", (w, 0.65, 1.2))
    p.add("top", B(w, 0.65, 0.04, z0=0.72), wood)
    _legs(p, "top", wood, w, 0.65, 0.72)
    p.add("monitor", B(0.55, 0.03, 0.33, 0, -0.18, 0.86), DARK)
    p.add("monitor", B(0.06, 0.06, 0.1, 0, -0.2, 0.76), DARK)
    return p


def office_chair(rng):
    p = Piece("office_chair", (0.6, 0.6, 1.05))
    p.add("base", C(0.28, 0.04, 0, 0, 0.02, 10), DARK)
    p.add("base", C(0.03, 0.4, 0, 0, 0.05, 8), METAL)
    cloth = _pick(rng, FABRIC)
    p.add("seat", B(0.48, 0.48, 0.08, 0, 0.02, 0.45), cloth)
    p.add("seat", B(0.46, 0.06, 0.5, 0, -0.24, 0.55), cloth)
    return p


def bookshelf(rng):
    w, h, wood = rng.uniform(0.8, 1.2), rng.uniform(1.6, 2.0), _pick(rng, WOOD)
    p = Piece("bookshelf", (w, 0.35, h))
    t = 0.025
    p.add("frame", B(w, t, h, 0, -0.35 / 2 + t / 2), wood)
    for s in (-1, 1):
        p.add("frame", B(t, 0.35, h, s * (w / 2 - t / 2), 0), wood)
    n = 5
    for k in range(n):
        z = k * (h - t) / (n - 1)
        p.add("frame", B(w, 0.35, t, 0, 0, z), wood)
        if k < n - 1:
            x = -w / 2 + t
            while x < w / 2 - t - 0.05:
                bw = float(rng.uniform(0.03, 0.06))
                bh = float(rng.uniform(0.18, 0.26))
                if x + bw > w / 2 - t:
                    break
                key = f"book{int(rng.integers(len(BOOKS)))}"
                p.add(key, B(bw, 0.24, bh, x + bw / 2, 0.0, z + t), BOOKS[int(key[4:])])
                x += bw + 0.004
    return p


def plant(rng):
    r, h = rng.uniform(0.14, 0.22), rng.uniform(0.8, 1.5)
    p = Piece("plant", (2 * r + 0.3, 2 * r + 0.3, h))
    p.add("pot", C(r, 0.35, sections=12), _pick(rng, [(0.72, 0.38, 0.24), CERAMIC, DARK]))
    green = _pick(rng, PLANT)
    p.add("leaves", C(0.02, h - 0.5, 0, 0, 0.35, 6), (0.35, 0.25, 0.15))
    for k in range(3):
        a = 2 * np.pi * k / 3
        p.add("leaves", S(r + 0.06, 0.07 * np.cos(a), 0.07 * np.sin(a), h - 0.2 - 0.12 * k), green)
    return p


def lamp(rng):
    h = rng.uniform(1.5, 1.75)
    p = Piece("lamp", (0.4, 0.4, h))
    p.add("metal", C(0.14, 0.03, sections=12), DARK)
    p.add("metal", C(0.015, h - 0.3, 0, 0, 0.03, 6), METAL)
    shade = trimesh.creation.cone(radius=0.2, height=0.3, sections=16)
    shade.apply_transform(trimesh.transformations.rotation_matrix(np.pi, [1, 0, 0]))
    shade.apply_translation([0, 0, h])
    p.add("shade", shade, _pick(rng, [(0.95, 0.9, 0.75), (0.9, 0.85, 0.8), (0.85, 0.75, 0.55)]))
    return p


def rug(rng):
    w, d = rng.uniform(1.4, 2.4), rng.uniform(1.0, 1.7)
    p = Piece("rug", (w, d, 0.012), walkable=True)
    base = _pick(rng, FABRIC)
    p.add("rug", B(w, d, 0.012), base)
    p.add("border", B(w - 0.16, d - 0.16, 0.002, 0, 0, 0.012), tuple(min(1.0, c * 1.35) for c in base))
    return p


def washing_machine(rng):
    p = Piece("washing_machine", (0.6, 0.6, 0.85))
    p.add("body", B(0.6, 0.58, 0.85), WHITE)
    door = trimesh.creation.cylinder(radius=0.17, height=0.03, sections=20)
    door.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    door.apply_translation([0, 0.29, 0.42])
    p.add("door", door, (0.25, 0.28, 0.32))
    return p


def shelf(rng):
    p = bookshelf(rng)
    p.category = "shelf"
    return p


# Generator 2: pieces that give hallways something, and wall decor.


def console_table(rng):
    w, d, wood = rng.uniform(0.8, 1.2), 0.32, _pick(rng, WOOD)
    p = Piece("console_table", (w, d, 0.95))
    p.add("top", B(w, d, 0.04, z0=0.78), wood)
    p.add("top", B(w - 0.1, d - 0.06, 0.12, 0, 0, 0.66), tuple(c * 0.8 for c in wood))  # drawer box
    _legs(p, "top", wood, w, d, 0.78, t=0.04, inset=0.02)
    for s in (-1, 1):
        p.add("metal", B(0.06, 0.015, 0.02, s * w / 4, d / 2 - 0.02, 0.71), METAL)  # drawer pulls
    p.add("vase", C(0.06, 0.17, 0, -0.03, 0.82, 12), _pick(rng, [CERAMIC, (0.25, 0.35, 0.55), (0.7, 0.35, 0.25)]))
    return p


def coat_rack(rng):
    h, wood = rng.uniform(1.7, 1.85), _pick(rng, WOOD)
    p = Piece("coat_rack", (0.5, 0.5, h))
    for k in range(3):  # tripod feet
        a = 2 * np.pi * k / 3
        p.add("wood", B(0.2, 0.04, 0.03, 0.1 * np.cos(a), 0.1 * np.sin(a)), wood)
    p.add("wood", C(0.022, h, 0, 0, 0.0, 10), wood)
    for k in range(4):  # hooks near the top, and a coat on one of them
        a = np.pi / 2 * k
        p.add("wood", B(0.16, 0.025, 0.025, 0.07 * np.cos(a), 0.07 * np.sin(a), h - 0.12), wood)
    p.add("coat", B(0.36, 0.14, 0.75, 0, 0.13, h - 0.95), _pick(rng, FABRIC))
    return p


def picture(rng):
    w, h = float(rng.uniform(0.5, 0.9)), float(rng.uniform(0.4, 0.7))
    lift = float(rng.uniform(1.25, 1.45))
    p = Piece("picture", (w, 0.03, lift + h), mounted=True, z0=lift)
    frame = _pick(rng, [DARK, *WOOD[:3], (0.8, 0.7, 0.3)])
    p.add("frame", B(w, 0.02, h, 0, -0.005, lift), frame)
    p.add("canvas", B(w - 0.08, 0.01, h - 0.08, 0, 0.01, lift + 0.04), _pick(rng, [(0.92, 0.9, 0.84), (0.55, 0.7, 0.85)]))
    for _ in range(3):  # a few blocks of colour: an abstract print
        bw, bh = float(rng.uniform(0.1, 0.3)) * w, float(rng.uniform(0.15, 0.4)) * h
        cx = float(rng.uniform(-1, 1)) * (w - 0.1 - bw) / 2
        cz = lift + 0.05 + float(rng.uniform(0, 1)) * (h - 0.1 - bh)
        p.add("paint", B(bw, 0.01, bh, cx, 0.015, cz), _pick(rng, FABRIC + PLANT))
    return p


CATALOGUE: dict[str, Callable[[np.random.Generator], Piece]] = {
    f.__name__: f
    for f in [
        bed, wardrobe, nightstand, sofa, armchair, coffee_table, tv_stand, dining_table, chair, fridge, stove,
        counter, kitchen_sink, vanity, toilet, bathtub, shower, desk, office_chair, bookshelf, plant, lamp, rug,
        washing_machine, shelf, console_table, coat_rack, picture,
    ]
}

# What each room type holds: (builder, placement rule, probability). Rules:
# "wall" back against a wall; "corner" in a corner; "center" near the middle;
# "front:K" in front of the K-th piece placed; "beside:K" next to it along its wall;
# "opposite:K" against the wall facing it; "around:K" chairs around a table.
ROOM_FURNITURE: dict[str, list[tuple[str, str, float]]] = {
    "bedroom": [("bed", "wall", 1.0), ("nightstand", "beside:0", 0.9), ("wardrobe", "wall", 0.8),
                ("rug", "center", 0.4), ("desk", "wall", 0.3), ("plant", "corner", 0.4), ("lamp", "corner", 0.3)],
    "living_room": [("sofa", "wall", 1.0), ("coffee_table", "front:0", 0.9), ("tv_stand", "opposite:0", 0.8),
                    ("armchair", "wall", 0.6), ("rug", "center", 0.6), ("bookshelf", "wall", 0.5),
                    ("plant", "corner", 0.7), ("lamp", "corner", 0.5)],
    "kitchen": [("fridge", "corner", 1.0), ("stove", "wall", 1.0), ("kitchen_sink", "wall", 1.0),
                ("counter", "wall", 0.8), ("plant", "corner", 0.2)],
    "dining_room": [("dining_table", "center", 1.0), ("chair", "around:0", 1.0), ("shelf", "wall", 0.5),
                    ("plant", "corner", 0.6), ("lamp", "corner", 0.3)],
    "bathroom": [("toilet", "wall", 1.0), ("vanity", "wall", 1.0), ("bathtub", "wall", 0.5), ("shower", "corner", 0.6)],
    "office": [("desk", "wall", 1.0), ("office_chair", "front:0", 1.0), ("bookshelf", "wall", 0.8),
               ("plant", "corner", 0.5), ("lamp", "corner", 0.4), ("armchair", "wall", 0.2)],
    "laundry_room": [("washing_machine", "wall", 1.0), ("shelf", "wall", 0.6), ("counter", "wall", 0.4)],
    "hallway": [("plant", "corner", 0.5), ("rug", "center", 0.4), ("lamp", "corner", 0.2)],
}

# Generator 2 (tiny-v2, default-v3): probability 1.0 marks a required piece, which is never dropped; where
# it does not fit, the house gets another floor plan. Hallways get decor and furniture of their own.
ROOM_FURNITURE_V2: dict[str, list[tuple[str, str, float]]] = {
    "bedroom": [("bed", "wall", 1.0), ("nightstand", "beside:0", 0.9), ("wardrobe", "wall", 0.8),
                ("rug", "center", 0.4), ("desk", "wall", 0.3), ("plant", "corner", 0.4), ("lamp", "corner", 0.3),
                ("picture", "wall", 0.6)],
    "living_room": [("sofa", "wall", 1.0), ("coffee_table", "front:0", 0.9), ("tv_stand", "opposite:0", 0.8),
                    ("armchair", "wall", 0.6), ("rug", "center", 0.6), ("bookshelf", "wall", 0.5),
                    ("plant", "corner", 0.7), ("lamp", "corner", 0.5), ("picture", "wall", 0.7)],
    "kitchen": [("fridge", "corner", 1.0), ("stove", "wall", 1.0), ("kitchen_sink", "wall", 1.0),
                ("counter", "wall", 0.8), ("washing_machine", "wall", 0.25), ("plant", "corner", 0.2)],
    "dining_room": [("dining_table", "center", 1.0), ("chair", "around:0", 1.0), ("shelf", "wall", 0.5),
                    ("plant", "corner", 0.6), ("lamp", "corner", 0.3), ("picture", "wall", 0.6)],
    "bathroom": [("toilet", "wall", 1.0), ("vanity", "wall", 1.0), ("bathtub", "wall", 0.5), ("shower", "corner", 0.6),
                 ("washing_machine", "wall", 0.25)],
    "office": [("desk", "wall", 1.0), ("office_chair", "front:0", 1.0), ("bookshelf", "wall", 0.8),
               ("plant", "corner", 0.5), ("lamp", "corner", 0.4), ("armchair", "wall", 0.2), ("picture", "wall", 0.5)],
    "laundry_room": [("washing_machine", "wall", 1.0), ("shelf", "wall", 0.6), ("counter", "wall", 0.4)],
    "hallway": [("picture", "wall", 1.0), ("console_table", "wall", 0.7), ("coat_rack", "corner", 0.5),
                ("plant", "corner", 0.5), ("rug", "center", 0.4), ("picture", "wall", 0.5), ("lamp", "corner", 0.2)],
}

# Generator 3 (tiny-v3, default-v4): generator 2's rooms, and after their pieces (so that "beside:0" and the
# like still name the same anchors) 17 more kinds of things (vlncl.scenes.catalogue_v3), none of them required.
ADDED_V3: dict[str, list[tuple[str, str, float]]] = {
    "bedroom": [("dresser", "wall", 0.5), ("mirror", "wall", 0.4), ("radiator", "wall", 0.3), ("wall_clock", "wall", 0.15)],
    "living_room": [("side_table", "beside:0", 0.6), ("fireplace", "wall", 0.35), ("ottoman", "wall", 0.3),
                    ("piano", "wall", 0.15), ("wall_clock", "wall", 0.3), ("radiator", "wall", 0.3)],
    "kitchen": [("dishwasher", "wall", 0.5), ("trash_can", "corner", 0.6), ("wall_clock", "wall", 0.35)],
    "dining_room": [("sideboard", "wall", 0.6), ("wall_clock", "wall", 0.25), ("radiator", "wall", 0.3)],
    "bathroom": [("mirror", "wall", 0.8), ("towel_rail", "wall", 0.7), ("laundry_basket", "corner", 0.4),
                 ("trash_can", "corner", 0.3)],
    "office": [("filing_cabinet", "wall", 0.6), ("wall_clock", "wall", 0.3), ("trash_can", "corner", 0.4),
               ("radiator", "wall", 0.3)],
    "laundry_room": [("dryer", "beside:0", 0.7), ("laundry_basket", "corner", 0.6)],
    "hallway": [("bench", "wall", 0.4), ("shoe_rack", "wall", 0.4), ("mirror", "wall", 0.4), ("radiator", "wall", 0.25)],
}
ROOM_FURNITURE_V3 = {room: ROOM_FURNITURE_V2[room] + ADDED_V3.get(room, []) for room in ROOM_FURNITURE_V2}

# Generator 4 (tiny-v4, default-v5): generator 3's rooms, and after their pieces windows on the walls that face
# outside ("outer"), ceiling fixtures, a staircase, kitchen islands and 17 more kinds of things (vlncl.scenes.catalogue_v4),
# none of them required. The big pieces come first, so the small ones fill what is left.
ADDED_V4: dict[str, list[tuple[str, str, float]]] = {
    "bedroom": [("window", "outer", 0.9), ("window", "outer", 0.3), ("ceiling_fan", "center", 0.35),
                ("dressing_table", "wall", 0.3), ("rocking_chair", "corner", 0.12), ("guitar", "corner", 0.12),
                ("bean_bag", "corner", 0.12), ("exercise_bike", "wall", 0.08)],
    "living_room": [("window", "outer", 0.95), ("window", "outer", 0.5), ("staircase", "wall", 0.35),
                    ("ceiling_fan", "center", 0.3), ("aquarium", "wall", 0.15), ("speaker", "corner", 0.3),
                    ("rocking_chair", "corner", 0.2), ("guitar", "corner", 0.15), ("bean_bag", "corner", 0.15),
                    ("sculpture", "corner", 0.15), ("floor_vase", "corner", 0.25)],
    "kitchen": [("window", "outer", 0.8), ("kitchen_island", "center", 0.45), ("cabinet", "wall", 0.35),
                ("wine_rack", "wall", 0.2)],
    "dining_room": [("window", "outer", 0.85), ("chandelier", "center", 0.6), ("cabinet", "wall", 0.2),
                    ("wine_rack", "wall", 0.25), ("floor_vase", "corner", 0.2)],
    "bathroom": [("window", "outer", 0.4)],
    "office": [("window", "outer", 0.85), ("whiteboard", "wall", 0.4), ("globe", "corner", 0.25),
               ("cabinet", "wall", 0.3), ("ceiling_fan", "center", 0.2), ("treadmill", "wall", 0.08),
               ("speaker", "corner", 0.15)],
    "laundry_room": [("window", "outer", 0.4), ("ironing_board", "wall", 0.5), ("cabinet", "wall", 0.4)],
    "hallway": [("window", "outer", 0.4), ("staircase", "wall", 0.5), ("umbrella_stand", "corner", 0.35),
                ("bicycle", "wall", 0.15), ("sculpture", "corner", 0.15), ("floor_vase", "corner", 0.2),
                ("chandelier", "center", 0.15)],
}
ROOM_FURNITURE_V4 = {room: ROOM_FURNITURE_V3[room] + ADDED_V4.get(room, []) for room in ROOM_FURNITURE_V3}

# What a complete room of each type holds (generator 2): scene.json categories, for the tests and checks.
REQUIRED_CATEGORIES: dict[str, tuple[str, ...]] = {
    "bedroom": ("bed",), "living_room": ("sofa",), "kitchen": ("fridge", "stove", "sink"),
    "dining_room": ("dining_table", "chair"), "bathroom": ("toilet", "sink"), "office": ("desk", "office_chair"),
    "laundry_room": ("washing_machine",), "hallway": ("picture",),
}


def catalogue_v2() -> dict[str, Callable[[np.random.Generator], Piece]]:
    """Generator 2's catalogue: generator 1's with the detailed builders of :mod:`.catalogue_v2`."""
    from .catalogue_v2 import REPLACED

    return {**CATALOGUE, **REPLACED}


def catalogue_v3() -> dict[str, Callable[[np.random.Generator], Piece]]:
    """Generator 3's catalogue: generator 2's and the new kinds of :mod:`.catalogue_v3`."""
    from .catalogue_v3 import CATALOGUE_V3

    return {**catalogue_v2(), **CATALOGUE_V3}


def catalogue_v4() -> dict[str, Callable[[np.random.Generator], Piece]]:
    """Generator 4's catalogue: generator 3's and the new kinds of :mod:`.catalogue_v4`."""
    from .catalogue_v4 import CATALOGUE_V4

    return {**catalogue_v3(), **CATALOGUE_V4}


def outer_sides(house: House, room: Room, eps: float = 1e-6) -> list[int]:
    """The wall sides of ``room`` (0 south, 1 north, 2 west, 3 east) that lie on the house's outline: they face outside."""
    x0, y0, x1, y1 = room.rect
    fx0, fy0, fx1, fy1 = house.footprint
    if fx1 - fx0 <= eps or fy1 - fy0 <= eps:  # no outline recorded: the union of the rooms' rectangles
        fx0, fy0 = min(r.rect[0] for r in house.rooms), min(r.rect[1] for r in house.rooms)
        fx1, fy1 = max(r.rect[2] for r in house.rooms), max(r.rect[3] for r in house.rooms)
    return [s for s, on in enumerate((abs(y0 - fy0) < eps, abs(y1 - fy1) < eps, abs(x0 - fx0) < eps, abs(x1 - fx1) < eps)) if on]


class NoFit(Exception):
    """A required piece found no place in its room: the floor plan must change."""


# --------------------------------------------------------------------------- placement


@dataclass
class Placed:
    """A piece placed in the world: centre of its footprint (x, y), yaw (multiple of 90 degrees)."""

    piece: Piece
    room: str
    x: float
    y: float
    yaw_deg: int
    wall: int | None = None  # index of the wall side it stands against
    required: bool = False  # generator 2: never thinned out on a retry

    def footprint(self) -> Polygon:
        w, d, _ = self.piece.size
        if self.yaw_deg % 180:
            w, d = d, w
        return sbox(self.x - w / 2, self.y - d / 2, self.x + w / 2, self.y + d / 2)

    def world_meshes(self) -> dict[str, MeshData]:
        """Each material group as one mesh in world coordinates."""
        T = trimesh.transformations.rotation_matrix(np.deg2rad(self.yaw_deg), [0, 0, 1])
        T[:2, 3] = [self.x, self.y]
        out = {}
        for key, parts in self.piece.parts.items():
            m = trimesh.util.concatenate(parts)
            m.apply_transform(T)
            out[key] = MeshData.from_trimesh(m)
        return out

    def bbox(self) -> tuple[list[float], list[float]]:
        x0, y0, x1, y1 = self.footprint().bounds
        return [x0, y0, self.piece.z0], [x1, y1, self.piece.size[2]]


# Wall sides of a room interior: 0 south (y0, faces +y), 1 north (y1, faces -y), 2 west (x0, faces +x), 3 east (x1, faces -x).
_SIDE_YAW = {0: 0, 1: 180, 2: -90, 3: 90}


def _door_keepout(house: House, room: Room) -> list[Polygon]:
    """Zones in front of each door of the room (1.0 m deep) that furniture must leave free."""
    x0, y0, x1, y1 = room.interior(house.wall_thickness)
    zones = []
    for d in house.doors:
        if room.id not in d.rooms:
            continue
        a, b = d.span[0] - 0.25, d.span[1] + 0.25
        if d.axis == "x":
            zones.append(sbox(a, d.line - 1.0, b, d.line + 1.0))
        else:
            zones.append(sbox(d.line - 1.0, a, d.line + 1.0, b))
    return zones


def _against_wall(side: int, t: float, interior, w, d, gap=0.02):
    """Centre and yaw of a w x d piece with its back on wall ``side`` at position t in [0, 1] along it."""
    x0, y0, x1, y1 = interior
    yaw = _SIDE_YAW[side]
    if side in (0, 1):
        x = x0 + w / 2 + t * (x1 - x0 - w)
        y = y0 + d / 2 + gap if side == 0 else y1 - d / 2 - gap
    else:
        y = y0 + w / 2 + t * (y1 - y0 - w)
        x = x0 + d / 2 + gap if side == 2 else x1 - d / 2 - gap
    return x, y, yaw


def _front_offset(p: Placed, dist: float) -> tuple[float, float]:
    """A point ``dist`` metres in front of a placed piece's front face."""
    yaw = np.deg2rad(p.yaw_deg)
    fx, fy = -np.sin(yaw), np.cos(yaw)  # local +y rotated by yaw
    reach = p.piece.size[1] / 2 + dist
    return p.x + fx * reach, p.y + fy * reach


def furnish_room(house: House, room: Room, rng: np.random.Generator, generator: int = 1) -> list[Placed]:
    """Place the furniture of one room.

    Generator 1 (tiny-v1, default-v1/v2) leaves out any piece that finds no valid spot. Generator 2
    marks the pieces of probability 1 as required: they get a systematic search of the room after the
    random tries, and raise :class:`NoFit` if that fails too, so that the caller changes the floor plan.
    It also keeps rounded positions inside the room, pulls the office chair clear of the desk's margin,
    and hangs wall decor.
    """
    interior = room.interior(house.wall_thickness)
    inner = sbox(*interior)
    keepout = _door_keepout(house, room)
    placed: list[Placed] = []
    anchors: dict[int, Placed | None] = {}
    table = {1: ROOM_FURNITURE, 2: ROOM_FURNITURE_V2, 3: ROOM_FURNITURE_V3}.get(generator, ROOM_FURNITURE_V4)
    catalogue = CATALOGUE if generator == 1 else catalogue_v2() if generator == 2 else catalogue_v3() if generator == 3 else catalogue_v4()
    outer = outer_sides(house, room) if generator >= 4 else []

    def overlaps(p: Placed, q: Placed) -> bool:
        if q.piece.walkable:
            return False
        if p.piece.mounted != q.piece.mounted:  # decor on a wall and a floor piece in front of it
            low, high = (q, p) if p.piece.mounted else (p, q)
            if low.piece.size[2] <= high.piece.z0:
                return False
        return p.footprint().buffer(0.05).intersects(q.footprint())

    def free(p: Placed) -> bool:
        fp = p.footprint()
        if not inner.buffer(1e-6).contains(fp):
            return False
        if p.piece.walkable:
            return not any(q.piece.walkable and fp.intersects(q.footprint()) for q in placed)
        if any(fp.intersects(z) for z in keepout):
            return False
        return not any(overlaps(p, q) for q in placed)

    def candidate(piece, kind, anchor, name, side, t, jitter, dist) -> Placed:
        w, d, _ = piece.size
        if kind in ("wall", "corner", "outer"):
            gap = 0.0 if piece.mounted else 0.02
            cand = Placed(piece, room.id, *_against_wall(side, t, interior, w, d, gap), wall=side)
        elif kind == "center":
            cx, cy = (interior[0] + interior[2]) / 2, (interior[1] + interior[3]) / 2
            yaw = 0 if (interior[2] - interior[0]) >= (interior[3] - interior[1]) else 90
            cand = Placed(piece, room.id, cx + jitter[0], cy + jitter[1], yaw)
        elif kind == "front":
            fx, fy = _front_offset(anchor, dist)
            yaw = anchor.yaw_deg if name == "coffee_table" else (anchor.yaw_deg + 180) % 360
            fx2, fy2 = fx + (-np.sin(np.deg2rad(anchor.yaw_deg))) * d / 2, fy + np.cos(np.deg2rad(anchor.yaw_deg)) * d / 2
            cand = Placed(piece, room.id, fx2, fy2, yaw)
        elif kind == "beside":
            side = anchor.wall
            along = np.array([1.0, 0.0]) if side in (0, 1) else np.array([0.0, 1.0])
            aw = anchor.piece.size[0]
            off = (aw / 2 + w / 2 + 0.05) * t
            back = np.array(_against_wall(side, 0.5, interior, w, d)[:2])
            pos = np.array([anchor.x, anchor.y]) * along + back * (1 - along) + along * off
            cand = Placed(piece, room.id, float(pos[0]), float(pos[1]), _SIDE_YAW[side], wall=side)
        elif kind == "opposite":
            side = {0: 1, 1: 0, 2: 3, 3: 2}[anchor.wall]
            x, y, yaw = _against_wall(side, 0.5, interior, w, d)
            if side in (0, 1):
                x = anchor.x + jitter[0]
            else:
                y = anchor.y + jitter[0]
            cand = Placed(piece, room.id, x, y, yaw, wall=side)
        else:
            raise ValueError(f"unknown placement rule {kind!r}")
        cand.x, cand.y = round(float(cand.x), 3), round(float(cand.y), 3)
        cand.yaw_deg = int(cand.yaw_deg) % 360
        if generator >= 2:  # rounding to the millimetre must not push a piece into the wall
            fw, fd = (w, d) if cand.yaw_deg % 180 == 0 else (d, w)
            cand.x = min(max(cand.x, np.ceil((interior[0] + fw / 2) * 1000) / 1000), np.floor((interior[2] - fw / 2) * 1000) / 1000)
            cand.y = min(max(cand.y, np.ceil((interior[1] + fd / 2) * 1000) / 1000), np.floor((interior[3] - fd / 2) * 1000) / 1000)
        return cand

    def systematic(piece, kind, anchor, name):
        """Every placement the rule allows, on a grid: the last resort of a required piece."""
        ts = np.linspace(0, 1, 11)
        if kind in ("wall", "corner"):
            order = [0.0, 1.0] + list(ts[1:-1]) if kind == "corner" else list(ts)
            for t in order:
                for side in range(4):
                    yield candidate(piece, kind, anchor, name, side, float(t), (0, 0), 0)
        elif kind == "center":
            x0, y0, x1, y1 = interior
            for dx in np.arange(0, (x1 - x0) / 2, 0.1):
                for dy in np.arange(0, (y1 - y0) / 2, 0.1):
                    for sx, sy in ((1, 1), (-1, 1), (1, -1), (-1, -1)):
                        yield candidate(piece, kind, anchor, name, 0, 0, (sx * dx, sy * dy), 0)
        elif kind == "front":
            for dist in np.arange(0.08, 0.6, 0.04):
                yield candidate(piece, kind, anchor, name, 0, 0, (0, 0), float(dist))

    for k, (name, rule, prob) in enumerate(table[room.type]):
        anchors[k] = None
        if rng.random() > prob:
            continue
        required = generator >= 2 and prob >= 1.0
        kind, _, ref = rule.partition(":")
        anchor = anchors.get(int(ref)) if ref else None
        if ref and anchor is None:
            continue
        if kind == "outer" and not outer:  # an inside room: no wall faces outside
            continue
        if kind == "around":
            chairs = _chairs_around(anchor, room, rng, free)
            if required and not chairs:
                raise NoFit(f"{room.id} ({room.type}): no {name} fits around the {anchor.piece.category}")
            for c in chairs:
                c.required = required
            placed += chairs
            continue
        piece = catalogue[name](rng)
        got = None
        for _ in range(40):
            side, t, jitter, dist = 0, 0.0, (0.0, 0.0), 0.0
            if kind in ("wall", "corner"):
                side = int(rng.integers(4))
                t = float(rng.choice([0.0, 1.0])) if kind == "corner" else float(rng.uniform(0, 1))
            elif kind == "outer":  # generator 4's windows: a wall that faces outside
                side = outer[int(rng.integers(len(outer)))]
                t = float(rng.uniform(0.15, 0.85))
            elif kind == "center":
                jitter = (rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3))
            elif kind == "front":
                if name == "coffee_table":
                    dist = rng.uniform(0.35, 0.55)
                else:
                    dist = 0.08 if generator >= 2 else 0.05  # the chair must clear free()'s 5 cm margin
            elif kind == "beside":
                t = float(rng.choice([-1, 1]))
            elif kind == "opposite":
                jitter = (rng.uniform(-0.2, 0.2), 0.0)
            cand = candidate(piece, kind, anchor, name, side, t, jitter, dist)
            if free(cand):
                got = cand
                break
        if got is None and required:
            got = next((c for c in systematic(piece, kind, anchor, name) if free(c)), None)
            if got is None:
                raise NoFit(f"{room.id} ({room.type}): the required {name} does not fit")
        if got is not None:
            got.required = required
            placed.append(got)
            anchors[k] = got
    return placed


def _chairs_around(table: Placed, room: Room, rng, free) -> list[Placed]:
    """Chairs on the two long sides of a table, facing it."""
    out = []
    w, d, _ = table.piece.size
    n_side = max(1, int(w // 0.6))
    long_x = table.yaw_deg % 180 == 0
    for s in (-1, 1):
        for k in range(n_side):
            along = -w / 2 + w * (k + 0.5) / n_side
            piece = chair(rng)
            off = d / 2 + 0.32  # chair centre: clear of the table edge by the 5 cm placement margin
            if long_x:
                x, y, yaw = table.x + along, table.y + s * off, 180 if s > 0 else 0
            else:
                x, y, yaw = table.x + s * off, table.y + along, 90 if s > 0 else 270
            c = Placed(piece, room.id, round(float(x), 3), round(float(y), 3), yaw)
            if free(c):
                out.append(c)
    return out
