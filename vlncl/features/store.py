"""The HDF5 feature store, in the HAMT/DUET layout: one dataset ``{scan}_{viewpoint}`` of shape (36, D).

File attributes record what made the features (encoder, weights hash,
resolution, VFOV, renderer, scene-set version, dtype), so a store made with
other settings is refused rather than mixed.

Crash safety: :class:`StoreWriter` never writes into the final file. Finished
batches go to small part files (each written to a temporary name, then renamed)
in a hidden ``.<name>.parts/`` folder beside it; when every viewpoint is done the
parts are merged into a temporary file that is renamed onto the final name with
``complete = True``. A run killed at any point leaves either a complete store,
or parts that a rerun picks up (and the final name untouched).
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import numpy as np

from ..errors import VlnclError
from ..io import atomic_write_text

# Attributes that must match for two sets of features to be mixed or reused.
SETTINGS_KEYS = ("encoder", "encoder_dim", "encoder_weights", "encoder_version", "resolution", "vfov", "renderer",
                 "renderer_version", "scene_set", "dtype")

# Why a store without a version attribute (made before versions were recorded) is out of date.
_VERSION_HISTORY = {
    "encoder_version": "made before the encoder fix: version 1 of efficientnet-lite0 ran Swish instead of the "
                       "pretrained ReLU6 and ImageNet mean/std instead of (x - 127) / 128, so its features are not "
                       "the pretrained network's",
    "renderer_version": "made before the renderer fix: version 1 drew geom groups 0-2 only, so rugs (group 3) "
                        "were never rendered",
}


def _h5py():
    try:
        import h5py
    except ImportError:
        from ..errors import DependencyNotInstalled

        raise DependencyNotInstalled("the feature store needs 'pip install h5py'") from None
    return h5py


def key(scan: str, viewpoint: str) -> str:
    return f"{scan}_{viewpoint}"


def _diff(a: dict, b: dict) -> list[str]:
    out = []
    for k in SETTINGS_KEYS:
        if k in b and str(a.get(k)) != str(b.get(k)):
            why = f" ({_VERSION_HISTORY[k]})" if k in _VERSION_HISTORY and a.get(k) is None else ""
            out.append(f"{k}: store has {a.get(k)!r}, asked for {b.get(k)!r}{why}")
    return out


def current_versions(settings: dict) -> dict:
    """The encoder and renderer versions a store with these settings must carry to be used now.

    Only stores that vlncl's renderer made (``renderer`` ``mujoco-*``) are held to them: a feature
    file of your own (HAMT/DUET layout, no such attributes) is taken as it is.
    """
    if not str(settings.get("renderer", "")).startswith("mujoco-"):
        return {}
    from ..sim.render import RENDERER_VERSION
    from .encoders import encoder_names, get_encoder_spec

    want = {"renderer_version": RENDERER_VERSION}
    if settings.get("encoder") in encoder_names():
        want["encoder_version"] = get_encoder_spec(settings["encoder"]).version
    return want


def read_settings(path: str | Path) -> dict:
    h5py = _h5py()
    with h5py.File(path, "r") as f:
        return {k: (v.decode() if isinstance(v, bytes) else v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}


class FeatureStore:
    """Read-only access to a complete feature store.

    Args:
        path: the ``.h5`` file.
        expect: settings the caller needs; any mismatch raises :class:`VlnclError` listing the differences.
    """

    def __init__(self, path: str | Path, expect: dict | None = None):
        h5py = _h5py()
        self.path = Path(path)
        if not self.path.is_file():
            raise VlnclError(f"{self.path}: feature store not found (make it with 'vlncl render-features')")
        try:
            self._f = h5py.File(self.path, "r")
        except OSError as e:
            raise VlnclError(f"{self.path}: not a readable HDF5 feature store ({e})") from None
        self.settings = read_settings(self.path)
        if expect is not None:
            expect = {**current_versions(self.settings), **expect}
            diff = _diff(self.settings, expect)
            if diff:
                raise VlnclError(f"{self.path}: made with other settings; refusing to use it ({'; '.join(diff)}). "
                                 "Render the features again with 'vlncl render-features'")
        self.dim = int(self.settings.get("encoder_dim", 0)) or None

    def __contains__(self, k: str) -> bool:
        return k in self._f

    def keys(self) -> list[str]:
        return list(self._f.keys())

    def get(self, scan: str, viewpoint: str) -> np.ndarray:
        """(36, D) float32 features of one viewpoint."""
        k = key(scan, viewpoint)
        if k not in self._f:
            raise VlnclError(f"{self.path}: no features for viewpoint {viewpoint} of scan {scan}")
        return self._f[k][()].astype(np.float32)

    def close(self) -> None:
        self._f.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class StoreWriter:
    """Writes a feature store crash-safely (see the module docstring).

    Args:
        path: the final ``.h5`` file.
        settings: the store attributes (must include the :data:`SETTINGS_KEYS`).
        expected: the keys the finished store must hold (this shard's viewpoints).
    """

    def __init__(self, path: str | Path, settings: dict, expected: list[str]):
        self.path = Path(path)
        self.settings = dict(settings)
        self.expected = list(expected)
        self.parts = self.path.parent / f".{self.path.name}.parts"
        self._seq = 0
        self.done: set[str] = set()
        if self.path.exists() and not self.path.is_file():
            raise VlnclError(f"{self.path}: is a folder; --out wants a feature store file (.h5)")
        if self.path.is_file():
            try:
                old = read_settings(self.path)
            except OSError:
                raise VlnclError(f"{self.path}: exists and is not an HDF5 feature store; refusing to replace it "
                                 "(choose another --out)") from None
            if "encoder" not in old or "complete" not in old:
                raise VlnclError(f"{self.path}: an HDF5 file that render-features did not write; refusing to add to it "
                                 "(choose another --out)")
            diff = _diff(old, self.settings)
            if diff:
                raise VlnclError(f"{self.path}: exists with other settings; refusing to mix ({'; '.join(diff)}). "
                                 "Choose another --out or delete it.")
            with _h5py().File(self.path, "r") as f:
                self.done |= set(f.keys())
        self.path.parent.mkdir(parents=True, exist_ok=True)
        meta = self.parts / "settings.json"
        if self.parts.is_dir():
            if meta.is_file():
                old = json.loads(meta.read_text())
                diff = _diff(old, self.settings)
                if diff:
                    raise VlnclError(f"{self.parts}: an unfinished run with other settings ({'; '.join(diff)}); "
                                     "delete that folder or rerun with its settings")
            for p in sorted(self.parts.glob("part-*.h5")):
                try:
                    with _h5py().File(p, "r") as f:
                        self.done |= set(f.keys())
                    self._seq = max(self._seq, int(p.stem.split("-")[-1]) + 1)
                except (OSError, ValueError):
                    p.unlink()  # cannot happen for renamed parts; a stray file is not trusted
            for t in self.parts.glob(".*.tmp"):
                t.unlink()
        self.parts.mkdir(exist_ok=True)
        atomic_write_text(meta, json.dumps(self.settings, sort_keys=True, default=str))

    def missing(self) -> list[str]:
        return [k for k in self.expected if k not in self.done]

    def write_part(self, feats: dict[str, np.ndarray]) -> None:
        """Write one batch of viewpoints as a new part file (atomically)."""
        if not feats:
            return
        h5py = _h5py()
        dtype = np.dtype(self.settings["dtype"])
        final = self.parts / f"part-{os.getpid()}-{self._seq:06d}.h5"
        tmp = self.parts / f".{final.name}.tmp"
        with h5py.File(tmp, "w") as f:
            for k, v in feats.items():
                f.create_dataset(k, data=np.asarray(v, dtype))
            f.flush()
        os.replace(tmp, final)
        self._seq += 1
        self.done |= set(feats)

    def finish(self) -> Path:
        """Merge the existing store and all parts into the final file; requires every expected key."""
        left = self.missing()
        if left:
            raise VlnclError(f"{self.path}: {len(left)} viewpoints still missing, e.g. {left[0]}")
        h5py = _h5py()
        tmp = self.path.parent / f".{self.path.name}.merge.tmp"
        sources = ([self.path] if self.path.is_file() else []) + sorted(self.parts.glob("part-*.h5"))
        with h5py.File(tmp, "w") as out:
            for src in sources:
                with h5py.File(src, "r") as f:
                    for k in f.keys():
                        if k not in out:
                            out.create_dataset(k, data=f[k][()])
            for k, v in self.settings.items():
                out.attrs[k] = v
            out.attrs["complete"] = True
            out.attrs["n_viewpoints"] = len(out.keys())
            out.flush()
        os.replace(tmp, self.path)
        shutil.rmtree(self.parts, ignore_errors=True)
        return self.path


def merge_stores(out: str | Path, inputs: list[str | Path]) -> Path:
    """Merge shard stores with identical settings into one store."""
    if not inputs:
        raise VlnclError("merge-features: give at least one input store")
    settings = read_settings(inputs[0])
    keys: list[str] = []
    for p in inputs:
        s = read_settings(p)
        diff = _diff(s, {k: settings.get(k) for k in SETTINGS_KEYS})
        if diff:
            raise VlnclError(f"{p}: settings differ from {inputs[0]} ({'; '.join(diff)})")
        with _h5py().File(p, "r") as f:
            keys += list(f.keys())
    settings.pop("shard", None)
    w = StoreWriter(Path(out), {k: v for k, v in settings.items() if k not in ("complete", "n_viewpoints")}, sorted(set(keys)))
    for p in inputs:
        with _h5py().File(p, "r") as f:
            w.write_part({k: f[k][()] for k in f.keys() if k not in w.done})
    return w.finish()
