"""weights.match (instruction-trajectory matching: AuxRN's matching task, HAMT's ITM) and weights.stop_contrast (the
counterfactual stop): each reads the goal decision with another path's instruction; both off by default."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from helpers import tiny_rollout_setup
from vlncl.agent.pipeline import train_base
from vlncl.agent.rollout import LossWeights, rollout
from vlncl.agent.trainer import load_checkpoint
from vlncl.errors import VlnclError


def _setup(cl_inputs, n: int, match: bool = True):
    return tiny_rollout_setup(cl_inputs, n, match_head=match)


def _partner(eps, dists, b):
    """Whose instruction agent b's goal decision is read with, re-derived from the episodes."""
    for k in range(1, len(eps)):
        o = (b + k) % len(eps)
        same_path = (eps[o]["scan"], eps[o]["path"]) == (eps[b]["scan"], eps[b]["path"])
        near = eps[o]["scan"] == eps[b]["scan"] and dists[eps[b]["scan"]](eps[b]["path"][-1], eps[o]["path"][-1]) < 3.0
        if not (same_path or near):
            return o
    return None


def _matching(model, env, batcher, eps, tokens, dists, weight=0.5):
    """The teacher-forced rollout with the loss on, and every match logit of its last call of the model."""
    seen = []
    hook = model.match_head.register_forward_hook(lambda m, i, o: seen.append(o.detach().squeeze(-1)))
    with torch.no_grad():
        out = rollout(model, env, batcher, eps, tokens, dists, "teacher", LossWeights(match=weight))
    hook.remove()
    return out, seen[-1]


def test_the_loss_tells_the_own_instruction_from_another_paths(cl_inputs):
    """The last call reads each agent's last decision with its own instruction (label 1) and with the next agent's
    (label 0): the loss is the mean binary cross-entropy of those logits, the other losses are untouched, and the
    total gains exactly match * M. A logit of the second half is the first half's agent read with the next agent's
    instruction: giving every agent that instruction reproduces it."""
    env, batcher, eps, dists, model = _setup(cl_inputs, 4)
    assert len({(e["scan"], tuple(e["path"])) for e in eps}) == 4
    tokens = torch.randint(4, 50, (4, 12))
    on, logits = _matching(model, env, batcher, eps, tokens, dists)
    with torch.no_grad():
        off = rollout(model, env, batcher, eps, tokens, dists, "teacher", LossWeights())
    assert logits.shape == (8,)
    M = F.binary_cross_entropy_with_logits(logits, torch.tensor([1.0] * 4 + [0.0] * 4))
    assert torch.allclose(on["losses"]["match"], M)
    assert "match" not in off["losses"]
    assert all(torch.equal(on["losses"][k], off["losses"][k]) for k in off["losses"])
    assert torch.allclose(on["loss"], off["loss"] + 0.5 * M)
    # Agent b is read with the instruction of the next agent whose path differs and whose goal is not within 3 m
    # of b's: the same decision as b's own with that instruction.
    partner = [_partner(eps, dists, b) for b in range(4)]
    _, own_of_partner = _matching(model, env, batcher, eps, tokens[partner], dists)
    assert torch.allclose(logits[4:], own_of_partner[:4], atol=1e-5)
    assert not torch.allclose(logits[:4], logits[4:], atol=1e-3)  # the instruction is read


def test_an_agent_on_the_same_path_or_near_the_same_goal_is_no_negative(cl_inputs):
    """Two agents on one path, or on two paths of one house whose goals are under 3 m apart: neither instruction is
    another goal's, so there is no negative. A path elsewhere gives each of them one."""
    env, batcher, eps, dists, model = _setup(cl_inputs, 12)
    e0 = eps[0]
    goal_gap = lambda e: dists[e0["scan"]](e0["path"][-1], e["path"][-1]) if e["scan"] == e0["scan"] else 99.0  # noqa: E731
    near = next(e for e in eps[1:] if e["path"] != e0["path"] and goal_gap(e) < 3.0)
    far = next(e for e in eps[1:] if goal_gap(e) >= 3.0)
    tokens = torch.randint(4, 50, (3, 12))
    for pair in ([e0, e0], [e0, near]):
        assert _matching(model, env, batcher, pair, tokens[:2], dists)[1].shape == (2,)
    _, three = _matching(model, env, batcher, [e0, e0, far], tokens, dists)
    assert three.shape == (6,)
    _, alone = _matching(model, env, batcher, [e0, far], tokens[[1, 2]], dists)
    # Agent 0's negative skips agent 1 (its own path) and reads agent 2's instruction, as agent 0 of [e0, far]
    # reading agent 1's instruction does.
    assert torch.allclose(three[3], alone[2], atol=1e-5)


