"""Shared fixtures: the committed scene sets, and paths."""

from __future__ import annotations

from pathlib import Path

import pytest

from helpers import ASSETS, TINY_RES


@pytest.fixture(scope="session")
def tiny_dir() -> Path:
    d = ASSETS / "tiny"
    assert (d / "scenes.txt").is_file(), "assets/scenes/tiny is missing: run `vlncl build-scenes --set tiny --out assets/scenes/tiny`"
    return d


@pytest.fixture(scope="session", autouse=True)
def _isolated_cache(tmp_path_factory):
    """Exported ONNX files go to a per-session folder, not ~/.cache."""
    import os

    old = os.environ.get("VLNCL_CACHE")
    os.environ["VLNCL_CACHE"] = str(tmp_path_factory.mktemp("vlncl-cache"))
    yield
    if old is None:
        os.environ.pop("VLNCL_CACHE", None)
    else:
        os.environ["VLNCL_CACHE"] = old


@pytest.fixture(scope="session")
def tiny_v3_dir(tmp_path_factory) -> Path:
    """The tiny houses of generator 3 (tiny-v3: the tiny set's seeds with 17 more kinds of objects), built once."""
    from vlncl.scenes.sets import build_set

    return build_set("tiny-v3", tmp_path_factory.mktemp("scenes") / "tiny-v3", workers=2, progress=False)


@pytest.fixture(scope="session")
def tiny_v4_dir(tmp_path_factory) -> Path:
    """The tiny houses of generator 4 (tiny-v4: windows, stairs, ceiling fixtures and 18 more kinds), built once."""
    from vlncl.scenes.sets import build_set

    return build_set("tiny-v4", tmp_path_factory.mktemp("scenes") / "tiny-v4", workers=2, progress=False)


@pytest.fixture(scope="session")
def encoder():
    from vlncl.features.encoders import Encoder

    return Encoder("efficientnet-lite0", backend="onnxruntime", batch_size=72)


@pytest.fixture(scope="session")
def tiny_data(tmp_path_factory, tiny_dir):
    """Episodes of the tiny set (tiny preset), generated once per session."""
    from vlncl.data.episodes import EpisodeConfig, make_episodes

    out = tmp_path_factory.mktemp("data") / "tiny"
    make_episodes(tiny_dir, out, EpisodeConfig.for_preset("tiny"), progress=False)
    return out




@pytest.fixture(scope="session")
def tiny_store(tmp_path_factory, tiny_dir, encoder):
    """Features of every tiny-set viewpoint at 32 px, rendered and encoded once per session."""
    from vlncl.features.extract import render_features

    out = tmp_path_factory.mktemp("feats") / "tiny-r32.h5"
    summary = render_features(tiny_dir, out, encoder, resolution=TINY_RES, workers=0, progress=False)
    assert summary["complete"]
    return out


@pytest.fixture(scope="session")
def cl_inputs(tiny_dir, tiny_store, tiny_data):
    from vlncl.agent.pipeline import Inputs

    from helpers import TINY_RES

    return Inputs(tiny_dir, tiny_store, tiny_data, TINY_RES, 60.0, "efficientnet-lite0")


@pytest.fixture(scope="session")
def cl_base(tmp_path_factory, cl_inputs):
    """A small navigator trained for a few iterations on the tiny train split (a real, if weak, base agent)."""
    from vlncl.agent.model import ModelConfig
    from vlncl.agent.pipeline import build_env
    from vlncl.agent.trainer import TrainConfig, train
    from vlncl.data.r2r import load_episodes
    from vlncl.data.tokenizer import Tokenizer

    env = build_env(cl_inputs, max_actions=8)
    tok = Tokenizer.load(cl_inputs.data / "vocab.txt")
    mcfg = ModelConfig(vocab_size=len(tok), feat_dim=env.obs.dim, hidden=32, heads=4, text_layers=1, cross_layers=1)
    out = tmp_path_factory.mktemp("base") / "model.pt"
    eps = load_episodes(cl_inputs.data / "R2R_train.json", env.graphs)
    train(mcfg, TrainConfig(iterations=8, batch_size=8, lr=2e-3, max_actions=8, eval_every=10**9, ckpt_every=10**9),
          env, tok, eps, out, progress=False)
    return out
