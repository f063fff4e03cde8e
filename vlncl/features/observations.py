"""Observation providers: what the agent reads at a viewpoint, a (36, D) float32 feature array.

The agent never touches MuJoCo: it asks a provider. :class:`StoreObservations`
reads the HDF5 store; :class:`LiveObservations` renders the panorama on demand
and encodes it (memoised), for ``--observations live``. Both give the same
features up to the store's float16 rounding.
"""

from __future__ import annotations

from collections import OrderedDict
from pathlib import Path
from typing import Protocol

import numpy as np

from ..errors import VlnclError


class ObservationProvider(Protocol):
    dim: int

    def features(self, scan: str, viewpoint: str) -> np.ndarray:
        """(36, D) float32 features of one viewpoint."""


# What a checkpoint records of the features it was trained on; evaluating or continuing it on features
# that differ in any of these is refused (the agent would read numbers from another network or view).
FEATURE_RECORD = ("encoder", "encoder_dim", "encoder_weights", "encoder_version", "resolution", "vfov", "renderer_version",
                  "scene_set", "condition", "condition_version")


def feature_record(obs) -> dict:
    """The :data:`FEATURE_RECORD` settings of an observation provider's features (those it knows)."""
    if isinstance(obs, StoreObservations):
        st = obs.store.settings
    elif isinstance(obs, LiveObservations):
        from ..sim.render import RENDERER_VERSION

        st = {**obs.encoder.describe(), "resolution": obs.resolution, "vfov": obs.vfov, "renderer_version": RENDERER_VERSION,
              **obs.condition.describe()}
    else:
        st = getattr(obs, "settings", {}) or {}
    return {k: st[k] for k in FEATURE_RECORD if k in st}


def check_feature_record(ckpt, recorded: dict | None, obs, where: str) -> None:
    """Refuse features that differ from those a checkpoint was trained on, naming both sides.

    ``recorded`` is the checkpoint's record (None: a checkpoint from before records, taken as it is);
    ``where`` names the features in the message (a store path, or ``live rendering``).

    An appearance condition is a shift the benchmark makes on purpose (an agent trained on the scene
    as built is evaluated, and continues learning, under ``night``): it is recorded, not refused, and
    neither is the field of view a condition such as ``wide-fov`` sets. Everything else must match.
    """
    if not recorded:
        return
    from ..sim.conditions import CONDITIONS

    now = feature_record(obs)
    shifts = {"condition", "condition_version"}
    cond = CONDITIONS.get(str(now.get("condition", "default")))
    if cond is not None and cond.vfov is not None and _norm(now.get("vfov")) == _norm(cond.vfov):
        shifts.add("vfov")
    diff = [f"{k}: checkpoint {recorded[k]!r}, features {now[k]!r}" for k in FEATURE_RECORD
            if k not in shifts and k in recorded and k in now and _norm(recorded[k]) != _norm(now[k])]
    if diff:
        raise VlnclError(f"{ckpt}: trained on other features than {where} ({'; '.join(diff)}); "
                         "give the features it was trained on (--features), or retrain")


def _norm(v):
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else str(v)


class StoreObservations:
    """Features from an HDF5 store (checked against the expected settings, if given)."""

    def __init__(self, path: str | Path, expect: dict | None = None, cache_size: int = 20000):
        from .store import FeatureStore

        self.store = FeatureStore(path, expect)
        self.dim = self.store.dim
        # Training revisits the same viewpoints thousands of times; an HDF5 read plus the float16 -> float32
        # conversion was 10% of a CPU training step. The memo keeps up to cache_size viewpoints
        # (0.18 MB each at 1280-d, so 990 default viewpoints take 180 MB).
        self._cache: dict[tuple[str, str], np.ndarray] = {}
        self._cache_size = cache_size

    def features(self, scan: str, viewpoint: str) -> np.ndarray:
        k = (scan, viewpoint)
        f = self._cache.get(k)
        if f is None:
            f = self.store.get(scan, viewpoint)
            f.flags.writeable = False  # shared between callers
            if len(self._cache) < self._cache_size:
                self._cache[k] = f
        return f

    def close(self) -> None:
        self.store.close()


