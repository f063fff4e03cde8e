"""Attributes that the renderer really draws: colour names of objects and painted walls, floor materials.

Every value comes from the compiled scene that is rendered (``scene.xml``), not from the generator's
intentions: an object's colour is read from the materials of the geoms that draw it, weighted by
their surface area, and a name is given only when it is clear.

* **Colour names**: a small vocabulary of 12 basic colour terms (Berlin and Kay's eleven, with
  beige), each with a few prototypes in CIE Lab (D65). A colour gets the name of its nearest
  prototype only if it is within ``MAX_DELTA_E`` of it and clearly nearer to it than to any
  prototype of another name (``MARGIN``), and white, grey and black need a low chroma; otherwise
  it has no name, and no instruction calls it anything. Material ``rgba`` is read as sRGB, as the renderer writes it to the image.
* **An object's colour** is the name that covers at least ``MIN_SHARE`` of its surface area (the
  sum over its mesh geoms with that colour name); a bed with a white sheet, a blue duvet and a
  brown frame, none of them half of it, has none.
* **Parts**: the colour of an object's nameable parts (a bed's duvet, a lamp's shade, a plant's pot:
  :data:`PART_NOUNS`), by the same rule over the part's geoms.
* **Walls**: painted walls are named by their paint's colour; tiled walls are "tiled".
* **Floors**: the material of the floor finish, as an adjective: wooden, carpeted, tiled, stone.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

MAX_DELTA_E = 30.0  # a colour this far (CIE76) from every prototype has no name
MARGIN = 0.8  # the nearest prototype must be nearer than MARGIN x the nearest of any other name
MIN_SHARE = 0.5  # an object's colour name must cover this share of its surface
ACHROMATIC = ("white", "black", "grey")
MAX_GREY_CHROMA = 14.0  # white, grey and black only below this chroma (C*ab): a muted teal is not grey

# name -> prototypes (sRGB in [0, 1]): a light and a dark variant where a basic term spans both.
PROTOTYPES: dict[str, list[tuple[float, float, float]]] = {
    "white": [(0.95, 0.95, 0.94), (0.88, 0.88, 0.86)],
    "black": [(0.06, 0.06, 0.06), (0.15, 0.15, 0.16)],
    "grey": [(0.35, 0.35, 0.36), (0.55, 0.55, 0.55), (0.72, 0.72, 0.72)],
    "brown": [(0.30, 0.20, 0.12), (0.45, 0.30, 0.18), (0.58, 0.42, 0.28)],
    "beige": [(0.86, 0.80, 0.68), (0.78, 0.70, 0.56)],
    "red": [(0.75, 0.12, 0.12), (0.55, 0.10, 0.10)],
    "orange": [(0.92, 0.52, 0.14), (0.80, 0.42, 0.12)],
    "yellow": [(0.92, 0.85, 0.25), (0.85, 0.75, 0.30)],
    "green": [(0.25, 0.55, 0.25), (0.20, 0.38, 0.22), (0.55, 0.70, 0.45)],
    "blue": [(0.20, 0.35, 0.70), (0.15, 0.20, 0.40), (0.50, 0.65, 0.85), (0.12, 0.30, 0.88)],
    "purple": [(0.50, 0.28, 0.60), (0.35, 0.20, 0.42)],
    "pink": [(0.92, 0.62, 0.72), (0.85, 0.45, 0.60)],
}
COLOURS = tuple(PROTOTYPES)

FLOOR_WORDS = {"wood": "wooden", "carpet": "carpeted", "tiles": "tiled", "smalltiles": "tiled", "stone": "stone"}


def srgb_to_lab(rgb) -> np.ndarray:
    """sRGB in [0, 1] (..., 3) -> CIE Lab (D65)."""
    c = np.asarray(rgb, np.float64)
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    m = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])
    xyz = lin @ m.T / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], axis=-1)


_NAMES = [n for n, ps in PROTOTYPES.items() for _ in ps]
_LAB = srgb_to_lab([p for ps in PROTOTYPES.values() for p in ps])


def colour_name(rgb) -> str | None:
    """The basic colour term of an sRGB colour in [0, 1], or None where no term is clearly right."""
    lab = srgb_to_lab(np.asarray(rgb, np.float64)[:3])
    d = np.linalg.norm(_LAB - lab, axis=1)
    i = int(np.argmin(d))
    other = min(float(x) for x, n in zip(d, _NAMES) if n != _NAMES[i])
    if d[i] > MAX_DELTA_E or d[i] > MARGIN * other:
        return None
    if _NAMES[i] in ACHROMATIC and float(np.hypot(*lab[1:])) >= MAX_GREY_CHROMA:
        return None
    return _NAMES[i]


def _mesh_area(model, mesh_id: int) -> float:
    v0, nv = int(model.mesh_vertadr[mesh_id]), int(model.mesh_vertnum[mesh_id])
    f0, nf = int(model.mesh_faceadr[mesh_id]), int(model.mesh_facenum[mesh_id])
    v = np.asarray(model.mesh_vert[v0 : v0 + nv], np.float64)
    f = np.asarray(model.mesh_face[f0 : f0 + nf])
    return float(0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum())


def _geom_area(model, g: int) -> float:
    import mujoco

    t = int(model.geom_type[g])
    s = np.asarray(model.geom_size[g], np.float64)
    if t == mujoco.mjtGeom.mjGEOM_MESH:
        return _mesh_area(model, int(model.geom_dataid[g]))
    if t == mujoco.mjtGeom.mjGEOM_BOX:
        return 8.0 * (s[0] * s[1] + s[1] * s[2] + s[0] * s[2])
    if t == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return 2 * np.pi * s[0] * (s[0] + 2 * s[1])
    if t == mujoco.mjtGeom.mjGEOM_SPHERE:
        return 4 * np.pi * s[0] ** 2
    return 0.0


def geom_rgb(model, g: int) -> np.ndarray:
    """The colour a geom is drawn with: its material's rgba, else its own."""
    m = int(model.geom_matid[g])
    return np.asarray(model.mat_rgba[m][:3] if m >= 0 else model.geom_rgba[g][:3], np.float64)


