"""Training the navigator: overfitting, checkpoints and resuming, determinism, DDP, bad input."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from vlncl.agent.env import NavEnv
from vlncl.agent.model import ModelConfig
from vlncl.agent.rollout import Batcher
from vlncl.agent.trainer import TrainConfig, evaluate, load_checkpoint, lr_at, recorded_train_config, train
from vlncl.data.r2r import Graphs, load_episodes
from vlncl.data.tokenizer import Tokenizer
from vlncl.errors import VlnclError
from vlncl.features.observations import StoreObservations


@pytest.fixture(scope="module")
def setup(tiny_data, tiny_dir, tiny_store):
    graphs = Graphs(tiny_dir)
    tok = Tokenizer.load(tiny_data / "vocab.txt")
    eps = load_episodes(tiny_data / "R2R_train.json", graphs)
    env = NavEnv(graphs, StoreObservations(tiny_store), max_actions=10)
    mcfg = ModelConfig(vocab_size=len(tok), hidden=64, heads=4, text_layers=1, cross_layers=2)  # default dropouts: resuming must be exact with them
    return env, tok, eps, mcfg


def _cfg(**kw):
    base = dict(iterations=6, batch_size=4, lr=1e-3, eval_every=10**9, ckpt_every=3, seed=0)
    base.update(kw)
    return TrainConfig(**base)


def test_overfits_twenty_instructions(setup, tmp_path):
    """About 20 train instructions reach >= 90% SR: the model, losses and rollouts can learn.

    120 iterations: at 90, SR over seeds 0-12 ranged 76-100 (mean 88), too close to the bar for a test
    whose point is that learning works; at 120, seeds 0-5 gave 95-100.
    """
    env, tok, eps, mcfg = setup
    few = eps[:7]  # 21 instructions
    r = train(mcfg, _cfg(iterations=120, batch_size=8, ckpt_every=10**9), env, tok, few, tmp_path / "ck.pt", progress=False)
    m, traj = evaluate(r["model"], env, Batcher(env, mcfg.feat_dim), tok, few)
    assert m["sr"] >= 90.0, m
    assert len(traj) == 21 and all(t["trajectory"][0][0] == e["path"][0] for t, e in zip(traj[::3], few))


@pytest.mark.parametrize("schedule", ["constant", "cosine"])
def test_resume_gives_the_same_weights(setup, tmp_path, schedule):
    env, tok, eps, mcfg = setup
    cfg = _cfg(lr_schedule=schedule)
    full = train(mcfg, cfg, env, tok, eps, tmp_path / "full.pt", progress=False)["model"]
    part = tmp_path / "part.pt"
    train(mcfg, cfg, env, tok, eps, part, progress=False, stop_after=3)
    assert load_checkpoint(part)["step"] == 3
    with open(tmp_path / "part.jsonl", "a") as f:  # as if killed after iteration 4 was logged, before its checkpoint
        f.write(json.dumps({"iter": 4, "loss": 1.0}) + "\n")
    resumed = train(mcfg, cfg, env, tok, eps, part, progress=False)["model"]
    for (k, a), (_, b) in zip(full.state_dict().items(), resumed.state_dict().items()):
        assert torch.equal(a, b), k
    log = [json.loads(line) for line in (tmp_path / "part.jsonl").read_text().splitlines()]
    assert [r["iter"] for r in log] == list(range(1, 7))


def test_cosine_schedule(setup, tmp_path):
    """lr * (1 + cos(pi i / n)) / 2 at step i: lr at the first step, half at the middle, near 0 at the last;
    the optimiser really takes it (the checkpoint's last rate), and it trains other weights than a constant rate."""
    cfg = _cfg(lr_schedule="cosine", iterations=6)
    rates = [lr_at(cfg, i) for i in range(6)]
    assert rates[0] == cfg.lr and rates[3] == pytest.approx(cfg.lr / 2) and 0 < rates[5] < 0.07 * cfg.lr
    assert all(a > b for a, b in zip(rates, rates[1:]))
    assert {lr_at(_cfg(), i) for i in range(6)} == {cfg.lr}
    env, tok, eps, mcfg = setup
    cos = train(mcfg, cfg, env, tok, eps, tmp_path / "cos.pt", progress=False)["model"]
    state = load_checkpoint(tmp_path / "cos.pt")
    assert state["optim"]["param_groups"][0]["lr"] == pytest.approx(rates[5])
    assert state["train_config"]["lr_schedule"] == "cosine"
    const = train(mcfg, _cfg(), env, tok, eps, tmp_path / "const.pt", progress=False)["model"]
    assert not all(torch.equal(a, b) for a, b in zip(cos.state_dict().values(), const.state_dict().values()))


def test_unknown_schedule_is_refused():
    from vlncl.agent.pipeline import split_overrides

    with pytest.raises(VlnclError, match=r"--set train.lr_schedule='linear': expected one of constant, cosine"):
        split_overrides({"train.lr_schedule": "linear"})
    assert split_overrides({"lr_schedule": "cosine"})[1] == {"lr_schedule": "cosine"}


def test_same_seed_same_weights(setup, tmp_path):
    env, tok, eps, mcfg = setup
    a = train(mcfg, _cfg(iterations=3), env, tok, eps, tmp_path / "a.pt", progress=False)["model"]
    b = train(mcfg, _cfg(iterations=3), env, tok, eps, tmp_path / "b.pt", progress=False)["model"]
    c = train(mcfg, _cfg(iterations=3, seed=1), env, tok, eps, tmp_path / "c.pt", progress=False)["model"]
    sa, sb, sc = a.state_dict(), b.state_dict(), c.state_dict()
    assert all(torch.equal(sa[k], sb[k]) for k in sa)
    assert not all(torch.equal(sa[k], sc[k]) for k in sa)


def test_checkpoint_of_another_config_is_refused(setup, tmp_path):
    env, tok, eps, mcfg = setup
    ck = tmp_path / "ck.pt"
    train(mcfg, _cfg(iterations=1), env, tok, eps, ck, progress=False)
    other = ModelConfig(**{**mcfg.__dict__, "hidden": 32})
    with pytest.raises(VlnclError, match="another model config.*hidden: checkpoint 64, expected 32"):
        train(other, _cfg(iterations=2), env, tok, eps, ck, progress=False)


def test_nan_loss_stops_and_keeps_last_good_checkpoint(setup, tiny_store, tmp_path):
    """Features that turn NaN make the loss NaN: training stops with a message, the checkpoint stays.

    (A store holding NaN is refused when it is read; these come from an observation provider of one's own.)
    """
    import numpy as np

    class Poisoned(StoreObservations):
        def features(self, scan, viewpoint):
            f = super().features(scan, viewpoint).copy()
            f[0, 0] = np.nan
            return f

    env, tok, eps, mcfg = setup
    ck = tmp_path / "ck.pt"
    train(mcfg, _cfg(iterations=3, ckpt_every=3), env, tok, eps, ck, progress=False)
    good = ck.read_bytes()
    bad_env = NavEnv(env.graphs, Poisoned(tiny_store), max_actions=10)
    with pytest.raises(VlnclError, match="loss became nan at iteration 3.*keeping the last good checkpoint"):
        train(mcfg, _cfg(iterations=6), bad_env, tok, eps, ck, progress=False)
    assert ck.read_bytes() == good


def test_store_missing_viewpoints_is_named(setup, tiny_dir, tmp_path, encoder):
    from vlncl.features.extract import render_features

    env, tok, eps, mcfg = setup
    part = tmp_path / "half.h5"
    render_features(tiny_dir, part, encoder, resolution=32, workers=0, shard="0/2", progress=False)
    env2 = NavEnv(env.graphs, StoreObservations(part), max_actions=10)
    with pytest.raises(VlnclError, match="no features for viewpoint"):
        evaluate(train(mcfg, _cfg(iterations=0), env, tok, eps, tmp_path / "x.pt", progress=False)["model"],
                 env2, Batcher(env2, mcfg.feat_dim), tok, eps[:4])


DDP_SCRIPT = r"""
import os, sys, json, torch
from pathlib import Path
from vlncl.agent.env import NavEnv
from vlncl.agent.model import ModelConfig
from vlncl.agent.trainer import TrainConfig, train
from vlncl.data.r2r import Graphs, load_episodes
from vlncl.data.tokenizer import Tokenizer
from vlncl.features.observations import StoreObservations
tiny, data, store, out = sys.argv[1:5]
graphs = Graphs(tiny); tok = Tokenizer.load(Path(data) / "vocab.txt")
eps = load_episodes(Path(data) / "R2R_train.json", graphs)
env = NavEnv(graphs, StoreObservations(store), max_actions=6)
mcfg = ModelConfig(vocab_size=len(tok), hidden=32, heads=4, text_layers=1, cross_layers=1, dropout=0.0)
r = train(mcfg, TrainConfig(iterations=3, batch_size=4, eval_every=10**9, ckpt_every=10**9), env, tok, eps, Path(out) / "ck.pt", progress=False)
torch.save(r["model"].state_dict(), Path(out) / f"rank{os.environ['RANK']}.pt")
"""


def test_ddp_two_processes_stay_in_sync(tiny_data, tiny_dir, tiny_store, tmp_path):
    script = tmp_path / "ddp.py"
    script.write_text(DDP_SCRIPT)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    r = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--nproc_per_node=2", "--master_port=29517",
                        str(script), str(tiny_dir), str(tiny_data), str(tiny_store), str(tmp_path)],
                       env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    a = torch.load(tmp_path / "rank0.pt", weights_only=True)
    b = torch.load(tmp_path / "rank1.pt", weights_only=True)
    assert all(torch.equal(a[k], b[k]) for k in a)
    init = ModelConfig(vocab_size=len(Tokenizer.load(tiny_data / "vocab.txt")), hidden=32, heads=4, text_layers=1, cross_layers=1)
    assert init and Path(tmp_path / "ck.pt").is_file()


