"""Reading a scene-set folder: ``DIR/scenes.txt`` and ``DIR/<scene_id>/``."""

from __future__ import annotations

from pathlib import Path

from ..errors import VlnclError
from ..io import NUMBER, Opt, Vec, check_id, read_json


def check_scene_id(scene_id: str) -> str:
    """Refuse ids that are empty, contain path separators or would escape the output folder."""
    import re

    if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9.-]{0,63}", scene_id or "") or ".." in scene_id:
        raise VlnclError(
            f"invalid scene id {scene_id!r}: use 1-64 letters, digits, '-' or '.', starting with a letter or digit "
            "(no '/', '_' or '..'; '_' separates scan and viewpoint in feature stores)"
        )
    return scene_id


def read_id_list(p: Path, what: str) -> list[str]:
    """The ids of a listing file, one a line (``scenes.txt``, ``scans.txt``), each checked by :func:`vlncl.io.check_id`."""
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise VlnclError(f"{p}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        for tok in line.split():
            out.append(check_id(tok, what, f"{p} line {n}"))
    return out


def read_scene_ids(scenes_dir: str | Path) -> list[str]:
    """The scene ids listed in ``DIR/scenes.txt`` (each checked: no separators, no '..', not absolute)."""
    p = Path(scenes_dir) / "scenes.txt"
    if not p.is_file():
        raise VlnclError(f"{p}: not found (is {scenes_dir} a scene-set folder made by 'vlncl build-scenes'?)")
    return read_id_list(p, "scene id")


def scene_dir(scenes_dir: str | Path, scene_id: str) -> Path:
    """The folder of ``scene_id`` in a scene-set folder; an unknown id lists a few known ones."""
    check_scene_id(scene_id)
    ids = read_scene_ids(scenes_dir)
    if scene_id not in ids:
        shown = ", ".join(ids[:8]) + (" ..." if len(ids) > 8 else "")
        raise VlnclError(f"unknown scene id {scene_id!r} in {scenes_dir}; known: {shown}")
    d = Path(scenes_dir) / scene_id
    if not (d / "scene.json").is_file():
        raise VlnclError(f"{d}: listed in scenes.txt but its scene.json is missing; rebuild the set")
    return d


# What every reader of scene.json relies on (procedural sets and --from-mesh scenes alike); other fields are free.
SCENE_SHAPE = {
    "scene_id?": str, "scene_set?": str, "camera_height?": NUMBER, "floor_z?": NUMBER,
    "viewpoints": [{"id": str, "position": Vec(3), "room?": Opt(str), "door?": Opt(str)}],
    "rooms?": [{"id": str, "type": str, "polygon": [Vec(2)]}],
    "doors?": [{"id": str, "center": Vec(2), "rooms?": [str], "width?": NUMBER}],
    "objects?": [{"id": str, "category": str, "position": Vec(3), "room?": Opt(str), "walkable?": bool,
                  "bbox?": {"min": Vec(3), "max": Vec(3)}}],
}


def read_scene(scene_dir: str | Path) -> dict:
    """A scene's ``scene.json``, checked: its shape (:data:`SCENE_SHAPE`) and every viewpoint id (:func:`check_id`).

    Every reader of scene.json goes through here, so a damaged or crafted file fails with one error
    naming the file and the field, never a KeyError deep inside a command.
    """
    p = Path(scene_dir) / "scene.json"
    s = read_json(p, "scene file", SCENE_SHAPE)
    seen = set()
    for k, v in enumerate(s["viewpoints"]):
        vid = check_id(v["id"], "viewpoint id (field 'id')", f"{p}: viewpoints[{k}]")
        if vid in seen:
            raise VlnclError(f"{p}: viewpoints[{k}]: viewpoint id {vid!r} appears twice")
        seen.add(vid)
    if not s["viewpoints"]:
        raise VlnclError(f"{p}: field 'viewpoints': the scene has no viewpoints")
    return s
