"""Generator 4 (tiny-v4, default-v5): windows on the walls that face outside, a staircase, ceiling fixtures and 18
more kinds, in houses that pass every structural check."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from vlncl.scenes.catalogue_v4 import CATALOGUE_V4, CEILING, CEILING_PIECES, NEW_CATEGORIES_V4
from vlncl.scenes.furniture import ADDED_V4, ROOM_FURNITURE_V3, ROOM_FURNITURE_V4, outer_sides
from vlncl.scenes.graph import HEADROOM
from vlncl.scenes.validate import check_scene


@pytest.mark.parametrize("name", NEW_CATEGORIES_V4)
def test_each_new_piece_fits_its_footprint(name):
    """Placement keeps a piece's footprint clear, so every part must lie inside it (a wall or ceiling piece above z0,
    a ceiling piece under the ceiling and above the headroom that viewpoints need)."""
    for seed in range(20):
        p = CATALOGUE_V4[name](np.random.default_rng(seed))
        assert p.category == name
        lo, hi = trimesh.util.concatenate([m for ms in p.parts.values() for m in ms]).bounds
        w, d, h = p.size
        assert np.all(lo[:2] >= -np.array([w, d]) / 2 - 1e-9) and np.all(hi[:2] <= np.array([w, d]) / 2 + 1e-9), (seed, lo, hi)
        assert hi[2] <= h + 1e-9 and lo[2] >= p.z0 - 1e-9 and (p.z0 > 0.5) == p.mounted, (seed, lo, hi, p.z0)
        assert hi[2] <= 2.7, (seed, hi)  # under the ceiling
        if name in CEILING_PIECES:
            assert p.z0 >= HEADROOM and hi[2] <= CEILING + 1e-9, (seed, p.z0, hi)


def test_generator_4_keeps_generator_3s_rooms_first():
    for room, pieces in ROOM_FURNITURE_V3.items():
        assert ROOM_FURNITURE_V4[room][: len(pieces)] == pieces
        assert all(prob < 1.0 for _, _, prob in ADDED_V4.get(room, []))  # none of them is required
    assert {n for adds in ADDED_V4.values() for n, _, _ in adds} == set(NEW_CATEGORIES_V4)
    assert all(rule == "outer" for adds in ADDED_V4.values() for n, rule, _ in adds if n == "window")


def test_tiny_v4_houses_pass_the_checks_and_hold_the_new_kinds(tiny_v4_dir, tiny_v3_dir):
    ids = (tiny_v4_dir / "scenes.txt").read_text().split()
    problems = {sid: check_scene(tiny_v4_dir / sid) for sid in ids}
    assert all(p == [] for p in problems.values()), problems
    scenes = {sid: json.loads((tiny_v4_dir / sid / "scene.json").read_text()) for sid in ids}
    new = {o["category"] for s in scenes.values() for o in s["objects"]} & set(NEW_CATEGORIES_V4)
    assert len(new) >= 8 and "window" in new and "ceiling_fan" in new, new
    old = {o["category"] for sid in (tiny_v3_dir / "scenes.txt").read_text().split()
           for o in json.loads((tiny_v3_dir / sid / "scene.json").read_text())["objects"]}
    assert not old & set(NEW_CATEGORIES_V4)  # tiny-v3 is generator 3's, unchanged
    # Every window is on a wall that faces outside: its back on the house's outline.
    for s in scenes.values():
        xs = [q[0] for r in s["rooms"] for q in r["polygon"]]
        ys = [q[1] for r in s["rooms"] for q in r["polygon"]]
        for o in s["objects"]:
            if o["category"] == "window":
                lo, hi = o["bbox"]["min"], o["bbox"]["max"]
                gap = min(lo[0] - min(xs), max(xs) - hi[0], lo[1] - min(ys), max(ys) - hi[1])
                assert gap <= 0.15, (s["scene_id"], o["id"], gap)  # the wall's half thickness and the frame's depth


def test_outer_sides_face_outside():
    """A side is outer exactly when no other room lies beyond it: a point just past its middle is in no room."""
    from vlncl.scenes.layout import generate_house

    for seed in range(5):
        house = generate_house(7, np.random.default_rng(seed))
        for room in house.rooms:
            x0, y0, x1, y1 = room.rect
            mx, my = (x0 + x1) / 2, (y0 + y1) / 2
            beyond = {0: (mx, y0 - 0.3), 1: (mx, y1 + 0.3), 2: (x0 - 0.3, my), 3: (x1 + 0.3, my)}
            inside = {s: any(r.rect[0] < x < r.rect[2] and r.rect[1] < y < r.rect[3] for r in house.rooms if r is not room)
                      for s, (x, y) in beyond.items()}
            assert outer_sides(house, room) == [s for s in range(4) if not inside[s]], (seed, room.id)
