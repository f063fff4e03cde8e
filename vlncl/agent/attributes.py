"""Targets of the candidate-attribute auxiliary loss: what a candidate's viewpoint shows.

For every viewpoint of a procedural scene, a multi-hot vector over :data:`ATTRIBUTES`: the types of the
rooms it sees into (its own room; both rooms of a doorway), their floors' materials, their walls' paint
(or tiling), the colour names of the objects in them, and those objects' categories. Every value is
read from ``scene.json`` and the rendered ``scene.xml`` by :func:`vlncl.data.attributes.scene_attributes`,
the source of the instructions' own colour and material words, so the loss teaches the candidate
tokens what the instructions can say about where a move leads.

It is an auxiliary task in the line of AuxRN (Zhu et al. 2020), whose auxiliaries are predicted from the
agent's own states; the paper does not use one. Training with it is ``train-base --set weights.attr=W``
(the default weight is 0: no head, no loss, the recipe unchanged).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import VlnclError

def attribute_names() -> tuple[str, ...]:
    """The fixed attribute vocabulary (the head's outputs, in order); independent of the scene set."""
    from ..data.attributes import COLOURS, FLOOR_WORDS
    from ..data.language import OBJECT_NOUNS
    from ..scenes.layout import ROOM_TYPES

    floors = tuple(dict.fromkeys(FLOOR_WORDS.values()))
    return (tuple(f"room:{t}" for t in ROOM_TYPES) + tuple(f"floor:{m}" for m in floors)
            + tuple(f"walls:{c}" for c in (*COLOURS, "tiled")) + tuple(f"colour:{c}" for c in COLOURS)
            + tuple(f"object:{c}" for c in sorted(OBJECT_NOUNS)))


ATTRIBUTES = attribute_names()


def scene_targets(scene_dir: str | Path) -> dict[str, np.ndarray]:
    """viewpoint id -> (len(ATTRIBUTES),) float32 multi-hot of one procedural scene."""
    from ..data.attributes import scene_attributes
    from ..data.describe import SceneIndex
    from ..scenes.folder import read_scene

    scene_dir = Path(scene_dir)
    for f in ("scene.json", "scene.xml"):
        if not (scene_dir / f).is_file():
            raise VlnclError(f"{scene_dir / f}: not found; the candidate-attribute loss (weights.attr > 0) reads what "
                             "each viewpoint shows from a procedural scene's scene.json and scene.xml; for scans without them (Matterport "
                             "connectivity graphs), train with --set weights.attr=0")
    scene = read_scene(scene_dir)
    attrs = scene_attributes(scene_dir, scene)
    idx = SceneIndex.from_scene(scene)
    at = {a: i for i, a in enumerate(ATTRIBUTES)}
    per_room: dict[str, np.ndarray] = {}
    for rid, room in idx.rooms.items():
        v = np.zeros(len(ATTRIBUTES), np.float32)
        names = [f"room:{room['type']}", f"floor:{attrs['floors'].get(rid)}", f"walls:{attrs['walls'].get(rid)}"]
        for o in idx.objects_in(rid):
            names += [f"colour:{attrs['objects'].get(o['id'])}", f"object:{o['category']}"]
        for n in names:
            if n in at:  # an unnamed colour or an unknown floor says nothing
                v[at[n]] = 1.0
        per_room[rid] = v
    if not any(v.any() for v in per_room.values()):  # a scene made from a user's mesh has no room types or objects
        raise VlnclError(f"{scene_dir / 'scene.json'}: none of its rooms has a known type, floor, wall paint or "
                         "object, so the candidate-attribute loss (weights.attr > 0) has nothing to predict there")
    return {vp: np.maximum.reduce([per_room[r] for r in idx.visible_rooms(vp)]) for vp in idx.vp_room}


def viewpoint_targets(scenes_dir: str | Path, scans) -> dict[tuple[str, str], np.ndarray]:
    """(scan, viewpoint) -> multi-hot attribute vector, for the given scans of a scene-set folder."""
    out: dict[tuple[str, str], np.ndarray] = {}
    for scan in sorted(set(scans)):
        for vp, v in scene_targets(Path(scenes_dir) / scan).items():
            out[(scan, vp)] = v
    return out
