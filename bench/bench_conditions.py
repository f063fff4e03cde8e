#!/usr/bin/env python
"""Benchmark: what each appearance condition costs the renderer, against the scene as built, in one run.

    MUJOCO_GL=egl python bench/bench_conditions.py [--scenes DIR] [--resolution 128] [--viewpoints 8] [--rounds 3]

For every condition, one renderer is built for the same scene (its set-up: compiling a spec for the
lighting and material conditions, reading scene.json for the camera ones) and renders the same
viewpoints' panoramas; the conditions alternate within each round, so drift falls on all of them.
Reported: set-up seconds, panoramas/s, and the ratio to ``default``'s panoramas/s.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    from vlncl.scenes.folder import read_scene, read_scene_ids
    from vlncl.sim.conditions import CONDITIONS
    from vlncl.sim.render import PanoramaRenderer

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenes", default=str(ROOT / "assets" / "scenes" / "tiny"))
    p.add_argument("--scene", help="scene id (default: the set's first)")
    p.add_argument("--resolution", type=int, default=128)
    p.add_argument("--viewpoints", type=int, default=8)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--json", help="write the figures here")
    a = p.parse_args()
    sid = a.scene or read_scene_ids(a.scenes)[0]
    d = Path(a.scenes) / sid
    pos = [v["position"] for v in read_scene(d)["viewpoints"]][: a.viewpoints]
    setup = {n: [] for n in CONDITIONS}
    rate = {n: [] for n in CONDITIONS}
    for _ in range(a.rounds):
        for name in CONDITIONS:
            t = time.perf_counter()
            with PanoramaRenderer(d / "scene.xml", a.resolution, condition=name) as r:
                setup[name].append(time.perf_counter() - t)
                r.render_panorama(pos[0])  # warm-up
                t = time.perf_counter()
                for x in pos:
                    r.render_panorama(x)
                rate[name].append(len(pos) / (time.perf_counter() - t))
    base = float(np.median(rate["default"]))
    rows = []
    print(f"scene {sid} of {a.scenes}, {a.resolution} px, {len(pos)} viewpoints x {a.rounds} rounds (medians)")
    print("| condition | set-up (s) | panoramas/s | vs default |")
    print("|---|---|---|---|")
    for name in CONDITIONS:
        s, r = float(np.median(setup[name])), float(np.median(rate[name]))
        rows.append({"condition": name, "setup_s": round(s, 3), "panoramas_per_s": round(r, 2), "ratio": round(r / base, 3)})
        print(f"| {name} | {s:.2f} | {r:.2f} | {r / base:.2f}x |")
    if a.json:
        from vlncl.io import atomic_write_json

        atomic_write_json(a.json, {"scene": sid, "resolution": a.resolution, "viewpoints": len(pos), "rounds": a.rounds,
                                   "rows": rows})


if __name__ == "__main__":
    main()
