"""Bring your own mesh: a two-room mesh with a door, built here, becomes a connected scene."""

from __future__ import annotations

import json

import networkx as nx
import numpy as np

from helpers import two_rooms_mesh
from vlncl.cli import main
from vlncl.scenes import build_from_mesh, load_graph
from vlncl.scenes.validate import check_scene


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
