"""The train-base / evaluate pipeline: make whatever is missing (scenes, features, episodes), then train or evaluate.

Everything goes under the work folder, keyed by what affects it:
``scenes/<set-version>-seed<N>``, ``features/<set>-<encoder>-r<R>-fov<V>.h5``,
``data/<scenes>-<preset>-seed<N>``, ``runs/base-<preset>[-blind]-seed<N>/``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

from ..config import data_path, features_path, get_preset, scenes_for
from ..errors import VlnclError
from ..io import holds_lock

# Per-preset sizes of the model, the training budget and the loss weights (LossWeights' defaults where unnamed).
# default and paper: the recipe measured on default-v5 with episode version 5 (README "Language"): the
# candidate-attribute loss (weight 1) and word dropout 0.1, and for default 1800 iterations, where the agent
# leans on the instruction (900 left it at 1.14x the instruction-blind agent on default-v3).
PRESET_TRAIN = {
    "tiny": dict(model=dict(hidden=64, heads=4, text_layers=1, cross_layers=2), train=dict(iterations=60, batch_size=8, eval_every=30, eval_episodes=60, ckpt_every=30)),
    "default": dict(model=dict(hidden=128, heads=4, text_layers=2, cross_layers=2),
                    train=dict(iterations=1800, batch_size=16, eval_every=450, eval_episodes=150, ckpt_every=50,
                               word_dropout=0.1), weights=dict(attr=1.0)),
    "paper": dict(model=dict(hidden=256, heads=8, text_layers=3, cross_layers=4),
                  train=dict(iterations=20000, batch_size=32, eval_every=1000, eval_episodes=0, ckpt_every=500,
                             word_dropout=0.1), weights=dict(attr=1.0)),
}


@dataclass
class Inputs:
    """Resolved inputs of one run."""

    scenes: Path
    features: Path
    data: Path
    resolution: int
    vfov: float
    encoder: str
    condition: str = "default"  # the appearance condition the features are rendered under


def prepare(preset_name: str, workdir: str | Path, scenes: str | None = None, features: str | None = None,
            data: str | None = None, encoder: str = "efficientnet-lite0", seed: int = 0, progress: bool = True,
            need_features: bool = True, timings: dict | None = None, condition: str | None = None,
            session=None) -> Inputs:
    """Resolve (and build where missing) the scene set, the feature store and the episodes.

    ``timings``, if given, gets each stage's wall time ("scenes", "features", "episodes"), or "cached".
    ``session``: a :class:`vlncl.executor.RaySession`, to render a missing store on Ray.
    ``condition`` picks the appearance condition of the default store (rendered under it if missing); a
    store given explicitly carries its own, and naming another is an error.
    """
    import time

    def took(stage, t, built):
        if timings is not None:
            timings[stage] = wall_time(time.perf_counter() - t) if built else "cached"

    from ..data.episodes import EpisodeConfig, make_episodes
    from ..features.extract import list_jobs

    preset = get_preset(preset_name)
    workdir = Path(workdir)
    t, built = time.perf_counter(), {}
    sc = Path(scenes) if scenes else scenes_for(preset, workdir, progress, built)
    took("scenes", t, bool(built))
    from ..sim.conditions import get_condition

    cond = get_condition(condition)
    res, vfov = preset.resolution, cond.vfov or preset.vfov
    feats = Path(features) if features else features_path(workdir, list_jobs(sc)[1], encoder, res, vfov, cond.name)
    if features and feats.is_file():
        # A store given explicitly sets the view settings (a checkpoint trained on it expects them).
        from ..features.store import read_settings

        st = read_settings(feats)  # not HDF5: the error names the file
        res, vfov, encoder = int(st.get("resolution", res)), float(st.get("vfov", vfov)), str(st.get("encoder", encoder))
        has = str(st.get("condition", "default"))
        if condition is not None and has != cond.name:
            raise VlnclError(f"{feats}: rendered under condition {has!r}, not {cond.name!r} (--condition); give its "
                             "store, or leave --condition out")
        condition = has
    else:
        condition = cond.name
    t, build = time.perf_counter(), need_features and not feats.is_file()
    if build:
        render_store(sc, feats, encoder, res, vfov, condition, progress, session)
    took("features", t, build)
    dd = Path(data) if data else data_path(workdir, sc.name, preset_name, seed)
    t, build = time.perf_counter(), not (dd / "R2R_train.json").is_file()
    if build:
        make_episodes(sc, dd, EpisodeConfig.for_preset(preset_name, seed=seed), progress=progress)
    took("episodes", t, build)
    return Inputs(sc, feats, dd, res, vfov, encoder, condition)


def render_store(scenes: Path, out: Path, encoder: str, resolution: int, vfov: float, condition: str,
                 progress: bool, session=None) -> None:
    """A missing feature store, rendered here (2 render workers) or, given a Ray session, on Ray."""
    from ..features.encoders import Encoder

    if session is not None:
        from ..features.distributed import render_features_ray

        render_features_ray(session, scenes, out, Encoder(encoder), resolution=resolution, vfov=vfov,
                            condition=condition, progress=progress)
    else:
        from ..features.extract import render_features

        render_features(scenes, out, Encoder(encoder), resolution=resolution, vfov=vfov, workers=2, progress=progress,
                        condition=condition)


def condition_inputs(inp: Inputs, condition: str, workdir: str | Path, observations: str = "store",
                     progress: bool = True, session=None) -> Inputs:
    """The same scenes and episodes under another appearance condition: its features are the condition's
    store beside the default ones (``WORKDIR/features/...-<condition>-cv<version>.h5``), rendered if it is
    missing and the features come from stores (live observations fill it as they go)."""
    from dataclasses import replace

    from ..features.extract import list_jobs
    from ..sim.conditions import get_condition

    cond = get_condition(condition)
    if cond.name == inp.condition:
        return inp
    vfov = cond.vfov or inp.vfov
    feats = features_path(workdir, list_jobs(inp.scenes)[1], inp.encoder, inp.resolution, vfov, cond.name)
    if observations == "store" and not feats.is_file():
        render_store(inp.scenes, feats, inp.encoder, inp.resolution, vfov, cond.name, progress, session)
    return replace(inp, features=feats, vfov=vfov, condition=cond.name)


def wall_time(seconds: float) -> str:
    """A stage's wall time as printed in the stage timings: ``37 s``, ``14 min 05 s``."""
    return f"{int(seconds // 60)} min {seconds % 60:02.0f} s" if seconds >= 60 else f"{seconds:.0f} s"


