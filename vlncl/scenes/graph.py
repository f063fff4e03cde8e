"""Viewpoints and navigable edges, checked by ray casts against the compiled MuJoCo geometry.

This follows the HM3D-AutoVLN recipe (see REFERENCE.md): sample many floor
points, greedily keep viewpoints about 1.5-2.5 m apart, join two viewpoints
when they are at most ``MAX_EDGE`` metres apart and a body-sized bundle of rays
between them is free, and drop small connected components.

The same checks serve procedural houses, user meshes and the tests:

* :meth:`RayCaster.on_floor` - a ray cast down from above the point first hits
  a floor surface (group 0) at floor height, not furniture; a ray up finds
  head room; short horizontal rays find no wall or furniture within a body radius;
* :meth:`RayCaster.segment_free` - the straight walk between two viewpoints is
  free at several heights and with a lateral offset on each side.
"""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx
import numpy as np

from .mjcf import GROUP_FLOOR, GROUP_FURNITURE, GROUP_STRUCTURE

CAMERA_HEIGHT = 1.5  # metres above the floor, as in Matterport3D
MAX_EDGE = 3.0  # longest navigable edge, metres
MIN_SPACING = 1.7  # between two room viewpoints, metres
DOOR_SPACING = 1.1  # between a doorway viewpoint and any other
BODY_RADIUS = 0.22  # free radius around a standing viewpoint, metres
HEADROOM = 1.9  # clear height above a viewpoint, metres
# Heights of the rays of an edge test: every 5 cm from 10 cm to 1.9 m (the camera's 1.5 m included).
# Dense, because tables and chairs are open underneath: a ray between their legs and one over
# their top both pass, so only a ray at the height of the top itself (4-5 cm thick) finds it.
EDGE_HEIGHTS = tuple(round(0.1 + 0.05 * k, 2) for k in range(37))
EDGE_LATERAL = 0.15  # lateral offset of the side rays of an edge test, metres

_BLOCKING = (GROUP_FLOOR, GROUP_STRUCTURE, GROUP_FURNITURE)


def _groups(*groups: int) -> np.ndarray:
    g = np.zeros(6, np.uint8)
    g[list(groups)] = 1
    return g


class RayCaster:
    """Ray casts against a static MuJoCo model (``mj_ray`` on the real triangles of every mesh)."""

    def __init__(self, model, floor_z: float = 0.0):
        import mujoco

        self._mj = mujoco
        self.model = model
        self.data = mujoco.MjData(model)
        mujoco.mj_forward(model, self.data)
        self.floor_z = floor_z
        self._geomid = np.zeros(1, np.int32)
        self._blocking = _groups(*_BLOCKING)
        self._walls_furniture = _groups(GROUP_STRUCTURE, GROUP_FURNITURE)

    def cast(self, origin, direction, groups: np.ndarray | None = None) -> tuple[float, int]:
        """Distance to the first hit along a unit direction (inf if none) and the geom id hit (-1 if none)."""
        d = np.asarray(direction, float)
        d = d / np.linalg.norm(d)
        dist = self._mj.mj_ray(
            self.model, self.data, np.asarray(origin, float), d,
            self._blocking if groups is None else groups, 1, -1, self._geomid,
        )
        gid = int(self._geomid[0])
        return (float("inf"), -1) if dist < 0 else (float(dist), gid)

    def on_floor(self, x: float, y: float, floor_z: float | None = None, radius: float = BODY_RADIUS) -> bool:
        """True if a person could stand at (x, y): on a floor, under no furniture, clear of walls."""
        fz = self.floor_z if floor_z is None else floor_z
        top = fz + 1.2
        dist, gid = self.cast((x, y, top), (0, 0, -1))
        if gid < 0 or self.model.geom_group[gid] != GROUP_FLOOR or abs(dist - 1.2) > 0.03:
            return False
        up, _ = self.cast((x, y, fz + 0.05), (0, 0, 1), self._walls_furniture)
        if up < HEADROOM:
            return False
        for h in (0.3, 1.0):
            for a in np.arange(8) * np.pi / 4:
                d, _ = self.cast((x, y, fz + h), (np.cos(a), np.sin(a), 0), self._walls_furniture)
                if d < radius:
                    return False
        return True

    def segment_free(self, p, q, heights=EDGE_HEIGHTS, lateral: float = EDGE_LATERAL) -> bool:
        """True if walking the straight line from floor point p to q is unobstructed.

        Rays run between p and q (floor points, z = floor height), in both directions, at each height in
        ``heights`` above the floor, plus rays offset sideways by ``lateral`` on each
        side at 0.45 m and 1.0 m. A ray is free if it hits nothing before reaching the other end.
        """
        p, q = np.asarray(p, float), np.asarray(q, float)
        v = q - p
        length = float(np.linalg.norm(v))
        if length < 1e-6:
            return True
        side = np.array([-v[1], v[0], 0.0])
        side = side / (np.linalg.norm(side) + 1e-12)
        offsets = [np.array([0, 0, h]) for h in heights]
        if lateral > 0:
            offsets += [np.array([0, 0, h]) + s * lateral * side for s in (-1, 1) for h in (0.45, 1.0)]
        # Cast both ways: a ray that grazes an edge or a face can miss it in one direction only.
        for off in offsets:
            if self.cast(p + off, v, self._walls_furniture)[0] < length:
                return False
            if self.cast(q + off, -v, self._walls_furniture)[0] < length:
                return False
        return True

    def line_of_sight(self, p, q, height: float = CAMERA_HEIGHT) -> bool:
        """True if the camera at p sees the camera at q (a single ray at camera height)."""
        return self.segment_free(p, q, heights=(height,), lateral=0.0)


