"""Does a pretrained CNN recognise what the renderer draws? Aimed views of every object, named by the encoder's own head.

For each object of a scene (``scene.json`` ``objects``), the viewpoints are taken nearest first (by
horizontal distance to the object's centre) and a view is aimed from each at the centre of the
object's bounding box, with the features' field of view. The first viewpoint that "sees it" is used:
the object covers at least ``min_cover`` of the view (as the segmentation render shows) and at least
6 of the 8 corners of its bounding box fall inside the frame, so the object is framed rather than a
close-up of one face. Where no viewpoint frames it, the one with the largest cover is used. The colour
render is classified by the weights' own 1000-way ImageNet head
(:meth:`vlncl.features.encoders.Encoder.classify`).

A category counts only where ImageNet has an equivalent class (:data:`IMAGENET_EQUIVALENTS`); a hit
is one of those classes in the top k. Pieces with no ImageNet class (nightstand, armchair, counter,
...) are rendered and reported with their top-1 answer, but not scored.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

# Furniture category -> the ImageNet-1k classes (Keras short names) that name it. Only direct
# equivalents: a class of the same kind of object, or bedding (quilt) on a bed. ImageNet has no
# plain rug or carpet class: its two floor textiles, prayer rug and doormat, both count for a rug.
IMAGENET_EQUIVALENTS: dict[str, tuple[str, ...]] = {
    "bed": ("four-poster", "quilt"),
    "wardrobe": ("wardrobe",),
    "sofa": ("studio_couch",),
    "tv_stand": ("television", "entertainment_center", "home_theater"),
    "dining_table": ("dining_table",),
    "fridge": ("refrigerator",),
    "stove": ("stove",),
    "sink": ("washbasin",),  # the kitchen sink and the bathroom vanity
    "toilet": ("toilet_seat",),
    "bathtub": ("bathtub", "tub"),
    "shower": ("shower_curtain",),
    "desk": ("desk",),
    "bookshelf": ("bookcase",),
    "shelf": ("bookcase",),
    "plant": ("pot",),
    "lamp": ("table_lamp", "lampshade"),
    "rug": ("prayer_rug", "doormat"),
    "washing_machine": ("washer",),
}


@dataclass
class Sighting:
    """One object, the view aimed at it, and what the classifier called it."""

    scene: str
    object: str
    category: str
    viewpoint: str | None = None
    distance: float | None = None  # horizontal metres from the viewpoint to the object's centre
    cover: float = 0.0  # share of the view's pixels that show the object
    top: list[str] = field(default_factory=list)  # top-5 ImageNet class names, best first
    image: np.ndarray | None = None

    @property
    def scored(self) -> bool:
        return self.category in IMAGENET_EQUIVALENTS and self.viewpoint is not None

    def hit(self, k: int) -> bool:
        return any(c in IMAGENET_EQUIVALENTS.get(self.category, ()) for c in self.top[:k])


def aim(position, target) -> tuple[float, float]:
    """(heading, elevation) in radians of a camera at ``position`` looking at ``target`` (heading clockwise from +y)."""
    d = np.asarray(target, float) - np.asarray(position, float)
    return math.atan2(d[0], d[1]), math.atan2(d[2], math.hypot(d[0], d[1]))


def corners_in_frame(position, heading: float, elevation: float, lo, hi, vfov: float) -> int:
    """How many of the 8 corners of the box ``lo``-``hi`` a square view with this aim and VFOV contains."""
    from ..sim.render import camera_axes

    f, u = camera_axes(heading, elevation)
    right = np.cross(f, u)
    t = math.tan(math.radians(vfov) / 2)
    n = 0
    for c in np.array(np.meshgrid(*zip(lo, hi), indexing="ij")).reshape(3, -1).T:
        d = c - np.asarray(position, float)
        z = d @ f
        n += int(z > 0 and abs(d @ right) <= t * z and abs(d @ u) <= t * z)
    return n


def object_geoms(model) -> dict[str, list[int]]:
    """Object id (``o3``) -> its model geom ids (geoms are named ``o<k>_<category>_<part>`` by the builder)."""
    import mujoco

    out: dict[str, list[int]] = {}
    for g in range(model.ngeom):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        head = name.split("_", 1)[0]
        if head[:1] == "o" and head[1:].isdigit():
            out.setdefault(head, []).append(g)
    return out


def aimed_views(scene_dir: str | Path, resolution: int = 224, vfov: float = 60.0, min_cover: float = 0.02,
                max_tries: int = 6) -> list[Sighting]:
    """An aimed view of every object of one scene (``image`` None where no viewpoint sees it)."""
    from ..sim.render import PanoramaRenderer

    scene_dir = Path(scene_dir)
    from ..scenes.folder import read_scene

    s = read_scene(scene_dir)
    vps = [(v["id"], np.asarray(v["position"], float)) for v in s["viewpoints"]]
    out = []
    with PanoramaRenderer(scene_dir / "scene.xml", resolution, vfov) as r:
        geoms = object_geoms(r.model)
        for o in s["objects"]:
            sight = Sighting(s["scene_id"], o["id"], o["category"])
            lo, hi = np.asarray(o["bbox"]["min"], float), np.asarray(o["bbox"]["max"], float)
            centre = (lo + hi) / 2
            ids = np.asarray(geoms.get(o["id"], []), np.int32)
            order = sorted(vps, key=lambda v: math.hypot(*(v[1][:2] - centre[:2])))
            best = None  # (cover, viewpoint id, position): the fallback where nothing frames the object
            chosen = None
            for vid, pos in order[:max_tries]:
                h, e = aim(pos, centre)
                seg = r.render_segmentation(pos, h, e)
                cover = float(np.isin(seg, ids).mean()) if len(ids) else 0.0
                if cover >= min_cover and corners_in_frame(pos, h, e, lo, hi, vfov) >= 6:
                    chosen = (cover, vid, pos)
                    break
                if cover >= min_cover and (best is None or cover > best[0]):
                    best = (cover, vid, pos)
            chosen = chosen or best
            if chosen is not None:
                cover, vid, pos = chosen
                sight.viewpoint, sight.cover = vid, cover
                sight.distance = float(math.hypot(*(pos[:2] - centre[:2])))
                sight.image = r.render_view(pos, *aim(pos, centre))[0]
            out.append(sight)
    return out


def classify(sightings: list[Sighting], encoder, k: int = 5) -> list[Sighting]:
    """Fill in each seen object's top-k ImageNet classes (batched)."""
    from .encoders import imagenet_classes

    names = imagenet_classes()
    seen = [x for x in sightings if x.image is not None]
    if seen:
        logits = encoder.classify(np.stack([x.image for x in seen]))
        for x, row in zip(seen, logits):
            x.top = [names[i] for i in np.argsort(-row)[:k]]
    return sightings


def summarise(sightings: list[Sighting]) -> dict:
    """Top-1 / top-5 rates per scored category, the mean over categories, and the commonest top-1 answers."""
    from collections import Counter

    per: dict[str, dict] = {}
    for cat in sorted({x.category for x in sightings}):
        xs = [x for x in sightings if x.category == cat]
        seen = [x for x in xs if x.viewpoint is not None]
        row = {"objects": len(xs), "seen": len(seen),
               "top1_answers": Counter(x.top[0] for x in seen if x.top).most_common(3)}
        if cat in IMAGENET_EQUIVALENTS and seen:
            row["top1"] = float(np.mean([x.hit(1) for x in seen]))
            row["top5"] = float(np.mean([x.hit(5) for x in seen]))
        per[cat] = row
    scored = [c for c, r in per.items() if "top5" in r]
    return {
        "categories": per,
        "scored_categories": scored,
        "mean_top1": float(np.mean([per[c]["top1"] for c in scored])) if scored else None,
        "mean_top5": float(np.mean([per[c]["top5"] for c in scored])) if scored else None,
        "objects_top5": float(np.mean([x.hit(5) for x in sightings if x.scored])) if scored else None,
        "common_top1": Counter(x.top[0] for x in sightings if x.top).most_common(5),
    }
