"""Draw one viewpoint under every appearance condition, as one picture (the README's figure).

    python tools/conditions_figure.py [--out assets/figures/conditions.png] [--scene tiny00] [--size 200]

The view is the level view at heading 30 degrees of the scene's first room viewpoint in the committed
tiny set, rendered by the same renderer and conditions as ``render-features``.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    from vlncl.io import atomic_write_bytes
    from vlncl.scenes.folder import read_scene
    from vlncl.sim.conditions import CONDITIONS
    from vlncl.sim.render import PanoramaRenderer

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=str(ROOT / "assets" / "figures" / "conditions.png"))
    p.add_argument("--scenes", default=str(ROOT / "assets" / "scenes" / "tiny"))
    p.add_argument("--scene", default="tiny00")
    p.add_argument("--size", type=int, default=200)
    p.add_argument("--heading", type=float, default=30.0, help="degrees, clockwise from +y")
    a = p.parse_args()
    d = Path(a.scenes) / a.scene
    vp = next(v for v in read_scene(d)["viewpoints"] if "door" not in v)
    tiles = []
    for name, cond in CONDITIONS.items():
        with PanoramaRenderer(d / "scene.xml", a.size, condition=name) as r:
            img, _ = r.render_view(vp["position"], math.radians(a.heading), 0.0)
        img = np.ascontiguousarray(img)
        label = f"{name} ({cond.kind})" if cond.kind != "-" else name
        cv2.rectangle(img, (0, 0), (a.size, 18), (0, 0, 0), -1)
        cv2.putText(img, label, (4, 13), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (255, 255, 255), 1, cv2.LINE_AA)
        tiles.append(img)
    cols = 3
    while len(tiles) % cols:
        tiles.append(np.zeros_like(tiles[0]))
    grid = np.concatenate([np.concatenate(tiles[i : i + cols], axis=1) for i in range(0, len(tiles), cols)], axis=0)
    ok, buf = cv2.imencode(".png", cv2.cvtColor(grid, cv2.COLOR_RGB2BGR))
    atomic_write_bytes(a.out, buf.tobytes())
    print(f"wrote {a.out} ({len(CONDITIONS)} conditions, viewpoint {vp['id']} of {a.scene})")


if __name__ == "__main__":
    main()
