"""``render-features --executor ray``: shards of viewpoints rendered and encoded as Ray tasks.

No shared file system is needed. Each scene's folder (its MJCF, meshes, textures and ``scene.json``)
goes once into Ray's object store; a worker unpacks it into a per-machine cache keyed by its content
hash, renders and encodes its shard (at most ``task_viewpoints`` viewpoints of one scene), and sends
the features back the same way. Only this process writes the store, through the same crash-safe part
files as a local render (:class:`vlncl.features.store.StoreWriter`): every finished shard is a part, a
rerun renders only what is missing, and a task whose worker dies is retried by Ray.

Every shard comes back with the settings its worker rendered with (renderer backend and version,
encoder weights, resolution, condition ...); one that differs from the store's is refused, as
``merge-features`` refuses a shard made with other settings, so a machine with another GL backend or
another encoder cannot slip its features into the store.
"""

from __future__ import annotations

import hashlib
import io
import os
import tarfile
import tempfile
import time
from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..io import holds_lock

TASK_VIEWPOINTS = 32  # viewpoints per Ray task (one part file each)


def pack_scene(scene_dir: Path) -> tuple[str, bytes]:
    """A scene folder as (content hash, tar bytes), files in sorted order so equal folders pack equally."""
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as tar:
        for p in sorted(scene_dir.rglob("*")):
            if p.is_file() and not p.name.startswith("."):
                info = tar.gettarinfo(str(p), arcname=str(p.relative_to(scene_dir)))
                info.mtime, info.uid, info.gid, info.uname, info.gname = 0, 0, 0, "", ""
                with open(p, "rb") as f:
                    tar.addfile(info, f)
    data = buf.getvalue()
    return hashlib.sha256(data).hexdigest()[:20], data


def unpack_scene(sha: str, data: bytes, scan: str) -> Path:
    """The scene unpacked on this machine (once per content hash; concurrent workers each rename a full copy in)."""
    root = Path(os.environ.get("VLNCL_RAY_SCENES") or Path(tempfile.gettempdir()) / "vlncl-ray-scenes")
    final = root / sha / scan
    if (final / "scene.xml").is_file():
        return final
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{scan}.", dir=final.parent))
    with tarfile.open(fileobj=io.BytesIO(data)) as tar:
        tar.extractall(tmp, filter="data")
    try:
        os.rename(tmp, final)
    except OSError:  # another worker got there first: its copy is the same bytes
        import shutil

        shutil.rmtree(tmp, ignore_errors=True)
    return final


_ENCODERS: dict = {}


def render_shard(task: dict, scene_data: bytes) -> dict:
    """What a Ray worker runs: render and encode one shard; returns its settings and ``{key: (36, D) array}``."""
    from ..executor import apply_worker_env

    apply_worker_env(task["env"])
    from ..sim.render import PanoramaRenderer
    from .encoders import Encoder
    from .extract import store_settings
    from .store import key

    ek = (task["encoder"], task["encoder_backend"], task["device"], task["threads"])
    if ek not in _ENCODERS:  # a worker process is reused by later tasks: load the network once
        _ENCODERS[ek] = Encoder(task["encoder"], backend=task["encoder_backend"], device=task["device"],
                                threads=task["threads"])
    enc = _ENCODERS[ek]
    settings = store_settings(enc, task["resolution"], task["vfov"], task["scene_set"], task["condition"], task["dtype"])
    scene = unpack_scene(task["sha"], scene_data, task["scan"])
    r = PanoramaRenderer(scene / "scene.xml", task["resolution"], task["vfov"], condition=task["condition"])
    try:
        imgs = [r.render_panorama(tuple(pos))[0] for _, pos in task["viewpoints"]]
    finally:
        r.close()
    feats = enc.encode(np.concatenate(imgs)).reshape(len(imgs), 36, -1).astype(task["dtype"])
    return {"settings": settings, "host": _host(),
            "feats": {key(task["scan"], vp): f for (vp, _), f in zip(task["viewpoints"], feats)}}


def _host() -> str:
    import socket

    return socket.gethostname()


