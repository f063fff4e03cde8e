"""Bring your own mesh: a two-room mesh with a door, built here, becomes a connected scene."""

from __future__ import annotations

import json

import networkx as nx
import numpy as np
import trimesh

from vlncl.cli import main
from vlncl.scenes import build_from_mesh, load_graph
from vlncl.scenes.validate import check_scene


def two_rooms_mesh(up: str = "z") -> trimesh.Trimesh:
    """An 8 x 4 m floor, 2.6 m walls, and a middle wall at x = 4 with a 1 m door at y in [1.5, 2.5]."""
    B = trimesh.creation.box
    parts = [B([8, 4, 0.1], trimesh.transformations.translation_matrix([4, 2, -0.05]))]
    for center, size in [([4, -0.05, 1.3], [8.2, 0.1, 2.6]), ([4, 4.05, 1.3], [8.2, 0.1, 2.6]),
                         ([-0.05, 2, 1.3], [0.1, 4, 2.6]), ([8.05, 2, 1.3], [0.1, 4, 2.6]),
                         ([4, 0.75, 1.3], [0.1, 1.5, 2.6]), ([4, 3.25, 1.3], [0.1, 1.5, 2.6]),
                         ([4, 2, 2.35], [0.1, 1.0, 0.5]),   # lintel over the door
                         ([2, 2, 0.4], [0.8, 0.8, 0.8])]:  # a box of furniture in the first room
        parts.append(B(size, trimesh.transformations.translation_matrix(center)))
    m = trimesh.util.concatenate(parts)
    if up == "y":
        m.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    return m


def test_two_rooms_and_a_door(tmp_path):
    f = tmp_path / "rooms.obj"
    two_rooms_mesh().export(f)
    d = build_from_mesh(f, "myscan", tmp_path / "out")
    assert (tmp_path / "out" / "scenes.txt").read_text().split() == ["myscan"]
    g = load_graph(d / "connectivity.json")
    assert nx.is_connected(g) and g.number_of_nodes() >= 6
    xs = np.array([g.nodes[n]["position"][0] for n in g.nodes])
    assert (xs < 3.9).any() and (xs > 4.1).any()  # viewpoints in both rooms
    crossing = [(a, b) for a, b in g.edges if (g.nodes[a]["position"][0] - 4) * (g.nodes[b]["position"][0] - 4) < 0]
    assert crossing, "no edge goes through the door"
    for a, b in crossing:  # ... and every crossing edge passes through the door opening
        pa, pb = g.nodes[a]["position"], g.nodes[b]["position"]
        t = (4 - pa[0]) / (pb[0] - pa[0])
        assert 1.5 < pa[1] + t * (pb[1] - pa[1]) < 2.5
    for n in g.nodes:  # no viewpoint inside the furniture box
        x, y, _ = g.nodes[n]["position"]
        assert not (1.6 < x < 2.4 and 1.6 < y < 2.4)
    assert check_scene(d) == []
    scene = json.loads((d / "scene.json").read_text())
    assert scene["floor_z"] == 0.0 and scene["scene_set"] == "custom"


def test_y_up_ply_and_scale_via_cli(tmp_path, capsys):
    f = tmp_path / "rooms.ply"
    m = two_rooms_mesh(up="y")
    m.apply_scale(100.0)  # centimetres
    m.export(f)
    rc = main(["build-scenes", "--from-mesh", str(f), "--scene-id", "cm", "--up", "y", "--scale", "0.01",
               "--out", str(tmp_path / "out"), "-q"])
    assert rc == 0
    g = load_graph(tmp_path / "out" / "cm" / "connectivity.json")
    assert nx.is_connected(g) and g.number_of_nodes() >= 6
    z = {round(g.nodes[n]["position"][2], 3) for n in g.nodes}
    assert z == {1.5}
