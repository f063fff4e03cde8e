"""``render-features``: render every viewpoint's 36 views and encode them into the feature store.

Render workers are processes (``spawn``, so each creates its own GL context in
a clean interpreter); they pull chunks of viewpoints from a task queue and push
uint8 panoramas into a bounded result queue. The main process batches
panoramas across viewpoints for the encoder and writes finished batches as
crash-safe parts (see :mod:`vlncl.features.store`). A rerun renders only what
is missing; ``--shard I/N`` takes every N-th viewpoint starting at I.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..io import holds_lock
from ..scenes.folder import read_scene, read_scene_ids
from ..sim.workers import render_worker
from .store import StoreWriter, key

CHUNK = 8  # viewpoints per render task
PART_VIEWPOINTS = 32  # viewpoints per part file


@dataclass
class Job:
    scan: str
    viewpoint: str
    position: tuple[float, float, float]


def list_jobs(scenes_dir: Path) -> tuple[list[Job], str]:
    """Every viewpoint of every scene, in scenes.txt order; and the scene-set version."""
    jobs, versions = [], set()
    for sid in read_scene_ids(scenes_dir):
        p = scenes_dir / sid / "scene.json"
        if not p.is_file():
            raise VlnclError(f"{p}: missing (scene {sid} is listed in scenes.txt)")
        s = read_scene(scenes_dir / sid)
        versions.add(str(s.get("scene_set", "custom")))
        jobs += [Job(sid, v["id"], tuple(v["position"])) for v in s["viewpoints"]]
    return jobs, ",".join(sorted(versions))


def parse_shard(text: str | None) -> tuple[int, int]:
    if not text:
        return 0, 1
    import re

    m = re.fullmatch(r"(\d{1,6})/(\d{1,6})", text)
    if not m:
        raise VlnclError(f"--shard must look like I/N (e.g. 0/4), got {text!r}")
    i, n = int(m[1]), int(m[2])
    if not (n >= 1 and 0 <= i < n):
        raise VlnclError(f"--shard {text}: need N >= 1 and 0 <= I < N")
    return i, n


def store_settings(encoder, resolution: int, vfov: float, scene_set: str, condition: str | None = None,
                   dtype: str = "float16") -> dict:
    """The attributes of a store made by this renderer and ``encoder`` (render-features and live observations alike)."""
    from ..sim.conditions import get_condition
    from ..sim.render import RENDERER_VERSION, select_backend

    cond = get_condition(condition)
    settings = {
        **encoder.describe(),
        "resolution": int(resolution),
        "vfov": float(cond.vfov if cond.vfov is not None else vfov),
        "renderer": f"mujoco-{select_backend()}",
        "renderer_version": RENDERER_VERSION,
        "scene_set": scene_set,
        **cond.describe(),
        "dtype": dtype,
        "layout": "HAMT/DUET: dataset {scan}_{viewpoint} of shape (36, D); views 0-11 down, 12-23 level, 24-35 up",
    }
    settings.pop("encoder_backend")  # ONNX Runtime and torch agree (tested); either may extend a store
    return settings


@holds_lock("out", "render-features")
def render_features(
    scenes_dir: str | Path,
    out: str | Path,
    encoder,
    resolution: int = 128,
    vfov: float = 60.0,
    workers: int = 1,
    shard: str | None = None,
    dtype: str = "float16",
    progress: bool = True,
    max_viewpoints: int | None = None,
    condition: str | None = None,
) -> dict:
    """Render and encode every (missing) viewpoint of ``scenes_dir`` into the store ``out``.

    Args:
        scenes_dir: a scene-set folder.
        out: the ``.h5`` store.
        encoder: a :class:`vlncl.features.encoders.Encoder`.
        resolution, vfov: view size in pixels and vertical field of view in degrees.
        workers: render processes; 0 renders in this process.
        shard: ``"I/N"``: only every N-th viewpoint, starting at I.
        dtype: stored dtype (``float16`` as in HAMT/DUET files, or ``float32``).
        progress: show a progress bar with views/s.
        max_viewpoints: stop after this many new viewpoints without finishing (for tests of resuming).
        condition: an appearance condition (:mod:`vlncl.sim.conditions`; default: none); one that sets the
            field of view replaces ``vfov``.

    Returns:
        A summary: viewpoints rendered now, total, seconds, views/s, and whether the store is complete.
    """
    from ..sim.conditions import get_condition

    cond = get_condition(condition)
    vfov = cond.vfov if cond.vfov is not None else vfov
    scenes_dir, out = Path(scenes_dir), Path(out)
    check_resolution(resolution)
    jobs, scene_set = list_jobs(scenes_dir)
    si, sn = parse_shard(shard)
    jobs = [j for k, j in enumerate(jobs) if k % sn == si]
    settings = store_settings(encoder, resolution, vfov, scene_set, cond.name, dtype)
    if sn > 1:
        settings["shard"] = f"{si}/{sn}"
    writer = StoreWriter(out, settings, [key(j.scan, j.viewpoint) for j in jobs])
    todo = [j for j in jobs if key(j.scan, j.viewpoint) not in writer.done]
    if max_viewpoints is not None:
        todo = todo[:max_viewpoints]
    t0 = time.perf_counter()
    from tqdm import tqdm

    bar = tqdm(total=len(todo) * 36, unit="view", unit_scale=False, desc="render-features", disable=not progress)
    pending: dict[str, np.ndarray] = {}
    batch_imgs: list[np.ndarray] = []
    batch_keys: list[str] = []
    per_call = max(1, encoder.batch_size // 36)

    def flush_encode() -> None:
        if not batch_imgs:
            return
        feats = encoder.encode(np.concatenate(batch_imgs)).reshape(len(batch_keys), 36, -1)
        for k, f in zip(batch_keys, feats):
            pending[k] = f
        bar.update(36 * len(batch_keys))
        batch_imgs.clear()
        batch_keys.clear()
        if len(pending) >= PART_VIEWPOINTS:
            writer.write_part(dict(pending))
            pending.clear()

    def take(scan: str, vp: str, rgb: np.ndarray) -> None:
        batch_imgs.append(rgb)
        batch_keys.append(key(scan, vp))
        if len(batch_keys) >= per_call:
            flush_encode()

    try:
        if workers <= 0:
            from ..sim.render import PanoramaRenderer

            current, r = None, None
            try:
                for j in todo:
                    if j.scan != current:
                        if r is not None:
                            r.close()
                        r = PanoramaRenderer(scenes_dir / j.scan / "scene.xml", resolution, vfov, condition=cond.name)
                        current = j.scan
                    take(j.scan, j.viewpoint, r.render_panorama(j.position)[0])
            finally:
                if r is not None:
                    r.close()
        elif todo:
            ctx = mp.get_context("spawn")
            tasks, results = ctx.Queue(), ctx.Queue(maxsize=4 * workers + 4)
            chunks = [[(j.scan, j.viewpoint, j.position) for j in todo[i : i + CHUNK]] for i in range(0, len(todo), CHUNK)]
            for c in chunks:
                tasks.put(c)
            n_workers = min(workers, len(chunks))
            for _ in range(n_workers):
                tasks.put(None)
            procs = [ctx.Process(target=render_worker, args=(str(scenes_dir), resolution, vfov, tasks, results, cond.name), daemon=True)
                     for _ in range(n_workers)]
            for p in procs:
                p.start()
            finished = 0
            try:
                import queue

                while finished < n_workers:
                    try:
                        scan, vp, rgb = results.get(timeout=2.0)
                    except queue.Empty:
                        # A worker that died without reporting (killed, crashed at start-up) must not hang us.
                        dead = [p for p in procs if p.exitcode not in (None, 0)]
                        if dead:
                            raise RuntimeError(f"render worker exited with code {dead[0].exitcode}") from None
                        continue
                    if scan == "__done__":
                        finished += 1
                    elif scan == "__error__":
                        if rgb:  # an expected error (a scene that does not compile...): the worker's own message
                            raise VlnclError(vp)
                        raise RuntimeError(f"render worker failed: {vp}")
                    else:
                        take(scan, vp, rgb)
            finally:
                for p in procs:
                    p.join(timeout=10)
                    if p.is_alive():
                        p.terminate()
        flush_encode()
        writer.write_part(dict(pending))
    except BaseException:
        writer.abandon()  # a failure before any part was written leaves nothing behind (parts are kept to resume)
        raise
    bar.close()
    return finish_store(writer, len(todo), len(jobs), time.perf_counter() - t0, out)


def check_resolution(resolution: int) -> None:
    if not 32 <= int(resolution) <= 1024:
        raise VlnclError(f"resolution {resolution}: the encoder needs views of 32 to 1024 pixels (it downsamples 32 times)")


def finish_store(writer: StoreWriter, rendered: int, total: int, seconds: float, out: Path) -> dict:
    """Merge the parts into the store if every viewpoint is there; the command's summary."""
    complete = not writer.missing()
    if complete:
        writer.finish()
    return {
        "rendered_viewpoints": rendered,
        "total_viewpoints": total,
        "seconds": round(seconds, 2),
        "views_per_s": round(36 * rendered / seconds, 1) if rendered and seconds > 0 else None,
        "complete": complete,
        "out": str(out),
    }
