"""Procedural floor plans: rooms of realistic size joined by doorways.

A house is a rectangle cut into axis-aligned rooms. Two layouts are used:

* **treemap**: the footprint is split recursively, along its longer side, into
  groups of rooms whose areas match the room programme (small houses);
* **corridor**: a hallway runs along the long axis with a row of rooms on each
  side, optionally with the living room across one end (larger houses).

Room rectangles are given on the wall *centre lines*; walls of thickness ``t``
are centred on them, so a room's clear interior is its rectangle shrunk by
``t / 2``. Doors are chosen on a weighted spanning tree of the room adjacency
graph (so every room is reachable) plus a few extra open-plan openings.

All randomness comes from the ``numpy.random.Generator`` passed in; coordinates
are snapped to 5 cm so that files are stable under float noise.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import networkx as nx
import numpy as np

SNAP = 0.05  # metres; every coordinate of a plan is a multiple of this
DOOR_MARGIN = 0.30  # metres of wall kept between a door and the nearest corner


@dataclass(frozen=True)
class RoomSpec:
    """Size rules for one room type."""

    area: tuple[float, float]  # target floor area range in m^2
    min_side: float  # shortest acceptable side (centre line to centre line), m
    max_aspect: float = 2.6  # longest / shortest side


ROOM_SPECS: dict[str, RoomSpec] = {
    "living_room": RoomSpec((16.0, 28.0), 3.4),
    "kitchen": RoomSpec((8.0, 14.0), 2.6),
    "dining_room": RoomSpec((9.0, 16.0), 2.8),
    "bedroom": RoomSpec((9.0, 16.0), 2.8),
    "bathroom": RoomSpec((4.0, 7.5), 1.9, 2.8),
    "office": RoomSpec((7.0, 12.0), 2.5),
    "laundry_room": RoomSpec((3.5, 6.0), 1.8, 2.8),
    "hallway": RoomSpec((0.0, 0.0), 1.3, 20.0),
}
ROOM_TYPES = tuple(ROOM_SPECS)

# Rooms that may open into each other without a door leaf (open plan).
OPEN_PLAN = {"living_room", "dining_room", "kitchen", "hallway"}
# Pairs that real plans avoid connecting directly (used only if nothing else connects).
AVOID_PAIRS = {
    frozenset(p)
    for p in [
        ("bathroom", "kitchen"),
        ("bathroom", "dining_room"),
        ("laundry_room", "bedroom"),
        ("bathroom", "office"),
        ("bathroom", "bathroom"),
        ("bathroom", "laundry_room"),
    ]
}


@dataclass
class Room:
    """One room: id, type and its rectangle on the wall centre lines (x0, y0, x1, y1)."""

    id: str
    type: str
    rect: tuple[float, float, float, float]

    @property
    def width(self) -> float:
        return self.rect[2] - self.rect[0]

    @property
    def depth(self) -> float:
        return self.rect[3] - self.rect[1]

    @property
    def area(self) -> float:
        return self.width * self.depth

    def interior(self, wall_thickness: float) -> tuple[float, float, float, float]:
        """The clear floor rectangle inside the walls."""
        h = wall_thickness / 2
        x0, y0, x1, y1 = self.rect
        return (x0 + h, y0 + h, x1 - h, y1 - h)


@dataclass
class Door:
    """An opening in the wall between two rooms.

    ``axis`` is the direction the wall runs: ``"x"`` for a wall on the line
    ``y = line``, ``"y"`` for a wall on ``x = line``. ``span`` is the opening's
    interval along that axis. ``kind`` is ``"door"`` (a doorway with a frame)
    or ``"opening"`` (a wide open-plan passage).
    """

    id: str
    rooms: tuple[str, str]
    axis: str
    line: float
    span: tuple[float, float]
    kind: str = "door"

    @property
    def width(self) -> float:
        return self.span[1] - self.span[0]

    @property
    def center(self) -> tuple[float, float]:
        mid = (self.span[0] + self.span[1]) / 2
        return (mid, self.line) if self.axis == "x" else (self.line, mid)


@dataclass
class House:
    """A floor plan: rooms, doors and the vertical dimensions shared by the whole house."""

    rooms: list[Room]
    doors: list[Door]
    wall_thickness: float = 0.12
    wall_height: float = 2.7
    door_height: float = 2.1
    layout: str = "treemap"
    footprint: tuple[float, float, float, float] = field(default=(0.0, 0.0, 0.0, 0.0))

    def room(self, room_id: str) -> Room:
        for r in self.rooms:
            if r.id == room_id:
                return r
        raise KeyError(room_id)


def snap(v: float) -> float:
    """Round to the plan grid (returns a clean float such as 3.45, not 3.4500000001)."""
    return round(round(v / SNAP) * SNAP, 4)


# --------------------------------------------------------------------------- programme


def room_programme(n_rooms: int, rng: np.random.Generator) -> list[str]:
    """Choose the room types of a house with ``n_rooms`` rooms.

    Every house has a living room, a kitchen and a bathroom; bedrooms come next,
    then the optional rooms. Larger houses get a hallway.
    """
    if n_rooms < 3:
        raise ValueError("a house needs at least 3 rooms")
    types = ["living_room", "kitchen", "bathroom"]
    if n_rooms >= 4:
        types.append("bedroom")
    wants_hallway = n_rooms >= 6 and rng.random() < 0.85
    if wants_hallway:
        types.append("hallway")
    extras = ["dining_room", "bedroom", "office", "bedroom", "bathroom", "laundry_room"]
    # Shuffle the tail a little so houses of the same size differ in programme.
    order = list(rng.permutation(len(extras)))
    order.sort(key=lambda i: i + rng.uniform(0, 3))
    for i in order:
        if len(types) >= n_rooms:
            break
        types.append(extras[i])
    while len(types) < n_rooms:
        types.append("bedroom")
    return types


def _target_area(room_type: str, rng: np.random.Generator, scale: float) -> float:
    lo, hi = ROOM_SPECS[room_type].area
    return float(rng.uniform(lo, hi)) * scale


# --------------------------------------------------------------------------- partition


def _leaf_badness(t: str, w: float, d: float) -> float:
    """0 for a room that meets its size rules, growing with how far it misses them."""
    spec = ROOM_SPECS[t]
    short, long_ = min(w, d), max(w, d)
    bad = max(0.0, spec.min_side - short) * 10 + max(0.0, long_ / max(short, 1e-6) - spec.max_aspect)
    return bad


def _treemap(rect, items, rng, out):
    """Recursively split ``rect`` among ``items`` = [(type, area)], appending (type, rect) to ``out``.

    Every cut index and both orientations are scored by how well the resulting
    single-room parts meet their size rules (and how square group parts are);
    one of the best two cuts is taken, for variety.
    """
    if len(items) == 1:
        out.append((items[0][0], rect))
        return
    x0, y0, x1, y1 = rect
    total = sum(a for _, a in items)
    options = []
    for k in range(1, len(items)):
        frac = sum(a for _, a in items[:k]) / total
        # Each side needs at least its rooms' minimum side across the cut; areas give way to that.
        need_a = max(ROOM_SPECS[t].min_side for t, _ in items[:k])
        need_b = max(ROOM_SPECS[t].min_side for t, _ in items[k:])
        for vertical in (True, False):
            lo, hi = (x0, x1) if vertical else (y0, y1)
            m = lo + frac * (hi - lo)
            if hi - lo >= need_a + need_b:
                m = min(max(m, lo + need_a), hi - need_b)
            m = snap(m)
            if vertical:
                parts = [((x0, y0, m, y1), items[:k]), ((m, y0, x1, y1), items[k:])]
            else:
                parts = [((x0, y0, x1, m), items[:k]), ((x0, m, x1, y1), items[k:])]
            score = 0.0
            for (a0, b0, a1, b1), its in parts:
                w, d = a1 - a0, b1 - b0
                if len(its) == 1:
                    score += _leaf_badness(its[0][0], w, d)
                else:
                    score += 0.05 * max(w, d) / max(min(w, d), 1e-6)
            options.append((score + float(rng.uniform(0, 0.05)), k, vertical, parts))
    options.sort(key=lambda o: o[0])
    pick = options[0] if len(options) == 1 or options[1][0] > options[0][0] + 0.2 else options[int(rng.integers(2))]
    for sub_rect, its in pick[3]:
        _treemap(sub_rect, its, rng, out)


def _row_widths(items, depth: float) -> list[float]:
    """Widths of side-by-side rooms of a band of the given depth: area / depth, but at least the min side."""
    return [max(a / depth, ROOM_SPECS[t].min_side + SNAP) for t, a in items]


def _slice_row(x0, x1, y0, y1, items, out):
    """Cut the band [x0, x1] x [y0, y1] into side-by-side rooms, widths stretched to fill the band."""
    widths = _row_widths(items, y1 - y0)
    scale = (x1 - x0) / sum(widths)
    x = x0
    for i, ((t, _), w) in enumerate(zip(items, widths)):
        xe = x1 if i == len(items) - 1 else snap(x + w * scale)
        out.append((t, (x, y0, xe, y1)))
        x = xe


def _corridor(types, areas, rng):
    """Hallway along x with a row of rooms on each side (optionally the living room across one end)."""
    items = [(t, a) for t, a in zip(types, areas) if t != "hallway"]
    out: list[tuple[str, tuple]] = []
    hall_w = snap(rng.uniform(1.4, 1.8))
    living_end = rng.random() < 0.5
    x_start = 0.0
    end_item = None
    if living_end:
        end_item = next(it for it in items if it[0] == "living_room")
        items.remove(end_item)
    # Assign rooms to the two sides, largest first, to balance their areas.
    order = sorted(range(len(items)), key=lambda i: (-items[i][1], i))
    sides: list[list] = [[], []]
    totals = [0.0, 0.0]
    for i in order:
        s = 0 if totals[0] <= totals[1] else 1
        sides[s].append(items[i])
        totals[s] += items[i][1]
    for s in sides:
        rng.shuffle(s)
    d0, d1 = snap(rng.uniform(3.2, 4.4)), snap(rng.uniform(3.2, 4.4))
    length = snap(max(sum(_row_widths(sides[0], d0)), sum(_row_widths(sides[1], d1)), 4.0))
    total_d = snap(d0 + hall_w + d1)
    if end_item is not None:
        end_w = snap(max(end_item[1] / total_d, ROOM_SPECS["living_room"].min_side))
        out.append(("living_room", (0.0, 0.0, end_w, total_d)))
        x_start = end_w
    x_end = snap(x_start + length)
    _slice_row(x_start, x_end, 0.0, d0, sides[0], out)
    out.append(("hallway", (x_start, d0, x_end, snap(d0 + hall_w))))
    _slice_row(x_start, x_end, snap(d0 + hall_w), total_d, sides[1], out)
    return out


def _plan_ok(placed) -> bool:
    for t, (x0, y0, x1, y1) in placed:
        w, d = x1 - x0, y1 - y0
        spec = ROOM_SPECS[t]
        if min(w, d) < spec.min_side - 1e-6 or max(w, d) / min(w, d) > spec.max_aspect:
            return False
    return True


# --------------------------------------------------------------------------- doors


def shared_wall(a: Room, b: Room, eps: float = 1e-6):
    """The wall segment two rooms share, as (axis, line, lo, hi), or None."""
    ax0, ay0, ax1, ay1 = a.rect
    bx0, by0, bx1, by1 = b.rect
    for line_a, line_b, axis in ((ax1, bx0, "y"), (ax0, bx1, "y"), (ay1, by0, "x"), (ay0, by1, "x")):
        if abs(line_a - line_b) < eps:
            if axis == "y":
                lo, hi = max(ay0, by0), min(ay1, by1)
            else:
                lo, hi = max(ax0, bx0), min(ax1, bx1)
            if hi - lo > eps:
                return axis, line_a, lo, hi
    return None


def _door_weight(ta: str, tb: str, rng: np.random.Generator) -> float:
    if frozenset((ta, tb)) in AVOID_PAIRS:
        return 10.0 + rng.uniform(0, 0.5)
    hub = {"hallway": 0.1, "living_room": 0.4}
    return min(hub.get(ta, 1.0), hub.get(tb, 1.0)) + float(rng.uniform(0, 0.6))


def _place_door(door_id, a, b, wall, kind, t, rng) -> Door | None:
    axis, line, lo, hi = wall
    if kind == "opening":
        width = snap(rng.uniform(1.2, 1.8))
    else:
        width = 0.8 if "bathroom" in (a.type, b.type) else 0.9
    room_lo, room_hi = lo + DOOR_MARGIN + t / 2, hi - DOOR_MARGIN - t / 2
    if room_hi - room_lo < width and kind == "opening":
        width = 0.9
        kind = "door"
    if room_hi - room_lo < width:
        return None
    c = snap(rng.uniform(room_lo + width / 2, room_hi - width / 2))
    start = snap(c - width / 2)
    start = min(max(start, snap(room_lo + SNAP / 2)), snap(room_hi - width))
    return Door(door_id, (a.id, b.id), axis, line, (start, snap(start + width)), kind)


def _choose_doors(rooms: list[Room], t: float, rng: np.random.Generator) -> list[Door] | None:
    g = nx.Graph()
    walls = {}
    for i, a in enumerate(rooms):
        for b in rooms[i + 1 :]:
            w = shared_wall(a, b)
            if w is not None and w[3] - w[2] >= 0.9 + 2 * DOOR_MARGIN + t:
                g.add_edge(a.id, b.id, weight=_door_weight(a.type, b.type, rng))
                walls[(a.id, b.id)] = w
    g.add_nodes_from(r.id for r in rooms)
    if not nx.is_connected(g):
        return None
    tree = nx.minimum_spanning_tree(g, weight="weight", algorithm="kruskal")
    by_id = {r.id: r for r in rooms}
    pairs = sorted(tuple(sorted(e, key=lambda rid: int(rid[1:]))) for e in tree.edges)
    extra = [
        tuple(sorted(e, key=lambda rid: int(rid[1:])))
        for e in g.edges
        if not tree.has_edge(*e) and {by_id[e[0]].type, by_id[e[1]].type} <= OPEN_PLAN
    ]
    extra.sort()
    pairs += [p for p in extra if rng.random() < 0.5]
    doors = []
    for a_id, b_id in pairs:
        a, b = by_id[a_id], by_id[b_id]
        w = walls.get((a_id, b_id)) or walls.get((b_id, a_id))
        kind = "opening" if {a.type, b.type} <= OPEN_PLAN and rng.random() < 0.6 else "door"
        d = _place_door(f"d{len(doors)}", a, b, w, kind, t, rng)
        if d is None:
            return None
        doors.append(d)
    return doors


# --------------------------------------------------------------------------- entry point


def generate_house(n_rooms: int, rng: np.random.Generator, area_scale: float = 1.0, max_tries: int = 200) -> House:
    """Generate a floor plan with ``n_rooms`` rooms.

    Args:
        n_rooms: number of rooms, hallway included (3 or more).
        rng: the only source of randomness.
        area_scale: multiplies every room's target area (``tiny`` uses < 1).
        max_tries: plans that break a size rule are redrawn this many times.

    Returns:
        A :class:`House` whose rooms tile its footprint and whose doors connect every room.
    """
    for _ in range(max_tries):
        types = room_programme(n_rooms, rng)
        areas = [_target_area(t, rng, area_scale) for t in types]
        if "hallway" in types:
            placed = _corridor(types, areas, rng)
            layout = "corridor"
        else:
            total = sum(areas)
            aspect = float(rng.uniform(1.0, 1.6))
            w = snap(np.sqrt(total * aspect))
            d = snap(total / w)
            items = list(zip(types, areas))
            rng.shuffle(items)
            placed = []
            _treemap((0.0, 0.0, w, d), items, rng, placed)
            layout = "treemap"
        if not _plan_ok(placed):
            continue
        rooms = [Room(f"r{i}", t, tuple(float(v) for v in r)) for i, (t, r) in enumerate(placed)]
        t = snap(rng.uniform(0.10, 0.15))
        doors = _choose_doors(rooms, t, rng)
        if doors is None:
            continue
        xs = [r.rect[0] for r in rooms] + [r.rect[2] for r in rooms]
        ys = [r.rect[1] for r in rooms] + [r.rect[3] for r in rooms]
        return House(
            rooms=rooms,
            doors=doors,
            wall_thickness=t,
            wall_height=snap(rng.uniform(2.55, 2.9)),
            door_height=2.1,
            layout=layout,
            footprint=(min(xs), min(ys), max(xs), max(ys)),
        )
    raise RuntimeError(f"could not generate a valid {n_rooms}-room plan in {max_tries} tries")
