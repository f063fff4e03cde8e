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
from ..io import atomic_write_text, holds_lock, read_json

# Attributes that must match for two sets of features to be mixed or reused.
SETTINGS_KEYS = ("encoder", "encoder_dim", "encoder_weights", "encoder_version", "resolution", "vfov", "renderer",
                 "renderer_version", "scene_set", "condition", "condition_version", "dtype")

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
    a, b = _with_condition(a), _with_condition(b)
    out = []
    for k in SETTINGS_KEYS:
        if k in b and str(a.get(k)) != str(b.get(k)):
            why = f" ({_VERSION_HISTORY[k]})" if k in _VERSION_HISTORY and a.get(k) is None else ""
            out.append(f"{k}: store has {a.get(k)!r}, asked for {b.get(k)!r}{why}")
    return out


def _with_condition(s: dict) -> dict:
    """Settings of vlncl's renderer from before conditions existed saw the scene as built (default, version 1)."""
    if str(s.get("renderer", "")).startswith("mujoco-") and "condition" not in s:
        return {**s, "condition": "default", "condition_version": 1}
    return s


def current_versions(settings: dict) -> dict:
    """The encoder and renderer versions a store with these settings must carry to be used now.

    Only stores that vlncl's renderer made (``renderer`` ``mujoco-*``) are held to them: a feature
    file of your own (HAMT/DUET layout, no such attributes) is taken as it is.
    """
    if not str(settings.get("renderer", "")).startswith("mujoco-"):
        return {}
    from ..sim.render import RENDERER_VERSION
    from .encoders import encoder_names, get_encoder_spec

    from ..sim.conditions import CONDITIONS

    want = {"renderer_version": RENDERER_VERSION}
    if settings.get("condition") in CONDITIONS:
        want["condition_version"] = CONDITIONS[settings["condition"]].version
    if settings.get("encoder") in encoder_names():
        want["encoder_version"] = get_encoder_spec(settings["encoder"]).version
    return want


def _open(path: Path, what: str = "feature store"):
    """Open an HDF5 file for reading; a missing, truncated or non-HDF5 file is one VlnclError naming it."""
    h5py = _h5py()
    path = Path(path)
    if path.is_dir():
        raise VlnclError(f"{path}: is a folder; expected a {what} (.h5)")
    if not path.is_file():
        raise VlnclError(f"{path}: {what} not found (make it with 'vlncl render-features')")
    try:
        return h5py.File(path, "r")
    except OSError as e:
        raise VlnclError(f"{path}: not a readable HDF5 {what} (truncated, still being written, or another kind of "
                         f"file: {str(e).splitlines()[0] if str(e) else type(e).__name__})") from e


# The type every known store attribute must have (a store of one's own may leave any of them out).
ATTR_TYPES = {"encoder": str, "encoder_dim": int, "encoder_weights": str, "encoder_version": int, "resolution": int,
              "vfov": float, "renderer": str, "renderer_version": int, "scene_set": str, "dtype": str,
              "complete": bool, "n_viewpoints": int, "shard": str, "condition": str, "condition_version": int}


def _scalar(v):
    if isinstance(v, bytes):
        return v.decode("utf-8", "replace")
    if hasattr(v, "shape") and v.shape == ():
        v = v.item()
    return v.decode("utf-8", "replace") if isinstance(v, bytes) else v


def _attrs(f, path=None) -> dict:
    """A store's attributes as Python values, each known one checked for its type."""
    import numpy as np

    out = {k: _scalar(v) for k, v in f.attrs.items()}
    for k, want in ATTR_TYPES.items():
        if k not in out:
            continue
        v = out[k]
        ok = (isinstance(v, (bool, np.bool_)) if want is bool
              else isinstance(v, (int, np.integer)) and not isinstance(v, (bool, np.bool_)) if want is int
              else isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))
              and np.isfinite(v) if want is float
              else isinstance(v, str))
        if not ok:
            raise VlnclError(f"{path or f.filename}: attribute {k!r} is {v!r}, expected "
                             f"{ {bool: 'true or false', int: 'an integer', float: 'a finite number', str: 'a string'}[want]}")
        out[k] = bool(v) if want is bool else int(v) if want is int else float(v) if want is float else v
    out = _with_condition(out)
    if out.get("dtype") is not None:
        try:
            np.dtype(out["dtype"])
        except TypeError:
            raise VlnclError(f"{path or f.filename}: attribute 'dtype' is {out['dtype']!r}, not a numpy dtype") from None
    return out