def build_env(inp: Inputs, observations: str = "store", max_actions: int = 15):
    from ..data.r2r import Graphs
    from ..features.observations import LiveObservations, StoreObservations
    from .env import NavEnv

    graphs = Graphs(inp.scenes)
    if observations == "live":
        from ..features.encoders import Encoder

        # Rendered when first needed, and written through to the store these settings name (a persistent memo).
        obs = LiveObservations(inp.scenes, Encoder(inp.encoder), resolution=inp.resolution, vfov=inp.vfov,
                               condition=inp.condition, memo=inp.features)
    else:
        obs = StoreObservations(inp.features, expect={"resolution": inp.resolution, "vfov": inp.vfov, "encoder": inp.encoder,
                                                      "condition": inp.condition})
    return NavEnv(graphs, obs, max_actions=max_actions)


def write_json(path: Path, obj) -> None:
    from ..io import atomic_write_json

    atomic_write_json(path, obj)


def resolved(inp: Inputs) -> dict:
    return {k: str(v) for k, v in asdict(inp).items()}


def _sha(*paths: Path) -> str:
    import hashlib

    h = hashlib.sha256()
    for p in paths:
        h.update(p.name.encode() + b"\0")
        if p.is_file():
            h.update(p.read_bytes())
    return h.hexdigest()[:16]


def _as_built(feats: dict) -> dict:
    """Feature settings of the scene as built are recorded as before conditions existed, so older runs still match."""
    if (feats.get("condition"), feats.get("condition_version")) == ("default", "1"):
        return {k: v for k, v in feats.items() if k not in ("condition", "condition_version")}
    return feats


