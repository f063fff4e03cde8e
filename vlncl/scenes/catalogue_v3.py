"""Generator 3's new furniture: 17 more kinds of things, for a richer world to describe.

Generator 2 furnishes a house with 27 kinds of objects; people describing a route name many more
(R2R's instructions name mirrors, fireplaces, dressers, benches, clocks...). These builders add the
common ones that stand on the floor or hang on a wall, each from the parts it is recognised by:
a dresser's rows of drawers, a fireplace's mantel, dark firebox and hearth, a piano's keys, a
clock's face and hands, a radiator's fins. Same local frame as the other catalogues (footprint
centred on the origin, standing on z = 0, front towards +y); wall pieces are ``mounted``.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .catalogue_v2 import STEEL, _rot, _shade, frustum
from .furniture import BOOKS, CERAMIC, DARK, FABRIC, METAL, WHITE, WOOD, B, C, Piece, _legs, _pick

BRICK = [(0.55, 0.25, 0.18), (0.62, 0.34, 0.24), (0.72, 0.70, 0.66)]
WICKER = [(0.72, 0.58, 0.38), (0.60, 0.46, 0.30), (0.85, 0.80, 0.70)]


def _front_disc(r: float, t: float, x: float, y: float, z: float, sections: int = 24) -> trimesh.Trimesh:
    """A disc of radius r and thickness t facing +y, centred at (x, y, z)."""
    m = trimesh.creation.cylinder(radius=r, height=t, sections=sections)
    _rot(m, np.pi / 2, [1, 0, 0])
    m.apply_translation([x, y, z])
    return m


def side_table(rng):
    r, h, wood = float(rng.uniform(0.22, 0.3)), float(rng.uniform(0.5, 0.62)), _pick(rng, WOOD)
    p = Piece("side_table", (2 * r, 2 * r, h))
    p.add("top", C(r, 0.03, 0, 0, h - 0.03, 20), wood)
    p.add("stem", C(0.03, h - 0.03, 0, 0, 0.0, 10), _shade(wood, 0.7))
    p.add("stem", C(r * 0.6, 0.025, 0, 0, 0.0, 16), _shade(wood, 0.7))  # foot
    p.add("book", B(0.2, 0.14, 0.04, 0.02, -0.02, h), _pick(rng, BOOKS))
    return p


def ottoman(rng):
    w, d, h = float(rng.uniform(0.5, 0.8)), float(rng.uniform(0.45, 0.6)), 0.42
    cloth = _pick(rng, FABRIC)
    p = Piece("ottoman", (w, d, h))
    p.add("cushion", B(w, d, h - 0.08, 0, 0, 0.08), cloth)
    p.add("cushion", B(w - 0.06, d - 0.06, 0.04, 0, 0, h - 0.02), _shade(cloth, 1.12))  # padded top
    _legs(p, "legs", _pick(rng, WOOD), w, d, 0.08, t=0.04, inset=0.03)
    return p


def fireplace(rng):
    w, d, h = float(rng.uniform(1.3, 1.7)), 0.42, float(rng.uniform(1.1, 1.25))
    stone = _pick(rng, BRICK)
    p = Piece("fireplace", (w + 0.2, d + 0.25, h))
    p.add("surround", B(w, d, h - 0.08), stone)
    p.add("mantel", B(w + 0.2, d + 0.08, 0.08, 0, 0.02, h - 0.08), _pick(rng, WOOD))  # the shelf on top
    p.add("firebox", B(w * 0.55, 0.02, h * 0.5, 0, d / 2, 0.12), DARK)  # the opening
    p.add("hearth", B(w * 0.8, 0.25, 0.05, 0, d / 2 + 0.12), _shade(stone, 0.75))
    for k in range(3):  # logs in the firebox
        p.add("logs", B(w * 0.4, 0.06, 0.06, 0, d / 2 - 0.02, 0.14 + 0.065 * k), WOOD[4])
    return p


def dresser(rng):
    w, d, h, wood = float(rng.uniform(0.8, 1.4)), 0.48, float(rng.uniform(0.8, 1.0)), _pick(rng, WOOD)
    p = Piece("dresser", (w, d + 0.03, h))
    p.add("body", B(w, d, h - 0.1, 0, 0, 0.1), wood)
    p.add("body", B(w - 0.06, d - 0.06, 0.1), _shade(wood, 0.6))  # plinth
    rows, cols = (3, 2) if w >= 1.1 else (4, 1)
    dh, dw = (h - 0.16) / rows, (w - 0.06) / cols
    for i in range(rows):
        for j in range(cols):
            cx, z0 = -w / 2 + 0.03 + dw * (j + 0.5), 0.13 + dh * i
            p.add("drawer", B(dw - 0.03, 0.015, dh - 0.03, cx, d / 2 + 0.005, z0), _shade(wood, 1.1))
            p.add("metal", B(0.1, 0.02, 0.02, cx, d / 2 + 0.02, z0 + dh / 2 - 0.02), METAL)  # pulls
    return p


def mirror(rng):
    w, h = float(rng.uniform(0.45, 0.8)), float(rng.uniform(0.6, 1.0))
    lift = float(rng.uniform(1.05, 1.2))
    p = Piece("mirror", (w, 0.03, lift + h), mounted=True, z0=lift)
    p.add("frame", B(w, 0.02, h, 0, -0.005, lift), _pick(rng, [DARK, WOOD[0], WOOD[2], (0.78, 0.66, 0.3)]))
    p.add("glass", B(w - 0.07, 0.01, h - 0.07, 0, 0.01, lift + 0.035), (0.78, 0.84, 0.88))
    p.specular["glass"] = 0.9
    return p


def dishwasher(rng):
    col = _pick(rng, [WHITE, STEEL, STEEL])
    p = Piece("dishwasher", (0.6, 0.62, 0.86))
    p.add("body", B(0.6, 0.58, 0.86), col)
    p.add("panel", B(0.6, 0.015, 0.1, 0, 0.295, 0.75), _shade(col, 0.8))  # control strip
    p.add("handle", B(0.4, 0.03, 0.025, 0, 0.305, 0.7), DARK)
    p.add("trim", B(0.6, 0.01, 0.08, 0, 0.292), DARK)  # kick plate
    if col == STEEL:
        p.specular["body"] = 0.6
    return p


def trash_can(rng):
    r, h = float(rng.uniform(0.14, 0.2)), float(rng.uniform(0.5, 0.7))
    col = _pick(rng, [STEEL, WHITE, DARK, (0.2, 0.45, 0.3)])
    p = Piece("trash_can", (2 * r + 0.02, 2 * r + 0.06, h + 0.03))
    p.add("bin", C(r, h, 0, 0, 0.0, 20), col)
    p.add("lid", C(r + 0.01, 0.03, 0, 0, h, 20), _shade(col, 0.8))
    p.add("pedal", B(0.1, 0.06, 0.02, 0, r + 0.02, 0.02), DARK)
    return p


def sideboard(rng):
    w, d, h, wood = float(rng.uniform(1.4, 1.9)), 0.45, float(rng.uniform(0.8, 0.9)), _pick(rng, WOOD)
    p = Piece("sideboard", (w, d + 0.03, h + 0.3))
    p.add("body", B(w, d, h - 0.15, 0, 0, 0.15), wood)
    _legs(p, "legs", _shade(wood, 0.6), w, d, 0.15, t=0.04, inset=0.03)
    n = 3 if w >= 1.6 else 2
    dw = (w - 0.04) / n
    for k in range(n):
        cx = -w / 2 + 0.02 + dw * (k + 0.5)
        p.add("door", B(dw - 0.02, 0.015, h - 0.22, cx, d / 2 + 0.005, 0.18), _shade(wood, 1.1))
        p.add("metal", B(0.02, 0.02, 0.1, cx + dw / 2 - 0.06, d / 2 + 0.02, 0.5), METAL)
    vase, bowl = frustum(0.06, 0.05, 0.22, h, 12), frustum(0.05, 0.14, 0.08, h, 16)  # a vase and a bowl on top
    vase.apply_translation([-w / 3, 0, 0])
    bowl.apply_translation([w / 4, 0, 0])
    p.add("vase", vase, CERAMIC)
    p.add("bowl", bowl, _pick(rng, [(0.2, 0.35, 0.6), (0.75, 0.45, 0.2), CERAMIC]))
    return p


def towel_rail(rng):
    w, lift = float(rng.uniform(0.5, 0.7)), float(rng.uniform(0.9, 1.1))
    p = Piece("towel_rail", (w, 0.1, lift + 0.62), mounted=True, z0=lift)
    for s in (-1, 1):
        p.add("chrome", B(0.03, 0.08, 0.03, s * w / 2 * 0.9, 0.0, lift + 0.55), STEEL)
    p.add("chrome", B(w, 0.025, 0.025, 0, 0.03, lift + 0.55), STEEL)
    towel = _pick(rng, [WHITE, (0.3, 0.45, 0.7), (0.85, 0.55, 0.6), (0.45, 0.6, 0.4), (0.9, 0.8, 0.5)])
    p.add("towel", B(w * 0.7, 0.04, 0.55, 0, 0.03, lift + 0.02), towel)  # hanging over the bar
    p.specular["chrome"] = 0.6
    return p


def laundry_basket(rng):
    r0, r1, h = 0.2, 0.24, float(rng.uniform(0.45, 0.6))
    wicker = _pick(rng, WICKER)
    p = Piece("laundry_basket", (2 * r1, 2 * r1, h + 0.08))
    p.add("basket", frustum(r0, r1, h, 0.0, 20), wicker)
    for k in range(4):  # woven bands
        z = 0.08 + k * (h - 0.12) / 3
        rr = r0 + (r1 - r0) * z / h + 0.006
        p.add("bands", frustum(rr, rr, 0.03, z, 20), _shade(wicker, 0.75))
    p.add("clothes", B(0.3, 0.25, 0.12, 0.0, 0.0, h - 0.04), _pick(rng, FABRIC))
    return p


def dryer(rng):
    p = Piece("dryer", (0.6, 0.66, 0.85))
    col = _pick(rng, [WHITE, (0.82, 0.83, 0.85), (0.3, 0.32, 0.36)])
    p.add("body", B(0.6, 0.58, 0.85), col)
    p.add("panel", B(0.6, 0.012, 0.12, 0, 0.295, 0.72), _shade(col, 0.85))
    for k in range(3):  # buttons
        p.add("button", B(0.04, 0.01, 0.03, 0.05 + 0.07 * k, 0.302, 0.76), DARK)
    p.add("porthole", _front_disc(0.21, 0.03, 0, 0.305, 0.4, 28), _shade(col, 0.9))  # an opaque door, unlike a washer's glass
    p.add("handle", B(0.04, 0.03, 0.14, 0.17, 0.325, 0.33), DARK)
    p.add("vent", B(0.4, 0.01, 0.04, 0, 0.292, 0.06), _shade(col, 0.6))  # lint vent grille
    return p


def filing_cabinet(rng):
    w, d, n = 0.47, 0.62, int(rng.integers(2, 5))
    h = 0.36 * n + 0.04
    col = _pick(rng, [(0.55, 0.57, 0.6), (0.25, 0.27, 0.3), (0.85, 0.85, 0.82), (0.3, 0.4, 0.55)])
    p = Piece("filing_cabinet", (w, d + 0.04, h))
    p.add("body", B(w, d, h), col)
    for k in range(n):
        z0 = 0.03 + 0.36 * k
        p.add("drawer", B(w - 0.04, 0.015, 0.33, 0, d / 2 + 0.005, z0), _shade(col, 1.08))
        p.add("metal", B(0.16, 0.03, 0.025, 0, d / 2 + 0.02, z0 + 0.24), STEEL)  # drawer handle
        p.add("label", B(0.08, 0.01, 0.04, 0, d / 2 + 0.016, z0 + 0.27), WHITE)
    return p


def bench(rng):
    w, d, wood = float(rng.uniform(0.9, 1.4)), 0.38, _pick(rng, WOOD)
    p = Piece("bench", (w, d, 0.47))
    p.add("seat", B(w, d, 0.05, z0=0.42), wood)
    for s in (-1, 1):  # slab ends, and a shelf for shoes
        p.add("seat", B(0.05, d - 0.04, 0.42, s * (w / 2 - 0.05)), _shade(wood, 0.85))
    p.add("shelf", B(w - 0.12, d - 0.06, 0.03, z0=0.12), _shade(wood, 0.85))
    if rng.random() < 0.6:
        p.add("cushion", B(w * 0.6, d - 0.06, 0.05, -w * 0.15, 0, 0.47), _pick(rng, FABRIC))
    return p


def shoe_rack(rng):
    w, d, wood = float(rng.uniform(0.6, 1.0)), 0.3, _pick(rng, WOOD + [DARK, WHITE])
    p = Piece("shoe_rack", (w, d, 0.5))
    for s in (-1, 1):
        p.add("frame", B(0.03, d, 0.5, s * (w / 2 - 0.015)), wood)
    for z in (0.05, 0.25, 0.47):
        p.add("frame", B(w, d, 0.025, z0=z), wood)
    for row, z in enumerate((0.075, 0.275)):  # pairs of shoes
        for k in range(int(w // 0.25)):
            x = -w / 2 + 0.14 + 0.25 * k
            col = _pick(rng, [DARK, (0.45, 0.28, 0.15), WHITE, (0.6, 0.15, 0.15), (0.2, 0.3, 0.55)])
            for dx in (-0.045, 0.045):
                p.add(f"shoes{row}{k}", B(0.08, 0.24, 0.09, x + dx, 0, z), col)
    return p


def wall_clock(rng):
    r, lift = float(rng.uniform(0.15, 0.22)), float(rng.uniform(1.75, 1.9))
    p = Piece("wall_clock", (2 * r + 0.02, 0.05, lift + 2 * r + 0.02), mounted=True, z0=lift)
    zc = lift + r + 0.01
    p.add("rim", _front_disc(r + 0.01, 0.04, 0, 0.0, zc, 28), _pick(rng, [DARK, WOOD[2], (0.75, 0.2, 0.15), STEEL]))
    p.add("face", _front_disc(r - 0.01, 0.01, 0, 0.022, zc, 28), _pick(rng, [WHITE, (0.95, 0.92, 0.8)]))
    for k in range(12):  # hour marks
        a = 2 * np.pi * k / 12
        p.add("hands", B(0.012, 0.006, 0.03, (r - 0.035) * np.sin(a), 0.028, zc + (r - 0.035) * np.cos(a) - 0.015), DARK)
    ah, am = float(rng.uniform(0, 2 * np.pi)), float(rng.uniform(0, 2 * np.pi))
    for length, a in ((r * 0.5, ah), (r * 0.8, am)):  # hour and minute hands
        hand = B(0.014, 0.006, length, 0, 0.03, zc)
        _rot(hand, -a, [0, 1, 0], about=(0, 0.03, zc))
        p.add("hands", hand, DARK)
    return p


def radiator(rng):
    w, h = float(rng.uniform(0.6, 1.1)), float(rng.uniform(0.5, 0.65))
    col = _pick(rng, [WHITE, WHITE, (0.85, 0.85, 0.82), (0.3, 0.32, 0.35)])
    p = Piece("radiator", (w, 0.12, h + 0.12))
    n = int(w / 0.06)
    for k in range(n):  # vertical fins
        p.add("fins", B(0.04, 0.1, h, -w / 2 + 0.03 + k * (w - 0.06) / max(1, n - 1), 0, 0.12), col)
    for z in (0.14, 0.1 + h - 0.04):
        p.add("fins", B(w, 0.05, 0.04, 0, 0, z), _shade(col, 0.92))
    p.add("valve", C(0.025, 0.07, -w / 2 - 0.0, 0.0, 0.05, 10), STEEL)
    return p


def piano(rng):
    w, h = 1.48, float(rng.uniform(1.15, 1.3))
    col = _pick(rng, [DARK, DARK, WOOD[2], WOOD[4]])
    p = Piece("piano", (w, 0.95, h))  # back at y = -0.475: the case, the keybed, then the stool
    p.add("body", B(w, 0.35, h, 0, -0.3), col)  # the upright case
    p.add("body", B(w, 0.3, 0.1, 0, 0.025, 0.62), col)  # keybed
    for s in (-1, 1):
        p.add("body", B(0.06, 0.3, 0.72, s * (w / 2 - 0.03), 0.025), col)  # cheek blocks
    p.add("keys", B(w - 0.16, 0.16, 0.02, 0, 0.095, 0.72), WHITE)
    for k in range(36):  # black keys, in groups of 2 and 3
        if k % 7 in (2, 6):
            continue
        x = -w / 2 + 0.1 + k * (w - 0.2) / 36
        p.add("black_keys", B(0.012, 0.09, 0.02, x, 0.06, 0.735), DARK)
    p.add("music", B(0.5, 0.02, 0.3, 0, -0.115, 0.76), (0.95, 0.93, 0.86))  # sheet music on its stand
    p.add("stool", B(0.55, 0.3, 0.5, 0, 0.325), col)  # the piano stool
    p.specular["body"] = 0.5
    return p


def _fitted(build):
    """``build`` whose piece is moved so its footprint is centred and its size is its meshes' bounds.

    The placement code keeps a piece's footprint clear; parts that stick out of the nominal size (a
    mantel, a hearth, a bin's pedal) would reach into walls and other pieces otherwise.
    """

    def fitted(rng):
        p = build(rng)
        lo, hi = trimesh.util.concatenate([m for ms in p.parts.values() for m in ms]).bounds
        shift = [-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, 0.0]
        for ms in p.parts.values():
            for m in ms:
                m.apply_translation(shift)
        p.size = (float(hi[0] - lo[0]), float(hi[1] - lo[1]), float(hi[2]))
        return p

    fitted.__name__ = build.__name__
    return fitted


CATALOGUE_V3 = {f.__name__: _fitted(f) for f in [
    side_table, ottoman, fireplace, dresser, mirror, dishwasher, trash_can, sideboard, towel_rail, laundry_basket,
    dryer, filing_cabinet, bench, shoe_rack, wall_clock, radiator, piano,
]}
NEW_CATEGORIES = tuple(CATALOGUE_V3)