def _last_logits(model):
    """Patch ``model.decide`` to keep the action logits of its last call."""
    seen, decide = [], model.decide
    model.decide = lambda text, p: seen.append(decide(text, p)) or seen[-1]
    return seen


def test_the_counterfactual_stop_is_the_stop_probability_under_another_instruction(cl_inputs):
    """S is the mean over the goal decisions read with the next agent's instruction of -log(1 - p(stop)), from the
    last call of the model; the other losses are untouched and the total gains stop_contrast * S."""
    env, batcher, eps, dists, model = _setup(cl_inputs, 4, match=False)
    tokens = torch.randint(4, 50, (4, 12))
    seen = _last_logits(model)
    with torch.no_grad():
        on = rollout(model, env, batcher, eps, tokens, dists, "teacher", LossWeights(stop_contrast=0.5))
        last = seen[-1]["logits"]
        off = rollout(model, env, batcher, eps, tokens, dists, "teacher", LossWeights())
    assert last.shape[0] == 4
    S = -torch.log1p(-torch.softmax(last, -1)[:, 0]).mean()
    assert torch.allclose(on["losses"]["stop_contrast"], S, atol=1e-6)
    assert "stop_contrast" not in off["losses"]
    assert all(torch.equal(on["losses"][k], off["losses"][k]) for k in off["losses"])
    assert torch.allclose(on["loss"], off["loss"] + 0.5 * S)


def test_only_the_teacher_forced_rollout_scores_it_and_only_with_the_head(cl_inputs):
    env, batcher, eps, dists, model = _setup(cl_inputs, 4)
    tokens = torch.randint(4, 50, (len(eps), 12))
    g = torch.Generator().manual_seed(0)
    sampled = rollout(model, env, batcher, eps, tokens, dists, "sample", LossWeights(match=1.0), generator=g)
    assert "match" not in sampled["losses"]
    _, _, _, _, plain = _setup(cl_inputs, 4, match=False)
    out = rollout(plain, env, batcher, eps, tokens, dists, "teacher", LossWeights(match=1.0))
    assert "match" not in out["losses"]


def test_its_gradient_reaches_the_instruction_encoder(cl_inputs):
    """The matching loss alone moves the head and the instruction's word embeddings (what it is for); with blank
    instructions, all alike, the own and the other instruction give the same logit, so it carries no signal."""
    env, batcher, eps, dists, model = _setup(cl_inputs, 4)
    tokens = torch.randint(4, 50, (4, 12))
    model.zero_grad()
    out = rollout(model, env, batcher, eps, tokens, dists, "teacher", LossWeights(il=0, ht=0, target=0, match=1.0))
    out["loss"].backward()
    assert model.match_head.weight.grad.abs().sum() > 0
    assert model.word.weight.grad[tokens.unique()].abs().sum() > 0
    blank = torch.tensor([[2, 3] + [0] * 10] * 4)  # <cls> <sep>: what an instruction-blind agent reads
    _, logits = _matching(model, env, batcher, eps, blank, dists)
    assert torch.allclose(logits[:4], logits[4:], atol=1e-6)


def test_it_trains_and_checkpoints_record_it_only_when_on(cl_inputs, tmp_path):
    """train-base --set weights.match=1 gives the model the head and logs the loss; a default checkpoint has
    neither field (the frozen benchmark's bytes), and a run with it resumes only with it."""
    quick = {"train.eval_every": 10**9, "train.eval_episodes": 1}
    plain, match = tmp_path / "plain" / "model.pt", tmp_path / "match" / "model.pt"
    train_base(cl_inputs, "tiny", plain, iterations=2, progress=False, sets=quick)
    train_base(cl_inputs, "tiny", match, iterations=3, progress=False, sets={"weights.match": 1.0, **quick})
    p, st = load_checkpoint(plain), load_checkpoint(match)
    assert "match_head" not in p["model_config"] and "match" not in p["train_config"]["weights"]
    assert st["model_config"]["match_head"] is True and st["train_config"]["weights"]["match"] == 1.0
    assert set(st["model"]) - set(p["model"]) == {"match_head.weight", "match_head.bias"}
    log = [json.loads(x) for x in match.with_suffix(".jsonl").read_text().splitlines()]
    assert len(log) == 3 and all(0.3 < r["loss/match"] < 1.5 for r in log), log  # about ln 2 = 0.69 at the start
    with pytest.raises(VlnclError, match=r"match_head: checkpoint True, expected False"):
        train_base(cl_inputs, "tiny", match, iterations=4, progress=False, sets=quick)