def check_vocabulary(ckpt: str | Path, data: Path) -> None:
    """Refuse ``data``'s vocabulary for checkpoint ``ckpt`` unless it is the one the checkpoint was trained with.

    A word's id is its line in ``vocab.txt``: two vocabularies of the same size (episodes of another seed, say)
    map the same ids to other words, and the model would read every instruction wrongly without an error.
    ``config.json`` beside the checkpoint names it: its ``vocab`` (the file's sha256, written by ``train-base``
    since the field exists) or, for an older one, the vocabulary of the ``inputs.data`` folder it names, where that
    is still there. With neither, the callers check the size alone.
    """
    import json

    from ..features.encoders import file_sha256

    have = Path(data) / "vocab.txt"
    cfg = Path(ckpt).parent / "config.json"
    try:
        saved = json.loads(cfg.read_text()) if cfg.is_file() else {}
    except (OSError, ValueError):
        return  # not ours to judge: check_same_inputs names a config.json it cannot read
    if not isinstance(saved, dict):
        return
    want, where = saved.get("vocab"), f"recorded in {cfg}"
    if not isinstance(want, str):
        old = saved.get("inputs", {}).get("data") if isinstance(saved.get("inputs"), dict) else None
        was = Path(old) / "vocab.txt" if isinstance(old, str) else None
        if was is None or not was.is_file() or was.resolve() == have.resolve():
            return
        want, where = file_sha256(was, 64), f"{was}, which {cfg} names"
    if have.is_file() and file_sha256(have, 64) != want:
        raise VlnclError(f"{ckpt}: trained with another vocabulary than {have} ({where}): its word ids would mean "
                         "other words; use the episodes it was trained with (--data)")


def input_identity(inp: Inputs, episode_files: tuple[str, ...] = ("R2R_train.json",), obs=None) -> dict:
    """What the inputs are, wherever they live: so a work folder can be moved or copied and still be recognised.

    scenes: a hash of the set's ``scene_set.json`` and ``scenes.txt``; features: the store's settings
    (encoder, weights hash, versions, resolution, VFOV, scene set, dtype; or the live renderer's);
    data: a hash of the named episode files and the vocabulary. With ``obs`` (live observations
    writing through to a store) the features are the settings that store gets, so a live run and a
    store run of the same features have the same identity, before and after the memo store exists.
    """
    from ..features.store import SETTINGS_KEYS, read_settings

    memo = getattr(obs, "memo", None)
    if memo is not None or inp.features.is_file():
        st = memo.settings if memo is not None else read_settings(inp.features)
        feats = _as_built({k: str(st[k]) for k in SETTINGS_KEYS if k in st})
    else:  # live observations
        feats = {"encoder": inp.encoder, "resolution": str(inp.resolution), "vfov": str(inp.vfov)}
    return {"scenes": _sha(inp.scenes / "scene_set.json", inp.scenes / "scenes.txt"), "features": feats,
            "data": _sha(*(inp.data / f for f in episode_files), inp.data / "vocab.txt")}


# Settings that must be above 0 (a model with no heads, or a run of 0 iterations, is not a run).
POSITIVE = {"hidden", "heads", "cross_layers", "max_text", "max_steps", "grid", "grid_spacing", "iterations",
            "batch_size", "lr", "eval_every", "ckpt_every", "max_actions"}


def check_settings(preset: str, sets: dict, frame: str | None = None) -> None:
    """Refuse --set values that make a model that cannot be built or run, before anything is read or built."""
    from .model import ModelConfig, config_problems
    from .trainer import TrainConfig

    m_set, t_set, _ = split_overrides(sets)
    sizes = PRESET_TRAIN[preset]
    mcfg = ModelConfig(vocab_size=8, **{**sizes["model"], **m_set, **({"frame": frame} if frame else {})})
    problems = config_problems(mcfg, {**sizes["train"], **t_set}.get("max_actions", TrainConfig.max_actions))
    if problems:
        raise VlnclError(f"train-base settings: {'; '.join(problems)}")


