"""The navigation environment: candidates, moves, jumps back along the seen graph, stopping."""

from __future__ import annotations

import json
import math

import pytest

from vlncl.agent.env import NavEnv, view_towards
from vlncl.data.r2r import Graphs
from vlncl.errors import VlnclError
from vlncl.metrics import check_walk


def test_view_towards_matches_matterport_order():
    assert view_towards(0.0, 0.0) == 12
    assert view_towards(math.pi / 2, 0.0) == 15
    assert view_towards(-math.pi / 6, -0.6) == 11
    assert view_towards(math.pi, 0.6) == 30


def test_moves_jumps_and_stop(tiny_data, tiny_dir):
    graphs = Graphs(tiny_dir)
    ep = json.loads((tiny_data / "R2R_train.json").read_text())[0]
    env = NavEnv(graphs, observations=None, max_actions=5)
    (st,) = env.reset([ep])
    g = graphs[ep["scan"]]
    cands = env.candidates(st)
    assert {c.viewpoint for c in cands} == set(g.neighbors(st.viewpoint))
    for c in cands:
        assert -math.pi <= c.heading <= math.pi and c.distance == pytest.approx(g[st.viewpoint][c.viewpoint]["weight"])
    # Walk the reference path two steps, then jump back to the start: the route goes through the seen graph.
    env.step([ep["path"][1]])
    env.step([ep["path"][2]])
    env.step([ep["path"][0]])
    assert st.viewpoint == ep["path"][0] and st.trajectory[-1] == ep["path"][0] and len(st.trajectory) >= 5
    check_walk(g, st.trajectory)  # every hop of a jump is a real edge
    assert st.visited == ep["path"][:3]
    with pytest.raises(VlnclError, match="neither a neighbour"):
        far = next(n for n in g.nodes if n not in st.visited and not g.has_edge(st.viewpoint, n))
        env.step([far])
    env.step([None])
    assert st.done and env.all_done()


def test_max_actions_ends_the_episode(tiny_data, tiny_dir):
    graphs = Graphs(tiny_dir)
    ep = json.loads((tiny_data / "R2R_train.json").read_text())[0]
    env = NavEnv(graphs, observations=None, max_actions=2)
    (st,) = env.reset([ep])
    env.step([ep["path"][1]])
    env.step([ep["path"][0]])
    assert st.done and st.actions == 2
    env.step([ep["path"][1]])  # ignored once done
    assert st.viewpoint == ep["path"][0]
