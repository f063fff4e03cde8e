"""Rooms are complete: every house of every set made by generator 2 holds each room type's defining furniture.

The sets of generator 1 (tiny-v1, default-v1, default-v2) are kept byte-identical to reproduce their
published results, missing fridges and all; see tests/scenes/test_determinism.py.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from vlncl.scenes.furniture import REQUIRED_CATEGORIES, ROOM_FURNITURE_V2
from vlncl.scenes.sets import get_set, registered_sets

# Each set once ("default" is another name of default-v5; default-v6's first houses are default-v5's, which
# tests/scenes/test_layout.py checks).
NEW_SETS = [n for n in registered_sets() if get_set(n).generator >= 2 and n not in ("default", "default-v6")]


def _incomplete(scene_dir: Path) -> list[str]:
    s = json.loads((scene_dir / "scene.json").read_text())
    out = []
    for r in s["rooms"]:
        cats = [o["category"] for o in s["objects"] if o["room"] == r["id"]]
        out += [f"{s['scene_id']}/{r['id']} ({r['type']}) has no {c}" for c in REQUIRED_CATEGORIES[r["type"]] if c not in cats]
        if not cats:
            out.append(f"{s['scene_id']}/{r['id']} ({r['type']}) is empty")
    return out


def test_every_room_type_has_required_pieces():
    assert set(REQUIRED_CATEGORIES) == set(ROOM_FURNITURE_V2)
    assert {"tiny", "default-v3", "default-v5"} <= set(NEW_SETS) and get_set("default") is get_set("default-v5")


# default-v3's 64 houses take 100 s to build on 2 cores, so the test builds a fixed sample of them:
# houses whose first floor plan could not hold their required furniture (plans 1 and 2: measured on
# default-v3 seed 0, where 12 of 64 houses need another plan: 3, 5, 9, 18, 19, 22, 30, 34, 46, 49, 50 and 53)
# and houses built on their first plan.
# `make main` builds the whole set, and build_house itself refuses a plan with a missing required piece.
DEFAULT_SAMPLE = {"house03": 2, "house05": 1, "house09": 1, "house63": 0}


@pytest.mark.parametrize("name", NEW_SETS)
def test_every_house_is_complete(name, tmp_path, tiny_dir, request):
    s = get_set(name)
    if name in ("tiny", "tiny-v3", "tiny-v4"):
        d = tiny_dir if name == "tiny" else request.getfixturevalue(name.replace("-", "_") + "_dir")
        ids = (d / "scenes.txt").read_text().split()
        assert len(ids) == s.n_houses
    else:
        from vlncl.scenes.builder import build_house

        d = tmp_path / name
        params = {p.scene_id: p for p in s.house_params(s.seed)}
        # default-v3's sample, or (default-v4, default-v5: generators 3 and 4 on the same seeds) the first two houses
        ids = [sid for sid in DEFAULT_SAMPLE if sid in params] if name == "default-v3" else list(params)[:2]
        plans = {}
        for sid in ids:
            (d / sid).mkdir(parents=True)
            plans[sid] = build_house(params[sid], d / sid)["plan"]
        if name == "default-v3":  # the sample still holds the replanned houses it was chosen for
            assert plans == DEFAULT_SAMPLE
    problems = [p for sid in ids for p in _incomplete(d / sid)]
    assert problems == [], f"{len(problems)} incomplete rooms in {s.version}, e.g. {problems[:5]}"


def test_the_check_finds_a_missing_piece(tmp_path, tiny_dir):
    import shutil

    d = tmp_path / "tiny00"
    shutil.copytree(tiny_dir / "tiny00", d)
    s = json.loads((d / "scene.json").read_text())
    kitchen = next(r["id"] for r in s["rooms"] if r["type"] == "kitchen")
    s["objects"] = [o for o in s["objects"] if not (o["room"] == kitchen and o["category"] == "fridge")]
    (d / "scene.json").write_text(json.dumps(s))
    assert _incomplete(d) == [f"tiny00/{kitchen} (kitchen) has no fridge"]