def greedy_viewpoints(
    candidates: np.ndarray,
    rng: np.random.Generator,
    accept,
    fixed: np.ndarray | None = None,
    spacing: float = MIN_SPACING,
    fixed_spacing: float = DOOR_SPACING,
    groups: np.ndarray | None = None,
) -> np.ndarray:
    """Keep candidates (in random order) that are far enough from all kept points and pass ``accept``.

    Args:
        candidates: (M, 2) floor points.
        rng: shuffles the candidates.
        accept: callable (x, y) -> bool, the ray-cast floor check.
        fixed: (K, 2) points kept first (doorway viewpoints).
        spacing: minimum distance between two kept candidates.
        fixed_spacing: minimum distance between a candidate and a fixed point.
        groups: (M,) labels (rooms); ``spacing`` applies only within a group, so that
            viewpoints on the two sides of a wall do not crowd each other out.

    Returns:
        (K + n, 2) the fixed points followed by the kept candidates.
    """
    fixed = np.zeros((0, 2)) if fixed is None else np.asarray(fixed, float)
    groups = np.zeros(len(candidates), int) if groups is None else np.asarray(groups)
    kept: list[int] = []
    for i in rng.permutation(len(candidates)):
        c = candidates[i]
        if len(fixed) and np.min(np.linalg.norm(fixed - c, axis=1)) < fixed_spacing:
            continue
        same = [k for k in kept if groups[k] == groups[i]]
        if same and np.min(np.linalg.norm(candidates[same] - c, axis=1)) < spacing:
            continue
        if accept(float(c[0]), float(c[1])):
            kept.append(int(i))
    return np.concatenate([fixed, candidates[kept].reshape(-1, 2)])


@dataclass
class ViewpointGraph:
    """Viewpoints (floor points), their navigable edges and mutual visibility."""

    points: np.ndarray  # (N, 3) floor points
    unobstructed: np.ndarray  # (N, N) bool, symmetric
    visible: np.ndarray  # (N, N) bool, symmetric

    def nx_graph(self) -> nx.Graph:
        g = nx.Graph()
        g.add_nodes_from(range(len(self.points)))
        for i, j in zip(*np.nonzero(np.triu(self.unobstructed, 1))):
            g.add_edge(int(i), int(j), weight=float(np.linalg.norm(self.points[i] - self.points[j])))
        return g

    def subset(self, keep: list[int]) -> "ViewpointGraph":
        k = np.array(sorted(keep))
        return ViewpointGraph(self.points[k], self.unobstructed[np.ix_(k, k)], self.visible[np.ix_(k, k)])


