"""The golden panorama: what it is and how it is rendered (shared by the test and tools/make_golden.py)."""

from __future__ import annotations

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden" / "tiny00_pano64.png"
SCENE = ROOT / "assets" / "scenes" / "tiny" / "tiny00"
RESOLUTION = 64


def golden_viewpoint() -> dict:
    """The first room (non-doorway) viewpoint of tiny00."""
    s = json.loads((SCENE / "scene.json").read_text())
    return next(v for v in s["viewpoints"] if "door" not in v)


def render_golden():
    from vlncl.sim.panorama import panorama_grid
    from vlncl.sim.render import PanoramaRenderer

    with PanoramaRenderer(SCENE / "scene.xml", RESOLUTION) as r:
        views, _ = r.render_panorama(golden_viewpoint()["position"])
    return panorama_grid(views)
