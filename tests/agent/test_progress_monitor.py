"""weights.progress: the progress monitor (Ma et al. 2019) on the global token; off by default."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from helpers import tiny_rollout_setup
from vlncl.agent.model import ModelConfig, Navigator
from vlncl.agent.pipeline import train_base
from vlncl.agent.rollout import LossWeights, rollout
from vlncl.agent.trainer import load_checkpoint
from vlncl.errors import VlnclError


def _setup(cl_inputs, n: int):
    return tiny_rollout_setup(cl_inputs, n, progress_monitor=True)


def test_the_loss_is_the_squared_error_of_the_progress_along_the_teachers_path(cl_inputs):
    """At every teacher-forced decision the target is 1 - d(here, goal) / d(start, goal), re-derived here from the
    geodesic: 0 at the start, 1 at the goal, rising on the way; the loss is the per-step mean of the squared error of
    the head's estimate, the other losses are untouched, and the total gains exactly progress * P."""
    env, batcher, ep, dists, model = _setup(cl_inputs, 1)  # one agent: every row is its step
    tokens = torch.randint(4, 50, (1, 12))
    seen = []
    hook = model.progress_head.register_forward_hook(lambda m, i, o: seen.append(torch.tanh(o.detach()).squeeze(-1)))
    with torch.no_grad():
        on = rollout(model, env, batcher, ep, tokens, dists, "teacher", LossWeights(progress=0.5))
    hook.remove()
    with torch.no_grad():
        off = rollout(model, env, batcher, ep, tokens, dists, "teacher", LossWeights())
    est = torch.cat(seen)
    walked, goal = on["trajectories"][0], ep[0]["path"][-1]
    assert len(est) == len(walked)  # one decision per viewpoint walked, the stop at the goal included
    d = dists[ep[0]["scan"]]
    want = torch.tensor([1 - d(v, goal) / d(walked[0], goal) for v in walked])
    assert want[0] == 0 and want[-1] == 1 and bool((want[1:] > want[:-1]).all())
    P = ((est - want) ** 2).mean()
    assert torch.allclose(on["losses"]["progress"], P)
    assert "progress" not in off["losses"]
    assert all(torch.equal(on["losses"][k], off["losses"][k]) for k in off["losses"])
    assert torch.allclose(on["loss"], off["loss"] + 0.5 * P)


def test_only_the_teacher_forced_rollout_scores_it(cl_inputs):
    """The sampled rollout (its teacher's cross-entropy, REINFORCE) has no progress term, and a model without the head
    gets none whatever the weight."""
    env, batcher, eps, dists, model = _setup(cl_inputs, 4)
    tokens = torch.randint(4, 50, (len(eps), 12))
    g = torch.Generator().manual_seed(0)
    sampled = rollout(model, env, batcher, eps, tokens, dists, "sample", LossWeights(progress=1.0), generator=g)
    assert "progress" not in sampled["losses"]
    torch.manual_seed(0)
    plain = Navigator(ModelConfig(vocab_size=50, feat_dim=env.obs.dim, hidden=32, heads=4, text_layers=1, cross_layers=1))
    out = rollout(plain.eval(), env, batcher, eps, tokens, dists, "teacher", LossWeights(progress=1.0))
    assert "progress" not in out["losses"]


def test_it_trains_and_checkpoints_record_it_only_when_on(cl_inputs, tmp_path):
    """train-base --set weights.progress=1 gives the model the head and lowers the loss; a default checkpoint has
    neither field (the frozen benchmark's bytes), and a run with it resumes only with it."""
    quick = {"train.eval_every": 10**9, "train.eval_episodes": 1}
    plain, prog = tmp_path / "plain" / "model.pt", tmp_path / "progress" / "model.pt"
    train_base(cl_inputs, "tiny", plain, iterations=2, progress=False, sets=quick)
    train_base(cl_inputs, "tiny", prog, iterations=20, progress=False,
               sets={"weights.progress": 1.0, "train.lr": 3e-3, **quick})
    p, st = load_checkpoint(plain), load_checkpoint(prog)
    assert "progress_monitor" not in p["model_config"] and "progress" not in p["train_config"]["weights"]
    assert st["model_config"]["progress_monitor"] is True and st["train_config"]["weights"]["progress"] == 1.0
    assert set(st["model"]) - set(p["model"]) == {"progress_head.weight", "progress_head.bias"}
    log = [json.loads(x) for x in prog.with_suffix(".jsonl").read_text().splitlines()]
    loss = [r["loss/progress"] for r in log]
    assert len(loss) == 20 and np.mean(loss[-4:]) < 0.6 * np.mean(loss[:4]), (loss[:4], loss[-4:])
    with pytest.raises(VlnclError, match=r"progress_monitor: checkpoint True, expected False"):
        train_base(cl_inputs, "tiny", prog, iterations=21, progress=False, sets=quick)


@pytest.mark.parametrize("head", ["progress_monitor", "match_head"])
def test_the_head_is_not_settable_by_hand(cl_inputs, tmp_path, capsys, head):
    """The heads of weights.progress and weights.match (tests/agent/test_match_loss.py) follow their weights."""
    from vlncl.cli import main

    rc = main(["train-base", "--preset", "tiny", "--scenes", str(cl_inputs.scenes), "--data", str(cl_inputs.data),
               "--features", str(cl_inputs.features), "--out", str(tmp_path / "m.pt"), "--set",
               f"model.{head}=true", "-q"])
    assert rc == 2 and f"--set model.{head}: is not a setting" in capsys.readouterr().err
