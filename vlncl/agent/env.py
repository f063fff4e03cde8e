"""A batched navigation environment over viewpoint graphs, fed by an observation provider.

At each step an agent sees its viewpoint's 36 view features and its candidates:
the graph neighbours, each with the feature of the discretized view that looks
towards it and its heading, elevation and distance relative to the agent. An
action is ``None`` (stop) or a viewpoint id: a neighbour, or any node the agent
has visited, which it reaches along the shortest path through the part of the
graph it has seen (TD-STP's global action space).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import networkx as nx
import numpy as np

from ..errors import VlnclError

N_VIEWS, N_HEADINGS = 36, 12
ANGLE = math.pi / 6


def view_towards(rel_heading_world: float, elevation: float) -> int:
    """Index of the discretized view that looks closest to a world heading (clockwise from +y) and elevation."""
    col = int(round((rel_heading_world % (2 * math.pi)) / ANGLE)) % N_HEADINGS
    row = 0 if elevation < -ANGLE / 2 else (2 if elevation > ANGLE / 2 else 1)
    return row * N_HEADINGS + col


@dataclass
class Candidate:
    viewpoint: str
    view_index: int  # the view that looks towards it
    heading: float  # relative to the agent's heading, radians, positive to the right
    elevation: float
    distance: float


@dataclass
class AgentState:
    """One agent's episode so far."""

    episode: dict
    scan: str
    viewpoint: str
    heading: float  # world heading, radians (clockwise from +y)
    trajectory: list[str] = field(default_factory=list)  # every viewpoint passed through, start included
    visited: list[str] = field(default_factory=list)  # distinct visited nodes, in order of first visit
    seen_graph: nx.Graph = field(default_factory=nx.Graph)  # edges walked or observed from visited nodes
    done: bool = False
    actions: int = 0


class NavEnv:
    """Batched environment.

    Args:
        graphs: scan -> networkx graph with node ``position`` (e.g. :class:`vlncl.data.r2r.Graphs`).
        observations: an observation provider (``features(scan, viewpoint) -> (36, D)``).
        max_actions: episode length limit (TD-STP uses about 15).
    """

    def __init__(self, graphs, observations, max_actions: int = 15):
        self.graphs, self.obs, self.max_actions = graphs, observations, max_actions
        self.states: list[AgentState] = []
        self._nbrs: dict[tuple[str, str], list] = {}

    def reset(self, episodes: list[dict]) -> list[AgentState]:
        self.states = []
        for ep in episodes:
            g = self.graphs[ep["scan"]]
            start = ep["path"][0]
            if start not in g:
                raise VlnclError(f"episode {ep.get('path_id')}: start {start} is not in the graph of {ep['scan']}")
            st = AgentState(ep, ep["scan"], start, float(ep["heading"]), [start], [start])
            st.seen_graph.add_node(start)
            self._observe_edges(st)
            self.states.append(st)
        return self.states

    def _observe_edges(self, st: AgentState) -> None:
        g = self.graphs[st.scan]
        for nb in g.neighbors(st.viewpoint):
            st.seen_graph.add_edge(st.viewpoint, nb, weight=g[st.viewpoint][nb]["weight"])

    def neighbours(self, scan: str, viewpoint: str) -> list[tuple[str, int, float, float, float]]:
        """(neighbour, view index, world heading, elevation, distance) of a viewpoint's neighbours, sorted; memoised."""
        k = (scan, viewpoint)
        out = self._nbrs.get(k)
        if out is None:
            g = self.graphs[scan]
            p = np.asarray(g.nodes[viewpoint]["position"], dtype=float)
            out = []
            for nb in sorted(g.neighbors(viewpoint)):
                d = np.asarray(g.nodes[nb]["position"], dtype=float) - p
                world = math.atan2(d[0], d[1])
                elev = math.atan2(d[2], math.hypot(d[0], d[1]))
                out.append((nb, view_towards(world, elev), world, elev, float(np.linalg.norm(d))))
            self._nbrs[k] = out
        return out

    def candidates(self, st: AgentState) -> list[Candidate]:
        return [Candidate(nb, vi, (world - st.heading + math.pi) % (2 * math.pi) - math.pi, elev, dist)
                for nb, vi, world, elev, dist in self.neighbours(st.scan, st.viewpoint)]

    def features(self, st: AgentState) -> np.ndarray:
        """(36, D) features of the agent's current viewpoint."""
        return self.obs.features(st.scan, st.viewpoint)

    def step(self, actions: list[str | None]) -> None:
        """Apply one action per agent: ``None`` stops; a viewpoint id moves (a visited node: along the seen graph)."""
        if len(actions) != len(self.states):
            raise VlnclError(f"step: expected {len(self.states)} actions, got {len(actions)}")
        for st, a in zip(self.states, actions):
            if st.done:
                continue
            st.actions += 1
            if a is None:
                st.done = True
                continue
            g = self.graphs[st.scan]
            if g.has_edge(st.viewpoint, a):
                route = [st.viewpoint, a]
            elif a in st.visited:
                route = nx.shortest_path(st.seen_graph, st.viewpoint, a, weight="weight")
            else:
                raise VlnclError(f"{a} is neither a neighbour of {st.viewpoint} nor a visited node (scan {st.scan})")
            for prev, nxt in zip(route, route[1:]):
                pp, qq = np.asarray(g.nodes[prev]["position"]), np.asarray(g.nodes[nxt]["position"])
                st.heading = math.atan2(qq[0] - pp[0], qq[1] - pp[1]) % (2 * math.pi)
                st.trajectory.append(nxt)
            st.viewpoint = a
            if a not in st.visited:
                st.visited.append(a)
            self._observe_edges(st)
            if st.actions >= self.max_actions:
                st.done = True

    def all_done(self) -> bool:
        return all(s.done for s in self.states)