def test_checkpoint_records_its_features_and_refuses_others(setup, tmp_path, tiny_store, tiny_dir, tiny_data, capsys):
    """A checkpoint names the features it learned from; evaluate refuses a store that differs, naming both."""
    import shutil

    import h5py

    from vlncl.cli import main
    from vlncl.features.store import read_settings

    env, tok, eps, mcfg = setup
    ck = tmp_path / "ck.pt"
    train(mcfg, _cfg(iterations=1), env, tok, eps, ck, progress=False)
    rec = load_checkpoint(ck)["extra"]["features"]
    st = read_settings(tiny_store)
    assert rec["resolution"] == st["resolution"] and rec["encoder_weights"] == st["encoder_weights"]
    assert set(rec) >= {"encoder", "encoder_version", "resolution", "vfov", "renderer_version"}
    other = tmp_path / "other.h5"
    shutil.copy(tiny_store, other)
    with h5py.File(other, "r+") as f:
        f.attrs["vfov"] = 90.0  # as if rendered with another field of view
    out = tmp_path / "e.json"
    args = ["evaluate", "--checkpoint", str(ck), "--scenes", str(tiny_dir), "--data", str(tiny_data), "--preset", "tiny",
            "--split", "val_seen", "--out", str(out), "--workdir", str(tmp_path / "w"), "-q"]
    rc = main([*args, "--features", str(other)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1, err
    assert "vfov: checkpoint 60.0, features 90.0" in err[0] and str(other) in err[0] and str(ck) in err[0]
    assert not out.exists()
    assert main([*args, "--features", str(tiny_store)]) == 0 and out.is_file()  # its own features are taken
    # An appearance condition is a shift made on purpose: recorded, not refused (nor the field of view it sets).
    for cond, vfov in (("dim", 60.0), ("wide-fov", 90.0)):
        shifted = tmp_path / f"{cond}.h5"
        shutil.copy(tiny_store, shifted)
        with h5py.File(shifted, "r+") as f:
            f.attrs["condition"], f.attrs["vfov"] = cond, vfov
        assert main([*args, "--features", str(shifted), "--out", str(tmp_path / f"{cond}.json")]) == 0, capsys.readouterr().err


def test_torchrun_builds_the_inputs_once_from_an_empty_work_folder(tmp_path):
    """The README's torchrun command from nothing: rank 0 builds the features and episodes, rank 1 waits, both train."""
    wd = tmp_path / "w"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    r = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--nproc_per_node=2", "--master_port=29531",
                        "-m", "vlncl.cli", "train-base", "--preset", "tiny", "--workdir", str(wd), "--iterations", "2",
                        "--set", "hidden=32", "--set", "cross_layers=1", "-q"],
                       env=env, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "Traceback" not in r.stderr
    ck = wd / "runs" / "base-tiny-seed0" / "model.pt"
    assert load_checkpoint(ck)["step"] == 2
    (store,) = (wd / "features").glob("*.h5")
    from vlncl.features.store import read_settings

    assert read_settings(store)["complete"]
    assert (next((wd / "data").iterdir()) / "R2R_train.json").is_file()
    leftovers = [p.name for p in wd.rglob(".*")]
    assert leftovers == [], leftovers  # no part folders, temporary files or locks left by either rank


def test_torchrun_a_failure_on_rank_0_is_one_error_on_every_rank(tmp_path):
    """Rank 0 fails to build the inputs: every rank exits with the one error line, none waits for ever."""
    r = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--nproc_per_node=2", "--master_port=29533",
                        "-m", "vlncl.cli", "train-base", "--preset", "tiny", "--workdir", str(tmp_path / "w"),
                        "--scenes", str(tmp_path / "nosuch"), "--iterations", "2", "-q"],
                       env={**os.environ, "OMP_NUM_THREADS": "1"}, capture_output=True, text=True, timeout=300)
    assert r.returncode != 0
    errors = [line for line in r.stderr.splitlines() if line.startswith("vlncl: error:")]
    assert len(errors) == 2 and all("nosuch" in e for e in errors), r.stderr[-2000:]


