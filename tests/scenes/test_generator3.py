"""Generator 3 (tiny-v3, default-v4): 17 more kinds of objects, in houses that pass every structural check."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from vlncl.scenes.catalogue_v3 import CATALOGUE_V3, NEW_CATEGORIES
from vlncl.scenes.furniture import ADDED_V3, ROOM_FURNITURE_V2, ROOM_FURNITURE_V3
from vlncl.scenes.validate import check_scene


@pytest.mark.parametrize("name", NEW_CATEGORIES)
def test_each_new_piece_fits_its_footprint(name):
    """Placement keeps a piece's footprint clear, so every part must lie inside it (and a wall piece above z0)."""
    for seed in range(20):
        p = CATALOGUE_V3[name](np.random.default_rng(seed))
        assert p.category == name
        lo, hi = trimesh.util.concatenate([m for ms in p.parts.values() for m in ms]).bounds
        w, d, h = p.size
        assert np.all(lo[:2] >= -np.array([w, d]) / 2 - 1e-9) and np.all(hi[:2] <= np.array([w, d]) / 2 + 1e-9), (seed, lo, hi)
        assert hi[2] <= h + 1e-9 and lo[2] >= p.z0 - 1e-9 and (p.z0 > 0.5) == p.mounted, (seed, lo, hi, p.z0)


def test_generator_3_keeps_generator_2s_rooms_first():
    """Its pieces come after generator 2's, so the anchors that "beside:0" and "front:0" name are unchanged."""
    for room, pieces in ROOM_FURNITURE_V2.items():
        assert ROOM_FURNITURE_V3[room][: len(pieces)] == pieces
        assert all(prob < 1.0 for _, _, prob in ADDED_V3.get(room, []))  # none of them is required
    assert {n for adds in ADDED_V3.values() for n, _, _ in adds} == set(NEW_CATEGORIES)


def test_tiny_v3_houses_pass_the_checks_and_hold_the_new_kinds(tiny_v3_dir, tiny_dir):
    ids = (tiny_v3_dir / "scenes.txt").read_text().split()
    problems = {sid: check_scene(tiny_v3_dir / sid) for sid in ids}
    assert all(p == [] for p in problems.values()), problems
    cats = lambda d, sid: {o["category"] for o in json.loads((d / sid / "scene.json").read_text())["objects"]}  # noqa: E731
    new = set().union(*(cats(tiny_v3_dir, sid) for sid in ids)) & set(NEW_CATEGORIES)
    assert len(new) >= 8, new
    old = set().union(*(cats(tiny_dir, sid) for sid in (tiny_dir / "scenes.txt").read_text().split()))
    assert not old & set(NEW_CATEGORIES)  # tiny-v2 is generator 2's, unchanged