def split_overrides(sets: dict) -> tuple[dict, dict, dict]:
    """Route ``--set`` keys of train-base to the model, training and loss-weight configs.

    A key is ``model.FIELD``, ``train.FIELD`` or ``weights.FIELD`` (``weights.il`` ...), or a bare
    field name that exactly one of them has. Unknown keys, and the fields a run derives itself
    (vocabulary size, feature size, seed, blind), are errors that list what may be set.
    """
    from dataclasses import fields

    from .model import ModelConfig
    from .rollout import LossWeights
    from .trainer import LR_SCHEDULES, TrainConfig

    from ..values import check_setting

    derived = {"vocab_size", "feat_dim", "seed", "blind", "weights", "attr_dim", "progress_monitor", "match_head"}
    classes = (("model", ModelConfig), ("train", TrainConfig), ("weights", LossWeights))
    known = {g: [f.name for f in fields(c) if f.name not in derived] for g, c in classes}
    defaults = {g: {f.name: f.default for f in fields(c) if f.name not in derived} for g, c in classes}
    out: dict[str, dict] = {g: {} for g in known}
    for key, value in sets.items():
        group, _, name = key.rpartition(".")
        groups = [group] if group else [g for g, names in known.items() if name in names]
        if len(groups) != 1 or groups[0] not in known or name not in known[groups[0]]:
            why = f"is in {' and '.join(groups)}; prefix it" if len(groups) > 1 else "is not a setting"
            listing = "; ".join(f"{g}.{{{', '.join(n)}}}" for g, n in known.items())
            raise VlnclError(f"--set {key}: {why} (settable: {listing})")
        value = check_setting(f"{groups[0]}.{name}", value, defaults[groups[0]][name])
        if name in POSITIVE and not value > 0:
            raise VlnclError(f"--set {key}={value!r}: expected a number above 0")
        if name == "frame" and value not in ("world", "start"):
            raise VlnclError(f"--set {key}={value!r}: expected 'world' or 'start'")
        if name == "ema" and not value < 1:
            raise VlnclError(f"--set {key}={value!r}: a weight average's decay must be below 1 (0: off)")
        if name == "lr_schedule" and value not in LR_SCHEDULES:
            raise VlnclError(f"--set {key}={value!r}: expected one of {', '.join(LR_SCHEDULES)}")
        out[groups[0]][name] = value
    return out["model"], out["train"], out["weights"]


def preset_train_config(preset: str, t_set: dict | None = None, w_set: dict | None = None, seed: int = 0,
                        blind: bool = False, iterations: int | None = None):
    """The preset's :class:`TrainConfig` (its budget, word dropout and loss weights), with ``--set`` overrides
    (``t_set``, ``w_set``: from :func:`split_overrides`) on top."""
    from .rollout import LossWeights
    from .trainer import TrainConfig

    sizes = PRESET_TRAIN[preset]
    return TrainConfig(**{**sizes["train"], **(t_set or {}), "seed": seed, "blind": blind,
                          **({"iterations": iterations} if iterations else {}),
                          "weights": LossWeights(**{**sizes.get("weights", {}), **(w_set or {})})})


@holds_lock("out", "train-base")
def train_base(inp: Inputs, preset: str, out: Path, seed: int = 0, blind: bool = False, iterations: int | None = None,
               observations: str = "store", progress: bool = True, frame: str | None = None,
               sets: dict | None = None, device: str = "cpu") -> dict:
    """Train (or resume) the preset's base agent into checkpoint ``out``; writes ``config.json`` beside it.

    ``sets`` overrides preset fields (see :func:`split_overrides`), e.g. ``{"train.lr": 1e-3, "hidden": 256}``.
    """
    import json

    from ..data.r2r import load_episodes
    from ..data.tokenizer import Tokenizer
    from .model import ModelConfig
    from .trainer import train

    sizes = PRESET_TRAIN[preset]
    m_set, t_set, w_set = split_overrides(sets or {})
    try:
        tcfg = preset_train_config(preset, t_set, w_set, seed, blind, iterations)
        env = build_env(inp, observations, tcfg.max_actions)
        tok = Tokenizer.load(inp.data / "vocab.txt")
        from .attributes import ATTRIBUTES

        mcfg = ModelConfig(vocab_size=len(tok), feat_dim=env.obs.dim or 1280,
                           **{**sizes["model"], **m_set, **({"frame": frame} if frame else {}),
                              **({"attr_dim": len(ATTRIBUTES)} if tcfg.weights.attr > 0 or tcfg.weights.goal > 0 else {}),
                              **({"progress_monitor": True} if tcfg.weights.progress > 0 else {}),
                              **({"match_head": True} if tcfg.weights.match > 0 else {})})
    except (TypeError, ValueError) as e:
        raise VlnclError(f"train-base settings: {e}") from None
    from .model import config_problems

    problems = config_problems(mcfg, tcfg.max_actions)
    if problems:
        raise VlnclError(f"train-base settings: {'; '.join(problems)}")
    tok.max_length = mcfg.max_text  # instructions are cut to what the model has positions for
    eps = {sp: load_episodes(inp.data / f"R2R_{sp}.json", env.graphs) for sp in ("train", "val_seen", "val_unseen")}
    out = Path(out)
    check_same_inputs(out, inp, env.obs)  # resuming another run's checkpoint would mix two datasets
    if out.is_file():  # a resumed checkpoint must match the model config before config.json is rewritten
        from .trainer import load_checkpoint

        load_checkpoint(out, mcfg)
    from .trainer import read_log

    read_log(out.with_suffix(".jsonl"))  # a foreign log beside it is refused before anything is written
    targets = None
    if tcfg.weights.attr > 0 or tcfg.weights.goal > 0:  # read (and refused, for scenes without them) before anything is written
        from .attributes import viewpoint_targets

        targets = viewpoint_targets(inp.scenes, {e["scan"] for e in eps["train"]})
    out.parent.mkdir(parents=True, exist_ok=True)
    import os

    if os.environ.get("RANK", "0") == "0":  # under torchrun only rank 0 writes
        from ..features.encoders import file_sha256

        write_json(out.parent / "config.json", {"train": json.loads(json.dumps(asdict(tcfg))), "model": asdict(mcfg),
                                                 "inputs": resolved(inp), "identity": input_identity(inp, obs=env.obs),
                                                 "vocab": file_sha256(inp.data / "vocab.txt", 64),
                                                 "preset": preset})
    try:
        from ..data.episodes import episode_version

        return train(mcfg, tcfg, env, tok, eps["train"], out, val={"val_seen": eps["val_seen"], "val_unseen": eps["val_unseen"]},
                     progress=progress, device=device, episode_version=episode_version(inp.data), attributes=targets)
    finally:
        env.obs.close()  # live observations write what they rendered through to the store