def object_geoms(model, object_ids) -> dict[str, list[int]]:
    """Model geom ids of each object (its geoms are named ``<object id>_<part>``)."""
    import mujoco

    want = set(object_ids)
    out: dict[str, list[int]] = {o: [] for o in want}
    for g in range(model.ngeom):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        oid = name.split("_", 1)[0]
        if oid in want and "_" in name:
            out[oid].append(g)
    return out


def object_colours(model, object_ids) -> dict[str, str | None]:
    """Each object's colour name (see the module docstring), from the compiled model."""
    out = {}
    for oid, geoms in object_geoms(model, object_ids).items():
        share: dict[str | None, float] = {}
        for g in geoms:
            name = colour_name(geom_rgb(model, g))
            share[name] = share.get(name, 0.0) + _geom_area(model, g)
        total = sum(share.values())
        best = max((n for n in share if n is not None), key=lambda n: share[n], default=None)
        out[oid] = best if best is not None and total > 0 and share[best] >= MIN_SHARE * total else None
    return out


# Parts worth naming (the last word of a geom's name, digits dropped) -> how an instruction says them.
PART_NOUNS = {"duvet": "duvet", "pillow": "pillows", "sheet": "sheets", "cushion": "cushions", "shade": "shade",
              "pot": "pot", "bloom": "flowers", "leaves": "leaves", "curtain": "curtain", "seat": "seat",
              "vase": "vase", "coat": "coats", "book": "books", "canvas": "canvas", "top": "top", "door": "doors",
              # generator 3's parts (no earlier piece has a part of these names)
              "towel": "towel", "bowl": "bowl", "clothes": "clothes", "face": "face", "mantel": "mantel",
              "drawer": "drawers",
              # generator 4's parts (no earlier piece has a part of these names)
              "drapes": "curtains", "blinds": "blinds", "barstool": "stools", "banister": "banister", "steps": "steps",
              "blades": "blades", "umbrellas": "umbrellas", "bottles": "bottles", "fish": "fish"}


