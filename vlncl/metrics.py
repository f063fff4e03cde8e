"""Navigation metrics, as pure functions over a viewpoint graph and trajectories.

All distances are geodesic: shortest paths on the navigation graph, edges
weighted by the Euclidean distance between viewpoints (R2R's evaluation,
Anderson et al. 2018). A trajectory that moves along a non-edge is an error,
not a number.
"""

from __future__ import annotations

import math
from typing import Sequence

import networkx as nx
import numpy as np

from .errors import VlnclError

SUCCESS_DISTANCE = 3.0  # metres (R2R)


class Geodesic:
    """All-pairs geodesic distances of one graph, computed once (Dijkstra, weight = edge length)."""

    def __init__(self, graph: nx.Graph):
        self.graph = graph
        self._d = dict(nx.all_pairs_dijkstra_path_length(graph, weight="weight"))

    def __call__(self, a: str, b: str) -> float:
        try:
            return self._d[a][b]
        except KeyError:
            raise VlnclError(f"no path between viewpoints {a} and {b}") from None


def check_walk(graph: nx.Graph, path: Sequence[str], what: str = "trajectory") -> None:
    """Raise if consecutive viewpoints of ``path`` are not joined by an edge (repeats are allowed: 'stay')."""
    for a, b in zip(path, path[1:]):
        if a != b and not graph.has_edge(a, b):
            raise VlnclError(f"{what} moves from {a} to {b}, which is not an edge of the navigation graph")


def trajectory_length(graph: nx.Graph, path: Sequence[str]) -> float:
    """TL: the summed edge lengths along the trajectory (Anderson et al. 2018)."""
    check_walk(graph, path)
    return float(sum(graph[a][b]["weight"] for a, b in zip(path, path[1:]) if a != b))


def navigation_error(dist: Geodesic, path: Sequence[str], goal: str) -> float:
    """NE: geodesic distance from the final viewpoint to the goal."""
    return dist(path[-1], goal)


def success(dist: Geodesic, path: Sequence[str], goal: str, threshold: float = SUCCESS_DISTANCE) -> float:
    """SR: 1 if NE < 3 m (Anderson et al. 2018)."""
    return float(navigation_error(dist, path, goal) < threshold)


def oracle_success(dist: Geodesic, path: Sequence[str], goal: str, threshold: float = SUCCESS_DISTANCE) -> float:
    """OSR: 1 if any viewpoint of the trajectory is < 3 m from the goal."""
    return float(min(dist(p, goal) for p in path) < threshold)


def spl(dist: Geodesic, graph: nx.Graph, path: Sequence[str], start: str, goal: str) -> float:
    """SPL = S * l / max(p, l): success weighted by (normalised inverse) path length (Anderson et al. 2018)."""
    shortest = dist(start, goal)
    taken = trajectory_length(graph, path)
    s = success(dist, path, goal)
    if shortest == 0:
        return s
    return s * shortest / max(taken, shortest)


def dtw(dist: Geodesic, path: Sequence[str], reference: Sequence[str]) -> float:
    """Dynamic time warping between two node sequences with geodesic cost."""
    n, m = len(path), len(reference)
    D = np.full((n + 1, m + 1), np.inf)
    D[0, 0] = 0.0
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            D[i, j] = dist(path[i - 1], reference[j - 1]) + min(D[i - 1, j], D[i, j - 1], D[i - 1, j - 1])
    return float(D[n, m])


def ndtw(dist: Geodesic, path: Sequence[str], reference: Sequence[str], threshold: float = SUCCESS_DISTANCE) -> float:
    """nDTW = exp(-DTW(P, R) / (d_th * |R|)) (Ilharco et al. 2019)."""
    return math.exp(-dtw(dist, path, reference) / (threshold * len(reference)))


def sdtw(dist: Geodesic, path: Sequence[str], reference: Sequence[str], threshold: float = SUCCESS_DISTANCE) -> float:
    """SDTW = 1[d(p_last, r_last) <= d_th] * nDTW (Ilharco et al. 2019); note the <= here."""
    return float(dist(path[-1], reference[-1]) <= threshold) * ndtw(dist, path, reference, threshold)


def cls(dist: Geodesic, graph: nx.Graph, path: Sequence[str], reference: Sequence[str], threshold: float = SUCCESS_DISTANCE) -> float:
    """CLS = PC * LS, coverage weighted by length score (Jain et al. 2019)."""
    pc = float(np.mean([math.exp(-min(dist(r, p) for p in path) / threshold) for r in reference]))
    epl = pc * trajectory_length(graph, reference)
    lp = trajectory_length(graph, path)
    if epl + abs(epl - lp) == 0:
        return pc
    return pc * epl / (epl + abs(epl - lp))


def episode_metrics(graph: nx.Graph, dist: Geodesic, path: Sequence[str], reference: Sequence[str]) -> dict[str, float]:
    """Every metric of one episode (trajectory ``path`` against the reference path)."""
    check_walk(graph, path)
    goal, start = reference[-1], reference[0]
    return {
        "tl": trajectory_length(graph, path),
        "ne": navigation_error(dist, path, goal),
        "sr": success(dist, path, goal),
        "osr": oracle_success(dist, path, goal),
        "spl": spl(dist, graph, path, start, goal),
        "ndtw": ndtw(dist, path, reference),
        "sdtw": sdtw(dist, path, reference),
        "cls": cls(dist, graph, path, reference),
    }


def summarise(per_episode: list[dict[str, float]]) -> dict[str, float]:
    """Means over episodes; SR, OSR, SPL, nDTW, SDTW and CLS in percent, TL and NE in metres."""
    if not per_episode:
        return {}
    out = {}
    for k in per_episode[0]:
        v = float(np.mean([e[k] for e in per_episode]))
        out[k] = 100 * v if k in ("sr", "osr", "spl", "ndtw", "sdtw", "cls") else v
    return out