def base_checkpoint_path(workdir: str | Path, preset: str, seed: int = 0, blind: bool = False) -> Path:
    """Where train-base puts a preset's base checkpoint when no --out is given."""
    return Path(workdir) / "runs" / f"base-{preset}{'-blind' if blind else ''}-seed{seed}" / "model.pt"


def check_same_inputs(ckpt: str | Path, inp: Inputs, obs=None) -> None:
    """Refuse a checkpoint whose ``config.json`` records other scenes, features or episodes than ``inp``.

    The default checkpoint path is keyed by preset and seed only, so after the preset's scene set
    changes (default-v1 -> default-v2) an old base agent sits where the new one would go.
    """
    from ..io import Map, read_json

    cfg = Path(ckpt).parent / "config.json"
    if not (Path(ckpt).is_file() and cfg.is_file()):
        return
    saved = read_json(cfg, "run config", {"inputs?": Map(str), "identity?": {"scenes": str, "features": Map(str),
                                                                            "data": str}})
    old = saved.get("inputs", {})
    if "identity" in saved:  # compared by content: a moved or copied work folder is still the same inputs
        ident = input_identity(inp, obs=obs)
        was = {**saved["identity"], "features": _as_built(saved["identity"]["features"])}
        what = {"scenes": "the scene set's listing differs",
                "data": "the episode files or the vocabulary differ",
                "features": "; ".join(f"{k} {was['features'].get(k)!r} -> {ident['features'].get(k)!r}"
                                      for k in sorted(set(was["features"]) | set(ident["features"]))
                                      if was["features"].get(k) != ident["features"].get(k))}
        diff = [f"{k}: {old.get(k, '?')} (now {getattr(inp, k)}: {what[k]})" for k in ("scenes", "features", "data")
                if was.get(k) != ident[k]]
    else:  # a config.json from before identities: by path
        now = resolved(inp)
        diff = [f"{k}: {old[k]} (now {now[k]})" for k in ("scenes", "features", "data")
                if k in old and Path(old[k]).resolve() != Path(now[k]).resolve()]
    if diff:
        raise VlnclError(f"{ckpt}: trained on other inputs ({'; '.join(diff)}); move it aside, "
                         "or name a checkpoint with --base / --out")


def base_is_complete(path: Path, preset: str) -> bool:
    """Whether a base checkpoint exists and finished the preset's iterations."""
    from .trainer import load_checkpoint

    if not Path(path).is_file():
        return False
    st = load_checkpoint(path)
    return int(st.get("step", 0)) >= int(st.get("train_config", {}).get("iterations", PRESET_TRAIN[preset]["train"]["iterations"]))
