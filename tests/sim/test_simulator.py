"""The MatterSim-like Simulator: navigable locations, their order, actions and errors."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from vlncl.errors import VlnclError
from vlncl.scenes import load_graph
from vlncl.sim.simulator import Simulator

R2R_SAMPLE = Path(__file__).resolve().parents[2].parent / "shared" / "r2r-sample"


def _start(tiny_dir, scan="tiny00", k=0):
    vps = json.loads((tiny_dir / scan / "scene.json").read_text())["viewpoints"]
    return vps[k]["id"]


def test_navigable_locations_match_graph_and_angle_order(tiny_dir):
    g = load_graph(tiny_dir / "tiny00" / "connectivity.json")
    sim = Simulator(tiny_dir, restrict_to_fov=False)
    for vp in list(g.nodes)[:6]:
        sim.new_episode(["tiny00"], [vp], [0.3], [0.0])
        st = sim.get_state()[0]
        nav = st.navigable_locations
        assert nav[0].viewpoint_id == vp and nav[0].rel_distance == 0.0
        assert {n.viewpoint_id for n in nav[1:]} == set(g.neighbors(vp))
        angles = [math.hypot(n.rel_heading, n.rel_elevation) for n in nav[1:]]
        assert angles == sorted(angles)
        for n in nav[1:]:  # rel_heading: positive to the right of the view, like heading
            p, q = g.nodes[vp]["position"], g.nodes[n.viewpoint_id]["position"]
            expect = math.atan2(q[0] - p[0], q[1] - p[1]) - st.heading
            assert math.isclose(math.remainder(n.rel_heading - expect, 2 * math.pi), 0.0, abs_tol=1e-9)
            assert n.rel_distance == pytest.approx(((q - p) ** 2).sum() ** 0.5)


def test_field_of_view_filter_covers_all_neighbours_over_a_turn(tiny_dir):
    g = load_graph(tiny_dir / "tiny00" / "connectivity.json")
    vp = max(g.nodes, key=g.degree)
    sim = Simulator(tiny_dir)  # MatterSim: only neighbours inside the 60 degree view
    sim.new_episode(["tiny00"], [vp], [0.0], [0.0])
    seen = set()
    for _ in range(12):
        st = sim.get_state()[0]
        assert all(abs(n.rel_heading) <= math.radians(30) + 1e-9 for n in st.navigable_locations[1:])
        seen |= {n.viewpoint_id for n in st.navigable_locations[1:]}
        sim.make_action([0], [1.0], [0.0])  # discretized: one 30 degree step right
    assert seen == set(g.neighbors(vp))
    assert sim.get_state()[0].heading == pytest.approx(0.0) and sim.get_state()[0].step == 12


def test_discretized_angles_and_view_index(tiny_dir):
    sim = Simulator(tiny_dir)
    sim.new_episode(["tiny00", "tiny01"], [_start(tiny_dir), _start(tiny_dir, "tiny01")], [math.radians(95), 0.0], [0.0, -0.4])
    a, b = sim.get_state()
    assert a.heading == pytest.approx(math.radians(90)) and a.view_index == 15
    assert b.elevation == pytest.approx(-math.pi / 6) and b.view_index == 0
    sim.make_action([0, 0], [-0.1, 0.0], [1.0, 1.0])
    a, b = sim.get_state()
    assert a.heading == pytest.approx(math.radians(60)) and a.view_index == 26
    assert b.view_index == 12


def test_moving_along_an_edge_keeps_heading(tiny_dir):
    sim = Simulator(tiny_dir, restrict_to_fov=False)
    sim.new_episode(["tiny00"], [_start(tiny_dir)], [0.5], [0.0])
    st = sim.get_state()[0]
    target = st.navigable_locations[1].viewpoint_id
    sim.make_action([1], [0.0], [0.0])
    st2 = sim.get_state()[0]
    assert st2.location.viewpoint_id == target and st2.heading == st.heading and st2.step == 1
    sim.make_action([st.location.viewpoint_id], [0.0], [0.0])  # a move may name the neighbour's id
    assert sim.get_state()[0].location.viewpoint_id == st.location.viewpoint_id


def test_bad_moves_name_the_viewpoint(tiny_dir):
    g = load_graph(tiny_dir / "tiny00" / "connectivity.json")
    vp = _start(tiny_dir)
    far = next(n for n in g.nodes if n != vp and not g.has_edge(vp, n))
    sim = Simulator(tiny_dir)
    sim.new_episode(["tiny00"], [vp], [0.0], [0.0])
    with pytest.raises(VlnclError, match=f"viewpoint {far} is not navigable from {vp}"):
        sim.make_action([far], [0.0], [0.0])
    with pytest.raises(VlnclError, match=f"invalid action index 99 at viewpoint {vp}"):
        sim.make_action([99], [0.0], [0.0])
    with pytest.raises(VlnclError, match="unknown scan 'nope'"):
        sim.new_episode(["nope"], [vp], [0.0], [0.0])
    with pytest.raises(VlnclError, match="unknown viewpoint 'xyz'"):
        sim.new_episode(["tiny00"], ["xyz"], [0.0], [0.0])


@pytest.mark.render
def test_rendered_state(tiny_dir):
    with Simulator(tiny_dir, render=True, resolution=32, depth=True) as sim:
        sim.new_episode(["tiny00"], [_start(tiny_dir)], [0.0], [0.0])
        st = sim.get_state()[0]
        assert st.rgb.shape == (32, 32, 3) and st.depth.shape == (32, 32)
        assert st.rgb.std() > 5 and 0.05 < st.depth.min() and st.depth.max() < 20


def test_real_matterport_graphs_load():
    if not R2R_SAMPLE.is_dir():
        pytest.skip(f"{R2R_SAMPLE} is absent: the real-R2R sample lives in ../shared (not shipped with the repo)")
    sim = Simulator(R2R_SAMPLE / "connectivity", restrict_to_fov=False)
    scan = "17DRP5sb8fy"
    g = load_graph(R2R_SAMPLE / "connectivity" / f"{scan}_connectivity.json")
    vp = next(iter(g.nodes))
    sim.new_episode([scan], [vp], [0.0], [0.0])
    assert {n.viewpoint_id for n in sim.get_state()[0].navigable_locations[1:]} == set(g.neighbors(vp))
