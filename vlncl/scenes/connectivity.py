"""Matterport3DSimulator's ``connectivity.json``: writing it, reading it, and the graph it defines.

The format (one entry per viewpoint, in a list): ``image_id``; ``pose``, 16
floats, the row-major 4x4 world pose of the camera with the translation at
indices 3, 7 and 11 (z up, metres); ``included``; ``visible`` and
``unobstructed``, one bool per entry of the list (``unobstructed`` is the
navigable-edge relation); ``height``, the camera's height above the floor.
The reader accepts genuine Matterport files (e.g. ``../shared/r2r-sample``) as
well as ours: like Matterport3DSimulator it keeps only ``included`` viewpoints
and an edge only where both ends are included.
"""

from __future__ import annotations

import math
from pathlib import Path

import networkx as nx
import numpy as np

from ..errors import VlnclError
from ..io import check_id, read_json


def make_entries(ids: list[str], cams: np.ndarray, height: float, visible: np.ndarray, unobstructed: np.ndarray) -> list[dict]:
    """Build connectivity entries.

    Args:
        ids: viewpoint ids, in list order.
        cams: (N, 3) camera positions (floor + ``height``).
        height: camera height above the floor, metres.
        visible, unobstructed: (N, N) symmetric bool matrices with a False diagonal.
    """
    out = []
    for i, vid in enumerate(ids):
        x, y, z = (round(float(v), 4) for v in cams[i])
        pose = [1.0, 0.0, 0.0, x, 0.0, 1.0, 0.0, y, 0.0, 0.0, 1.0, z, 0.0, 0.0, 0.0, 1.0]
        out.append(
            {
                "height": float(height),
                "image_id": vid,
                "included": True,
                "pose": pose,
                "unobstructed": [bool(v) for v in unobstructed[i]],
                "visible": [bool(v) for v in visible[i]],
            }
        )
    return out


def validate_entries(entries, source: str) -> None:
    """Check the Matterport schema; raise :class:`VlnclError` naming the file, entry and field."""
    if not isinstance(entries, list) or not entries:
        raise VlnclError(f"{source}: expected a non-empty JSON list of viewpoints")
    n = len(entries)
    seen: dict[str, int] = {}
    for k, e in enumerate(entries):
        where = f"{source}: entry {k}"
        if not isinstance(e, dict):
            raise VlnclError(f"{where}: expected an object")
        for key in ("image_id", "pose", "included", "unobstructed"):
            if key not in e:
                raise VlnclError(f"{where}: missing field '{key}'")
        check_id(e["image_id"], "viewpoint id (field 'image_id')", where)
        where = f"{source}: viewpoint {e['image_id']}"
        if e["image_id"] in seen:
            raise VlnclError(f"{where}: viewpoint id {e['image_id']!r} appears twice (also entry {seen[e['image_id']]})")
        seen[e["image_id"]] = k
        where = f"{source}: viewpoint {e['image_id']}"
        pose = e["pose"]
        if not (isinstance(pose, list) and len(pose) == 16 and all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in pose)):
            raise VlnclError(f"{where}: field 'pose' must be a list of 16 finite numbers")
        if any(abs(pose[i]) > 1e4 for i in (3, 7, 11)):
            raise VlnclError(f"{where}: field 'pose': position {[pose[3], pose[7], pose[11]]} is beyond 10 km")
        if not isinstance(e["included"], bool):
            raise VlnclError(f"{where}: field 'included' must be true or false, got {e['included']!r}")
        h = e.get("height", 1.5)
        if isinstance(h, bool) or not isinstance(h, (int, float)) or not math.isfinite(h):
            raise VlnclError(f"{where}: field 'height' must be a finite number (metres), got {h!r}")
        for key in ("unobstructed", "visible"):
            if key in e and not (isinstance(e[key], list) and len(e[key]) == n and all(isinstance(v, bool) for v in e[key])):
                raise VlnclError(f"{where}: field '{key}' must be a list of {n} booleans (one per viewpoint)")
    if not any(e["included"] for e in entries):
        raise VlnclError(f"{source}: no viewpoint is included (every 'included' is false)")


def load_connectivity(path: str | Path) -> list[dict]:
    """Read and validate a connectivity file."""
    path = Path(path)
    entries = read_json(path, "connectivity file")
    validate_entries(entries, str(path))
    return entries


def graph_from_entries(entries: list[dict]) -> nx.Graph:
    """The navigation graph: included viewpoints, ``unobstructed`` edges weighted by Euclidean distance.

    Node attributes: ``position`` (camera x, y, z) and ``height``. Like
    Matterport3DSimulator, an edge is kept if either end lists the other.
    """
    g = nx.Graph()
    pos = {}
    for e in entries:
        if e.get("included", True):
            p = np.array([e["pose"][3], e["pose"][7], e["pose"][11]], float)
            pos[e["image_id"]] = p
            g.add_node(e["image_id"], position=p, height=float(e.get("height", 1.5)))
    for i, e in enumerate(entries):
        if e["image_id"] not in pos:
            continue
        for j, ok in enumerate(e["unobstructed"]):
            other = entries[j]["image_id"]
            if ok and other in pos and other != e["image_id"]:
                g.add_edge(e["image_id"], other, weight=float(np.linalg.norm(pos[e["image_id"]] - pos[other])))
    return g


def load_graph(path: str | Path) -> nx.Graph:
    """Read a connectivity file straight into its navigation graph."""
    return graph_from_entries(load_connectivity(path))


def connectivity_files(root: str | Path) -> dict[str, Path]:
    """The connectivity file of every scan under ``root``, by scan id.

    Two layouts are accepted:

    * a vlncl scene-set folder: ``root/scenes.txt`` and ``root/<scan>/connectivity.json``;
    * Matterport3DSimulator's: ``root/scans.txt`` and ``root/<scan>_connectivity.json``.
    """
    from ..io import check_id
    from .folder import read_id_list

    root = Path(root)
    if (root / "scenes.txt").is_file():
        return {s: root / s / "connectivity.json" for s in read_id_list(root / "scenes.txt", "scene id")}
    if (root / "scans.txt").is_file():
        return {s: root / f"{s}_connectivity.json" for s in read_id_list(root / "scans.txt", "scan id")}
    found = {check_id(p.name[: -len("_connectivity.json")], "scan id", str(p)): p
             for p in sorted(root.glob("*_connectivity.json"))}
    if found:
        return found
    raise VlnclError(f"{root}: no scenes.txt, scans.txt or *_connectivity.json files (expected a scene-set or Matterport connectivity folder)")
