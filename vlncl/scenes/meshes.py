"""Triangle meshes of a house's structure, and a deterministic OBJ writer.

Walls are built per room, so that each side of a shared wall carries the finish
of its own room: every room contributes a slab of half the wall thickness on its
side of each centre line, with the door spans cut out and a lintel above each
door. The two half-slabs of a shared wall meet on the centre line and form one
wall of full thickness. The outside of the house gets a plain outer half-slab.

Textured surfaces get world-scaled UVs (box mapping), so a texture repeats every
``tile`` metres whatever the size of the surface. OBJ text is written with a
fixed number of decimals so that rebuilds are byte-identical.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import trimesh

from .layout import House, Room

FLOOR_THICKNESS = 0.05  # the floor slab's top is at z = 0
CEILING_THICKNESS = 0.05
FRAME_WIDTH = 0.06  # door frame trim


@dataclass
class MeshData:
    """Vertices, triangles and optional per-vertex UVs of one mesh."""

    vertices: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    faces: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.int64))
    uvs: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.faces)

    def extend(self, other: "MeshData") -> None:
        if len(other) == 0:
            return
        if len(self) and (self.uvs is None) != (other.uvs is None):
            raise ValueError("cannot mix meshes with and without UVs")
        off = len(self.vertices)
        self.vertices = np.concatenate([self.vertices, other.vertices])
        self.faces = np.concatenate([self.faces, other.faces + off])
        if other.uvs is not None:
            self.uvs = other.uvs if self.uvs is None else np.concatenate([self.uvs, other.uvs])

    @classmethod
    def from_trimesh(cls, m: trimesh.Trimesh) -> "MeshData":
        return cls(np.asarray(m.vertices, float), np.asarray(m.faces, np.int64))

    def bounds(self) -> np.ndarray:
        return np.stack([self.vertices.min(0), self.vertices.max(0)])

    def to_obj(self) -> str:
        """OBJ text: ``v`` lines, optional ``vt`` lines, 1-based ``f`` lines (counter-clockwise = outward)."""
        lines = [f"v {x:.4f} {y:.4f} {z:.4f}" for x, y, z in self.vertices]
        if self.uvs is not None:
            lines += [f"vt {u:.4f} {v:.4f}" for u, v in self.uvs]
            lines += [f"f {a}/{a} {b}/{b} {c}/{c}" for a, b, c in self.faces + 1]
        else:
            lines += [f"f {a} {b} {c}" for a, b, c in self.faces + 1]
        return "\n".join(lines) + "\n"


# The six faces of an axis-aligned box: (axis of the normal, sign, the two in-plane axes (u, v)).
_BOX_FACES = [(0, -1, (1, 2)), (0, 1, (1, 2)), (1, -1, (0, 2)), (1, 1, (0, 2)), (2, -1, (0, 1)), (2, 1, (0, 1))]


def box(lo, hi, tile: float | None = None) -> MeshData:
    """An axis-aligned box from corner ``lo`` to ``hi``, with world-scaled UVs if ``tile`` is given.

    Each face has its own four vertices so that UVs and flat normals are per face.
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    verts, faces, uvs = [], [], []
    for axis, sign, (a, b) in _BOX_FACES:
        c = hi[axis] if sign > 0 else lo[axis]
        quad = []
        for ua, vb in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = np.zeros(3)
            p[axis] = c
            p[a] = hi[a] if ua else lo[a]
            p[b] = hi[b] if vb else lo[b]
            quad.append(p)
        quad = np.array(quad)
        # Order the quad counter-clockwise as seen from outside (along +normal).
        n = np.zeros(3)
        n[axis] = sign
        if np.dot(np.cross(quad[1] - quad[0], quad[2] - quad[0]), n) < 0:
            quad = quad[::-1]
        k = len(verts) * 4
        verts.append(quad)
        faces += [[k, k + 1, k + 2], [k, k + 2, k + 3]]
        if tile is not None:
            uvs.append(quad[:, [a, b]] / tile)
    md = MeshData(np.concatenate(verts), np.array(faces, np.int64))
    if tile is not None:
        md.uvs = np.concatenate(uvs)
    return md