class LiveObservations:
    """Render and encode on demand; results are memoised (LRU of ``cache_size`` viewpoints).

    Args:
        scenes_dir: a scene-set folder.
        encoder: a :class:`vlncl.features.encoders.Encoder`.
        resolution, vfov: as for ``render-features`` (use the same values as the store you compare with).
        condition: an appearance condition (:mod:`vlncl.sim.conditions`); one that sets the field of view replaces ``vfov``.
        memo: a feature store path: each viewpoint is looked up there first, and what is rendered is written
            through to it (as render-features' crash-safe parts, so a kill loses at most the last
            ``memo_every`` viewpoints); once every viewpoint is in, the parts become the complete store.
            Features then pass through the store's dtype, so a live run sees exactly what a store run sees.
    """

    memo_every = 16  # viewpoints per part written through to the memo store
    renderer_cache = 8  # open renderers (one per house, each with its GL context) kept between viewpoints

    def __init__(self, scenes_dir: str | Path, encoder, resolution: int = 128, vfov: float = 60.0, cache_size: int = 4096,
                 condition: str | None = None, memo: str | Path | None = None):
        import json

        from ..sim.conditions import get_condition

        self.condition = get_condition(condition)
        vfov = self.condition.vfov if self.condition.vfov is not None else vfov
        self.scenes_dir = Path(scenes_dir)
        self.encoder, self.resolution, self.vfov = encoder, resolution, vfov
        self.dim = encoder.dim
        self._cache: OrderedDict = OrderedDict()
        self._cache_size = cache_size
        self._renderers: OrderedDict = OrderedDict()  # scan -> its open renderer (the most recent few)
        self._positions: dict[str, dict[str, list[float]]] = {}
        self._json = json
        self.memo = None if memo is None else _Memo(Path(memo), self)
        self.rendered = 0  # viewpoints rendered by this provider (the rest came from the memo or the LRU)

    def _position(self, scan: str, viewpoint: str):
        if scan not in self._positions:
            p = self.scenes_dir / scan / "scene.json"
            if not p.is_file():
                raise VlnclError(f"{p}: not found (unknown scan {scan!r} for live observations)")
            from ..scenes.folder import read_scene

            self._positions[scan] = {v["id"]: v["position"] for v in read_scene(p.parent)["viewpoints"]}
        try:
            return self._positions[scan][viewpoint]
        except KeyError:
            raise VlnclError(f"unknown viewpoint {viewpoint!r} in scan {scan}") from None

    def features(self, scan: str, viewpoint: str) -> np.ndarray:
        k = (scan, viewpoint)
        if k in self._cache:
            self._cache.move_to_end(k)
            return self._cache[k]
        f = self.memo.get(scan, viewpoint) if self.memo is not None else None
        if f is None:
            f = self._render(scan, viewpoint)
        self._cache[k] = f
        if len(self._cache) > self._cache_size:
            self._cache.popitem(last=False)
        return f

    def _render(self, scan: str, viewpoint: str) -> np.ndarray:
        pos = self._position(scan, viewpoint)
        r = self._renderers.get(scan)
        if r is None:
            # Evaluation batches mix houses, so a renderer (compile, GL context, upload) is kept per house:
            # up to renderer_cache of them, the least recently used closed first.
            from ..sim.render import PanoramaRenderer

            if len(self._renderers) >= self.renderer_cache:
                self._renderers.popitem(last=False)[1].close()
            r = self._renderers[scan] = PanoramaRenderer(self.scenes_dir / scan / "scene.xml", self.resolution, self.vfov,
                                                         condition=self.condition.name)
        self._renderers.move_to_end(scan)
        rgb, _ = r.render_panorama(pos)
        f = self.encoder.encode(rgb)
        self.rendered += 1
        if self.memo is not None:
            f = self.memo.put(scan, viewpoint, f)
        f.flags.writeable = False
        return f

    def close(self) -> None:
        if self.memo is not None:
            self.memo.close()
        while self._renderers:
            self._renderers.popitem()[1].close()


class _Memo:
    """The write-through feature store of :class:`LiveObservations` (reads the store and its parts; writes parts)."""

    def __init__(self, path: Path, live: "LiveObservations"):
        from .extract import list_jobs, store_settings
        from .store import StoreWriter, key

        jobs, scene_set = list_jobs(live.scenes_dir)
        self.path = path
        self.settings = store_settings(live.encoder, live.resolution, live.vfov, scene_set, live.condition.name)
        self.dtype = np.dtype(self.settings["dtype"])
        self.writer = StoreWriter(path, self.settings, [key(j.scan, j.viewpoint) for j in jobs])
        self._files: dict[str, Path] = {}  # key -> the file holding it
        self._open: dict[Path, object] = {}
        import h5py

        sources = ([path] if path.is_file() else []) + sorted(self.writer.parts.glob("part-*.h5"))
        for src in sources:
            with h5py.File(src, "r") as f:
                for k in f.keys():
                    self._files.setdefault(k, src)
        self.pending: dict[str, np.ndarray] = {}

    def get(self, scan: str, viewpoint: str) -> np.ndarray | None:
        from .store import check_dataset, key

        k = key(scan, viewpoint)
        if k in self.pending:
            return self.pending[k].astype(np.float32)
        src = self._files.get(k)
        if src is None:
            return None
        if src not in self._open:
            import h5py

            self._open[src] = h5py.File(src, "r")
        d = self._open[src][k]
        check_dataset(src, k, d, int(self.settings["encoder_dim"]))
        return d[()].astype(np.float32)

    def put(self, scan: str, viewpoint: str, f: np.ndarray) -> np.ndarray:
        """Keep ``f`` for the store (in its dtype); returns what the store will return for it."""
        from .store import key

        stored = np.asarray(f, self.dtype)
        self.pending[key(scan, viewpoint)] = stored
        if len(self.pending) >= LiveObservations.memo_every:
            self.flush()
        return stored.astype(np.float32)

    def flush(self) -> None:
        if not self.pending:
            return
        part = self.writer.write_part(dict(self.pending))
        for k in self.pending:
            self._files[k] = part
        self.pending.clear()

    def close(self) -> None:
        """Write what is pending; when every viewpoint is in, merge the parts into the complete store."""
        self.flush()
        for f in self._open.values():
            f.close()
        self._open.clear()
        if not self.writer.missing() and any(self.writer.parts.glob("part-*.h5")):
            from ..io import locked

            try:
                with locked(self.path, "live observations (finishing the store)"):
                    self.writer.finish()
            except VlnclError:
                pass  # another process is writing the store; the parts stay for it or a later run
        elif self.writer.created_parts and not any(self.writer.parts.glob("part-*.h5")):
            self.writer.abandon()  # nothing was rendered: leave no empty part folder beside a complete store