def read_settings(path: str | Path) -> dict:
    """The attributes of a store (what made its features); an unreadable file is a VlnclError naming it."""
    with _open(Path(path)) as f:
        return _attrs(f, path)


def check_dataset(path, k: str, d, dim: int | None = None) -> None:
    """A dataset of a store must be (36, D) floats (D = ``dim`` when the store records it)."""
    import h5py

    if not isinstance(d, h5py.Dataset):
        raise VlnclError(f"{path}: {k!r} is a group, not a (36, D) dataset; expected the HAMT/DUET layout "
                         "(one dataset {scan}_{viewpoint} per viewpoint)")
    if len(d.shape) != 2 or d.shape[0] != 36 or (dim and d.shape[1] != dim) or d.dtype.kind != "f":
        want = f"(36, {dim})" if dim else "(36, D)"
        raise VlnclError(f"{path}: dataset {k!r} has shape {d.shape} and dtype {d.dtype}; expected {want} floats")


class FeatureStore:
    """Read-only access to a complete feature store.

    Args:
        path: the ``.h5`` file.
        expect: settings the caller needs; any mismatch raises :class:`VlnclError` listing the differences.
    """

    def __init__(self, path: str | Path, expect: dict | None = None):
        self.path = Path(path)
        self._f = _open(self.path)
        try:
            self.settings = _attrs(self._f, self.path)
        except VlnclError:
            self._f.close()
            raise
        if self.settings.get("renderer", "").startswith("mujoco-") and not self.settings.get("complete"):
            self._f.close()
            raise VlnclError(f"{self.path}: an unfinished feature store (attribute 'complete' is not set); "
                             "run the same 'vlncl render-features' again to finish it")
        self.dim = int(self.settings.get("encoder_dim", 0)) or None
        first = next(iter(self._f.keys()), None)
        if first is None:
            self._f.close()
            raise VlnclError(f"{self.path}: holds no datasets; expected one (36, D) dataset per viewpoint")
        check_dataset(self.path, first, self._f[first], self.dim)
        got = str(self._f[first].dtype)
        if self.settings.get("dtype") and got != self.settings["dtype"]:
            self._f.close()
            raise VlnclError(f"{self.path}: dataset {first!r} is {got}, but attribute 'dtype' says {self.settings['dtype']}")
        self.dim = self.dim or int(self._f[first].shape[1])
        if expect is not None:
            if not str(self.settings.get("renderer", "")).startswith("mujoco-"):
                # A feature file of your own (HAMT/DUET layout) is held only to the settings it records: one
                # without attributes has no encoder, resolution or field of view to compare.
                expect = {k: v for k, v in expect.items() if k in _with_condition(self.settings)}
            expect = {**current_versions(self.settings), **expect}
            diff = _diff(self.settings, expect)
            if diff:
                self._f.close()
                raise VlnclError(f"{self.path}: made with other settings; refusing to use it ({'; '.join(diff)}). "
                                 "Render the features again with 'vlncl render-features'")

    def __contains__(self, k: str) -> bool:
        return k in self._f

    def keys(self) -> list[str]:
        return list(self._f.keys())

    def get(self, scan: str, viewpoint: str) -> np.ndarray:
        """(36, D) float32 features of one viewpoint."""
        k = key(scan, viewpoint)
        if k not in self._f:
            raise VlnclError(f"{self.path}: no features for viewpoint {viewpoint} of scan {scan}")
        d = self._f[k]
        check_dataset(self.path, k, d, self.dim)
        try:
            f = d[()].astype(np.float32)
        except OSError as e:  # a store cut short after its index was written
            raise VlnclError(f"{self.path}: dataset {k!r} cannot be read (the file is damaged or truncated)") from e
        if not np.isfinite(f).all():
            raise VlnclError(f"{self.path}: dataset {k!r} holds NaN or infinite values")
        return f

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
            except VlnclError:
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
                old = read_json(meta, "settings file of an unfinished run", dict)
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
        self.created_parts = not self.parts.exists()
        self.parts.mkdir(exist_ok=True)
        atomic_write_text(meta, json.dumps(self.settings, sort_keys=True, default=str))

    def abandon(self) -> None:
        """After an expected error: remove the parts folder if this run made it and wrote no part into it."""
        if self.created_parts and self.parts.is_dir() and not any(self.parts.glob("part-*.h5")):
            shutil.rmtree(self.parts, ignore_errors=True)

    def missing(self) -> list[str]:
        return [k for k in self.expected if k not in self.done]

    def write_part(self, feats: dict[str, np.ndarray]) -> Path | None:
        """Write one batch of viewpoints as a new part file (atomically); returns its path."""
        if not feats:
            return None
        h5py = _h5py()
        dtype = np.dtype(self.settings["dtype"])
        self.parts.mkdir(exist_ok=True)  # a finishing writer may have merged and removed the folder meanwhile
        final = self.parts / f"part-{os.getpid()}-{self._seq:06d}.h5"
        while final.exists():  # another process of the same pid namespace wrote this sequence number
            self._seq += 1
            final = self.parts / f"part-{os.getpid()}-{self._seq:06d}.h5"
        tmp = self.parts / f".{final.name}.tmp"
        with h5py.File(tmp, "w") as f:
            for k, v in feats.items():
                f.create_dataset(k, data=np.asarray(v, dtype))
            f.flush()
        os.replace(tmp, final)
        self._seq += 1
        self.done |= set(feats)
        return final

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