def connect(points: np.ndarray, caster: RayCaster, max_edge: float = MAX_EDGE, forbid=None) -> ViewpointGraph:
    """Edges where two viewpoints are within ``max_edge`` and the walk between them is free.

    ``visible`` is the camera-height line of sight, at any distance. ``forbid(i, j)``
    may veto an edge (two doorways in the same wall, whose straight line runs inside it).
    """
    n = len(points)
    unob = np.zeros((n, n), bool)
    vis = np.zeros((n, n), bool)
    for i in range(n):
        for j in range(i + 1, n):
            d = float(np.linalg.norm(points[i][:2] - points[j][:2]))
            if forbid is not None and forbid(i, j):
                continue
            if d <= max_edge and caster.segment_free(points[i], points[j]):
                unob[i, j] = unob[j, i] = True
                vis[i, j] = vis[j, i] = True
            elif caster.line_of_sight(points[i], points[j]):
                vis[i, j] = vis[j, i] = True
    return ViewpointGraph(points, unob, vis)


def largest_component(vg: ViewpointGraph) -> tuple[ViewpointGraph, list[int]]:
    """Drop every node outside the largest connected component; returns the graph and the kept indices."""
    g = vg.nx_graph()
    comp = max(nx.connected_components(g), key=lambda c: (len(c), -min(c)))
    keep = sorted(comp)
    return vg.subset(keep), keep


def add_point(vg: ViewpointGraph, p: np.ndarray, caster: RayCaster, max_edge: float = MAX_EDGE) -> ViewpointGraph:
    """The graph with one more viewpoint ``p`` (a floor point) and its edges and visibility."""
    n = len(vg.points)
    unob = np.zeros((n + 1, n + 1), bool)
    vis = np.zeros((n + 1, n + 1), bool)
    unob[:n, :n], vis[:n, :n] = vg.unobstructed, vg.visible
    for j in range(n):
        q = vg.points[j]
        if float(np.linalg.norm(p[:2] - q[:2])) <= max_edge and caster.segment_free(p, q):
            unob[n, j] = unob[j, n] = vis[n, j] = vis[j, n] = True
        elif caster.line_of_sight(p, q):
            vis[n, j] = vis[j, n] = True
    return ViewpointGraph(np.concatenate([vg.points, p[None]]), unob, vis)


def bridge_components(vg: ViewpointGraph, candidates: np.ndarray, caster: RayCaster, accept,
                      max_edge: float = MAX_EDGE, min_gap: float = 0.8) -> tuple[ViewpointGraph, int]:
    """Add viewpoints from ``candidates`` (floor points) that join separate components.

    Greedy spacing can leave gaps a little wider than ``max_edge``, for example
    along a narrow hallway. A candidate qualifies if it passes ``accept`` and
    has free edges into at least two components; the one joining most is added,
    until the graph is connected or no candidate helps.

    Returns:
        The new graph and the number of viewpoints added.
    """
    added = 0
    tried: set[int] = set()
    while True:
        g = vg.nx_graph()
        comps = list(nx.connected_components(g))
        if len(comps) <= 1:
            return vg, added
        label = np.zeros(len(vg.points), int)
        for k, c in enumerate(comps):
            label[list(c)] = k
        best, best_n = None, 1
        for i, c in enumerate(candidates):
            if i in tried:
                continue
            d = np.linalg.norm(vg.points[:, :2] - c[:2], axis=1)
            if d.min() < min_gap:
                continue
            near = np.nonzero(d <= max_edge)[0]
            if len(set(label[near])) < 2:
                continue
            tried.add(i)
            if not accept(float(c[0]), float(c[1])):
                continue
            joined = {label[j] for j in near if caster.segment_free(c, vg.points[j])}
            if len(joined) > best_n:
                best, best_n = c, len(joined)
                if best_n == len(comps):
                    break
        if best is None:
            return vg, added
        vg = add_point(vg, np.asarray(best, float), caster, max_edge)
        added += 1