def _check_shard(got: dict, settings: dict, want_keys: list[str], dim: int, what: str) -> dict:
    from .store import _diff

    diff = _diff(got["settings"], {k: v for k, v in settings.items() if k != "shard"})
    if diff:
        raise VlnclError(f"{what}: the Ray worker on {got['host']} rendered with other settings than the store's "
                         f"({'; '.join(diff)}); give every machine the same MUJOCO_GL and vlncl install")
    feats = got["feats"]
    if sorted(feats) != sorted(want_keys):
        raise VlnclError(f"{what}: the Ray worker on {got['host']} returned other viewpoints than asked for")
    for k, f in feats.items():
        if f.shape != (36, dim) or not np.isfinite(f).all():
            raise VlnclError(f"{what}: the Ray worker on {got['host']} returned {k} with shape {f.shape} "
                             f"(expected (36, {dim}) finite numbers)")
    return feats


@holds_lock("out", "render-features")
def render_features_ray(session, scenes_dir: str | Path, out: str | Path, encoder, resolution: int = 128,
                        vfov: float = 60.0, condition: str | None = None, dtype: str = "float16",
                        task_viewpoints: int = TASK_VIEWPOINTS, retries: int = 3, progress: bool = True,
                        max_viewpoints: int | None = None) -> dict:
    """Render and encode every missing viewpoint of ``scenes_dir`` into the store ``out`` on Ray.

    ``encoder`` is this process's :class:`~vlncl.features.encoders.Encoder`: its settings are the store's,
    and each worker builds the same one (name, backend, device). Returns the summary ``render_features`` returns.
    """
    from tqdm import tqdm

    from ..executor import task_error, worker_env
    from ..sim.conditions import get_condition
    from .extract import check_resolution, finish_store, list_jobs, store_settings
    from .store import StoreWriter, key

    ray = session.ray
    cond = get_condition(condition)
    vfov = cond.vfov if cond.vfov is not None else vfov
    scenes_dir, out = Path(scenes_dir), Path(out)
    check_resolution(resolution)
    jobs, scene_set = list_jobs(scenes_dir)
    settings = store_settings(encoder, resolution, vfov, scene_set, cond.name, dtype)
    writer = StoreWriter(out, settings, [key(j.scan, j.viewpoint) for j in jobs])
    todo = [j for j in jobs if key(j.scan, j.viewpoint) not in writer.done]
    if max_viewpoints is not None:
        todo = todo[:max_viewpoints]
    t0 = time.perf_counter()
    by_scan: dict[str, list] = {}
    for j in todo:
        by_scan.setdefault(j.scan, []).append(j)
    remote = ray.remote(render_shard).options(num_cpus=1, max_retries=retries, retry_exceptions=False,
                                              name="vlncl render-features")
    base = {"encoder": encoder.name, "encoder_backend": encoder.backend, "device": encoder.device, "threads": 1,
            "resolution": int(resolution), "vfov": float(vfov), "scene_set": scene_set, "condition": cond.name,
            "dtype": dtype, "env": worker_env()}
    refs: dict = {}
    for scan, js in by_scan.items():
        sha, data = pack_scene(scenes_dir / scan)
        scene_ref = ray.put(data)  # once per scene, however many shards read it
        for i in range(0, len(js), task_viewpoints):
            part = js[i : i + task_viewpoints]
            task = {**base, "scan": scan, "sha": sha, "viewpoints": [(j.viewpoint, list(j.position)) for j in part]}
            refs[remote.remote(task, scene_ref)] = (scan, [key(scan, j.viewpoint) for j in part])
    bar = tqdm(total=len(todo) * 36, unit="view", desc=f"render-features on Ray ({len(refs)} tasks)", disable=not progress)
    pending = list(refs)
    try:
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for ref in ready:
                scan, want = refs.pop(ref)
                what = f"{out}: shard of {len(want)} viewpoint(s) of scene {scan}"
                try:
                    got = ray.get(ref)
                except Exception as e:  # the task's own error, or its worker lost with the retries spent
                    raise VlnclError(f"{what} failed: {task_error(e)} (the finished shards are kept: the same "
                                     "command again renders only what is missing)") from None
                writer.write_part(_check_shard(got, settings, want, encoder.dim, what))
                bar.update(36 * len(want))
    except BaseException:
        for ref in pending:
            ray.cancel(ref, force=True)
        writer.abandon()
        raise
    finally:
        bar.close()
    return {
        **finish_store(writer, len(todo), len(jobs), time.perf_counter() - t0, out),
        "executor": "ray",
        "tasks": sum(-(-len(js) // task_viewpoints) for js in by_scan.values()),
        "ray_start_s": round(session.start_s, 2),
    }
