"""Generator 2's furniture: pieces built with the parts that make them recognisable.

Generator 1's pieces (:mod:`vlncl.scenes.furniture`) are a few plain boxes each; an ImageNet CNN
names hardly any of them. These builders replace them for the sets of generator 2 (``tiny-v2``,
``default-v3``) with the parts a person and a CNN recognise a piece by: a bed's pillows, duvet and
posts; a fridge's two doors and bar handles; a stove's knobs, grates and oven window; a plant's
leaf blades; a rug's border and medallion; a lit lampshade; a television showing a picture. Same
local frame and size conventions as generator 1 (footprint centred on the origin, standing on
z = 0, front towards +y), so placement is unchanged.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .furniture import (
    CERAMIC, DARK, FABRIC, METAL, PLANT, WHITE, WOOD, B, C, Piece, S, _legs, _pick, bookshelf, tub_shell,
)

GLASS = (0.55, 0.62, 0.66)
STEEL = (0.74, 0.75, 0.77)


def _rot(m: trimesh.Trimesh, angle: float, axis, about=(0.0, 0.0, 0.0)) -> trimesh.Trimesh:
    m.apply_transform(trimesh.transformations.rotation_matrix(angle, axis, about))
    return m


def frustum(r0: float, r1: float, h: float, z0: float = 0.0, sections: int = 20) -> trimesh.Trimesh:
    """A closed truncated cone: radius r0 at z0, r1 at z0 + h."""
    a = np.linspace(0, 2 * np.pi, sections, endpoint=False)
    ring = np.stack([np.cos(a), np.sin(a)], 1)
    v = np.concatenate([np.c_[ring * r0, np.full(sections, z0)], np.c_[ring * r1, np.full(sections, z0 + h)],
                        [[0, 0, z0], [0, 0, z0 + h]]])
    f = []
    for i in range(sections):
        j = (i + 1) % sections
        f += [[i, j, sections + j], [i, sections + j, sections + i]]  # side
        f += [[2 * sections, j, i], [2 * sections + 1, sections + i, sections + j]]  # bottom, top caps
    return trimesh.Trimesh(v, np.array(f), process=False)


def leaf_blade(length: float, width: float, thickness: float = 0.012) -> trimesh.Trimesh:
    """A flat, pointed leaf along +z: a diamond prism of 12 triangles (widest at 40% of its length)."""
    outline = np.array([[0, 0], [width / 2, 0.4 * length], [0, length], [-width / 2, 0.4 * length]])
    v = np.concatenate([np.c_[outline[:, 0], np.full(4, -thickness / 2), outline[:, 1]],
                        np.c_[outline[:, 0], np.full(4, thickness / 2), outline[:, 1]]])
    f = [[0, 1, 2], [0, 2, 3], [4, 6, 5], [4, 7, 6]]
    for i in range(4):
        j = (i + 1) % 4
        f += [[i, 4 + j, j], [i, 4 + i, 4 + j]]
    return trimesh.Trimesh(v, np.array(f), process=False)


def _shade(rgb, k: float):
    return tuple(min(1.0, max(0.0, c * k)) for c in rgb)


def bed(rng):
    w = _pick(rng, [0.95, 1.4, 1.6, 1.8])
    d, wood, cloth = 2.05, _pick(rng, WOOD), _pick(rng, FABRIC)
    posts = rng.random() < 0.6  # a four-poster (canopy) frame on 60% of the beds
    h = 2.0 if posts else 1.05
    p = Piece("bed", (w + 0.06, d + 0.1, h))
    p.add("frame", B(w, d, 0.12, 0, 0.03, 0.18), wood)  # side rails
    _legs(p, "frame", wood, w, d, 0.2, t=0.07, inset=0.0)
    p.add("frame", B(w + 0.04, 0.07, 1.05, 0, -d / 2 - 0.005), wood)  # headboard
    p.add("frame", B(w + 0.04, 0.06, 0.45, 0, d / 2 + 0.02), wood)  # footboard
    if posts:  # turned posts in a dark wood, with finials, joined by canopy rails
        post = _pick(rng, [WOOD[2], WOOD[4], (0.3, 0.2, 0.13)])
        for sx in (-1, 1):
            for sy in (-1, 1):
                x, y = sx * (w / 2 - 0.005), sy * d / 2 + 0.01
                p.add("post", C(0.035, h - 0.04, x, y, 0.0, 8), post)
                p.add("post", C(0.05, 0.06, x, y, 0.35, 8), post)
                p.add("post", C(0.045, 0.07, x, y, h - 0.05, 8), post)  # finial
        for sy in (-1, 1):
            p.add("post", B(w, 0.05, 0.06, 0, sy * d / 2 + 0.01, h - 0.1), post)
        for sx in (-1, 1):
            p.add("post", B(0.05, d, 0.06, sx * (w / 2 - 0.005), 0.01, h - 0.1), post)
    p.add("sheet", B(w - 0.06, d - 0.1, 0.2, 0, 0.04, 0.3), WHITE)  # mattress
    # The duvet: over the lower two thirds, hanging over the sides, with its top folded back.
    dd = d * 0.68
    p.add("duvet", B(w + 0.0, dd, 0.08, 0, d / 2 - dd / 2 - 0.02, 0.47), cloth)
    for sx in (-1, 1):
        p.add("duvet", B(0.03, dd, 0.28, sx * (w / 2 - 0.005), d / 2 - dd / 2 - 0.02, 0.25), cloth)
    p.add("fold", B(w - 0.02, 0.16, 0.1, 0, d / 2 - dd - 0.05, 0.47), _shade(cloth, 1.35))
    if rng.random() < 0.6:  # a patchwork quilt: small squares of four colours over the top and down the sides
        colours = [_shade(cloth, 1.3), _pick(rng, FABRIC), WHITE, _pick(rng, FABRIC + [(0.85, 0.75, 0.4)])]
        size = float(rng.uniform(0.2, 0.26))
        n_x, n_y = max(4, int(w / size)), max(5, int(dd / size))
        for i in range(n_x):
            for j in range(n_y):
                k = int(rng.integers(len(colours)))
                p.add(f"patch{k}", B(w / n_x - 0.008, dd / n_y - 0.008, 0.004, -w / 2 + w * (i + 0.5) / n_x,
                                     d / 2 - 0.02 - dd + dd * (j + 0.5) / n_y, 0.55), colours[k])
        for sx in (-1, 1):
            for j in range(n_y):
                k = int(rng.integers(len(colours)))
                p.add(f"patch{k}", B(0.004, dd / n_y - 0.008, 0.26, sx * (w / 2 + 0.012),
                                     d / 2 - 0.02 - dd + dd * (j + 0.5) / n_y, 0.27), colours[k])
    pillows = 1 if w < 1.2 else 2
    for k in range(pillows):
        cx = 0 if pillows == 1 else (k - 0.5) * w / 2
        pw = min(0.62, w / pillows - 0.12)
        pil = trimesh.creation.capsule(height=pw - 0.14, radius=0.07, count=[6, 6])
        _rot(pil, np.pi / 2, [0, 1, 0])
        pil.apply_scale([1.0, 2.2, 1.0])
        pil.apply_translation([cx, -d / 2 + 0.26, 0.57])
        p.add("pillow", pil, WHITE)
    return p


def wardrobe(rng):
    w, d, h, wood = rng.uniform(1.0, 1.6), 0.6, rng.uniform(1.9, 2.2), _pick(rng, WOOD)
    p = Piece("wardrobe", (w + 0.04, d + 0.03, h + 0.06))
    p.add("body", B(w, d, h - 0.08, 0, 0, 0.08), wood)
    p.add("trim", B(w - 0.04, d - 0.04, 0.08), _shade(wood, 0.6))  # plinth
    p.add("body", B(w + 0.04, d + 0.03, 0.06, 0, 0.0, h), _shade(wood, 0.85))  # crown
    n = 2 if w < 1.3 else 3
    dw = (w - 0.02) / n
    for k in range(n):
        cx = -w / 2 + 0.01 + dw * (k + 0.5)
        p.add("door", B(dw - 0.012, 0.02, h - 0.14, cx, d / 2 + 0.005, 0.1), _shade(wood, 1.08))
        for z0, zh in ((0.16, (h - 0.3) * 0.55), (0.22 + (h - 0.3) * 0.55, (h - 0.3) * 0.4)):  # door panels
            p.add("panel", B(dw - 0.12, 0.012, zh, cx, d / 2 + 0.018, z0), _shade(wood, 0.92))
        hx = cx + (dw / 2 - 0.06) * (1 if k % 2 == 0 else -1)
        p.add("metal", B(0.02, 0.035, 0.22, hx, d / 2 + 0.03, h * 0.47), METAL)
    return p


def sofa(rng, seats=None):
    seats = seats or int(rng.integers(2, 4))
    arm = 0.22
    w, d, cloth = 0.72 * seats + 2 * arm, rng.uniform(0.88, 0.96), _pick(rng, FABRIC)
    foot = _pick(rng, [DARK, WOOD[0]])
    p = Piece("sofa" if seats > 1 else "armchair", (w, d, 0.88))
    dark, light = _shade(cloth, 0.82), _shade(cloth, 1.18)
    p.add("base", B(w - 2 * arm, d - 0.1, 0.22, 0, 0.03, 0.1), dark)
    p.add("base", B(w, 0.22, 0.62, 0, -d / 2 + 0.11, 0.26), cloth)  # back frame
    for s in (-1, 1):
        p.add("base", B(arm, d, 0.42, s * (w / 2 - arm / 2), 0, 0.1), cloth)  # arms
        roll = trimesh.creation.cylinder(radius=arm / 2, height=d, sections=12)
        _rot(roll, np.pi / 2, [1, 0, 0])
        roll.apply_translation([s * (w / 2 - arm / 2), 0, 0.52])
        p.add("base", roll, cloth)
        for sy in (-1, 1):
            p.add("feet", C(0.025, 0.1, s * (w / 2 - 0.06), sy * (d / 2 - 0.06), 0.0, 8), foot)
    inner = w - 2 * arm
    for k in range(seats):
        cx = -inner / 2 + inner * (k + 0.5) / seats
        p.add("cushion", B(inner / seats - 0.025, d - 0.3, 0.14, cx, 0.1, 0.32), light)  # seat cushions
        back = B(inner / seats - 0.03, 0.16, 0.42, cx, -d / 2 + 0.28, 0.45)
        _rot(back, -0.18, [1, 0, 0], [cx, -d / 2 + 0.28, 0.45])
        p.add("cushion", back, light)  # back cushions, leaning back
    for s in (-1, 1):  # throw pillows in the corners
        pil = B(0.36, 0.12, 0.34, s * (inner / 2 - 0.2), -d / 2 + 0.42, 0.46)
        _rot(pil, -0.3, [1, 0, 0], [s * (inner / 2 - 0.2), -d / 2 + 0.42, 0.46])
        _rot(pil, s * 0.35, [0, 0, 1], [s * (inner / 2 - 0.2), -d / 2 + 0.42, 0.46])
        p.add("pillow", pil, _pick(rng, [WHITE, *FABRIC]))
    return p


def armchair(rng):
    return sofa(rng, seats=1)


def tv_stand(rng):
    w, wood = rng.uniform(1.3, 1.9), _pick(rng, WOOD)
    p = Piece("tv_stand", (w, 0.45, 1.35))
    p.add("body", B(w, 0.45, 0.48, 0, 0, 0.06), wood)
    _legs(p, "body", _shade(wood, 0.6), w, 0.45, 0.06, t=0.05, inset=0.03)
    for k in range(2):  # two cabinet doors and an open shelf with a box in the middle
        cx = (k - 0.5) * w * 0.66
        p.add("door", B(w * 0.3, 0.015, 0.36, cx, 0.23, 0.12), _shade(wood, 1.1))
        p.add("metal", B(0.1, 0.02, 0.015, cx, 0.245, 0.42), METAL)
    p.add("trim", B(w * 0.3, 0.02, 0.36, 0, 0.215, 0.12), DARK)
    p.add("trim", B(0.3, 0.3, 0.06, 0, 0.02, 0.2), (0.15, 0.15, 0.17))  # a player on the shelf
    tv_w = min(w - 0.1, rng.uniform(1.0, 1.4))
    tv_h = tv_w * 0.58
    p.add("tv", B(tv_w, 0.05, tv_h, 0, -0.08, 0.68), DARK)  # bezel and body
    p.add("tv", B(0.35, 0.22, 0.02, 0, -0.05, 0.54), DARK)  # foot
    p.add("tv", B(0.06, 0.04, 0.14, 0, -0.1, 0.55), DARK)  # neck
    # The screen shows a picture: a sky, a horizon and a few shapes, lit from within.
    sw, sh = tv_w - 0.05, tv_h - 0.05
    y = -0.08 + 0.026
    p.add("screen", B(sw, 0.002, sh * 0.55, 0, y, 0.705 + sh * 0.45), _pick(rng, [(0.35, 0.6, 0.9), (0.9, 0.55, 0.3)]))
    p.add("screen_lo", B(sw, 0.002, sh * 0.45, 0, y, 0.705), _pick(rng, [(0.25, 0.55, 0.25), (0.2, 0.35, 0.6)]))
    for _ in range(3):
        bw, bh = float(rng.uniform(0.08, 0.25)) * sw, float(rng.uniform(0.15, 0.45)) * sh
        cx = float(rng.uniform(-1, 1)) * (sw - bw) / 2
        p.add("screen_fg", B(bw, 0.002, bh, cx, y + 0.002, 0.705 + float(rng.uniform(0.05, 0.4)) * sh), _pick(rng, FABRIC))
    for k in ("screen", "screen_lo", "screen_fg"):
        p.emission[k] = 0.6
    return p


def fridge(rng):
    w, h = rng.uniform(0.66, 0.84), rng.uniform(1.75, 1.95)
    col = _pick(rng, [WHITE, STEEL, STEEL, (0.2, 0.2, 0.22)])
    p = Piece("fridge", (w, 0.74, h))
    p.add("body", B(w, 0.66, h - 0.08, 0, -0.03, 0.08), _shade(col, 0.88))
    p.add("kick", B(w - 0.04, 0.6, 0.08, 0, -0.03), (0.12, 0.12, 0.13))
    p.add("kick", B(w * 0.7, 0.01, 0.04, 0, 0.27, 0.02), (0.05, 0.05, 0.05))  # the grille slot
    bottom_freezer = rng.random() < 0.5
    split = h * (0.36 if bottom_freezer else rng.uniform(0.62, 0.68))
    doors = ((0.08, split - 0.012), (split + 0.012, h))
    handle = (0.85, 0.85, 0.87) if col == WHITE else (0.3, 0.3, 0.32) if col == STEEL else STEEL
    for z0, z1 in doors:  # two doors, a dark gap between them, bar handles on stand-offs
        p.add("door", B(w - 0.012, 0.05, z1 - z0, 0, 0.325, z0), col)
        long = (z1 - z0) > 0.8
        lo, hi = (z0 + 0.2 * (z1 - z0), z0 + 0.8 * (z1 - z0)) if long else (z1 - 0.38, z1 - 0.06)
        if bottom_freezer and not long:
            lo, hi = z1 - 0.12, z1 - 0.06  # the freezer drawer: a horizontal bar
            bar = C(0.015, w - 0.2, 0, 0, 0, 10)
            _rot(bar, np.pi / 2, [0, 1, 0])
            bar.apply_translation([-(w - 0.2) / 2, 0.41, (lo + hi) / 2])
            p.add("handle", bar, handle)
        else:
            p.add("handle", C(0.016, hi - lo, w / 2 - 0.07, 0.41, lo, 10), handle)
        for z in ((lo + hi) / 2 - 0.02, ) if bottom_freezer and not long else (lo + 0.02, hi - 0.04):
            x = w / 2 - 0.07 if not (bottom_freezer and not long) else 0.0
            p.add("handle", B(0.025, 0.04, 0.025, x, 0.37, z), handle)
    p.add("gap", B(w - 0.012, 0.04, 0.024, 0, 0.32, split - 0.012), (0.04, 0.04, 0.04))
    upper = doors[1] if not bottom_freezer else doors[1]
    note = _pick(rng, [(0.95, 0.9, 0.4), (0.4, 0.6, 0.9), (0.9, 0.45, 0.4)])
    if col == WHITE or rng.random() < 0.4:  # magnets and notes on the door
        for _ in range(int(rng.integers(3, 7))):
            nw, nh = float(rng.uniform(0.06, 0.14)), float(rng.uniform(0.06, 0.16))
            x = float(rng.uniform(-w / 2 + 0.06, w / 2 - 0.16))
            z = float(rng.uniform(upper[0] + 0.1, min(upper[1] - 0.2, upper[0] + 0.9)))
            p.add("note", B(nw, 0.004, nh, x, 0.352, z), note)
    elif rng.random() < 0.7:  # a water and ice dispenser
        zc = split + 0.45 if not bottom_freezer else h * 0.55
        p.add("dispenser", B(0.2, 0.012, 0.3, -w / 4, 0.352, zc), (0.15, 0.15, 0.17))
        p.add("display", B(0.12, 0.004, 0.04, -w / 4, 0.359, zc + 0.24), (0.3, 0.6, 0.9))
        p.emission["display"] = 0.6
    for key in ("door", "body"):
        p.specular[key] = 0.6
    return p


def stove(rng):
    w = _pick(rng, [0.6, 0.76])
    col = _pick(rng, [WHITE, STEEL])
    p = Piece("stove", (w, 0.66, 1.1))
    p.add("body", B(w, 0.6, 0.9), col)
    p.add("top", B(w, 0.6, 0.03, z0=0.9), (0.06, 0.06, 0.07))  # glass-black hob
    p.add("body", B(w, 0.06, 0.2, 0, -0.27, 0.9), col)  # back panel
    for k in range(4):  # knobs on the back panel
        x = -w / 2 + w * (k + 0.5) / 5
        knob = C(0.022, 0.025, x, 0, 0, 8)
        _rot(knob, np.pi / 2, [1, 0, 0])
        knob.apply_translation([0, -0.24, 1.0])
        p.add("knob", knob, DARK)
    p.add("display", B(0.1, 0.01, 0.05, w / 2 - 0.12, -0.239, 0.975), (0.1, 0.25, 0.3))  # clock
    for sx in (-1, 1):
        for sy in (-1, 1):
            x, y, r = sx * w / 4, sy * 0.13 + 0.02, 0.085 if sx * sy > 0 else 0.065
            p.add("burner", C(r, 0.008, x, y, 0.93, 14), (0.3, 0.3, 0.32))  # burner ring
            p.add("cap", C(r * 0.45, 0.012, x, y, 0.935, 10), (0.5, 0.5, 0.52))
            for a in (0.0, np.pi / 2):  # the pan grate: two crossed bars
                bar = B(2 * r + 0.04, 0.015, 0.015, 0, 0, 0.0)
                _rot(bar, a, [0, 0, 1])
                bar.apply_translation([x, y, 0.942])
                p.add("grate", bar, (0.12, 0.12, 0.13))
    # The oven door: a frame, a dark window, a bar handle; a drawer below.
    p.add("door", B(w - 0.04, 0.02, 0.56, 0, 0.305, 0.2), _shade(col, 0.95))
    p.add("window", B(w * 0.68, 0.01, 0.3, 0, 0.318, 0.3), (0.08, 0.08, 0.09))
    p.add("handle", C(0.014, w - 0.16, 0, 0, 0, 10), STEEL)
    _rot(p.parts["handle"][-1], np.pi / 2, [0, 1, 0])
    p.parts["handle"][-1].apply_translation([-(w - 0.16) / 2, 0.35, 0.72])
    p.add("trim", B(w - 0.04, 0.02, 0.13, 0, 0.305, 0.04), _shade(col, 0.8))
    return p


def plant(rng):
    r, h = rng.uniform(0.13, 0.2), rng.uniform(0.7, 1.4)
    p = Piece("plant", (2 * r + 0.5, 2 * r + 0.5, h))
    pot_h = rng.uniform(0.25, 0.38)
    p.add("pot", frustum(r * 0.85, r * 1.25, pot_h), _pick(rng,  # tapered, the wide end up
                                                             [(0.72, 0.38, 0.24), CERAMIC, (0.2, 0.22, 0.25), (0.55, 0.6, 0.65)]))
    p.add("rim", C(r * 1.27, 0.03, 0, 0, pot_h - 0.03, 20), _pick(rng, [(0.62, 0.32, 0.2), CERAMIC]))
    p.add("soil", C(r * 1.15, 0.01, 0, 0, pot_h - 0.035, 16), (0.25, 0.17, 0.11))
    greens = [PLANT[int(rng.integers(len(PLANT)))], _shade(PLANT[int(rng.integers(len(PLANT)))], 1.25)]
    n = int(rng.integers(14, 22))
    for k in range(n):  # leaf blades fanning out from the soil: long, thin, arching upwards
        yaw = 2 * np.pi * k / n + rng.uniform(-0.2, 0.2)
        tilt = rng.uniform(0.25, 0.9)
        length = rng.uniform(0.45, 1.0) * (h - pot_h)
        blade = leaf_blade(length, rng.uniform(0.07, 0.11))
        _rot(blade, tilt, [1, 0, 0])
        _rot(blade, yaw, [0, 0, 1])
        blade.apply_translation([0, 0, pot_h - 0.02])
        p.add(f"leaves{k % 2}", blade, greens[k % 2])
    if rng.random() < 0.3:  # some flower
        bloom = _pick(rng, [(0.9, 0.85, 0.3), (0.85, 0.3, 0.4), (0.95, 0.95, 0.95)])
        for k in range(3):
            a = rng.uniform(0, 2 * np.pi)
            p.add("bloom", S(0.04, 0.1 * np.cos(a), 0.1 * np.sin(a), pot_h + (h - pot_h) * rng.uniform(0.5, 0.8)), bloom)
    return p


def lamp(rng):
    h = rng.uniform(1.45, 1.7)
    p = Piece("lamp", (0.46, 0.46, h))
    p.add("metal", C(0.15, 0.025, sections=16), DARK)
    p.add("metal", C(0.012, h - 0.25, 0, 0, 0.025, 8), _pick(rng, [METAL, (0.7, 0.6, 0.35)]))
    # A drum shade, wider at the bottom, lit from inside.
    top_r, bot_r, sh = 0.15, 0.22, 0.3
    p.add("shade", frustum(bot_r, top_r, sh, h - sh - 0.02, 24), _pick(rng, [(0.97, 0.92, 0.78), (0.95, 0.9, 0.85), (0.9, 0.8, 0.6)]))
    p.emission["shade"] = 0.5
    p.add("bulb", S(0.05, 0, 0, h - sh - 0.05), (1.0, 0.95, 0.8))  # the bulb inside the shade
    p.emission["bulb"] = 0.8
    return p


def rug(rng):
    w, d = rng.uniform(1.4, 2.4), rng.uniform(1.0, 1.7)
    p = Piece("rug", (w + 0.1, d, 0.014), walkable=True)
    base, accent = _pick(rng, [(0.55, 0.12, 0.12), (0.15, 0.2, 0.45), (0.6, 0.45, 0.25), *FABRIC]), _pick(rng, FABRIC)
    light = _pick(rng, [(0.9, 0.85, 0.7), (0.85, 0.8, 0.72)])
    p.add("rug", B(w, d, 0.008), base)
    # Border bands, the field, a central medallion and corner pieces, each a little higher.
    p.add("band", B(w - 0.08, d - 0.08, 0.002, 0, 0, 0.008), light)
    p.add("rug", B(w - 0.16, d - 0.16, 0.002, 0, 0, 0.01), base)
    p.add("band2", B(w - 0.28, d - 0.28, 0.002, 0, 0, 0.012), accent)
    med = B(min(w, d) * 0.42, min(w, d) * 0.42, 0.002, 0, 0, 0.0)
    _rot(med, np.pi / 4, [0, 0, 1])
    med.apply_translation([0, 0, 0.013])
    p.add("medallion", med, light)
    p.add("medallion2", C(min(w, d) * 0.1, 0.002, 0, 0, 0.0135, 16), base)
    for sx in (-1, 1):
        for sy in (-1, 1):
            p.add("medallion", B(0.16, 0.16, 0.002, sx * (w / 2 - 0.24), sy * (d / 2 - 0.24), 0.013), light)
    for sx in (-1, 1):  # fringes on the short ends
        p.add("fringe", B(0.05, d, 0.004, sx * (w / 2 + 0.025), 0), light)
    return p


def washing_machine(rng):
    p = Piece("washing_machine", (0.6, 0.64, 0.85))
    col = _pick(rng, [WHITE, WHITE, (0.82, 0.83, 0.85)])
    p.add("body", B(0.6, 0.58, 0.85), col)
    p.add("panel", B(0.6, 0.012, 0.12, 0, 0.295, 0.72), _shade(col, 0.9))  # control panel
    p.add("trim", B(0.16, 0.01, 0.07, -0.17, 0.302, 0.745), _shade(col, 0.75))  # detergent drawer
    p.add("display", B(0.12, 0.006, 0.045, 0.05, 0.302, 0.755), (0.1, 0.2, 0.25))
    knob = C(0.035, 0.03, 0, 0, 0, 16)
    _rot(knob, np.pi / 2, [1, 0, 0])
    knob.apply_translation([0.2, 0.31, 0.78])
    p.add("chrome", knob, STEEL)
    for r, y, colr in ((0.2, 0.3, STEEL), (0.165, 0.312, (0.2, 0.24, 0.28)), (0.12, 0.318, (0.42, 0.5, 0.56))):
        ring = trimesh.creation.cylinder(radius=r, height=0.02, sections=28)  # chrome ring, glass, drum
        _rot(ring, np.pi / 2, [1, 0, 0])
        ring.apply_translation([0, y, 0.4])
        p.add("chrome" if colr == STEEL else f"door{r}", ring, colr)
    return p


def shower(rng):
    s = rng.uniform(0.85, 1.0)
    p = Piece("shower", (s, s, 2.05))
    p.add("tray", B(s, s, 0.06), CERAMIC)
    p.add("metal", C(0.015, 1.95, 0, -s / 2 + 0.05, 0.06, 8), METAL)
    p.add("metal", C(0.1, 0.02, 0, -s / 2 + 0.2, 1.9), METAL)  # the head
    if rng.random() < 0.65:
        # A curtain on a rail along the open sides, in pleats.
        cloth = _pick(rng, [WHITE, (0.6, 0.75, 0.85), (0.85, 0.8, 0.6), *FABRIC[:3]])
        rail = C(0.012, s, 0, 0, 0, 8)
        _rot(rail, np.pi / 2, [0, 1, 0])
        rail.apply_translation([-s / 2, s / 2 - 0.03, 1.95])
        p.add("metal", rail, METAL)
        n = int(s / 0.07)
        for k in range(n):
            x = -s / 2 + 0.035 + 0.07 * k
            p.add(f"curtain{k % 2}", B(0.075, 0.012, 1.7, x, s / 2 - 0.03 + (0.025 if k % 2 else 0.0), 0.22),
                  cloth if k % 2 else _shade(cloth, 0.85))
        for k in range(6):  # a printed band near the top and the hem
            x = -s / 2 + s * (k + 0.5) / 6
            p.add("print", B(s / 9, 0.04, 0.08, x, s / 2 - 0.02, 1.6), _pick(rng, FABRIC + PLANT))
    else:
        p.add("glass", B(s, 0.02, 1.9, 0, s / 2 - 0.01, 0.06), (0.70, 0.85, 0.90), 0.35)
        p.add("glass", B(0.02, s, 1.9, s / 2 - 0.01, 0, 0.06), (0.70, 0.85, 0.90), 0.35)
        p.add("metal", B(0.02, 0.02, 1.9, s / 2 - 0.01, s / 2 - 0.01, 0.06), METAL)
    return p


def bathtub(rng):
    w, d = rng.uniform(1.5, 1.75), 0.75
    p = Piece("bathtub", (w, d, 0.85))
    t = tub_shell(p, w, d)
    p.add("rim", B(w + 0.02, d + 0.02, 0.03, 0, 0, 0.58), (0.98, 0.98, 0.97))
    p.add("inside", B(w - 2 * t, d - 2 * t, 0.005, 0, 0, 0.1), (0.86, 0.88, 0.9))
    p.add("water", B(w - 2 * t, d - 2 * t, 0.01, 0, 0, 0.32), (0.55, 0.75, 0.85), 0.6)
    p.add("metal", C(0.02, 0.25, -w / 2 + 0.04, -d / 2 + 0.04, 0.58, 10), STEEL)  # the tap
    spout = C(0.016, 0.16, 0, 0, 0, 10)
    _rot(spout, np.pi / 2, [0, 1, 0])
    spout.apply_translation([-w / 2 + 0.04, -d / 2 + 0.04, 0.81])
    p.add("metal", spout, STEEL)
    return p


def desk(rng):
    w, wood = rng.uniform(1.1, 1.6), _pick(rng, WOOD)
    p = Piece("desk", (w, 0.65, 1.2))
    p.add("top", B(w, 0.65, 0.04, z0=0.72), wood)
    pw = 0.4  # a drawer pedestal on one side, legs on the other
    p.add("body", B(pw, 0.6, 0.72, w / 2 - pw / 2 - 0.01, 0), _shade(wood, 0.9))
    for k in range(3):
        z = 0.05 + k * 0.22
        p.add("door", B(pw - 0.04, 0.015, 0.2, w / 2 - pw / 2 - 0.01, 0.3, z), _shade(wood, 1.1))
        p.add("metal", B(0.1, 0.02, 0.015, w / 2 - pw / 2 - 0.01, 0.315, z + 0.15), METAL)
    for sy in (-1, 1):
        p.add("top", B(0.05, 0.05, 0.72, -w / 2 + 0.05, sy * (0.65 / 2 - 0.05)), wood)
    p.add("monitor", B(0.55, 0.03, 0.33, 0, -0.18, 0.88), DARK)
    p.add("monitor", B(0.06, 0.06, 0.12, 0, -0.2, 0.76), DARK)
    p.add("monitor", B(0.22, 0.16, 0.01, 0, -0.2, 0.76), DARK)
    p.add("screen", B(0.51, 0.002, 0.29, 0, -0.164, 0.9), (0.35, 0.55, 0.8))
    p.emission["screen"] = 0.5
    p.add("keys", B(0.42, 0.14, 0.02, 0, 0.05, 0.76), (0.2, 0.2, 0.22))
    p.add("keys", B(0.06, 0.1, 0.025, 0.3, 0.05, 0.76), (0.2, 0.2, 0.22))  # mouse
    return p


def bookcase(rng):
    p = bookshelf(rng)
    p.add("trim", B(p.size[0], 0.35, 0.06, 0, 0, p.size[2] - 0.03), tuple(c * 0.9 for c in p.colors["frame"][:3]))
    return p


def shelf(rng):
    p = bookcase(rng)
    p.category = "shelf"
    return p


# Builders that replace generator 1's in generator 2; the rest are generator 1's as they are.
REPLACED = {f.__name__: f for f in [
    bed, wardrobe, sofa, armchair, tv_stand, fridge, stove, plant, lamp, rug, washing_machine, shower, bathtub, desk, shelf,
]}
REPLACED["bookshelf"] = bookcase