def _intervals_minus(lo: float, hi: float, cuts: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """[lo, hi] with the given sub-intervals removed."""
    out, cur = [], lo
    for a, b in sorted(cuts):
        if a > cur + 1e-9:
            out.append((cur, min(a, hi)))
        cur = max(cur, b)
    if hi > cur + 1e-9:
        out.append((cur, hi))
    return [(a, b) for a, b in out if b - a > 1e-6]


def _side_doors(house: House, room: Room, axis: str, line: float) -> list:
    return [d for d in house.doors if room.id in d.rooms and d.axis == axis and abs(d.line - line) < 1e-6]


def room_wall_mesh(house: House, room: Room, tile: float | None) -> MeshData:
    """The inner half-slabs of one room's four walls, door spans cut out, lintels above doors."""
    h = house.wall_thickness / 2
    H, Hd = house.wall_height, house.door_height
    x0, y0, x1, y1 = room.rect
    out = MeshData()
    # (wall axis, centre line, slab's extent across the line, span along the wall)
    sides = [
        ("x", y0, (y0, y0 + h), (x0 + h, x1 - h)),
        ("x", y1, (y1 - h, y1), (x0 + h, x1 - h)),
        ("y", x0, (x0, x0 + h), (y0, y1)),
        ("y", x1, (x1 - h, x1), (y0, y1)),
    ]
    for axis, line, (c0, c1), (s0, s1) in sides:
        doors = _side_doors(house, room, axis, line)
        pieces = [(a, b, 0.0, H) for a, b in _intervals_minus(s0, s1, [d.span for d in doors])]
        pieces += [(d.span[0], d.span[1], Hd, H) for d in doors]  # lintels
        for a, b, z0, z1 in pieces:
            if axis == "x":
                out.extend(box((a, c0, z0), (b, c1, z1), tile))
            else:
                out.extend(box((c0, a, z0), (c1, b, z1), tile))
    return out


def exterior_wall_mesh(house: House) -> MeshData:
    """The outer half-slabs around the footprint (the house has no exterior doors)."""
    h = house.wall_thickness / 2
    X0, Y0, X1, Y1 = house.footprint
    H = house.wall_height
    out = MeshData()
    out.extend(box((X0 - h, Y0 - h, 0), (X1 + h, Y0, H)))
    out.extend(box((X0 - h, Y1, 0), (X1 + h, Y1 + h, H)))
    out.extend(box((X0 - h, Y0, 0), (X0, Y1, H)))
    out.extend(box((X1, Y0, 0), (X1 + h, Y1, H)))
    return out


SKIRT_DROP = 0.002  # generator 2: the under-wall skirt's top, just below the floor's


def floor_mesh(house: House, room: Room, tile: float, skirt: bool = False) -> MeshData:
    """The room's floor slab under its clear interior; its top face is at z = 0.

    With ``skirt`` (generator 2), a second slab spans the whole room rectangle, under the walls to
    their centre lines, with its top 2 mm lower: the rasteriser leaves pinholes where the floor's
    edge meets the wall's face, and through them the skirt shows instead of the empty background.
    """
    x0, y0, x1, y1 = room.interior(house.wall_thickness)
    out = box((x0, y0, -FLOOR_THICKNESS), (x1, y1, 0.0), tile)
    if skirt:
        rx0, ry0, rx1, ry1 = room.rect
        out.extend(box((rx0, ry0, -FLOOR_THICKNESS), (rx1, ry1, -SKIRT_DROP), tile))
    return out


def ceiling_mesh(house: House, room: Room) -> MeshData:
    """The room's ceiling slab, from the wall tops up, over the whole room rectangle."""
    x0, y0, x1, y1 = room.rect
    H = house.wall_height
    return box((x0, y0, H), (x1, y1, H + CEILING_THICKNESS))


def threshold_mesh(house: House, door) -> MeshData:
    """The floor strip inside a door opening (through the wall's thickness)."""
    h = house.wall_thickness / 2
    a, b = door.span
    if door.axis == "x":
        return box((a, door.line - h, -FLOOR_THICKNESS), (b, door.line + h, 0.0))
    return box((door.line - h, a, -FLOOR_THICKNESS), (door.line + h, b, 0.0))


def door_frame_mesh(house: House, door, lip: float = 0.0) -> MeshData:
    """Jamb and head trims, proud of the wall on both sides, so doorways read clearly in images.

    ``lip`` (generator 2: 5 mm) brings the trims that far into the opening, so that their faces
    do not lie in the plane of the wall's cut faces (coplanar faces z-fight in the renders).
    """
    h = house.wall_thickness / 2 + 0.015
    a, b = door.span
    Hd = house.door_height
    w = FRAME_WIDTH
    parts = [((a - w, a + lip), (0.0, Hd + w)), ((b - lip, b + w), (0.0, Hd + w)), ((a - w, b + w), (Hd - lip, Hd + w))]
    out = MeshData()
    for (s0, s1), (z0, z1) in parts:
        if door.axis == "x":
            out.extend(box((s0, door.line - h, z0), (s1, door.line + h, z1)))
        else:
            out.extend(box((door.line - h, s0, z0), (door.line + h, s1, z1)))
    return out
