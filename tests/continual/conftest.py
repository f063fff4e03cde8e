"""Fixtures for the continual tests: a tiny base checkpoint and the inputs of the tiny benchmark."""

from __future__ import annotations

import pytest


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


@pytest.fixture
def cl_cfg():
    from vlncl.continual import ContinualConfig

    return ContinualConfig(iterations=2, batch_size=3, replay_size=3, memory_size=6, eval_batch=16)
