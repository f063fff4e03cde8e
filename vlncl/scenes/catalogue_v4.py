"""Generator 4's new things: windows on the outside walls, a staircase, ceiling fixtures and 18 more kinds (22 in all).

Human route instructions name what a house is built of as much as what stands in it: R2R's writers
say "the window", "the stairs", "the kitchen island", "the ceiling fan", "the chandelier". Generator 3's
houses have none of these. The builders below add them, each from the parts it is recognised by: a
window's frame, panes of bright sky, sill and curtains or blinds; a staircase's steps and banister; a
fan's blades; a chandelier's arms and lit bulbs; an island's worktop and bar stools. Same local frame
as the other catalogues (footprint centred on the origin, standing on z = 0, front towards +y); wall
and ceiling pieces are ``mounted`` (ceiling pieces hang from just under the 2.7 m ceiling).

A window hangs only on a wall that faces outside (placement rule ``outer``, :mod:`.furniture`); the
sky in its panes is an emissive pale blue, so a window reads as daylight in the renders.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .catalogue_v2 import GLASS, STEEL, _rot, _shade, frustum
from .catalogue_v3 import _fitted, _front_disc
from .furniture import BOOKS, CERAMIC, DARK, FABRIC, METAL, PLANT, WHITE, WOOD, B, C, Piece, S, _legs, _pick

CEILING = 2.68  # the top of a ceiling piece: just under the walls' 2.7 m
SKY = (0.72, 0.84, 0.96)
CURTAIN = [(0.75, 0.15, 0.15), (0.2, 0.3, 0.6), (0.85, 0.8, 0.65), (0.35, 0.5, 0.35), (0.9, 0.9, 0.88),
           (0.55, 0.3, 0.55), (0.85, 0.55, 0.62), (0.4, 0.4, 0.42)]
PAINT = [(0.75, 0.15, 0.15), (0.2, 0.35, 0.7), (0.92, 0.85, 0.25), (0.25, 0.55, 0.25), DARK, WHITE, (0.92, 0.52, 0.14)]


def window(rng):
    w, h, sill = float(rng.uniform(0.9, 1.6)), float(rng.uniform(1.1, 1.4)), float(rng.uniform(0.8, 0.95))
    frame = _pick(rng, [WHITE, WHITE, WOOD[2], DARK])
    drapes = rng.random() < 0.6
    extra = 0.5 if drapes else 0.0
    p = Piece("window", (w + extra, 0.16, sill + h + 0.12), mounted=True, z0=sill - 0.04)
    p.add("pane", B(w - 0.1, 0.01, h - 0.1, 0, -0.07, sill + 0.05), SKY)
    p.emission["pane"] = 0.5
    t = 0.05
    for z in (sill, sill + h - t):  # the frame: sill rail, head, jambs, and a cross of glazing bars
        p.add("frame", B(w, 0.06, t, 0, -0.05, z), frame)
    for s in (-1, 1):
        p.add("frame", B(t, 0.06, h, s * (w - t) / 2, -0.05, sill), frame)
    p.add("frame", B(0.03, 0.04, h, 0, -0.05, sill), frame)
    p.add("frame", B(w, 0.04, 0.03, 0, -0.05, sill + h / 2), frame)
    p.add("sill", B(w + 0.1, 0.14, 0.04, 0, -0.01, sill - 0.04), _shade(frame, 0.95) if frame != DARK else WHITE)
    col = _pick(rng, CURTAIN)
    if drapes:  # two curtains drawn to either side, on a rod above the window
        for s in (-1, 1):
            p.add("drapes", B(0.3, 0.05, h + 0.05, s * (w / 2 + 0.1), 0.045, sill), col)
        p.add("rod", B(w + 0.5, 0.02, 0.02, 0, 0.05, sill + h + 0.08), METAL)
    else:  # a blind, half drawn down
        p.add("blinds", B(w - 0.04, 0.02, h * 0.45, 0, -0.02, sill + h * 0.53), col)
    return p


def staircase(rng):
    run, width, n = float(rng.uniform(2.2, 2.7)), float(rng.uniform(0.8, 0.95)), 12
    rise, wood, paint = 2.4 / n, _pick(rng, WOOD), _pick(rng, [WHITE, WOOD[3], (0.85, 0.8, 0.7)])
    p = Piece("staircase", (run, width + 0.06, 2.4 + 0.9))
    tread = run / n
    for k in range(n):  # each step a block from the floor: treads and the solid flight under them
        x0 = -run / 2 + tread * k
        p.add("steps", B(tread, width, rise * (k + 1), x0 + tread / 2, -0.03), wood)
        p.add("risers", B(0.01, width, rise, x0, -0.03, rise * k), paint)
    p.add("stringer", B(run, 0.04, 0.1, 0, width / 2 - 0.01, 0), paint)
    # The banister along the open side, 0.85 m above the nosing line, up to 2.6 m (under the ceiling).
    slope = np.arctan2(2.4, run)
    reach = (2.6 - 0.85) / np.tan(slope)
    rail = B(float(np.hypot(reach, 2.6 - 0.85)), 0.05, 0.05, 0, 0, -0.025)
    _rot(rail, -slope, [0, 1, 0])
    rail.apply_translation([-run / 2 + reach / 2, width / 2, 0.85 + (2.6 - 0.85) / 2])
    p.add("banister", rail, _pick(rng, [WOOD[2], DARK, WOOD[0]]))
    for k in range(0, n, 2):  # balusters, where the banister runs
        x = -run / 2 + tread * (k + 0.5)
        if x <= -run / 2 + reach:
            p.add("balusters", B(0.03, 0.03, 0.85, x, width / 2, rise * (k + 1)), paint)
    return p


def kitchen_island(rng):
    w, d, h = float(rng.uniform(1.3, 1.9)), float(rng.uniform(0.75, 0.9)), 0.92
    body = _pick(rng, [WHITE, (0.2, 0.3, 0.45), (0.3, 0.42, 0.32), WOOD[0], (0.55, 0.57, 0.6)])
    p = Piece("kitchen_island", (w + 0.06, d + 0.5, h + 0.04))
    p.add("body", B(w, d, h, 0, -0.25), body)
    p.add("top", B(w + 0.06, d + 0.26, 0.04, 0, -0.12, h), _pick(rng, [WHITE, (0.2, 0.2, 0.22), (0.7, 0.68, 0.62)]))
    stool = _pick(rng, [DARK, WOOD[2], (0.6, 0.15, 0.12), STEEL])
    n = max(2, int(w // 0.55))
    for k in range(n):  # bar stools on the overhanging side
        x = -w / 2 + w * (k + 0.5) / n
        p.add("barstool", C(0.17, 0.05, x, d / 2 + 0.05, 0.66, 16), stool)
        p.add("barstool", C(0.025, 0.66, x, d / 2 + 0.05, 0.0, 8), _shade(stool, 0.8))
        p.add("barstool", C(0.15, 0.02, x, d / 2 + 0.05, 0.0, 16), _shade(stool, 0.8))
    return p


def ceiling_fan(rng):
    r, drop = float(rng.uniform(0.5, 0.65)), float(rng.uniform(0.3, 0.45))
    z0 = CEILING - drop - 0.2
    col, blade = _pick(rng, [WHITE, DARK, STEEL]), _pick(rng, [WOOD[0], WOOD[2], WHITE, DARK])
    p = Piece("ceiling_fan", (2 * r, 2 * r, CEILING), mounted=True, z0=z0)
    p.add("rod", C(0.02, drop, 0, 0, CEILING - drop, 8), col)
    p.add("motor", C(0.12, 0.12, 0, 0, z0 + 0.08, 16), col)
    p.add("light", S(0.08, 0, 0, z0 + 0.08), (0.98, 0.96, 0.88))  # a glass bowl under the motor
    p.emission["light"] = 0.6
    for k in range(4):
        b = B(r - 0.1, 0.13, 0.012, (r + 0.1) / 2, 0, z0 + 0.15)
        _rot(b, k * np.pi / 2 + 0.3, [0, 0, 1])
        p.add("blades", b, blade)
    return p


def chandelier(rng):
    r, n = float(rng.uniform(0.3, 0.42)), int(rng.integers(5, 9))
    z0 = float(rng.uniform(1.95, 2.05))
    metal = _pick(rng, [(0.78, 0.66, 0.3), STEEL, DARK])
    p = Piece("chandelier", (2 * r + 0.1, 2 * r + 0.1, CEILING), mounted=True, z0=z0)
    p.add("chain", C(0.012, CEILING - z0 - 0.2, 0, 0, z0 + 0.2, 6), metal)
    p.add("arms", C(0.05, 0.2, 0, 0, z0 + 0.05, 12), metal)
    for k in range(n):
        a = 2 * np.pi * k / n
        x, y = r * np.cos(a), r * np.sin(a)
        arm = B(r, 0.02, 0.02, r / 2, 0, z0 + 0.12)
        _rot(arm, a, [0, 0, 1])
        p.add("arms", arm, metal)
        p.add("bulbs", S(0.045, x, y, z0 + 0.2), (1.0, 0.95, 0.8))
        p.add("arms", C(0.03, 0.06, x, y, z0 + 0.1, 10), metal)
    p.emission["bulbs"] = 0.8
    p.specular["arms"] = 0.6
    return p


def cabinet(rng):
    w, d, h = float(rng.uniform(0.75, 1.0)), 0.45, float(rng.uniform(1.75, 2.0))
    col = _pick(rng, [WHITE, WOOD[0], WOOD[3], (0.55, 0.57, 0.6), (0.25, 0.35, 0.5)])
    p = Piece("cabinet", (w, d + 0.04, h))
    p.add("body", B(w, d, h), col)
    for s in (-1, 1):  # two tall doors with handles
        p.add("door", B(w / 2 - 0.02, 0.015, h - 0.08, s * w / 4, d / 2 + 0.005, 0.04), _shade(col, 1.08))
        p.add("metal", B(0.02, 0.03, 0.2, s * 0.04, d / 2 + 0.02, h * 0.5), METAL)
    return p


def umbrella_stand(rng):
    r = float(rng.uniform(0.12, 0.16))
    p = Piece("umbrella_stand", (2 * r + 0.1, 2 * r + 0.1, 0.95))
    p.add("stand", C(r, 0.5, 0, 0, 0, 18), _pick(rng, [DARK, STEEL, CERAMIC, (0.6, 0.2, 0.15)]))
    for k in range(int(rng.integers(2, 4))):  # the umbrellas' shafts and furled canopies
        a = 2 * np.pi * k / 3
        x, y = 0.05 * np.cos(a), 0.05 * np.sin(a)
        p.add("umbrellas", C(0.045, 0.55, x, y, 0.3, 10), _pick(rng, PAINT))
        p.add("handles", C(0.012, 0.12, x, y, 0.83, 6), DARK)
    return p


def exercise_bike(rng):
    col = _pick(rng, [DARK, (0.55, 0.57, 0.6), WHITE, (0.7, 0.12, 0.12)])
    p = Piece("exercise_bike", (0.5, 1.1, 1.25))
    p.add("frame", B(0.45, 0.12, 0.06, 0, -0.45), col)  # the feet
    p.add("frame", B(0.45, 0.12, 0.06, 0, 0.45), col)
    p.add("frame", B(0.08, 0.9, 0.08, 0, 0, 0.06), col)
    p.add("flywheel", _rot(_front_disc(0.22, 0.05, 0, 0, 0.3, 24), np.pi / 2, [0, 0, 1], about=(0, 0, 0.3)), DARK)
    p.add("frame", B(0.06, 0.06, 0.85, 0, -0.25, 0.1), col)  # seat post
    p.add("frame", B(0.06, 0.06, 1.0, 0, 0.35, 0.1), col)  # handlebar post
    p.add("seat", B(0.2, 0.28, 0.07, 0, -0.27, 0.95), DARK)
    p.add("handlebar", B(0.45, 0.05, 0.05, 0, 0.38, 1.1), DARK)
    p.add("console", B(0.18, 0.04, 0.12, 0, 0.36, 1.13), (0.15, 0.2, 0.25))
    return p


def treadmill(rng):
    col = _pick(rng, [DARK, (0.55, 0.57, 0.6)])
    p = Piece("treadmill", (0.8, 1.8, 1.35))
    p.add("deck", B(0.75, 1.7, 0.18, 0, -0.05), col)
    p.add("belt", B(0.5, 1.5, 0.01, 0, -0.1, 0.18), (0.12, 0.12, 0.13))
    for s in (-1, 1):
        p.add("uprights", B(0.05, 0.08, 1.15, s * 0.36, 0.8, 0.18), col)
    p.add("console", B(0.75, 0.2, 0.25, 0, 0.78, 1.1), _shade(col, 1.4))
    p.add("screen", B(0.3, 0.02, 0.12, 0, 0.69, 1.18), (0.2, 0.4, 0.5))
    p.emission["screen"] = 0.4
    return p


def aquarium(rng):
    w, d = float(rng.uniform(0.9, 1.3)), 0.42
    wood = _pick(rng, WOOD + [DARK])
    p = Piece("aquarium", (w, d, 1.35))
    p.add("cabinet", B(w, d, 0.75), wood)
    p.add("tank", B(w - 0.04, d - 0.04, 0.5, 0, 0, 0.75), (0.2, 0.55, 0.75), 0.8)
    p.emission["tank"] = 0.3
    p.add("hood", B(w, d, 0.08, 0, 0, 1.25), wood)
    p.add("gravel", B(w - 0.06, d - 0.06, 0.05, 0, 0, 0.76), (0.8, 0.72, 0.55))
    for k in range(4):  # fish
        p.add("fish", B(0.07, 0.02, 0.035, -w / 3 + k * w / 5, 0.1 - 0.05 * k, 0.9 + 0.07 * k), (0.95, 0.5, 0.1))
    return p


def rocking_chair(rng):
    wood = _pick(rng, WOOD)
    p = Piece("rocking_chair", (0.6, 0.95, 1.05))
    p.add("seat", B(0.5, 0.5, 0.05, 0, 0.0, 0.42), wood)
    p.add("back", B(0.5, 0.05, 0.6, 0, -0.24, 0.45), wood)
    for s in (-1, 1):
        for y in (-0.2, 0.2):
            p.add("frame", B(0.04, 0.04, 0.3, s * 0.23, y, 0.12), wood)
        p.add("frame", B(0.04, 0.45, 0.04, s * 0.25, 0.0, 0.62), wood)  # arm rests
        for k in range(5):  # each rocker as five short segments along an arc
            a0 = -0.45 + 0.18 * k
            seg = B(0.04, 0.2, 0.03, 0, 0, 0)
            _rot(seg, a0 + 0.09, [1, 0, 0])
            seg.apply_translation([s * 0.23, 1.0 * np.sin(a0 + 0.09), 1.0 - 1.0 * np.cos(a0 + 0.09) + 0.02])
            p.add("rockers", seg, _shade(wood, 0.8))
    if rng.random() < 0.6:
        p.add("cushion", B(0.46, 0.46, 0.05, 0, 0.0, 0.47), _pick(rng, FABRIC))
    return p


def guitar(rng):
    body = _pick(rng, [(0.75, 0.45, 0.2), (0.6, 0.15, 0.1), DARK, (0.85, 0.7, 0.45)])
    p = Piece("guitar", (0.42, 0.4, 1.05))
    p.add("stand", B(0.36, 0.3, 0.03, 0, 0.0, 0.0), DARK)
    p.add("stand", B(0.03, 0.03, 0.75, 0, -0.14, 0.0), DARK)
    p.add("body", _front_disc(0.19, 0.1, 0, 0, 0.25, 20), body)  # lower bout
    p.add("body", _front_disc(0.15, 0.1, 0, 0, 0.5, 20), body)  # upper bout
    p.add("soundhole", _front_disc(0.05, 0.01, 0, 0.052, 0.42, 14), DARK)
    p.add("neck", B(0.05, 0.03, 0.4, 0, 0.0, 0.6), WOOD[4])
    p.add("neck", B(0.08, 0.03, 0.05, 0, 0.0, 1.0), WOOD[4])  # headstock
    return p


def ironing_board(rng):
    cover = _pick(rng, [(0.3, 0.45, 0.7), (0.85, 0.85, 0.82), (0.8, 0.55, 0.6), (0.6, 0.62, 0.64)])
    p = Piece("ironing_board", (1.3, 0.4, 0.92))
    p.add("board", B(1.1, 0.36, 0.03, -0.1, 0, 0.86), cover)
    p.add("board", C(0.17, 0.03, 0.45, 0, 0.86, 16), cover)  # the pointed end, rounded
    for x in (-0.35, 0.25):
        p.add("legs", B(0.03, 0.03, 0.86, x, 0, 0), STEEL)
    p.add("iron", B(0.24, 0.12, 0.1, 0.25, 0.0, 0.89), _pick(rng, [WHITE, (0.2, 0.4, 0.7), (0.6, 0.15, 0.3)]))
    return p


def bean_bag(rng):
    r = float(rng.uniform(0.38, 0.48))
    m = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    m.apply_scale([r, r, 0.7 * r])
    m.apply_translation([0, 0, 0.7 * r])
    p = Piece("bean_bag", (2 * r, 2 * r, 1.4 * r))
    p.add("bag", m, _pick(rng, FABRIC + [(0.75, 0.15, 0.15), (0.9, 0.8, 0.3)]))
    return p


def whiteboard(rng):
    w, h, lift = float(rng.uniform(0.9, 1.5)), float(rng.uniform(0.6, 0.9)), float(rng.uniform(0.95, 1.1))
    p = Piece("whiteboard", (w + 0.04, 0.06, lift + h + 0.04), mounted=True, z0=lift - 0.04)
    p.add("board", B(w, 0.015, h, 0, -0.015, lift), (0.97, 0.97, 0.97))
    p.specular["board"] = 0.7
    for z in (lift - 0.02, lift + h):
        p.add("frame", B(w + 0.04, 0.025, 0.025, 0, -0.01, z), STEEL)
    p.add("frame", B(w * 0.5, 0.05, 0.02, 0, 0.0, lift - 0.04), STEEL)  # marker tray
    for k, col in enumerate([(0.1, 0.2, 0.7), (0.75, 0.1, 0.1), DARK]):  # marker scribbles
        p.add("marks", B(w * 0.4 - 0.1 * k, 0.005, 0.015, -w * 0.1, -0.005, lift + h * (0.7 - 0.15 * k)), col)
    return p


def bicycle(rng):
    col = _pick(rng, PAINT)
    p = Piece("bicycle", (1.7, 0.5, 1.05))
    for x in (-0.55, 0.55):  # wheels: a tyre ring each, stood up facing +y
        tyre = trimesh.creation.annulus(r_min=0.3, r_max=0.34, height=0.04, sections=32)
        _rot(tyre, np.pi / 2, [1, 0, 0])
        tyre.apply_translation([x, 0, 0.34])
        p.add("wheels", tyre, DARK)
        p.add("hubs", C(0.03, 0.08, x, -0.04, 0.34 - 0.03, 8), STEEL)
    for (x0, z0), (x1, z1) in [((-0.55, 0.34), (0.0, 0.34)), ((0.0, 0.34), (-0.15, 0.85)), ((-0.15, 0.85), (0.45, 0.85)),
                               ((0.0, 0.34), (0.45, 0.85)), ((0.45, 0.85), (0.55, 0.34)), ((-0.55, 0.34), (-0.15, 0.85))]:
        length = float(np.hypot(x1 - x0, z1 - z0))
        tube = B(length, 0.035, 0.035, 0, 0, -0.0175)
        _rot(tube, -np.arctan2(z1 - z0, x1 - x0), [0, 1, 0])
        tube.apply_translation([(x0 + x1) / 2, 0, (z0 + z1) / 2])
        p.add("frame", tube, col)
    p.add("seat", B(0.24, 0.1, 0.05, -0.17, 0, 0.9), DARK)
    p.add("handlebar", B(0.06, 0.46, 0.04, 0.48, 0, 0.98), DARK)
    return p


def speaker(rng):
    w, h = float(rng.uniform(0.24, 0.32)), float(rng.uniform(0.9, 1.1))
    col = _pick(rng, [DARK, DARK, WOOD[2], WHITE])
    p = Piece("speaker", (w, 0.32, h))
    p.add("cabinet", B(w, 0.3, h), col)
    for z, r in ((h - 0.15, 0.05), (h - 0.4, 0.1), (h - 0.7, 0.1)):  # tweeter and woofers
        p.add("cones", _front_disc(r, 0.02, 0, 0.155, z, 20), (0.2, 0.2, 0.21) if col != DARK else (0.35, 0.35, 0.36))
    return p


def globe(rng):
    p = Piece("globe", (0.5, 0.5, 1.05))
    wood = _pick(rng, WOOD)
    p.add("stand", C(0.2, 0.03, 0, 0, 0, 16), wood)
    p.add("stand", C(0.025, 0.55, 0, 0, 0.03, 8), wood)
    p.add("ball", S(0.22, 0, 0, 0.8), (0.2, 0.4, 0.75))
    for k in range(3):  # continents
        p.add("land", S(0.07, 0.16 * np.cos(2.1 * k), 0.16 * np.sin(2.1 * k), 0.83 + 0.04 * k), (0.35, 0.6, 0.3))
    ring = trimesh.creation.annulus(r_min=0.24, r_max=0.26, height=0.02, sections=32)
    _rot(ring, np.pi / 2, [1, 0, 0])
    ring.apply_translation([0, 0, 0.8])
    p.add("meridian", ring, (0.78, 0.66, 0.3))
    return p


def sculpture(rng):
    stone = _pick(rng, [(0.9, 0.9, 0.88), (0.45, 0.45, 0.47), (0.72, 0.52, 0.3), DARK])
    p = Piece("sculpture", (0.45, 0.45, 1.75))
    p.add("pedestal", B(0.4, 0.4, 1.0), _pick(rng, [WHITE, DARK, (0.6, 0.6, 0.6)]))
    shapes = [S(0.14, 0, 0, 1.15), S(0.1, 0.04, 0, 1.36), S(0.07, -0.02, 0.02, 1.52)]
    if rng.random() < 0.5:  # a standing figure rather than stacked stones
        shapes = [C(0.1, 0.45, 0, 0, 1.0, 12), S(0.09, 0, 0, 1.55)]
    for m in shapes:
        p.add("statue", m, stone)
    return p


def floor_vase(rng):
    r, h = float(rng.uniform(0.14, 0.2)), float(rng.uniform(0.6, 0.9))
    col = _pick(rng, [CERAMIC, (0.2, 0.35, 0.65), (0.7, 0.35, 0.2), DARK, (0.3, 0.5, 0.35)])
    p = Piece("floor_vase", (2 * r + 0.2, 2 * r + 0.2, h + 0.45))
    p.add("body", frustum(r * 0.7, r, h * 0.6, 0.0, 18), col)
    p.add("body", frustum(r, r * 0.45, h * 0.4, h * 0.6, 18), col)
    for k in range(5):  # dried stems
        a = 2 * np.pi * k / 5
        p.add("stems", C(0.008, 0.45, 0.05 * np.cos(a), 0.05 * np.sin(a), h, 6), (0.6, 0.5, 0.3))
    return p


def wine_rack(rng):
    w, h = float(rng.uniform(0.6, 0.9)), float(rng.uniform(0.8, 1.1))
    wood = _pick(rng, WOOD + [DARK])
    p = Piece("wine_rack", (w, 0.32, h))
    rows, cols = int(h // 0.14), int(w // 0.14)
    for s in (-1, 1):
        p.add("frame", B(0.03, 0.3, h, s * (w / 2 - 0.015)), wood)
    for i in range(rows + 1):
        p.add("frame", B(w, 0.3, 0.02, 0, 0, i * (h - 0.02) / rows), wood)
    for i in range(rows):
        for j in range(cols):
            if rng.random() < 0.7:  # bottles lying with their bases to the front
                x, z = -w / 2 + 0.07 + j * (w - 0.14) / max(1, cols - 1), 0.07 + i * (h - 0.02) / rows
                p.add("bottles", _front_disc(0.04, 0.28, x, 0.0, z, 10), _pick(rng, [(0.15, 0.3, 0.15), (0.3, 0.08, 0.1), DARK]))
    return p


def dressing_table(rng):
    w, wood = float(rng.uniform(0.9, 1.2)), _pick(rng, WOOD + [WHITE])
    p = Piece("dressing_table", (w, 0.45, 1.6))
    p.add("top", B(w, 0.45, 0.04, 0, 0, 0.72), wood)
    _legs(p, "legs", wood, w, 0.45, 0.72, t=0.04, inset=0.02)
    p.add("drawer", B(w * 0.4, 0.015, 0.12, 0, 0.225, 0.58), _shade(wood, 1.1))
    p.add("frame", B(w * 0.6, 0.03, 0.8, 0, -0.2, 0.76), wood)  # the mirror's frame, and its glass
    p.add("glass", B(w * 0.55, 0.01, 0.74, 0, -0.18, 0.79), (0.78, 0.84, 0.88))
    p.specular["glass"] = 0.9
    p.add("bottles", C(0.03, 0.12, w / 3, 0.05, 0.76, 8), (0.85, 0.55, 0.62))
    return p


CATALOGUE_V4 = {f.__name__: _fitted(f) for f in [
    window, staircase, kitchen_island, ceiling_fan, chandelier, cabinet, umbrella_stand, exercise_bike, treadmill,
    aquarium, rocking_chair, guitar, ironing_board, bean_bag, whiteboard, bicycle, speaker, globe, sculpture,
    floor_vase, wine_rack, dressing_table,
]}
NEW_CATEGORIES_V4 = tuple(CATALOGUE_V4)
CEILING_PIECES = ("ceiling_fan", "chandelier")
