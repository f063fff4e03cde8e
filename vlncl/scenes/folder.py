"""Reading a scene-set folder: ``DIR/scenes.txt`` and ``DIR/<scene_id>/``."""

from __future__ import annotations

from pathlib import Path

from ..errors import VlnclError
from ..io import NUMBER, Opt, Vec, check_id, read_json


def check_scene_id(scene_id: str, source: str = "") -> str:
    """Refuse ids that are empty, contain path separators or would escape the output folder."""
    import re

    if not isinstance(scene_id, str) or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9.-]{0,63}", scene_id) or ".." in scene_id:
        raise VlnclError(
            f"{source + ': ' if source else ''}invalid scene id {scene_id!r}: use 1-64 letters, digits, '-' or '.', "
            "starting with a letter or digit (no '/', '_' or '..'; '_' separates scan and viewpoint in feature stores)"
        )
    return scene_id


def read_id_list(p: Path, what: str) -> list[str]:
    """The ids of a listing file, one a line (``scenes.txt``, ``scans.txt``), each checked by :func:`vlncl.io.check_id`."""
    try:
        text = p.read_text(encoding="utf-8-sig")  # a byte-order mark is not part of the first id
    except UnicodeDecodeError as e:
        raise VlnclError(f"{p}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    out: dict[str, int] = {}
    for n, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("#"):
            continue  # a comment
        for tok in line.split():
            check_id(tok, what, f"{p} line {n}")
            if what == "scene id":
                check_scene_id(tok, f"{p} line {n}")
            if tok in out:
                raise VlnclError(f"{p} line {n}: {what} {tok!r} is listed twice (also line {out[tok]})")
            out[tok] = n
    if not out:
        raise VlnclError(f"{p}: lists no {what}s (one a line; '#' starts a comment)")
    return list(out)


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
    "doors?": [{"id": str, "center": Vec(2), "rooms?": [str], "width?": NUMBER}],  # ids checked unique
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
    if not s["viewpoints"]:
        raise VlnclError(f"{p}: field 'viewpoints': the scene has no viewpoints")
    if "camera_height" in s and not 0 < s["camera_height"] < 10:
        raise VlnclError(f"{p}: field 'camera_height': expected metres in (0, 10), got {s['camera_height']}")
    rooms = _unique(p, "rooms", s.get("rooms", []))
    _unique(p, "viewpoints", s["viewpoints"])
    _unique(p, "objects", s.get("objects", []))
    doors = _unique(p, "doors", s.get("doors", []))
    for k, r in enumerate(s.get("rooms", [])):
        if len(r["polygon"]) < 3:
            raise VlnclError(f"{p}: field 'rooms[{k}].polygon': a room needs at least 3 corners, got {len(r['polygon'])}")
    for field in ("viewpoints", "objects", "doors"):
        for k, item in enumerate(s.get(field, [])):
            where = f"{p}: field '{field}[{k}]"
            for c in item.get("position", []) + item.get("center", []):
                if abs(c) > MAX_COORD:
                    raise VlnclError(f"{where}': coordinate {c:g} is beyond {MAX_COORD:g} m")
            if item.get("room") is not None and item["room"] not in rooms:
                raise VlnclError(f"{where}.room': room {item['room']!r} is not among the scene's rooms")
            for j, r in enumerate(item.get("rooms", [])):
                if r not in rooms:
                    raise VlnclError(f"{where}.rooms[{j}]': room {r!r} is not among the scene's rooms")
            if item.get("door") is not None and item["door"] not in doors:
                raise VlnclError(f"{where}.door': door {item['door']!r} is not among the scene's doors")
            box = item.get("bbox")
            if box and any(lo > hi for lo, hi in zip(box["min"], box["max"])):
                raise VlnclError(f"{where}.bbox': min {box['min']} exceeds max {box['max']}")
    for k, v in enumerate(s["viewpoints"]):
        check_id(v["id"], "viewpoint id (field 'id')", f"{p}: viewpoints[{k}]")
    return s


MAX_COORD = 1e4  # metres: a house is not 10 km across; bigger numbers are a broken file


def _unique(p: Path, field: str, items: list[dict]) -> set[str]:
    ids: dict[str, int] = {}
    for k, item in enumerate(items):
        if item["id"] in ids:
            raise VlnclError(f"{p}: field '{field}[{k}].id': id {item['id']!r} appears twice (also {field}[{ids[item['id']]}])")
        ids[item["id"]] = k
    return set(ids)
