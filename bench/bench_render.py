#!/usr/bin/env python
"""Benchmark: panoramas/s of vlncl's renderer against a bare mujoco.Renderer loop, and 1 vs 2 workers.

    MUJOCO_GL=egl python bench/bench_render.py [--scenes DIR] [--resolution 128] [--baseline-scenes DIR2]

Both loops render the same 36 views of the same viewpoints of one default house.
The bare loop is what a user would write with the library alone: a free
``MjvCamera`` aimed with azimuth/elevation, ``update_scene`` and ``render`` per
view. Worker scaling renders panoramas in N processes, each with its own GL
context, timed from a common start after every worker has built its renderer.

With ``--baseline-scenes``, the cost per view of one scene set against another is measured too (the
same renderer, the first ``--houses`` houses of each, the same number of viewpoints each, interleaved
repetitions): the ratio that says what richer scenes (default-v3's furniture) cost over older ones.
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
    from vlncl.sim.render import visual_options

    r = mujoco.Renderer(m, res, res)
    opt = visual_options()  # every geom group, as vlncl draws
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
            r.update_scene(d, camera=cam, scene_option=opt)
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


def set_cost(scenes: Path, houses: int, viewpoints: int, res: int) -> float:
    """Milliseconds per view over the first ``houses`` houses of a scene set (``viewpoints`` each)."""
    from vlncl.sim.render import PanoramaRenderer

    ids = (scenes / "scenes.txt").read_text().split()[:houses]
    total, views = 0.0, 0
    for sid in ids:
        pos = _positions(scenes / sid, viewpoints)
        with PanoramaRenderer(scenes / sid / "scene.xml", res) as r:
            r.render_panorama(pos[0])
            t = time.perf_counter()
            for p in pos:
                r.render_panorama(p)
            total += time.perf_counter() - t
            views += 36 * len(pos)
    return 1000 * total / views


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", default="vlncl-work/scenes/default-v3-seed0")
    ap.add_argument("--baseline-scenes", help="another scene set to compare the cost per view with (e.g. default-v2)")
    ap.add_argument("--houses", type=int, default=8, help="houses of each set for --baseline-scenes")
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
    compare = {}
    if a.baseline_scenes:
        ms = {"scenes": [], "baseline": []}
        for _ in range(a.repeats):
            ms["baseline"].append(set_cost(Path(a.baseline_scenes), a.houses, 6, a.resolution))
            ms["scenes"].append(set_cost(Path(a.scenes), a.houses, 6, a.resolution))
        new, old = float(np.median(ms["scenes"])), float(np.median(ms["baseline"]))
        compare = {"ms_per_view": round(new, 3), "baseline_ms_per_view": round(old, 3), "cost_ratio_vs_baseline": round(new / old, 2),
                   "scenes": str(a.scenes), "baseline_scenes": str(a.baseline_scenes), "houses": a.houses}
    print(json.dumps({
        "backend": backend, "resolution": a.resolution, "viewpoints": len(pos),
        "bare_mujoco_renderer_pano_per_s": round(b, 2), "vlncl_pano_per_s": round(o, 2), "ratio_vs_bare": round(o / b, 2),
        "views_per_s": round(36 * o, 1),
        "workers1_pano_per_s": round(w1, 2), "workers2_pano_per_s": round(w2, 2), "workers2_speedup": round(w2 / w1, 2),
        **compare,
    }, indent=1))


if __name__ == "__main__":
    main()
