"""Checks that a scene folder is sound, re-derived from the files on disk.

Used by ``vlncl check-scenes`` and by the tests over every committed scene.
Each check returns human-readable problems (an empty list means it passed), so
a failure says which viewpoint or edge is wrong.
"""

from __future__ import annotations

from pathlib import Path

import networkx as nx
import numpy as np

from ..errors import VlnclError
from .connectivity import graph_from_entries, load_connectivity
from .folder import read_scene
from .graph import HEADROOM, MAX_EDGE, RayCaster
from .mjcf import compile_with_warnings


def check_compiles(scene_dir: Path) -> tuple[object | None, list[str]]:
    try:
        model, warns = compile_with_warnings(scene_dir / "scene.xml")
    except Exception as e:  # MuJoCo raises ValueError with the parser's message
        return None, [f"scene.xml does not compile: {e}"]
    return model, [f"MuJoCo warning: {w}" for w in warns]


def check_schema(scene_dir: Path) -> list[str]:
    try:
        entries = load_connectivity(scene_dir / "connectivity.json")
    except VlnclError as e:
        return [str(e)]
    problems = []
    scene = read_scene(scene_dir)
    ids = [e["image_id"] for e in entries]
    if ids != [v["id"] for v in scene["viewpoints"]]:
        problems.append("connectivity.json and scene.json list different viewpoints")
    for e in entries:
        for key in ("visible", "height"):
            if key not in e:
                problems.append(f"viewpoint {e['image_id']}: missing field '{key}'")
    return problems


def check_graph(scene_dir: Path) -> list[str]:
    entries = load_connectivity(scene_dir / "connectivity.json")
    problems = []
    n = len(entries)
    for key in ("unobstructed", "visible"):
        m = np.array([e[key] for e in entries], bool)
        if np.any(m != m.T):
            i, j = np.argwhere(m != m.T)[0]
            problems.append(f"'{key}' is not symmetric: {entries[i]['image_id']} -> {entries[j]['image_id']}")
        if np.any(np.diag(m)):
            problems.append(f"'{key}' has a self-loop")
    g = graph_from_entries(entries)
    if g.number_of_nodes() != n:
        problems.append("some viewpoints are not included")
    if n < 2 or not nx.is_connected(g):
        problems.append(f"graph is not connected ({nx.number_connected_components(g)} components)")
    for a, b, w in g.edges(data="weight"):
        if w > MAX_EDGE + 1e-6:
            problems.append(f"edge {a}-{b} is {w:.2f} m long (max {MAX_EDGE})")
    return problems


def check_geometry(scene_dir: Path, model) -> list[str]:
    """Every viewpoint stands on a floor outside furniture; every edge has a free line of sight."""
    scene = read_scene(scene_dir)
    entries = load_connectivity(scene_dir / "connectivity.json")
    floor_z = float(scene.get("floor_z", 0.0))
    caster = RayCaster(model, floor_z)
    problems = []
    pos = {}
    # Rugs are walked on, and a person stands under a ceiling fan or a chandelier that hangs above the headroom.
    blocks = [o["bbox"] for o in scene.get("objects", []) if not o.get("walkable", False)
              and not (o.get("mounted", False) and o["bbox"]["min"][2] >= HEADROOM)]
    for e in entries:
        x, y, z = e["pose"][3], e["pose"][7], e["pose"][11]
        fz = z - e["height"]
        pos[e["image_id"]] = np.array([x, y, fz])
        if abs(fz - floor_z) > 0.02:
            problems.append(f"viewpoint {e['image_id']}: camera is not {e['height']} m above the floor")
        if not caster.on_floor(x, y, fz, radius=0.18):
            problems.append(f"viewpoint {e['image_id']} at ({x:.2f}, {y:.2f}) is not on a clear floor")
        for bb in blocks:
            (x0, y0, _), (x1, y1, _) = bb["min"], bb["max"]
            if x0 < x < x1 and y0 < y < y1:
                problems.append(f"viewpoint {e['image_id']} at ({x:.2f}, {y:.2f}) is inside furniture")
    for a, b in graph_from_entries(entries).edges:
        for h in (0.5, 0.75, float(entries[0]["height"])):
            if not caster.segment_free(pos[a], pos[b], heights=(h,), lateral=0.0):
                problems.append(f"edge {a}-{b}: line of sight blocked at {h} m")
    return problems


def check_scene(scene_dir: str | Path) -> list[str]:
    """All checks on one scene folder; returns the problems found."""
    scene_dir = Path(scene_dir)
    for f in ("scene.xml", "scene.json", "connectivity.json"):
        if not (scene_dir / f).is_file():
            return [f"{scene_dir / f}: missing"]
    model, problems = check_compiles(scene_dir)
    problems += check_schema(scene_dir)
    if not problems:
        problems += check_graph(scene_dir)
        problems += check_geometry(scene_dir, model)
    return problems