# Episode version 5's tones: an object's colour is 'dark' or 'light' when the surface that carries its name has a
# mean CIE L* at most DARK_L or at least LIGHT_L (white, black and beige are not toned: they are light or dark by name).
DARK_L, LIGHT_L = 35.0, 68.0
UNTONED = ("white", "black", "beige")


def object_tones(model, object_ids, colours: dict[str, str | None]) -> dict[str, str]:
    """Per object with a toned colour name (:data:`UNTONED` are not), 'dark' or 'light' where the area-weighted
    mean L* of its geoms of that name is clearly so (:data:`DARK_L`, :data:`LIGHT_L`); objects in between have none."""
    out = {}
    for oid, geoms in object_geoms(model, object_ids).items():
        name = colours.get(oid)
        if name is None or name in UNTONED:
            continue
        area = lightness = 0.0
        for g in geoms:
            rgb = geom_rgb(model, g)
            if colour_name(rgb) == name:
                a = _geom_area(model, g)
                area += a
                lightness += a * float(srgb_to_lab(rgb)[0])
        if area > 0:
            mean = lightness / area
            if mean <= DARK_L:
                out[oid] = "dark"
            elif mean >= LIGHT_L:
                out[oid] = "light"
    return out


def part_colours(model, object_ids) -> dict[str, dict[str, str]]:
    """Per object, its nameable parts' colour names: {part: colour}, where one name covers MIN_SHARE of that part."""
    import mujoco

    out: dict[str, dict[str, str]] = {}
    for oid, geoms in object_geoms(model, object_ids).items():
        share: dict[str, dict[str | None, float]] = {}
        for g in geoms:
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
            part = name.rsplit("_", 1)[-1].rstrip("0123456789")
            if part in PART_NOUNS:
                c = colour_name(geom_rgb(model, g))
                share.setdefault(part, {})
                share[part][c] = share[part].get(c, 0.0) + _geom_area(model, g)
        named = {}
        for part, sh in share.items():
            total = sum(sh.values())
            best = max((c for c in sh if c is not None), key=lambda c: sh[c], default=None)
            if best is not None and total > 0 and sh[best] >= MIN_SHARE * total:
                named[part] = best
        out[oid] = named
    return out


def wall_colours(model, room_ids) -> dict[str, str | None]:
    """Each room's wall: the paint's colour name, or 'tiled' (a textured wall material)."""
    import mujoco

    out = {}
    for rid in room_ids:
        m = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_MATERIAL, f"mat_wall_{rid}")
        if m < 0:
            out[rid] = None
        elif int(model.mat_texid[m].max()) >= 0:
            out[rid] = "tiled"
        else:
            out[rid] = colour_name(model.mat_rgba[m][:3])
    return out


def scene_attributes(scene_dir: str | Path, scene: dict | None = None) -> dict:
    """{objects: {id: colour}, parts: {id: {part: colour}}, walls: {room id: colour or 'tiled'},
    floors: {room id: material adjective}, tones: {id: 'dark' or 'light'}} of one scene."""
    import json

    import mujoco

    scene_dir = Path(scene_dir)
    scene = scene if scene is not None else json.loads((scene_dir / "scene.json").read_text())
    model = mujoco.MjModel.from_xml_path(str(scene_dir / "scene.xml"))
    rooms = [r["id"] for r in scene["rooms"]]
    oids = [o["id"] for o in scene.get("objects", [])]
    colours = object_colours(model, oids)
    return {"objects": colours, "parts": part_colours(model, oids), "tones": object_tones(model, oids, colours),
            "walls": wall_colours(model, rooms),
            "floors": {r["id"]: FLOOR_WORDS.get(r.get("floor_material")) for r in scene["rooms"]}}
