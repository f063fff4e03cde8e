"""What a path does, derived from the scene: rooms, doorways, turns, landmarks and the stop.

This is the grounded description that instructions are generated from, and
the same functions let the tests check any claim an instruction makes against
the geometry. Angles follow Matterport: heading clockwise from +y; a positive
turn is to the right.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

STRAIGHT_DEG = 20.0  # |turn| below this is "straight"
SLIGHT_DEG = 55.0  # below this, "slight"
AROUND_DEG = 135.0  # above this, "around"
LANDMARK_DISTANCE = 1.6  # metres from the path for an object to count as passed
LANDMARK_CATEGORIES_SKIP = {"rug"}  # too flat to be a good landmark


def wrap_deg(a: float) -> float:
    """An angle in degrees, in (-180, 180]."""
    a = math.fmod(a + 180.0, 360.0)
    if a <= 0:
        a += 360.0
    return a - 180.0


def edge_heading(p, q) -> float:
    """Heading in degrees (clockwise from +y) of the move from p to q."""
    return math.degrees(math.atan2(q[0] - p[0], q[1] - p[1])) % 360.0


def turn_class(delta_deg: float) -> str:
    """'straight', 'slight left', 'left', 'around', 'slight right' or 'right' for a heading change."""
    a = abs(delta_deg)
    if a < STRAIGHT_DEG:
        return "straight"
    if a > AROUND_DEG:
        return "around"
    side = "right" if delta_deg > 0 else "left"
    return f"slight {side}" if a < SLIGHT_DEG else side


def side_of(p, q, x) -> str:
    """Which side of the move p -> q the point x is on: 'left' or 'right'."""
    cross = (q[0] - p[0]) * (x[1] - p[1]) - (q[1] - p[1]) * (x[0] - p[0])
    return "left" if cross > 0 else "right"


def point_segment_distance(x, p, q) -> tuple[float, float]:
    """Distance from 2D point x to segment p-q, and the position t in [0, 1] of the nearest point."""
    p, q, x = np.asarray(p[:2], float), np.asarray(q[:2], float), np.asarray(x[:2], float)
    v = q - p
    t = float(np.clip(np.dot(x - p, v) / max(np.dot(v, v), 1e-12), 0, 1))
    return float(np.linalg.norm(x - (p + t * v))), t


@dataclass
class SceneIndex:
    """The parts of scene.json a description needs, indexed."""

    rooms: dict  # id -> room dict
    objects: dict  # id -> object dict
    vp_room: dict  # viewpoint id -> room id
    vp_door: dict  # viewpoint id -> door id (doorway viewpoints only)
    vp_pos: dict  # viewpoint id -> np.array camera position
    doors: dict  # id -> door dict

    @classmethod
    def from_scene(cls, scene: dict) -> "SceneIndex":
        return cls(
            rooms={r["id"]: r for r in scene["rooms"]},
            objects={o["id"]: o for o in scene.get("objects", [])},
            vp_room={v["id"]: v["room"] for v in scene["viewpoints"]},
            vp_door={v["id"]: v["door"] for v in scene["viewpoints"] if "door" in v},
            vp_pos={v["id"]: np.asarray(v["position"], float) for v in scene["viewpoints"]},
            doors={d["id"]: d for d in scene.get("doors", [])},
        )

    def room_type(self, room_id: str) -> str:
        return self.rooms[room_id]["type"]

    def objects_in(self, room_id: str) -> list[dict]:
        return [o for o in self.objects.values() if o["room"] == room_id]

    def door_rooms(self, vp: str) -> list[str]:
        d = self.vp_door.get(vp)
        return list(self.doors[d]["rooms"]) if d else [self.vp_room[vp]]

    def visible_rooms(self, vp: str) -> set[str]:
        """Rooms whose contents are visible from a viewpoint: its own room (rooms are convex), or both rooms of a doorway."""
        return set(self.door_rooms(vp))


@dataclass
class Landmark:
    object_id: str
    category: str
    edge: int  # the edge it is passed on
    side: str  # 'left' or 'right' of that edge
    distance: float


@dataclass
class PathDescription:
    """A grounded account of one path."""

    path: list[str]
    start_heading_deg: float
    initial_turn: str  # turn class from the start heading to the first edge
    initial_delta: float
    turns: list[tuple[int, str, float]]  # (node index, class, delta) at intermediate nodes
    segments: list[tuple[str, int, int]]  # (room id, first node, last node), in order
    doors: list[tuple[int, str]]  # (node index, door id) of doorways walked through
    landmarks: list[Landmark]
    stop_room: str
    stop_object: str | None  # id of the nearest distinctive object in the stop room
    edge_lengths: list[float] = field(default_factory=list)


def node_rooms(idx: SceneIndex, path: list[str]) -> list[str]:
    """The room of each path node; a doorway node belongs to the room the path goes on into."""
    rooms = []
    for k, vp in enumerate(path):
        if vp in idx.vp_door:
            cands = idx.door_rooms(vp)
            nxt = next((idx.vp_room[v] for v in path[k + 1 :] if v not in idx.vp_door), None)
            prev = rooms[-1] if rooms else None
            room = nxt if nxt in cands else (prev if prev in cands else cands[0])
            rooms.append(room)
        else:
            rooms.append(idx.vp_room[vp])
    return rooms


def describe_path(idx: SceneIndex, path: list[str], start_heading_rad: float) -> PathDescription:
    pos = [idx.vp_pos[v] for v in path]
    heads = [edge_heading(pos[k], pos[k + 1]) for k in range(len(path) - 1)]
    start_deg = math.degrees(start_heading_rad) % 360.0
    d0 = wrap_deg(heads[0] - start_deg)
    turns = []
    for k in range(1, len(path) - 1):
        d = wrap_deg(heads[k] - heads[k - 1])
        turns.append((k, turn_class(d), d))
    rooms = node_rooms(idx, path)
    segments = []
    for k, r in enumerate(rooms):
        if segments and segments[-1][0] == r:
            segments[-1] = (r, segments[-1][1], k)
        else:
            segments.append((r, k, k))
    doors = [(k, idx.vp_door[v]) for k, v in enumerate(path) if v in idx.vp_door and 0 < k < len(path) - 1]
    # Landmarks: objects near an edge, in a room visible from that edge's start or end.
    best: dict[str, Landmark] = {}
    for k in range(len(path) - 1):
        # Objects of the rooms this edge runs in (so a landmark is named while its room is the current one).
        vis = {rooms[k], rooms[k + 1]}
        for o in idx.objects.values():
            if o["room"] not in vis or o["category"] in LANDMARK_CATEGORIES_SKIP:
                continue
            dist, t = point_segment_distance(o["position"], pos[k], pos[k + 1])
            if dist <= LANDMARK_DISTANCE and 0.05 < t < 0.95 and (o["id"] not in best or dist < best[o["id"]].distance):
                best[o["id"]] = Landmark(o["id"], o["category"], k, side_of(pos[k], pos[k + 1], o["position"]), dist)
    stop_room = rooms[-1]
    stop_obj = stop_object(idx, path[-1], stop_room)
    stop_cat = idx.objects[stop_obj]["category"] if stop_obj else None
    # A landmark of the stop object's category would make "stop next to the X" ambiguous.
    landmarks = sorted((l for l in best.values() if l.category != stop_cat), key=lambda l: (l.edge, l.distance))
    return PathDescription(
        path=list(path), start_heading_deg=start_deg, initial_turn=turn_class(d0), initial_delta=d0, turns=turns,
        segments=segments, doors=doors, landmarks=landmarks, stop_room=stop_room,
        stop_object=stop_obj,
        edge_lengths=[float(np.linalg.norm(pos[k + 1] - pos[k])) for k in range(len(path) - 1)],
    )


def stop_object(idx: SceneIndex, goal: str, room: str) -> str | None:
    """The nearest object in the stop room whose category is unique there (so 'the fridge' is unambiguous)."""
    objs = [o for o in idx.objects_in(room) if o["category"] not in LANDMARK_CATEGORIES_SKIP]
    counts: dict[str, int] = {}
    for o in objs:
        counts[o["category"]] = counts.get(o["category"], 0) + 1
    g = idx.vp_pos[goal]
    unique = [o for o in objs if counts[o["category"]] == 1]
    if not unique:
        return None
    o = min(unique, key=lambda o: (float(np.linalg.norm(np.asarray(o["position"][:2]) - g[:2])), o["id"]))
    if float(np.linalg.norm(np.asarray(o["position"][:2]) - g[:2])) > 2.5:
        return None  # too far to say "next to"
    return o["id"]
