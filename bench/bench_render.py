#!/usr/bin/env python
"""Benchmark: panoramas/s of vlncl's renderer against a bare mujoco.Renderer loop, and 1 vs 2 workers.

    MUJOCO_GL=egl python bench/bench_render.py [--scenes DIR] [--resolution 128]

Both loops render the same 36 views of the same viewpoints of one default house.
The bare loop is what a user would write with the library alone: a free
``MjvCamera`` aimed with azimuth/elevation, ``update_scene`` and ``render`` per
view. Worker scaling renders panoramas in N processes, each with its own GL
context, timed from a common start after every worker has built its renderer.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import time
from pathlib import Path

import numpy as np


def _positions(scene_dir: Path, n: int):
    s = json.loads((scene_dir / "scene.json").read_text())
    return [v["position"] for v in s["viewpoints"]][:n]


def bare_loop(xml: Path, positions, res: int) -> float:
    import mujoco

    from vlncl.sim.render import camera_axes, view_angles

    m = mujoco.MjModel.from_xml_path(str(xml))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    r = mujoco.Renderer(m, res, res)
    cam = mujoco.MjvCamera()
    t = time.perf_counter()
    for pos in positions:
        for i in range(36):
            h, e = view_angles(i)
            f, _ = camera_axes(h, e)
            cam.lookat[:] = np.asarray(pos) + f
            cam.distance = 1.0
            cam.azimuth = 90.0 - math.degrees(h)
            cam.elevation = math.degrees(e)
            r.update_scene(d, camera=cam)
            r.render()
    dt = time.perf_counter() - t
    r.close()
    return len(positions) / dt


def ours(xml: Path, positions, res: int) -> float:
    from vlncl.sim.render import PanoramaRenderer

    with PanoramaRenderer(xml, res) as r:
        r.render_panorama(positions[0])
        t = time.perf_counter()
        for pos in positions:
            r.render_panorama(pos)
        return len(positions) / (time.perf_counter() - t)


def _worker(xml, positions, res, ready, go, out):
    from vlncl.sim.render import PanoramaRenderer

    with PanoramaRenderer(xml, res) as r:
        r.render_panorama(positions[0])
        ready.put(1)
        go.wait()
        t = time.perf_counter()
        for pos in positions:
            r.render_panorama(pos)
        out.put((len(positions), time.perf_counter() - t))


def workers(xml: Path, positions, res: int, n: int) -> float:
    ctx = mp.get_context("spawn")
    ready, out, go = ctx.Queue(), ctx.Queue(), ctx.Event()
    procs = [ctx.Process(target=_worker, args=(str(xml), positions, res, ready, go, out)) for _ in range(n)]
    for p in procs:
        p.start()
    for _ in procs:
        ready.get()
    go.set()
    res_ = [out.get() for _ in procs]
    for p in procs:
        p.join()
    return sum(c for c, _ in res_) / max(t for _, t in res_)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", default="vlncl-work/scenes/default-v1-seed0")
    ap.add_argument("--scene", default="house00")
    ap.add_argument("--resolution", type=int, default=128)
    ap.add_argument("--viewpoints", type=int, default=12)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    from vlncl.sim.render import select_backend

    backend = select_backend()
    d = Path(a.scenes) / a.scene
    pos = _positions(d, a.viewpoints)
    xml = d / "scene.xml"
    bare_loop(xml, pos[:1], a.resolution)  # warm-up
    # Interleave the repetitions and take medians: the machine's speed drifts between runs.
    runs = {"bare": [], "ours": [], "w1": [], "w2": []}
    for _ in range(a.repeats):
        runs["bare"].append(bare_loop(xml, pos, a.resolution))
        runs["ours"].append(ours(xml, pos, a.resolution))
        runs["w1"].append(workers(xml, pos, a.resolution, 1))
        runs["w2"].append(workers(xml, pos, a.resolution, 2))
    b, o, w1, w2 = (float(np.median(runs[k])) for k in ("bare", "ours", "w1", "w2"))
    print(json.dumps({
        "backend": backend, "resolution": a.resolution, "viewpoints": len(pos),
        "bare_mujoco_renderer_pano_per_s": round(b, 2), "vlncl_pano_per_s": round(o, 2), "ratio_vs_bare": round(o / b, 2),
        "views_per_s": round(36 * o, 1),
        "workers1_pano_per_s": round(w1, 2), "workers2_pano_per_s": round(w2, 2), "workers2_speedup": round(w2 / w1, 2),
    }, indent=1))


if __name__ == "__main__":
    main()