def test_word_dropout_hides_only_words_and_changes_training(setup, tmp_path):
    from vlncl.agent.trainer import drop_words, encode_batch

    env, tok, eps, mcfg = setup
    items = [{"instruction": t} for e in eps[:8] for t in e["instructions"]]
    tokens = encode_batch(tok, items, False, "cpu")
    assert torch.equal(drop_words(tokens, tok, 0.0, torch.Generator().manual_seed(0)), tokens)
    dropped = drop_words(tokens, tok, 0.3, torch.Generator().manual_seed(0))
    changed = dropped != tokens
    assert (dropped[changed] == tok.unk_id).all()
    special = (tokens == tok.pad_id) | (tokens == tok.cls_id) | (tokens == tok.sep_id)
    assert not changed[special].any()
    share = changed.sum().item() / (~special).sum().item()
    assert 0.2 < share < 0.4, share
    assert torch.equal(dropped, drop_words(tokens, tok, 0.3, torch.Generator().manual_seed(0)))  # seeded
    a = train(mcfg, _cfg(iterations=3), env, tok, eps, tmp_path / "a.pt", progress=False)["model"]
    b = train(mcfg, _cfg(iterations=3, word_dropout=0.3), env, tok, eps, tmp_path / "b.pt", progress=False)["model"]
    assert any(not torch.equal(x, y) for x, y in zip(a.state_dict().values(), b.state_dict().values()))
    # a blind run has no words to drop: with or without dropout it is the same run
    a = train(mcfg, _cfg(iterations=3, blind=True), env, tok, eps, tmp_path / "ab.pt", progress=False)["model"]
    b = train(mcfg, _cfg(iterations=3, blind=True, word_dropout=0.3), env, tok, eps, tmp_path / "bb.pt", progress=False)["model"]
    assert all(torch.equal(x, y) for x, y in zip(a.state_dict().values(), b.state_dict().values()))


