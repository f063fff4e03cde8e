#!/usr/bin/env python
"""Benchmark: training iterations/s and evaluation episodes/s of the base agent, optionally against another commit.

    python bench/bench_agent.py [--preset default] [--workdir vlncl-work] [--iterations 20] [--eval-episodes 192]
                                [--against HEAD~1 [--rounds 2]] [--threads N] [--procs N] [--profile]

Training: ``--iterations`` optimiser steps of a fresh model on the preset's train
episodes (after 3 untimed warm-up steps, which fill the feature memo for both
sides alike), and as many steps of the trained base agent resumed from its
checkpoint (its sampled episodes are as long as late training's, a fresh
model's are shorter). Evaluation: greedy rollouts of the preset's base checkpoint
(``runs/base-<preset>-seed0/model.pt``, made by train-base if missing) on the
first ``--eval-episodes`` val_unseen instructions; its SR is printed too, and
must agree between the two sides. ``--against REV`` runs the same measurement
with REV's ``vlncl`` in the same run, alternating, and prints the ratios.
``--procs N`` trains this checkout's side as N DDP ranks of one thread each, as ``vlncl train-base``
does by default on a multi-core CPU (the ``--against`` side runs as ``--threads`` says); evaluation
is one process either way, rank 0 with N threads once the ranks have trained.
``--profile`` breaks one run's time into the parts of a training iteration and
an evaluation batch (cProfile, cumulative time of the named functions).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))


def _setup(a):
    import torch

    if a.threads:
        torch.set_num_threads(a.threads)
    from vlncl.agent.model import ModelConfig
    from vlncl.agent.pipeline import PRESET_TRAIN, base_checkpoint_path, base_is_complete, build_env, prepare, train_base
    from vlncl.data.r2r import load_episodes
    from vlncl.data.tokenizer import Tokenizer

    inp = prepare(a.preset, a.workdir, progress=False)
    base = base_checkpoint_path(a.workdir, a.preset)
    if not base_is_complete(base, a.preset):
        train_base(inp, a.preset, base, progress=True)
    env = build_env(inp)
    tok = Tokenizer.load(inp.data / "vocab.txt")
    sizes = PRESET_TRAIN[a.preset]
    eps = {sp: load_episodes(inp.data / f"R2R_{sp}.json", env.graphs) for sp in ("train", "val_unseen")}
    extra, attr = _train_inputs(a.preset, inp, eps["train"])
    mcfg = ModelConfig(vocab_size=len(tok), feat_dim=env.obs.dim, **sizes["model"], **attr)
    return env, tok, sizes, mcfg, eps, base, extra


def _train_inputs(preset: str, inp, train_eps: list[dict]) -> tuple[dict, dict]:
    """What ``train()`` needs besides the recipe, as ``train_base`` passes it: the episodes' version (a resumed
    base agent refuses another) and, when the recipe has an attribute loss, its targets and the head's size.
    Empty for a commit whose ``train()`` predates them, which trained without them."""
    import inspect

    from vlncl.agent.trainer import train

    params = inspect.signature(train).parameters
    extra, attr = {}, {}
    if "episode_version" in params:
        from vlncl.data.episodes import episode_version

        extra["episode_version"] = episode_version(inp.data)
    w = _train_config(preset, {"train": {}}, 1).weights if "attributes" in params else None
    if w is not None and (w.attr > 0 or getattr(w, "goal", 0) > 0):
        from vlncl.agent.attributes import ATTRIBUTES, viewpoint_targets

        extra["attributes"] = viewpoint_targets(inp.scenes, {e["scan"] for e in train_eps})
        attr["attr_dim"] = len(ATTRIBUTES)
    return extra, attr


def _train_config(preset: str, sizes: dict, n: int):
    """The preset's training recipe (its loss weights and word dropout too) for ``n`` iterations, without evaluation
    or checkpoints; a commit older than ``preset_train_config`` gets its ``PRESET_TRAIN`` sizes, as it trained then."""
    from vlncl.agent import pipeline
    from vlncl.agent.trainer import TrainConfig

    quiet = {"eval_every": 10**9, "ckpt_every": 10**9}
    if hasattr(pipeline, "preset_train_config"):
        return dataclasses.replace(pipeline.preset_train_config(preset, iterations=n), **quiet)
    return TrainConfig(**{**sizes["train"], "iterations": n, **quiet})


def _base_config(st: dict, base) -> "ModelConfig":
    """The base checkpoint's model config for this side's code.

    The other side's ``ModelConfig`` may predate fields of this checkpoint's (``attr_dim``): a field it does
    not know is dropped when it is off (0, the old behaviour); one that is on cannot be compared.
    """
    import vlncl
    from vlncl.agent.model import ModelConfig

    known = {f.name for f in dataclasses.fields(ModelConfig)}
    extra = {k: v for k, v in st["model_config"].items() if k not in known}
    if any(extra.values()):
        raise SystemExit(f"{base}: made with model fields {extra} that the vlncl in {Path(vlncl.__file__).parent} does not know")
    return ModelConfig(**{k: v for k, v in st["model_config"].items() if k in known})


def measure(a) -> dict:
    import torch

    import vlncl
    from vlncl.agent.model import Navigator
    from vlncl.agent.rollout import Batcher
    from vlncl.agent.trainer import evaluate, load_checkpoint, train

    env, tok, sizes, mcfg, eps, base, extra = _setup(a)
    rank = int(os.environ.get("RANK", "0"))
    cfg = lambda n: _train_config(a.preset, sizes, n)  # noqa: E731
    with tempfile.TemporaryDirectory() as d:
        train(mcfg, cfg(3), env, tok, eps["train"], Path(d) / "warm.pt", progress=False, **extra)
        t = time.perf_counter()
        train(mcfg, cfg(a.iterations), env, tok, eps["train"], Path(d) / "ck.pt", progress=False, **extra)
        train_s = time.perf_counter() - t
    st = load_checkpoint(base)
    mcfg_base = _base_config(st, base)
    # Training iterations of the trained agent (its sampled episodes are as long as late training's): resume a
    # copy of the base checkpoint for a.iterations more steps.
    with tempfile.TemporaryDirectory() as d:
        import shutil

        shutil.copy(base, Path(d) / "ck.pt")
        done = int(st["step"])
        t = time.perf_counter()
        train(mcfg_base, cfg(done + a.iterations), env, tok, eps["train"], Path(d) / "ck.pt",
              progress=False, **extra)
        trained_s = time.perf_counter() - t
    if rank != 0:  # under --procs, rank 0 evaluates and reports
        return {}
    if int(os.environ.get("WORLD_SIZE", "1")) > 1:  # evaluation is one process: it takes the cores the ranks had
        torch.set_num_threads(int(os.environ["WORLD_SIZE"]))
    model = Navigator(mcfg_base)
    model.load_state_dict(st["model"])
    batcher = Batcher(env, model.cfg.feat_dim)
    evaluate(model, env, batcher, tok, eps["val_unseen"], limit=32)  # warm-up
    t = time.perf_counter()
    m, _ = evaluate(model, env, batcher, tok, eps["val_unseen"], limit=a.eval_episodes)
    eval_s = time.perf_counter() - t
    return {"vlncl": str(Path(vlncl.__file__).parent.parent), "threads": torch.get_num_threads(),
            "train_s_per_it": round(train_s / a.iterations, 4), "trained_s_per_it": round(trained_s / a.iterations, 4),
            "eval_episodes_per_s": round(a.eval_episodes / eval_s, 2),
            "eval_sr": round(m["sr"], 3)}


PARTS = {  # part -> the functions whose cumulative time it is (old and new names; the largest counts)
    "model": ["model.py:decide", "model.py:forward"],
    "text": ["model.py:encode_text"],
    "backward": ["_tensor.py:backward"],
    "optim": ["optimizer.py:wrapper", "adamw.py:step"],
    "clip": ["clip_grad.py:clip_grad_norm_"],
    "obs": ["observations.py:features"],
    "batcher": ["rollout.py:decision", "rollout.py:build"],
    "collate": ["rollout.py:collate"],
    "rollout": ["rollout.py:rollout"],
}


def _breakdown(cum: dict) -> list[tuple[str, float]]:
    """Exclusive parts: the Batcher without the observation lookup it makes, the rollout without what it calls."""
    v = {k: max(cum.get(n, 0.0) for n in names) for k, names in PARTS.items()}
    batcher = v["batcher"] + v["collate"]
    return [("model forward (tokens, transformer layers, heads)", v["model"]), ("instruction encoder", v["text"]),
            ("backward", v["backward"]), ("optimiser step and gradient clipping", v["optim"] + v["clip"]),
            ("observation lookup", v["obs"]), ("Batcher (candidates, history, padding)", batcher - v["obs"]),
            ("rollout bookkeeping (teachers, env steps, losses)", v["rollout"] - v["model"] - v["text"] - batcher)]


def profile(a) -> None:
    import cProfile
    import pstats

    from vlncl.agent.model import Navigator
    from vlncl.agent.rollout import Batcher
    from vlncl.agent.trainer import evaluate, load_checkpoint, train

    env, tok, sizes, mcfg, eps, base, extra = _setup(a)
    cfg = lambda n: _train_config(a.preset, sizes, n)  # noqa: E731
    st = load_checkpoint(base)
    mcfg_base = _base_config(st, base)
    model = Navigator(mcfg_base)
    model.load_state_dict(st["model"])
    with tempfile.TemporaryDirectory() as d:
        train(mcfg, cfg(3), env, tok, eps["train"], Path(d) / "warm.pt", progress=False, **extra)
        evaluate(model, env, Batcher(env, model.cfg.feat_dim), tok, eps["val_unseen"], limit=32)
        for what, fn in (("training iteration", lambda: train(mcfg, cfg(a.iterations), env, tok, eps["train"], Path(d) / "p.pt", progress=False, **extra)),
                         ("evaluation batch of 16", lambda: evaluate(model, env, Batcher(env, model.cfg.feat_dim), tok, eps["val_unseen"], limit=a.eval_episodes))):
            pr = cProfile.Profile()
            t = time.perf_counter()
            pr.enable()
            fn()
            pr.disable()
            total = time.perf_counter() - t
            per = a.iterations if what.startswith("training") else a.eval_episodes / 16
            stats = pstats.Stats(pr).stats
            cum = {}
            for (file, _, name), (_, _, _, ct, _) in stats.items():
                key = f"{Path(file).name}:{name}"
                cum[key] = max(cum.get(key, 0.0), ct)  # the outermost of same-named functions (Navigator.forward, layer.forward)
            import vlncl

            print(f"\n{what} ({Path(vlncl.__file__).parent.parent}): {total / per * 1000:.0f} ms under cProfile")
            print("| part | ms | share |\n|---|---|---|")
            parts = _breakdown(cum)
            for label, v in parts:
                if v > 0:
                    print(f"| {label} | {v / per * 1000:.0f} | {v / total:.0%} |")
            rest = total - sum(v for _, v in parts)
            print(f"| other (the training loop, batch drawing, logging) | {rest / per * 1000:.0f} | {rest / total:.0%} |")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="default")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--iterations", type=int, default=20)
    ap.add_argument("--eval-episodes", type=int, default=192)
    ap.add_argument("--threads", type=int, default=0, help="torch threads (0: torch's default)")
    ap.add_argument("--against", help="also measure this commit, alternating with this checkout, and print the ratios")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--procs", type=int, default=1, help="this checkout trains as N DDP ranks of one thread each")
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.profile:
        return profile(a)
    if a.worker or not a.against:
        r = measure(a)
        if r:
            print(json.dumps(r))
        return
    from against import commit_of, compare

    args = [f"--preset={a.preset}", f"--workdir={Path(a.workdir).resolve()}", f"--iterations={a.iterations}",
            f"--eval-episodes={a.eval_episodes}", f"--threads={a.threads}"]
    mine_args = [*args[:-1], "--threads=1"] if a.procs > 1 else None
    mine, theirs = compare(__file__, a.against, args, a.rounds, mine_args, a.procs)
    best = lambda rows, k, f: f(r[k] for r in rows)  # noqa: E731
    tr_new, tr_old = best(mine, "train_s_per_it", min), best(theirs, "train_s_per_it", min)
    tt_new, tt_old = best(mine, "trained_s_per_it", min), best(theirs, "trained_s_per_it", min)
    ev_new, ev_old = best(mine, "eval_episodes_per_s", max), best(theirs, "eval_episodes_per_s", max)
    print(json.dumps({"this": mine, a.against: theirs}))
    how = f"{a.procs} processes of 1 torch thread" if a.procs > 1 else f"torch threads {mine[0]['threads']}"
    print(f"\n{a.preset} preset, this: {how}, {a.against}: torch threads {theirs[0]['threads']}; best of {a.rounds} alternating rounds; "
          f"{a.against} = {commit_of(a.against)}, this = {commit_of('HEAD')}{' + changes' if _dirty() else ''}")
    print(f"| measure | {a.against} | this | ratio |\n|---|---|---|---|")
    print(f"| training s / iteration, a fresh model (iterations 4-{3 + a.iterations}) | {tr_old:.3f} | {tr_new:.3f} | {tr_old / tr_new:.2f}x |")
    print(f"| training s / iteration, the trained base agent resumed | {tt_old:.3f} | {tt_new:.3f} | {tt_old / tt_new:.2f}x |")
    print(f"| evaluation episodes / s | {ev_old:.1f} | {ev_new:.1f} | {ev_new / ev_old:.2f}x |")
    print(f"| evaluation SR ({a.eval_episodes} val_unseen instructions) | {theirs[0]['eval_sr']} | {mine[0]['eval_sr']} | |")


def _dirty() -> bool:
    import subprocess

    from against import ROOT

    return bool(subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip())


if __name__ == "__main__":
    main()
