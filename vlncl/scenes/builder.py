"""Procedural house -> meshes -> MJCF -> viewpoint graph -> one scene folder.

A scene folder holds::

    scene.xml           MJCF; loads meshes/ and textures/, compiles with zero warnings
    connectivity.json   Matterport3DSimulator connectivity format
    scene.json          semantics: rooms, doors, objects, viewpoints
    meshes/*.obj        triangle meshes (world coordinates, metres, z up)
    textures/*.png      procedural textures

Each stage draws from its own RNG stream derived from the house seed, so that a
change to, say, furniture placement leaves the floor plan as it was.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from shapely.geometry import Point

from ..io import atomic_write_bytes, atomic_write_json, atomic_write_text
from . import furniture as F
from .connectivity import make_entries
from .folder import check_scene_id  # noqa: F401  (re-exported for older imports)
from .graph import CAMERA_HEIGHT, RayCaster, bridge_components, connect, greedy_viewpoints, largest_component
from .layout import House, generate_house
from .materials import Finish, encode_png, floor_finish, wall_finish
from .meshes import MeshData, ceiling_mesh, door_frame_mesh, exterior_wall_mesh, floor_mesh, room_wall_mesh, threshold_mesh
from .mjcf import GROUP_FLOOR, GROUP_FURNITURE, GROUP_STRUCTURE, GROUP_WALKABLE, MjGeom, MjMaterial, compile_with_warnings, write_mjcf

CANDIDATE_STEP = 0.25  # grid step of candidate viewpoint positions, metres
WALL_CLEARANCE = 0.40  # candidate viewpoints keep this far from walls
FURNITURE_CLEARANCE = 0.30  # ... and this far from furniture footprints
# Directional lights (direction, diffuse): two from above at different azimuths so that walls of
# different orientation shade differently, and a weak one from below for the ceilings.
LIGHTS = [((-0.35, -0.55, -0.76), 0.32), ((0.6, 0.25, -0.76), 0.2), ((0.15, 0.3, 0.94), 0.3)]

# Stream ids for np.random.default_rng([seed, STREAM]).
_PLAN, _FINISH, _FURNISH, _VIEWPOINTS = 1, 2, 3, 4


@dataclass
class HouseParams:
    """What a single procedural house is built from."""

    scene_id: str
    seed: int
    n_rooms: int
    area_scale: float = 1.0
    # 1: tiny-v1, default-v1/v2, kept byte-identical. 2: floors closed under the walls, complete rooms
    # (required pieces never dropped; a new floor plan where one does not fit), hallway furniture, wall decor.
    generator: int = 1


def viewpoint_id(scene_id: str, index: int) -> str:
    """A Matterport-style 32-hex-digit viewpoint id, stable for a (scene, index)."""
    return hashlib.md5(f"{scene_id}/{index}".encode()).hexdigest()


def _rng(seed: int, stream: int, attempt: int = 0) -> np.random.Generator:
    return np.random.default_rng([seed, stream, attempt])


def _room_candidates(house: House, room, placed: list[F.Placed]) -> np.ndarray:
    x0, y0, x1, y1 = room.interior(house.wall_thickness)
    c = WALL_CLEARANCE
    xs = np.arange(x0 + c, x1 - c + 1e-9, CANDIDATE_STEP)
    ys = np.arange(y0 + c, y1 - c + 1e-9, CANDIDATE_STEP)
    if len(xs) == 0:
        xs = np.array([(x0 + x1) / 2])
    if len(ys) == 0:
        ys = np.array([(y0 + y1) / 2])
    grid = np.array([(x, y) for y in ys for x in xs])
    blocks = [p.footprint().buffer(FURNITURE_CLEARANCE) for p in placed
              if p.room == room.id and not p.piece.walkable and not p.piece.mounted]
    keep = [not any(b.contains(Point(x, y)) for b in blocks) for x, y in grid]
    return np.round(grid[np.array(keep, bool)], 3) if any(keep) else np.zeros((0, 2))


def _room_of(house: House, x: float, y: float) -> str | None:
    for r in house.rooms:
        x0, y0, x1, y1 = r.interior(house.wall_thickness)
        if x0 <= x <= x1 and y0 <= y <= y1:
            return r.id
    return None


def _write_geometry(out: Path, scene_id: str, house: House, floors, walls, placed, generator: int = 1) -> None:
    """Write meshes/, textures/ and scene.xml for the house and its furniture."""
    (out / "meshes").mkdir(parents=True, exist_ok=True)
    (out / "textures").mkdir(parents=True, exist_ok=True)
    materials: list[MjMaterial] = []
    geoms: list[MjGeom] = []

    def add(name: str, mesh: MeshData, finish: Finish | None, rgba, group: int, emission: float = 0.0,
            specular: float | None = None) -> None:
        atomic_write_text(out / "meshes" / f"{name}.obj", mesh.to_obj())
        tex = None
        if finish is not None and finish.texture is not None:
            tex = f"{name}.png"
            atomic_write_bytes(out / "textures" / tex, encode_png(finish.texture))
        if finish is not None:
            spec, shin = finish.specular, finish.shininess
        elif specular is not None:  # a glossy furniture part
            spec, shin = specular, 0.6
        else:
            spec, shin = 0.1, 0.2
        materials.append(MjMaterial(f"mat_{name}", tuple(rgba), tex, spec, shin, emission))
        geoms.append(MjGeom(name, f"{name}.obj", f"mat_{name}", group))

    for room in house.rooms:
        ff, wf = floors[room.id], walls[room.id]
        add(f"floor_{room.id}", floor_mesh(house, room, ff.tile, skirt=generator >= 2), ff, ff.rgba, GROUP_FLOOR)
        wall_tile = wf.tile if wf.texture is not None else None
        add(f"wall_{room.id}", room_wall_mesh(house, room, wall_tile), wf if wf.texture is not None else None, wf.rgba, GROUP_STRUCTURE)
    ceil = MeshData()
    for room in house.rooms:
        ceil.extend(ceiling_mesh(house, room))
    add("ceiling", ceil, None, (0.95, 0.95, 0.94, 1.0), GROUP_STRUCTURE)
    add("exterior", exterior_wall_mesh(house), None, (0.85, 0.84, 0.80, 1.0), GROUP_STRUCTURE)
    if house.doors:
        thr, frames = MeshData(), MeshData()
        for d in house.doors:
            thr.extend(threshold_mesh(house, d))
            if d.kind == "door":
                frames.extend(door_frame_mesh(house, d, lip=0.005 if generator >= 2 else 0.0))
        add("thresholds", thr, None, (0.55, 0.42, 0.30, 1.0), GROUP_FLOOR)
        if len(frames):
            add("door_frames", frames, None, (0.96, 0.95, 0.92, 1.0), GROUP_STRUCTURE)
    for k, p in enumerate(placed):
        group = GROUP_WALKABLE if p.piece.walkable else GROUP_FURNITURE
        for key, mesh in p.world_meshes().items():
            add(f"o{k}_{p.piece.category}_{key}", mesh, None, p.piece.colors[key], group, p.piece.emission.get(key, 0.0),
                p.piece.specular.get(key))

    x0, y0, x1, y1 = house.footprint
    center = ((x0 + x1) / 2, (y0 + y1) / 2, house.wall_height / 2)
    extent = float(np.hypot(x1 - x0, y1 - y0) / 2)
    xml = write_mjcf(scene_id, materials, geoms, center, round(extent, 3), LIGHTS)
    atomic_write_text(out / "scene.xml", xml)


def _clear_geometry(out: Path) -> None:
    for sub in ("meshes", "textures"):
        for f in sorted((out / sub).glob("*")) if (out / sub).exists() else []:
            f.unlink()


def build_house(params: HouseParams, out: Path, meta: dict | None = None, max_attempts: int = 8,
                max_plans: int = 12) -> dict:
    """Build one procedural house into the (empty or staging) folder ``out``.

    Furniture that cuts a room off from the viewpoint graph is redrawn, with
    fewer optional pieces each attempt. Generator 2 thins out optional pieces only; when a required
    piece does not fit, or no furniture attempt gives a connected graph, the house gets the next
    floor plan of its seed (plan 0 is the one generator 1 uses).

    Returns:
        The scene.json dictionary that was written.
    """
    plans = max_plans if params.generator >= 2 else 1
    for plan in range(plans):
        house = generate_house(params.n_rooms, _rng(params.seed, _PLAN, plan), params.area_scale)
        frng = _rng(params.seed, _FINISH, plan)
        floors = {r.id: floor_finish(r.type, frng, f"floor_{r.id}") for r in house.rooms}
        walls = {r.id: wall_finish(r.type, frng, f"wall_{r.id}", params.generator) for r in house.rooms}
        result = _furnish_and_connect(params, out, house, floors, walls, max_attempts, plan)
        if result is not None:
            break
    else:
        raise RuntimeError(f"{params.scene_id}: no floor plan of {plans} gave complete rooms and a connected "
                           f"viewpoint graph within {max_attempts} furniture attempts")
    result, placed = result
    if params.generator >= 2:
        meta = {**(meta or {}), "plan": plan}

    vg, rooms_of, doors_of = result
    n = len(vg.points)
    ids = [viewpoint_id(params.scene_id, i) for i in range(n)]
    cams = vg.points + np.array([0, 0, CAMERA_HEIGHT])
    atomic_write_json(out / "connectivity.json", make_entries(ids, cams, CAMERA_HEIGHT, vg.visible, vg.unobstructed))
    scene = _semantics(params, house, floors, walls, placed, ids, cams, rooms_of, doors_of, meta or {})
    atomic_write_json(out / "scene.json", scene)
    return scene


def _plan_rng(seed: int, stream: int, attempt: int, plan: int) -> np.random.Generator:
    """The stream of one furniture attempt on one floor plan; plan 0 keeps generator 1's (seed, stream, attempt)."""
    return _rng(seed, stream, attempt) if plan == 0 else np.random.default_rng([seed, stream, attempt, plan])