def test_word_dropout_out_of_range_is_refused(tmp_path, capsys):
    from vlncl.cli import main

    assert main(["train-base", "--preset", "tiny", "--workdir", str(tmp_path), "--set", "train.word_dropout=1.0"]) == 2
    assert "train.word_dropout=1.0: a dropout rate must be below 1" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())


# train.ema: a bias-corrected exponential moving average of the weights, kept beside the raw ones.
def _params(sd: dict) -> dict:
    return {k: v for k, v in sd.items() if v.is_floating_point()}


def test_average_is_the_weighted_mean_of_the_iterates_and_leaves_training_alone(setup, tmp_path):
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


def test_resumed_average_equals_one_run(setup, tmp_path):
    env, tok, eps, mcfg = setup
    cfg = _cfg(ema=0.9)
    train(mcfg, cfg, env, tok, eps, tmp_path / "full.pt", progress=False)
    part = tmp_path / "part.pt"
    train(mcfg, cfg, env, tok, eps, part, progress=False, stop_after=3)
    train(mcfg, cfg, env, tok, eps, part, progress=False)
    a, b = load_checkpoint(tmp_path / "full.pt"), load_checkpoint(part)
    for key in ("model", "train_model"):
        assert all(torch.equal(a[key][k], b[key][k]) for k in a[key]), key


def test_off_records_nothing_new_and_cannot_be_switched_mid_run(setup, tmp_path):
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
