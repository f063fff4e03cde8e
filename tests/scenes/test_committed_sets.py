"""Every scene of every committed set passes the structural checks.

Each check is run directly, per scene, so a failure names the scene and the
check. ``test_checks_can_fail`` proves that the checks catch broken scenes.
"""

from __future__ import annotations

import json
import shutil

import networkx as nx
import numpy as np
import pytest

from helpers import committed_scene_dirs
from vlncl.scenes.connectivity import load_connectivity, load_graph
from vlncl.scenes.mjcf import compile_with_warnings
from vlncl.scenes.validate import check_geometry, check_graph, check_schema, check_scene

SCENES = committed_scene_dirs()
IDS = [f"{d.parent.name}/{d.name}" for d in SCENES]


def test_there_are_committed_scenes():
    assert len(SCENES) >= 5
    sets = {d.parent.name for d in SCENES}
    assert "tiny" in sets


@pytest.mark.parametrize("scene", SCENES, ids=IDS)
def test_compiles_with_zero_warnings(scene):
    model, warns = compile_with_warnings(scene / "scene.xml")
    assert warns == []
    assert model.ngeom > 10 and model.nmesh == model.ngeom


@pytest.mark.parametrize("scene", SCENES, ids=IDS)
def test_connectivity_matches_matterport_schema(scene):
    entries = json.loads((scene / "connectivity.json").read_text())
    n = len(entries)
    assert n >= 2
    for e in entries:
        assert set(e) >= {"image_id", "pose", "included", "visible", "unobstructed", "height"}
        assert len(e["pose"]) == 16 and all(isinstance(v, float) for v in e["pose"])
        assert e["pose"][12:] == [0.0, 0.0, 0.0, 1.0]
        assert len(e["unobstructed"]) == n and len(e["visible"]) == n
        assert all(isinstance(v, bool) for v in e["unobstructed"] + e["visible"])
        assert e["height"] == 1.5 and e["included"] is True
    assert check_schema(scene) == []


@pytest.mark.parametrize("scene", SCENES, ids=IDS)
def test_graph_connected_and_symmetric(scene):
    entries = load_connectivity(scene / "connectivity.json")
    unob = np.array([e["unobstructed"] for e in entries])
    assert (unob == unob.T).all() and not np.diag(unob).any()
    g = load_graph(scene / "connectivity.json")
    assert nx.is_connected(g)
    lengths = [w for _, _, w in g.edges(data="weight")]
    assert max(lengths) <= 3.0 + 1e-6
    assert check_graph(scene) == []


@pytest.mark.parametrize("scene", SCENES, ids=IDS)
def test_viewpoints_on_floor_and_edges_free(scene):
    model, _ = compile_with_warnings(scene / "scene.xml")
    assert check_geometry(scene, model) == []


@pytest.mark.parametrize("scene", SCENES, ids=IDS)
def test_every_room_reachable_with_semantics(scene):
    s = json.loads((scene / "scene.json").read_text())
    rooms = {r["id"] for r in s["rooms"]}
    assert {v["room"] for v in s["viewpoints"]} == rooms
    for o in s["objects"]:
        assert o["room"] in rooms
        lo, hi = np.array(o["bbox"]["min"]), np.array(o["bbox"]["max"])
        assert (hi > lo).all() and np.allclose(o["position"], (lo + hi) / 2, atol=1e-3)
    # Camera height is 1.5 m above the floor for every viewpoint.
    assert all(abs(v["position"][2] - 1.5) < 1e-6 for v in s["viewpoints"])


def _copy(scene, tmp_path):
    dst = tmp_path / scene.name
    shutil.copytree(scene, dst)
    return dst


def test_checks_can_fail(tmp_path, tiny_dir):
    """Break a copy of a scene in four ways; each check must report it."""
    src = tiny_dir / "tiny00"
    # 1. an asymmetric, disconnected graph
    d = _copy(src, tmp_path / "a")
    entries = json.loads((d / "connectivity.json").read_text())
    for e in entries:
        e["unobstructed"] = [False] * len(entries)
    entries[0]["unobstructed"][1] = True
    (d / "connectivity.json").write_text(json.dumps(entries))
    probs = check_graph(d)
    assert any("not symmetric" in p for p in probs) and any("not connected" in p for p in probs)
    # 2. a viewpoint moved into a wall / outside the house
    d = _copy(src, tmp_path / "b")
    entries = json.loads((d / "connectivity.json").read_text())
    entries[0]["pose"][3] = -5.0
    (d / "connectivity.json").write_text(json.dumps(entries))
    model, _ = compile_with_warnings(d / "scene.xml")
    assert any("not on a clear floor" in p for p in check_geometry(d, model))
    # 3. an edge through a wall: join the two viewpoints farthest apart in x that see no line between them
    d = _copy(src, tmp_path / "c")
    entries = json.loads((d / "connectivity.json").read_text())
    vis = np.array([e["visible"] for e in entries])
    i, j = np.argwhere(~vis & ~np.eye(len(entries), dtype=bool))[0]
    entries[i]["unobstructed"][j] = entries[j]["unobstructed"][i] = True
    (d / "connectivity.json").write_text(json.dumps(entries))
    assert any("blocked" in p for p in check_geometry(d, model))
    # 4. a schema violation
    d = _copy(src, tmp_path / "d")
    entries = json.loads((d / "connectivity.json").read_text())
    entries[2]["pose"] = entries[2]["pose"][:12]
    (d / "connectivity.json").write_text(json.dumps(entries))
    assert any("16 finite numbers" in p for p in check_scene(d))


def test_warning_capture_sees_a_real_warning(tmp_path):
    """compile_with_warnings must report MuJoCo's compiler warnings (else 'zero warnings' proves nothing)."""
    xml = tmp_path / "w.xml"
    xml.write_text(
        '<mujoco><worldbody><flexcomp name="f" type="grid" count="3 3 1" spacing=".05 .05 .05" radius=".01" dim="2"/>'
        "</worldbody></mujoco>"
    )
    _, warns = compile_with_warnings(xml)
    assert any("rigid" in w for w in warns)
