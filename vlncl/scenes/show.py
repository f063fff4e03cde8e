"""Top-down map of a scene: rooms coloured and labelled by type, furniture, viewpoints, graph edges.

Reads only the scene folder's files (``scene.json`` and ``connectivity.json``),
so it draws procedural houses and ``--from-mesh`` scenes alike. matplotlib is
imported lazily and used with the non-interactive Agg backend.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..io import atomic_write_bytes
from .connectivity import load_graph

ROOM_COLORS = {
    "living_room": "#f4d8a8",
    "kitchen": "#cfe8cf",
    "dining_room": "#f2c4b5",
    "bedroom": "#c9d7f0",
    "bathroom": "#bfe6ea",
    "office": "#e2d4ef",
    "laundry_room": "#e6e6c8",
    "hallway": "#e8e4dc",
    "floor": "#dddddd",
}
FURNITURE_COLOR = "#7a6a58"


def load_scene_json(scene_dir: Path) -> dict:
    from .folder import read_scene

    return read_scene(scene_dir)


def draw_map(scene_dir: str | Path, out: str | Path, dpi: int = 120, trajectory=None) -> Path:
    """Draw the map of the scene in ``scene_dir`` to the PNG ``out``; returns ``out``.

    ``trajectory`` = (agent path, reference path or None, instruction text or None) draws an
    agent's path (orange) next to the reference (green), with the instruction as the title.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as MplPolygon, Rectangle

    scene_dir, out = Path(scene_dir), Path(out)
    scene = load_scene_json(scene_dir)
    g = load_graph(scene_dir / "connectivity.json")

    xs = [p[0] for r in scene["rooms"] for p in r["polygon"]] or [0, 1]
    ys = [p[1] for r in scene["rooms"] for p in r["polygon"]] or [0, 1]
    w, h = max(xs) - min(xs), max(ys) - min(ys)
    fig, ax = plt.subplots(figsize=(min(14, 2 + w * 0.7), min(12, 1.5 + h * 0.7)))
    for r in scene["rooms"]:
        poly = np.array(r["polygon"])
        ax.add_patch(MplPolygon(poly, closed=True, fc=ROOM_COLORS.get(r["type"], "#dddddd"), ec="#333333", lw=2.5, zorder=1))
        c = poly.mean(0)
        label = r["type"].replace("_", " ")
        ax.text(c[0], c[1], label, ha="center", va="center", fontsize=9, weight="bold", color="#333333", zorder=6,
                bbox=dict(fc="white", ec="none", alpha=0.6, pad=1.5))
    for d in scene.get("doors", []):
        cx, cy = d["center"]
        half = d["width"] / 2
        if d["axis"] == "x":
            ax.plot([cx - half, cx + half], [cy, cy], color="white", lw=5, zorder=2, solid_capstyle="butt")
        else:
            ax.plot([cx, cx], [cy - half, cy + half], color="white", lw=5, zorder=2, solid_capstyle="butt")
    for o in scene.get("objects", []):
        (x0, y0, _), (x1, y1, _) = o["bbox"]["min"], o["bbox"]["max"]
        walk = o.get("walkable", False)
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fc="none" if walk else FURNITURE_COLOR,
                               ec=FURNITURE_COLOR, ls="--" if walk else "-", alpha=0.55 if not walk else 0.8, zorder=3))
        if not walk:
            ax.text((x0 + x1) / 2, (y0 + y1) / 2, o["category"].replace("_", " "), ha="center", va="center",
                    fontsize=6, color="white", zorder=4)
    pos = {n: g.nodes[n]["position"] for n in g.nodes}
    for a, b in g.edges:
        ax.plot([pos[a][0], pos[b][0]], [pos[a][1], pos[b][1]], color="#1f77b4", lw=1.0, alpha=0.7, zorder=4)
    if pos:
        P = np.array(list(pos.values()))
        ax.scatter(P[:, 0], P[:, 1], s=16, c="#d62728", zorder=5, label=f"{len(P)} viewpoints, {g.number_of_edges()} edges")
        ax.legend(loc="upper right", fontsize=8)
    if trajectory is not None:
        agent, ref, text = trajectory
        for path, color, label, lw in ((ref, "#2ca02c", "reference", 5), (agent, "#ff7f0e", "agent", 2.5)):
            if path:
                missing = [v for v in path if v not in pos]
                if missing:
                    raise VlnclError(f"viewpoint {missing[0]} of the {label} path is not in this scene")
                P = np.array([pos[v][:2] for v in path])
                ax.plot(P[:, 0], P[:, 1], color=color, lw=lw, alpha=0.85, zorder=7, label=label)
                ax.scatter(P[-1:, 0], P[-1:, 1], s=90, marker="*", color=color, zorder=8)
        ax.scatter([pos[agent[0]][0]], [pos[agent[0]][1]], s=70, marker="o", color="black", zorder=8, label="start")
        ax.legend(loc="upper right", fontsize=8)
        if text:
            import textwrap

            fig.suptitle("\n".join(textwrap.wrap(text, 100)), fontsize=8)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{scene.get('scene_id', scene_dir.name)}  ({scene.get('scene_set', 'custom')})")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    atomic_write_bytes(out, buf.getvalue())
    return out
