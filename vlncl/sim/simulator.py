"""A batched simulator with Matterport3DSimulator's API, over vlncl scenes or Matterport graphs.

Users with MatterSim habits will recognise it::

    sim = Simulator("assets/scenes/tiny", render=True)
    sim.new_episode(["tiny00"], [vp], [0.0], [0.0])
    state = sim.get_state()[0]          # scan_id, step, location, heading, elevation, view_index,
                                        # navigable_locations, rgb, depth
    sim.make_action([1], [0.0], [0.0])  # move to navigable_locations[1]

Semantics follow MatterSim (``src/lib/MatterSim.cpp``): ``navigable_locations[0]``
is the current viewpoint ("stay"); the rest are the graph neighbours inside the
camera's horizontal field of view, sorted by their angular distance from the
view centre. ``rel_heading`` is positive to the right (clockwise), like
heading. Moving keeps the camera's heading and elevation. With
``discretized=True`` (the R2R setting) heading snaps to 30 degree steps,
elevation to -30/0/+30, and a non-zero delta turns by one step.

An action may also name the target viewpoint id directly; it must be a graph
neighbour of the current viewpoint (a move that is not navigable raises an
error naming both viewpoints).
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..scenes.connectivity import connectivity_files, load_graph
from .render import ANGLE_STEP, N_HEADINGS

_TWO_PI = 2 * math.pi


@dataclass
class Location:
    """A viewpoint as seen from the agent's camera (MatterSim's ``Viewpoint``)."""

    viewpoint_id: str
    ix: int
    x: float
    y: float
    z: float
    rel_heading: float = 0.0
    rel_elevation: float = 0.0
    rel_distance: float = 0.0


@dataclass
class SimState:
    """One agent's state (MatterSim's ``SimState``)."""

    scan_id: str
    step: int
    location: Location
    heading: float
    elevation: float
    view_index: int
    navigable_locations: list[Location] = field(default_factory=list)
    rgb: np.ndarray | None = None
    depth: np.ndarray | None = None


class _Scan:
    def __init__(self, scan_id: str, path: Path):
        g = load_graph(path)
        self.scan_id, self.graph = scan_id, g
        self.ids = list(g.nodes)
        self.index = {v: i for i, v in enumerate(self.ids)}
        self.pos = {v: np.asarray(g.nodes[v]["position"], float) for v in self.ids}


def wrap_angle(a: float) -> float:
    """An angle in (-pi, pi]."""
    a = math.fmod(a + math.pi, _TWO_PI)
    if a <= 0:
        a += _TWO_PI
    return a - math.pi


class Simulator:
    """Batched MatterSim-style simulator.

    Args:
        scenes: a vlncl scene-set folder, or a Matterport connectivity folder (graph only, no rendering).
        render: render ``rgb`` (and ``depth``) for each state's current view.
        resolution, vfov: camera image size (square) and vertical field of view in degrees.
        depth: also render depth (metres).
        discretized: MatterSim's ``setDiscretizedViewingAngles``.
        restrict_to_fov: list only neighbours inside the horizontal field of view, as MatterSim does;
            False lists every neighbour (still sorted by angle).
        max_renderers: scenes whose renderer is kept open at once (each holds a GL context).
    """

    def __init__(self, scenes: str | Path, render: bool = False, resolution: int = 128, vfov: float = 60.0,
                 depth: bool = False, discretized: bool = True, restrict_to_fov: bool = True, max_renderers: int = 4):
        self.root = Path(scenes)
        self._files = connectivity_files(self.root)
        self._scans: dict[str, _Scan] = {}
        self.render, self.resolution, self.vfov, self.depth = render, resolution, float(vfov), depth
        self.discretized, self.restrict_to_fov = discretized, restrict_to_fov
        self.hfov = math.radians(vfov)  # square images: horizontal FOV = vertical FOV
        self._renderers: OrderedDict = OrderedDict()
        self._max_renderers = max_renderers
        self._states: list[SimState] = []

    # ------------------------------------------------------------------ graph access

    def scan(self, scan_id: str) -> _Scan:
        if scan_id not in self._scans:
            if scan_id not in self._files:
                known = ", ".join(sorted(self._files)[:8])
                raise VlnclError(f"unknown scan {scan_id!r} in {self.root}; known: {known}")
            self._scans[scan_id] = _Scan(scan_id, self._files[scan_id])
        return self._scans[scan_id]

    def _renderer(self, scan_id: str):
        from .render import PanoramaRenderer

        if scan_id in self._renderers:
            self._renderers.move_to_end(scan_id)
            return self._renderers[scan_id]
        xml = self.root / scan_id / "scene.xml"
        if not xml.is_file():
            raise VlnclError(f"{xml}: not found; rendering needs a vlncl scene folder (Matterport graphs have no geometry)")
        while len(self._renderers) >= self._max_renderers:
            _, old = self._renderers.popitem(last=False)
            old.close()
        r = PanoramaRenderer(xml, self.resolution, self.vfov, depth=self.depth)
        self._renderers[scan_id] = r
        return r

    # ------------------------------------------------------------------ angles

    def _set_angles(self, st: SimState, heading: float, elevation: float) -> None:
        h = math.fmod(heading, _TWO_PI)
        if h < 0:
            h += _TWO_PI
        if self.discretized:
            step = int(round(h / ANGLE_STEP)) % N_HEADINGS
            h = step * ANGLE_STEP
            if elevation < -ANGLE_STEP / 2:
                e, row = -ANGLE_STEP, 0
            elif elevation > ANGLE_STEP / 2:
                e, row = ANGLE_STEP, 2
            else:
                e, row = 0.0, 1
            st.view_index = row * N_HEADINGS + step
        else:
            e = max(-math.pi / 2, min(math.pi / 2, elevation))
            step = int(round(h / ANGLE_STEP)) % N_HEADINGS
            row = 0 if e < -ANGLE_STEP / 2 else (2 if e > ANGLE_STEP / 2 else 1)
            st.view_index = row * N_HEADINGS + step
        st.heading, st.elevation = h, e

    # ------------------------------------------------------------------ navigable locations

    def _relative(self, sc: _Scan, here: str, there: str, heading: float, elevation: float) -> Location:
        p, q = sc.pos[here], sc.pos[there]
        d = q - p
        flat = math.hypot(d[0], d[1])
        rel_heading = wrap_angle(math.atan2(d[0], d[1]) - heading)  # heading is clockwise from +y
        rel_elevation = math.atan2(d[2], flat) - elevation
        return Location(there, sc.index[there], float(q[0]), float(q[1]), float(q[2]),
                        rel_heading, rel_elevation, float(np.linalg.norm(d)))

    def _populate(self, st: SimState) -> None:
        sc = self.scan(st.scan_id)
        here = st.location.viewpoint_id
        out = []
        for nb in sc.graph.neighbors(here):
            loc = self._relative(sc, here, nb, st.heading, st.elevation)
            if not self.restrict_to_fov or abs(loc.rel_heading) <= self.hfov / 2 + 1e-9:
                out.append(loc)
        out.sort(key=lambda l: (math.hypot(l.rel_heading, l.rel_elevation), l.viewpoint_id))
        stay = Location(here, sc.index[here], st.location.x, st.location.y, st.location.z)
        st.navigable_locations = [stay] + out

    def _render(self, st: SimState) -> None:
        if self.render:
            r = self._renderer(st.scan_id)
            st.rgb, st.depth = r.render_view((st.location.x, st.location.y, st.location.z), st.heading, st.elevation)

    # ------------------------------------------------------------------ the API

    def new_episode(self, scan_ids, viewpoint_ids, headings, elevations) -> None:
        """Start one episode per batch entry (lists of equal length)."""
        n = len(scan_ids)
        if not (len(viewpoint_ids) == len(headings) == len(elevations) == n):
            raise VlnclError("new_episode: scan_ids, viewpoint_ids, headings and elevations must have the same length")
        self._states = []
        for scan_id, vp, h, e in zip(scan_ids, viewpoint_ids, headings, elevations):
            sc = self.scan(scan_id)
            if vp not in sc.index:
                raise VlnclError(f"unknown viewpoint {vp!r} in scan {scan_id}")
            p = sc.pos[vp]
            st = SimState(scan_id, 0, Location(vp, sc.index[vp], float(p[0]), float(p[1]), float(p[2])), 0.0, 0.0, 0)
            self._set_angles(st, float(h), float(e))
            self._populate(st)
            self._render(st)
            self._states.append(st)

    def make_action(self, indices, heading_deltas, elevation_deltas) -> None:
        """Move each agent to ``navigable_locations[index]`` (or to a neighbouring viewpoint id) and turn."""
        if not (len(indices) == len(heading_deltas) == len(elevation_deltas) == len(self._states)):
            raise VlnclError(f"make_action: expected {len(self._states)} entries per argument (the batch size)")
        for st, idx, dh, de in zip(self._states, indices, heading_deltas, elevation_deltas):
            sc = self.scan(st.scan_id)
            here = st.location.viewpoint_id
            if isinstance(idx, str):
                if idx != here and not sc.graph.has_edge(here, idx):
                    raise VlnclError(f"viewpoint {idx} is not navigable from {here} in scan {st.scan_id}")
                target = self._relative(sc, here, idx, st.heading, st.elevation) if idx != here else st.navigable_locations[0]
            else:
                if not 0 <= int(idx) < len(st.navigable_locations):
                    raise VlnclError(
                        f"invalid action index {idx} at viewpoint {here} in scan {st.scan_id}: "
                        f"{len(st.navigable_locations)} navigable locations (0 = stay)"
                    )
                target = st.navigable_locations[int(idx)]
            st.location = Location(target.viewpoint_id, target.ix, target.x, target.y, target.z)
            st.step += 1
            dh, de = float(dh), float(de)
            if self.discretized:
                dh = math.copysign(ANGLE_STEP, dh) if dh else 0.0
                de = math.copysign(ANGLE_STEP, de) if de else 0.0
            self._set_angles(st, st.heading + dh, st.elevation + de)
            self._populate(st)
            self._render(st)

    def get_state(self) -> list[SimState]:
        """The current state of every agent of the batch."""
        return self._states

    def close(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