@holds_lock("out", "merge-features")
def merge_stores(out: str | Path, inputs: list[str | Path]) -> Path:
    """Merge shard stores with identical settings into one store.

    Every input is checked before anything is written: it exists and is a complete store that
    render-features made; all have the same settings; every dataset is (36, encoder_dim) of the
    store's dtype; and the shards cover the set (``0/N`` ... ``N-1/N``, each once).
    """
    if not inputs:
        raise VlnclError("merge-features: give at least one input store")
    inputs = [Path(p) for p in inputs]
    if len(set(map(str, inputs))) != len(inputs):
        raise VlnclError("merge-features: an input store is named twice")
    settings = read_settings(inputs[0])
    keys: list[str] = []
    owner: dict[str, Path] = {}
    shards: dict[str, Path] = {}
    for p in inputs:
        s = read_settings(p)
        if "encoder" not in s or not s.get("complete"):
            raise VlnclError(f"{p}: not a complete store made by render-features (attributes 'encoder' and 'complete' "
                             "missing); finish it with the same render-features command first")
        diff = _diff(s, {k: settings.get(k) for k in SETTINGS_KEYS})
        if diff:
            raise VlnclError(f"{p}: settings differ from {inputs[0]} ({'; '.join(diff)})")
        if "shard" in s:
            if s["shard"] in shards:
                raise VlnclError(f"{p}: shard {s['shard']} is also {shards[s['shard']]}")
            shards[s["shard"]] = p
        with _open(p) as f:
            for k in f.keys():
                check_dataset(p, k, f[k], int(s["encoder_dim"]))
                if str(f[k].dtype) != str(s["dtype"]):
                    raise VlnclError(f"{p}: dataset {k!r} is {f[k].dtype}, but the store says {s['dtype']}")
                if k in owner:  # shards are disjoint: a viewpoint in two inputs means they are not shards of one set
                    raise VlnclError(f"{p}: viewpoint {k!r} is also in {owner[k]}; merge-features merges disjoint "
                                     "shards (render-features --shard I/N), not stores that overlap")
                owner[k] = p
                if not np.isfinite(f[k][()]).all():  # copied into the merged store, it would poison every run
                    raise VlnclError(f"{p}: dataset {k!r} holds NaN or infinite values; render it again")
            keys += list(f.keys())
    if shards:
        ns = {int(str(t).split("/")[1]) for t in shards}
        if len(ns) != 1:
            raise VlnclError(f"merge-features: the inputs come from different splits ({', '.join(sorted(shards))})")
        n = ns.pop()
        missing = [f"{i}/{n}" for i in range(n) if f"{i}/{n}" not in shards]
        if missing:
            raise VlnclError(f"merge-features: incomplete coverage: shard(s) {', '.join(missing)} of {n} not given "
                             f"(render them with 'vlncl render-features --shard I/{n}')")
    settings.pop("shard", None)
    w = StoreWriter(Path(out), {k: v for k, v in settings.items() if k not in ("complete", "n_viewpoints")}, sorted(set(keys)))
    for p in inputs:
        with _open(p) as f:
            w.write_part({k: f[k][()] for k in f.keys() if k not in w.done})
    return w.finish()
