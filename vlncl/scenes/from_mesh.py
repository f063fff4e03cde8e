"""Bring your own mesh: any mesh trimesh loads (OBJ, GLB, PLY; a real indoor scan) becomes a scene.

The walkable floor is found from the geometry: upward-facing triangles, grouped
by height, and the largest such level in the lower half of the mesh. Those
triangles become the floor geom (group 0) and the rest the structure (group 1),
so the same ray-cast checks as for procedural houses apply: viewpoints are
sampled on the floor where a person fits, and edges join viewpoints whose
straight walk is free. The output has the same layout as a procedural scene.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..io import atomic_write_json, atomic_write_text, holds_lock, staging_dir
from .builder import check_scene_id, viewpoint_id
from .connectivity import make_entries
from .graph import CAMERA_HEIGHT, RayCaster, bridge_components, connect, greedy_viewpoints, largest_component
from .meshes import MeshData
from .mjcf import GROUP_FLOOR, GROUP_STRUCTURE, MjGeom, MjMaterial, compile_with_warnings, write_mjcf

UP_NORMAL = 0.9  # a triangle is floor-like if its normal's z exceeds this
LEVEL_BIN = 0.05  # metres; floor heights are grouped in bins of this size
MIN_FLOOR_AREA = 1.0  # m^2 of walkable floor needed at least
MAX_SIZE = 500.0  # metres: a building bigger than this is a mesh in other units (the viewpoint search is quadratic in area)


def load_user_mesh(path: str | Path, up: str = "z", scale: float = 1.0):
    """Load a mesh with trimesh, rotate it to z-up and scale it; clear errors for unreadable input."""
    import trimesh

    path = Path(path)
    if not path.is_file():
        raise VlnclError(f"{path}: mesh file not found")
    if up not in ("z", "y"):
        raise VlnclError(f"--up must be 'z' or 'y', got {up!r}")
    if not scale > 0:
        raise VlnclError(f"--scale must be positive, got {scale}")
    try:
        mesh = trimesh.load(str(path), force="mesh")
    except Exception as e:  # trimesh raises many types for unreadable files
        raise VlnclError(f"{path}: trimesh cannot read this mesh ({type(e).__name__}: {e})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise VlnclError(f"{path}: no triangles found (expected a triangle mesh in OBJ, GLB, PLY, STL or OFF)")
    v = np.asarray(mesh.vertices, float)
    if not np.isfinite(v).all():
        raise VlnclError(f"{path}: {int((~np.isfinite(v)).any(axis=1).sum())} vertices are NaN or infinite")
    mesh = trimesh.Trimesh(v, np.asarray(mesh.faces), process=True)
    mesh.update_faces(mesh.nondegenerate_faces())
    if up == "y":
        mesh.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    if scale != 1.0:
        mesh.apply_scale(scale)
    size = float(np.max(mesh.bounds[1] - mesh.bounds[0]))
    if size > MAX_SIZE:
        raise VlnclError(f"{path}: the mesh is {size:.3g} m across after --scale {scale:g} (at most {MAX_SIZE:g} m); "
                         "is it in millimetres or centimetres? give --scale 0.001 or 0.01")
    return mesh


def find_floor(mesh, source: str) -> tuple[float, np.ndarray]:
    """Height of the walkable floor and a mask of its triangles.

    Raises:
        VlnclError: if less than ``MIN_FLOOR_AREA`` of upward-facing surface exists.
    """
    normals = np.asarray(mesh.face_normals)
    areas = np.asarray(mesh.area_faces)
    zc = np.asarray(mesh.triangles_center)[:, 2]
    up = normals[:, 2] > UP_NORMAL
    if areas[up].sum() < MIN_FLOOR_AREA:
        raise VlnclError(f"{source}: no walkable floor found (less than {MIN_FLOOR_AREA} m^2 of upward-facing surface)")
    zmin, zmax = float(mesh.bounds[0, 2]), float(mesh.bounds[1, 2])
    low = up & (zc <= zmin + 0.5 * (zmax - zmin) + LEVEL_BIN)
    if not low.any():  # a closed solid (a box's lid faces up, its floor faces down) or a mesh upside down
        raise VlnclError(f"{source}: no walkable floor found: every upward-facing surface is in the upper half of the "
                         "mesh; a room's floor faces up into the room (is the mesh a closed solid with its normals "
                         "outward, or is its up axis another than --up says?)")
    bins = np.floor((zc[low] - zmin) / LEVEL_BIN).astype(int)
    weight = np.bincount(bins, weights=areas[low])
    best = int(np.argmax(weight))
    if weight[best] < MIN_FLOOR_AREA:
        raise VlnclError(f"{source}: no walkable floor found (largest level has {weight[best]:.2f} m^2)")
    level = low & (np.abs(np.floor((zc - zmin) / LEVEL_BIN) - best) <= 1)
    floor_z = float(np.average(zc[level], weights=areas[level]))
    return floor_z, level


def _floor_regions(mesh, mask):
    from shapely.geometry import Polygon
    from shapely.ops import unary_union

    tris = np.asarray(mesh.triangles)[mask][:, :, :2]
    polys = [Polygon(t) for t in tris if Polygon(t).area > 1e-8]
    region = unary_union(polys).buffer(0.01).buffer(-0.01).simplify(0.05)
    return [region] if region.geom_type == "Polygon" else list(region.geoms)


@holds_lock("out", "build-scenes --from-mesh")
def build_from_mesh(mesh_file: str | Path, scene_id: str, out: str | Path, up: str = "z", scale: float = 1.0, seed: int = 0) -> Path:
    """Turn a user mesh into a scene folder ``out/scene_id``; returns that folder."""
    check_scene_id(scene_id)
    out = Path(out)
    _check_custom_folder(out, scene_id, Path(mesh_file), up, scale)
    mesh = load_user_mesh(mesh_file, up, scale)
    floor_z, floor_mask = find_floor(mesh, str(mesh_file))
    regions = [r for r in _floor_regions(mesh, floor_mask) if r.area >= 0.25]
    final = out / scene_id
    with staging_dir(final) as tmp:
        (tmp / "meshes").mkdir()
        (tmp / "textures").mkdir()
        parts = [("floor", floor_mask, GROUP_FLOOR, (0.62, 0.55, 0.45, 1.0)), ("structure", ~floor_mask, GROUP_STRUCTURE, (0.82, 0.8, 0.76, 1.0))]
        geoms, mats = [], []
        for name, mask, group, rgba in parts:
            if not mask.any():
                continue
            sub = mesh.submesh([np.nonzero(mask)[0]], append=True)
            atomic_write_text(tmp / "meshes" / f"{name}.obj", MeshData.from_trimesh(sub).to_obj())
            mats.append(MjMaterial(f"mat_{name}", rgba))
            geoms.append(MjGeom(name, f"{name}.obj", f"mat_{name}", group))
        lo, hi = mesh.bounds
        center = tuple(float(v) for v in (lo + hi) / 2)
        xml = write_mjcf(scene_id, mats, geoms, center, round(float(np.linalg.norm(hi - lo) / 2), 3),
                         [((-0.35, -0.55, -0.76), 0.32), ((0.6, 0.25, -0.76), 0.2), ((0.15, 0.3, 0.94), 0.3)])
        atomic_write_text(tmp / "scene.xml", xml)
        try:
            model, warns = compile_with_warnings(tmp / "scene.xml")
        except ValueError as e:  # MuJoCo's compiler: degenerate meshes and the like
            raise VlnclError(f"{mesh_file}: MuJoCo cannot compile the mesh ({str(e).splitlines()[0]})") from e
        if warns:
            raise VlnclError(f"{mesh_file}: MuJoCo warned while compiling the mesh: {'; '.join(warns)}")
        caster = RayCaster(model, floor_z)
        # Candidates on a 25 cm grid inside the floor region, checked lazily by ray casts.
        from shapely.geometry import Point

        cands = []
        for reg in regions:
            x0, y0, x1, y1 = reg.bounds
            for y in np.arange(y0 + 0.2, y1, 0.25):
                for x in np.arange(x0 + 0.2, x1, 0.25):
                    if reg.contains(Point(x, y)):
                        cands.append((round(float(x), 3), round(float(y), 3)))
        rng = np.random.default_rng([seed, 4])
        pts2 = greedy_viewpoints(np.array(cands).reshape(-1, 2), rng, lambda x, y: caster.on_floor(x, y, floor_z))
        if len(pts2) < 2:
            raise VlnclError(f"{mesh_file}: found {len(pts2)} viewpoint(s) on the floor; a scene needs at least 2 "
                             "(is the floor large enough, and is --up right?)")
        pts = np.concatenate([pts2, np.full((len(pts2), 1), floor_z)], axis=1)
        acc = lambda x, y: caster.on_floor(x, y, floor_z)  # noqa: E731
        cands3 = np.concatenate([np.array(cands).reshape(-1, 2), np.full((len(cands), 1), floor_z)], axis=1)
        vg, _ = bridge_components(connect(pts, caster), cands3, caster, acc)
        vg, _ = largest_component(vg)
        if len(vg.points) < 2:
            raise VlnclError(f"{mesh_file}: no two viewpoints can reach each other; a scene needs a connected graph of at least 2")
        ids = [viewpoint_id(scene_id, i) for i in range(len(vg.points))]
        cams = vg.points + np.array([0, 0, CAMERA_HEIGHT])
        atomic_write_json(tmp / "connectivity.json", make_entries(ids, cams, CAMERA_HEIGHT, vg.visible, vg.unobstructed))
        scene = {
            "scene_id": scene_id,
            "scene_set": "custom",
            "source_mesh": Path(mesh_file).name,
            "transform": {"up": up, "scale": scale},
            "floor_z": round(floor_z, 4),
            "camera_height": CAMERA_HEIGHT,
            "rooms": [
                {"id": f"r{k}", "type": "floor", "polygon": [[round(x, 4), round(y, 4)] for x, y in list(r.exterior.coords)[:-1]]}
                for k, r in enumerate(regions)
            ],
            "doors": [],
            "objects": [],
            "viewpoints": [
                {"id": vid, "position": [round(float(v), 4) for v in cams[i]], "room": _region_of(regions, cams[i])}
                for i, vid in enumerate(ids)
            ],
        }
        atomic_write_json(tmp / "scene.json", scene)
    _add_to_index(out, scene_id)
    return final


def _region_of(regions, p) -> str:
    from shapely.geometry import Point

    for k, r in enumerate(regions):
        if r.buffer(0.05).contains(Point(p[0], p[1])):
            return f"r{k}"
    return "r0"


def _check_custom_folder(out: Path, scene_id: str, mesh_file: Path, up: str, scale: float) -> None:
    """``out`` must be a folder of custom scenes (or new); a scene of that id may only be rebuilt from the same mesh.

    A procedural set (it has ``scene_set.json``) is refused: a scene added to it has no split, and its
    features and episodes would no longer match it. Anything else in the folder must be a custom scene,
    ``scenes.txt``, or a staging folder a killed build left.
    """
    from ..io import read_json, refuse_foreign

    if (out / "scene_set.json").is_file():
        raise VlnclError(f"{out}: is a procedural scene set (it has scene_set.json); --from-mesh writes to a folder "
                         "of custom scenes: choose another --out")

    def own(p: Path) -> bool:
        if p.name == "scenes.txt" or (p.name.startswith(".") and p.name.endswith((".partial", ".old", ".tmp", ".lock"))):
            return True
        try:
            return p.is_dir() and read_json(p / "scene.json", "scene file").get("scene_set") == "custom"
        except (VlnclError, AttributeError):
            return False

    refuse_foreign(out, "build-scenes --from-mesh", own)
    final = out / scene_id
    if final.exists():
        old = read_json(final / "scene.json", "scene file")
        same = old.get("source_mesh") == mesh_file.name and old.get("transform") == {"up": up, "scale": scale}
        if not same:
            raise VlnclError(f"{final}: already holds scene {scene_id!r}, made from {old.get('source_mesh')!r} with "
                             f"{old.get('transform')}; refusing to replace it with {mesh_file.name!r}: "
                             "choose another --scene-id (a scene is rebuilt only from the same mesh and transform)")


def _add_to_index(out: Path, scene_id: str) -> None:
    idx = out / "scenes.txt"
    ids = idx.read_text().split() if idx.is_file() else []
    if scene_id not in ids:
        ids.append(scene_id)
    atomic_write_text(idx, "".join(f"{i}\n" for i in ids))
