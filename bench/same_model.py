#!/usr/bin/env python
"""Same seed, same inputs: does this checkout train the same model as another commit, up to float rounding?

    python bench/same_model.py --against REV [--preset default] [--workdir vlncl-work] [--iterations 30]

Both sides train a fresh model for ``--iterations`` steps from the same seed with
the two sources of randomness whose draws the speed-up changed switched off:
the transformer's residual dropout (``model.dropout=0``; the EnvDrop feature mask
stays on, its draws are unchanged) and the sampled rollout's influence on the
weights (``weights.rl = weights.ht = weights.target = 0``: the sampled rollout
still runs, but only teacher-forced IL is minimised; a sampled rollout draws
actions for the agents still going, so its draws cannot match the old code's,
which drew for every agent). What is left is deterministic, so the two
trajectories of weights may differ only by floating-point order. Printed: the
largest relative difference of the per-iteration losses (as logged, to 5 decimals),
and of the final weights: per tensor, |a - b| / |a - a0| (the distance between the
two ends over the distance training moved it from the common initial a0).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))


def measure(a) -> dict:
    import torch

    import vlncl
    from vlncl.agent.model import ModelConfig
    from vlncl.agent.pipeline import PRESET_TRAIN, build_env, prepare
    from vlncl.agent.rollout import LossWeights
    from vlncl.agent.trainer import TrainConfig, train
    from vlncl.data.r2r import load_episodes
    from vlncl.data.tokenizer import Tokenizer

    inp = prepare(a.preset, a.workdir, progress=False)
    env = build_env(inp)
    tok = Tokenizer.load(inp.data / "vocab.txt")
    sizes = PRESET_TRAIN[a.preset]
    mcfg = ModelConfig(vocab_size=len(tok), feat_dim=env.obs.dim, **{**sizes["model"], "dropout": 0.0})
    tcfg = TrainConfig(**{**sizes["train"], "iterations": a.iterations, "eval_every": 10**9, "ckpt_every": 10**9,
                          "weights": LossWeights(il=1.0, rl=0.0, ht=0.0, target=0.0)})
    eps = load_episodes(inp.data / "R2R_train.json", env.graphs)
    with tempfile.TemporaryDirectory() as d:
        r = train(mcfg, tcfg, env, tok, eps, Path(d) / "ck.pt", progress=False)
        losses = [json.loads(line)["loss"] for line in (Path(d) / "ck.jsonl").read_text().splitlines()]
    from vlncl.agent.model import Navigator
    from vlncl.agent.trainer import set_seed

    set_seed(tcfg.seed)  # what train() does before it builds the model: the same initial weights
    init = Navigator(mcfg).state_dict()
    torch.save({"final": {k: v.detach() for k, v in r["model"].state_dict().items()}, "init": init}, a.weights_out)
    return {"vlncl": str(Path(vlncl.__file__).parent.parent), "losses": losses}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="default")
    ap.add_argument("--workdir", default="vlncl-work")
    ap.add_argument("--iterations", type=int, default=30)
    ap.add_argument("--against", required=True)
    ap.add_argument("--weights-out", help=argparse.SUPPRESS)
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        print(json.dumps(measure(a)))
        return
    import torch

    from against import commit_of, run_side, worktree

    with tempfile.TemporaryDirectory() as d:
        args = [f"--preset={a.preset}", f"--workdir={Path(a.workdir).resolve()}", f"--iterations={a.iterations}",
                f"--against={a.against}"]
        with worktree(a.against) as tree:
            old = run_side(__file__, tree, [*args, f"--weights-out={d}/old.pt"])
        new = run_side(__file__, None, [*args, f"--weights-out={d}/new.pt"])
        so, sn = torch.load(f"{d}/old.pt"), torch.load(f"{d}/new.pt")
    wo, wn, w0 = so["final"], sn["final"], so["init"]
    assert all(torch.equal(w0[k], sn["init"][k]) for k in w0), "the two sides did not start from the same weights"
    rel = [abs(x - y) / abs(x) for x, y in zip(old["losses"], new["losses"])]
    # How far apart the two ends are, relative to how far training moved each tensor (a tensor that
    # training leaves nearly alone, like a softmax-invariant bias, is not divided by its own tiny size).
    wrel = {k: float((wo[k] - wn[k]).norm() / (wo[k] - w0[k]).norm().clamp(min=1e-12)) for k in wo if wo[k].is_floating_point()}
    worst = max(wrel, key=wrel.get)
    print(json.dumps({"iterations": a.iterations, "loss_rel_diff_max": max(rel), "loss_rel_diff_last": rel[-1],
                      "weights_rel_diff_max": wrel[worst], "worst_tensor": worst,
                      "losses": {a.against: old["losses"], "this": new["losses"]}}))
    print(f"\n{a.preset} preset, {a.iterations} iterations, dropout 0, IL only; {a.against} = {commit_of(a.against)}")
    print("| iterations | largest relative loss difference | at the last iteration | largest |a - b| / |a - a0| |")
    print(f"|---|---|---|---|\n| {a.iterations} | {max(rel):.1e} | {rel[-1]:.1e} | {wrel[worst]:.1e} ({worst}) |")


if __name__ == "__main__":
    main()