def _furnish_and_connect(params: HouseParams, out: Path, house: House, floors, walls, max_attempts: int, plan: int):
    """Furnish the house and sample its graph: ((graph, rooms, doors), placed), or None if no attempt works."""
    gen = params.generator
    for attempt in range(max_attempts):
        placed: list[F.Placed] = []
        frn = _plan_rng(params.seed, _FURNISH, attempt, plan)
        try:
            for room in house.rooms:
                placed += F.furnish_room(house, room, frn, generator=gen)
        except F.NoFit:
            return None  # this plan cannot hold a required piece: the caller takes the next plan
        if attempt:
            # Thin out the optional pieces a little more on every retry (generator 1: any piece).
            placed = [p for p in placed if (gen >= 2 and p.required) or frn.random() > 0.15 * attempt]
        _clear_geometry(out)
        _write_geometry(out, params.scene_id, house, floors, walls, placed, gen)
        model, warns = compile_with_warnings(out / "scene.xml")
        if warns:
            raise RuntimeError(f"{params.scene_id}: MuJoCo compile warnings: {warns}")
        result = _viewpoints(house, placed, model, _plan_rng(params.seed, _VIEWPOINTS, attempt, plan))
        if result is not None:
            return result, placed
    return None


def _viewpoints(house: House, placed, model, rng):
    """Sample viewpoints and edges; None if some room is not reachable in the largest component."""
    caster = RayCaster(model)
    door_pts = np.array([d.center for d in house.doors]).reshape(-1, 2)
    door_ok = [caster.on_floor(x, y) for x, y in door_pts]
    if not all(door_ok):
        return None
    per_room = [_room_candidates(house, r, placed) for r in house.rooms]
    cands = np.concatenate(per_room)
    labels = np.concatenate([np.full(len(c), k) for k, c in enumerate(per_room)])
    pts2 = greedy_viewpoints(cands, rng, caster.on_floor, fixed=door_pts, groups=labels)
    rooms_of = [None] * len(door_pts) + [_room_of(house, x, y) for x, y in pts2[len(door_pts):]]
    doors_of = [d.id for d in house.doors] + [None] * (len(pts2) - len(door_pts))
    # A room with no viewpoint yet gets its best remaining candidate, if any passes the floor check.
    for room in house.rooms:
        if room.id not in rooms_of:
            c = _room_candidates(house, room, placed)
            c = [p for p in c if caster.on_floor(*p)]
            if not c:
                return None
            ctr = np.mean(np.array(room.interior(house.wall_thickness)).reshape(2, 2), axis=0)
            best = min(c, key=lambda p: float(np.linalg.norm(p - ctr)))
            pts2 = np.concatenate([pts2, [best]])
            rooms_of.append(room.id)
            doors_of.append(None)
    pts = np.concatenate([pts2, np.zeros((len(pts2), 1))], axis=1)
    doors = house.doors

    def same_wall(i: int, j: int) -> bool:
        # Two doorway viewpoints on one wall line: the straight line between them runs inside the wall.
        if i >= len(doors) or j >= len(doors):
            return False
        return doors[i].axis == doors[j].axis and abs(doors[i].line - doors[j].line) < 1e-6

    vg = connect(pts, caster, forbid=same_wall)
    cands3 = np.concatenate([cands, np.zeros((len(cands), 1))], axis=1)
    vg, n_added = bridge_components(vg, cands3, caster, caster.on_floor)
    for k in range(n_added):
        x, y = vg.points[len(pts) + k][:2]
        rooms_of.append(_room_of(house, x, y))
        doors_of.append(None)
    vg, keep = largest_component(vg)
    rooms_kept = {rooms_of[i] for i in keep if rooms_of[i]}
    doors_kept = {doors_of[i] for i in keep if doors_of[i]}
    if rooms_kept != {r.id for r in house.rooms} or doors_kept != {d.id for d in house.doors} or len(keep) < 2:
        return None
    return vg, [rooms_of[i] for i in keep], [doors_of[i] for i in keep]


