"""train.ema: a bias-corrected exponential moving average of the weights, kept beside the raw ones."""

from __future__ import annotations

import pytest
import torch

from tests.agent.test_training import _cfg, setup  # noqa: F401  (the module fixture)
from vlncl.agent.trainer import load_checkpoint, recorded_train_config, train
from vlncl.errors import VlnclError


def _params(sd: dict) -> dict:
    return {k: v for k, v in sd.items() if v.is_floating_point()}


def test_average_is_the_weighted_mean_of_the_iterates_and_leaves_training_alone(setup, tmp_path):  # noqa: F811
    """With decay d the checkpoint's model is sum_s d^(n-s) w_s / sum_s d^(n-s) over the n iterates; its
    train_model is the raw last iterate, equal to a run without the average (no random draws added)."""
    env, tok, eps, mcfg = setup
    d, n = 0.5, 4
    iterates = []
    for i in range(1, n + 1):  # each iterate: the plain run stopped after i steps (resuming is exact)
        train(mcfg, _cfg(iterations=n), env, tok, eps, tmp_path / f"plain{i}.pt", progress=False, stop_after=i)
        iterates.append(_params(load_checkpoint(tmp_path / f"plain{i}.pt")["model"]))
    train(mcfg, _cfg(iterations=n, ema=d), env, tok, eps, tmp_path / "avg.pt", progress=False)
    state = load_checkpoint(tmp_path / "avg.pt")
    raw, avg = _params(state["train_model"]), _params(state["model"])
    assert all(torch.equal(raw[k], iterates[-1][k]) for k in raw)
    w = [d ** (n - s) for s in range(1, n + 1)]
    moved = 0
    for k in avg:
        want = sum(wi * it[k] for wi, it in zip(w, iterates)) / sum(w)
        assert torch.allclose(avg[k], want, atol=1e-6, rtol=1e-5), k
        moved += not torch.allclose(avg[k], raw[k])
    assert moved > len(avg) // 2  # the average is not the last iterate
    assert state["train_config"]["ema"] == d


def test_resumed_average_equals_one_run(setup, tmp_path):  # noqa: F811
    env, tok, eps, mcfg = setup
    cfg = _cfg(ema=0.9)
    train(mcfg, cfg, env, tok, eps, tmp_path / "full.pt", progress=False)
    part = tmp_path / "part.pt"
    train(mcfg, cfg, env, tok, eps, part, progress=False, stop_after=3)
    train(mcfg, cfg, env, tok, eps, part, progress=False)
    a, b = load_checkpoint(tmp_path / "full.pt"), load_checkpoint(part)
    for key in ("model", "train_model"):
        assert all(torch.equal(a[key][k], b[key][k]) for k in a[key]), key


def test_off_records_nothing_new_and_cannot_be_switched_mid_run(setup, tmp_path):  # noqa: F811
    env, tok, eps, mcfg = setup
    ck = tmp_path / "ck.pt"
    train(mcfg, _cfg(iterations=2), env, tok, eps, ck, progress=False)
    state = load_checkpoint(ck)
    assert "train_model" not in state and "ema" not in state["train_config"] and "goal" not in state["train_config"]["weights"]
    assert "ema" not in recorded_train_config(_cfg()) and recorded_train_config(_cfg(ema=0.99))["ema"] == 0.99
    with pytest.raises(VlnclError, match=r"ck\.pt: trained with train\.ema=0\.0, not 0\.99"):
        train(mcfg, _cfg(iterations=4, ema=0.99), env, tok, eps, ck, progress=False)
    avg = tmp_path / "avg.pt"
    train(mcfg, _cfg(iterations=2, ema=0.99), env, tok, eps, avg, progress=False)
    with pytest.raises(VlnclError, match=r"avg\.pt: trained with train\.ema=0\.99, not 0\.0"):
        train(mcfg, _cfg(iterations=4), env, tok, eps, avg, progress=False)


def test_decay_of_one_or_more_is_refused():
    from vlncl.agent.pipeline import split_overrides

    with pytest.raises(VlnclError, match=r"--set train.ema=1.0: a weight average's decay must be below 1"):
        split_overrides({"train.ema": 1.0})
    assert split_overrides({"ema": 0.995})[1] == {"ema": 0.995}
