"""Floor plans: rooms tile the footprint, sizes are realistic, doors connect every room."""

from __future__ import annotations

import json

import networkx as nx
import numpy as np
import pytest

from vlncl.scenes.furniture import CATALOGUE, ROOM_FURNITURE, furnish_room
from vlncl.scenes.layout import ROOM_SPECS, generate_house, shared_wall
from vlncl.scenes.sets import get_set


@pytest.mark.parametrize("n_rooms", [4, 6, 8, 10])
def test_plans_are_valid(n_rooms):
    for seed in range(6):
        h = generate_house(n_rooms, np.random.default_rng([seed, n_rooms]))
        assert len(h.rooms) == n_rooms
        X0, Y0, X1, Y1 = h.footprint
        assert sum(r.area for r in h.rooms) == pytest.approx((X1 - X0) * (Y1 - Y0), abs=1e-6)
        for r in h.rooms:
            spec = ROOM_SPECS[r.type]
            assert min(r.width, r.depth) >= spec.min_side - 1e-6, (r.type, r.width, r.depth)
        g = nx.Graph()
        g.add_nodes_from(r.id for r in h.rooms)
        for d in h.doors:
            a, b = h.room(d.rooms[0]), h.room(d.rooms[1])
            axis, line, lo, hi = shared_wall(a, b)
            assert d.axis == axis and d.line == line and lo < d.span[0] < d.span[1] < hi
            assert d.width >= 0.8 - 1e-9
            g.add_edge(*d.rooms)
        assert nx.is_connected(g)


def test_room_types_and_sizes_realistic():
    h = generate_house(9, np.random.default_rng(3))
    types = {r.type for r in h.rooms}
    assert {"living_room", "kitchen", "bathroom", "bedroom"} <= types
    living = [r for r in h.rooms if r.type == "living_room"][0]
    bath = [r for r in h.rooms if r.type == "bathroom"][0]
    assert living.area > bath.area


def test_furniture_fits_room_and_avoids_overlap():
    h = generate_house(8, np.random.default_rng(5))
    rng = np.random.default_rng(0)
    for room in h.rooms:
        placed = furnish_room(h, room, rng)
        allowed = {name for name, _, _ in ROOM_FURNITURE[room.type]} | {"chair"}
        inner = room.interior(h.wall_thickness)
        for i, p in enumerate(placed):
            assert p.piece.category in {CATALOGUE[n](np.random.default_rng(0)).category for n in allowed} | {"chair"}
            x0, y0, x1, y1 = p.footprint().bounds
            assert x0 >= inner[0] - 1e-6 and y0 >= inner[1] - 1e-6 and x1 <= inner[2] + 1e-6 and y1 <= inner[3] + 1e-6
            for q in placed[i + 1 :]:
                if not (p.piece.walkable or q.piece.walkable):
                    assert not p.footprint().intersects(q.footprint())


def test_catalogue_builds_every_piece():
    rng = np.random.default_rng(0)
    for name, build in CATALOGUE.items():
        p = build(rng)
        assert p.parts and all(len(m.faces) for ms in p.parts.values() for m in ms), name
        w, d, h = p.size
        assert 0 < w < 3 and 0 < d < 3 and 0 < h < 2.5


def test_split_assignment_recorded(tiny_dir):
    info = json.loads((tiny_dir / "scene_set.json").read_text())
    assert {k: len(v) for k, v in info["splits"].items()} == {"seen": 2, "val_unseen": 2, "test_unseen": 1}
    for split, ids in info["splits"].items():
        for sid in ids:
            assert json.loads((tiny_dir / sid / "scene.json").read_text())["split"] == split
    d = get_set("default")
    assert d.n_houses >= 40 and d.split_sizes[0] >= 24 and min(d.split_sizes[1:]) >= 8
    sp = d.splits(0)
    assert not set(sp["seen"]) & set(sp["val_unseen"]) and not set(sp["seen"]) & set(sp["test_unseen"])


def test_split_pool_extends_a_set_with_seen_houses():
    # A set that adds training houses to an older one keeps the older one's houses and val/test split.
    from vlncl.scenes.sets import SceneSet

    old = SceneSet("o", "o-v1", 10, (6, 2, 2), rooms=(4, 6), area_scale=1.0, prefix="h")
    new = SceneSet("n", "n-v1", 14, (10, 2, 2), rooms=(4, 6), area_scale=1.0, prefix="h", split_pool=10)
    a, b = old.splits(3), new.splits(3)
    assert b["val_unseen"] == a["val_unseen"] and b["test_unseen"] == a["test_unseen"]
    assert b["seen"] == sorted(a["seen"] + ["h10", "h11", "h12", "h13"])
    assert new.house_params(3)[:10] == old.house_params(3)
    import pytest

    with pytest.raises(ValueError, match="split_pool"):
        from vlncl.scenes.sets import register

        register(SceneSet("bad", "bad-v1", 14, (2, 6, 6), rooms=(4, 6), area_scale=1.0, prefix="x", split_pool=10))


def test_default_v6_is_default_v5_with_48_more_training_houses():
    # The same house ids (house07, not house007, past 100 houses), seeds, room counts and val/test split, so the
    # episodes of the first 64 houses are the same too (each house's episode stream is seeded by its index).
    v5, v6 = get_set("default-v5"), get_set("default-v6")
    assert v6.scene_ids()[:64] == v5.scene_ids() and v6.scene_ids()[-1] == "house111"
    assert v6.house_params(0)[:64] == v5.house_params(0)
    a, b = v5.splits(0), v6.splits(0)
    assert b["val_unseen"] == a["val_unseen"] and b["test_unseen"] == a["test_unseen"]
    assert b["seen"] == sorted(a["seen"] + [f"house{i}" for i in range(64, 112)]) and len(b["seen"]) == 96