def _r(v, nd=4):
    return [round(float(x), nd) for x in v]


def _semantics(params, house, floors, walls, placed, ids, cams, rooms_of, doors_of, meta) -> dict:
    by_id = {d.id: d for d in house.doors}
    rooms = []
    for r in house.rooms:
        x0, y0, x1, y1 = r.interior(house.wall_thickness)
        rooms.append(
            {
                "id": r.id,
                "type": r.type,
                "polygon": [_r(p) for p in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]],
                "floor_material": floors[r.id].name.split("_")[-1],
                "wall_material": walls[r.id].name.split("_")[-1],
            }
        )
    objects = []
    for k, p in enumerate(placed):
        lo, hi = p.bbox()
        objects.append(
            {
                "id": f"o{k}",
                "category": p.piece.category,
                "room": p.room,
                "position": _r([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2]),
                "bbox": {"min": _r(lo), "max": _r(hi)},
                "yaw": p.yaw_deg,
                "walkable": p.piece.walkable,
                **({"mounted": True} if p.piece.mounted else {}),
            }
        )
    viewpoints = []
    for i, vid in enumerate(ids):
        room = rooms_of[i] if rooms_of[i] else by_id[doors_of[i]].rooms[0]
        vp = {"id": vid, "position": _r(cams[i]), "room": room}
        if doors_of[i]:
            vp["door"] = doors_of[i]
        viewpoints.append(vp)
    doors = [
        {"id": d.id, "rooms": list(d.rooms), "kind": d.kind, "center": _r(d.center), "width": round(d.width, 4), "axis": d.axis}
        for d in house.doors
    ]
    return {
        **meta,
        **({"generator": params.generator} if params.generator >= 2 else {}),
        "scene_id": params.scene_id,
        "seed": params.seed,
        "camera_height": CAMERA_HEIGHT,
        "house": {
            "layout": house.layout,
            "footprint": _r(house.footprint),
            "wall_thickness": house.wall_thickness,
            "wall_height": house.wall_height,
            "door_height": house.door_height,
        },
        "rooms": rooms,
        "doors": doors,
        "objects": objects,
        "viewpoints": viewpoints,
    }
