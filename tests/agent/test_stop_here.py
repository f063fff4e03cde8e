"""model.stop_here: the stop is also scored as the current node, the way a candidate is; off by default."""

from __future__ import annotations

import pytest
import torch

from vlncl.agent.model import ModelConfig, Navigator
from vlncl.agent.pipeline import build_env, train_base
from vlncl.agent.rollout import Batcher, _Rollout, rollout
from vlncl.agent.trainer import load_checkpoint
from vlncl.data.r2r import load_episodes
from vlncl.errors import VlnclError
from vlncl.metrics import Geodesic


def _model(env, stop_here: bool) -> Navigator:
    torch.manual_seed(0)
    return Navigator(ModelConfig(vocab_size=50, feat_dim=env.obs.dim, hidden=32, heads=4, text_layers=1,
                                 cross_layers=1, stop_here=stop_here)).eval()


def test_the_current_slot_is_here_also_after_a_jump_back(cl_inputs):
    """hist_here names the current viewpoint's history slot, which after a jump back is not the last one."""
    env = build_env(cl_inputs)
    batcher = Batcher(env, env.obs.dim)
    eps = load_episodes(cl_inputs.data / "R2R_train.json", env.graphs)[:16]
    dists = {e["scan"]: Geodesic(env.graphs[e["scan"]]) for e in eps}
    seen = []
    collate = batcher.collate

    def spy(decs, attributes=False, here=False):
        out = collate(decs, attributes, here)
        seen.append((decs, out["hist_here"]))
        return out

    batcher.collate = spy
    with torch.no_grad():
        rollout(_model(env, True), env, batcher, eps, torch.randint(4, 50, (len(eps), 12)), dists, "sample",
                generator=torch.Generator().manual_seed(0))
    pairs = [(d, int(k)) for decs, here in seen for d, k in zip(decs, here)]
    assert all(d.hist[k] == d.viewpoint for d, k in pairs)
    assert any(k != len(d.hist) - 1 for d, k in pairs)  # some agent went back to a node it had visited


def test_the_stop_reads_the_current_node_and_nothing_else_changes(cl_inputs):
    """With stop_here, moving ``hist_here`` to another visited node changes the stop logit only; without, nothing."""
    env = build_env(cl_inputs)
    batcher = Batcher(env, env.obs.dim)
    eps = load_episodes(cl_inputs.data / "R2R_train.json", env.graphs)[:4]
    dists = {e["scan"]: Geodesic(env.graphs[e["scan"]]) for e in eps}
    tokens = torch.randint(4, 50, (len(eps), 12))
    for on in (True, False):
        model = _model(env, on)
        states = env.reset(eps)
        text = model.encode_text(tokens)
        run = _Rollout(model, batcher, states, text, None, [None] * len(eps), [e["path"][-1] for e in eps], dists,
                       False, None)
        run.forward(run.decisions(0))  # step 0's panoramas become history records
        env.step([env.candidates(s)[0].viewpoint for s in states])  # two visited nodes each, the second is here
        decs = run.decisions(1)
        calls = []
        decide = model.decide

        def spy(text, p):
            calls.append(p)
            return decide(text, p)

        model.decide = spy
        with torch.no_grad():
            out, C, H = run.forward(decs)
            p = calls[-1]
            assert H == 2 and ("hist_here" in p) is on
            assert batcher.collate(decs, here=True)["hist_here"].tolist() == [1] * len(decs)
            moved = decide(text, {**p, "hist_here": torch.zeros(len(decs), dtype=torch.long)})  # the start instead
        stop, other = out["logits"][:, 0], out["logits"][:, 1:]
        assert (not torch.allclose(stop, moved["logits"][:, 0])) if on else torch.equal(stop, moved["logits"][:, 0])
        assert torch.equal(other, moved["logits"][:, 1:])


def test_the_stop_gradient_reaches_the_action_head(cl_inputs):
    """Only with stop_here does the stop logit depend on the head that scores candidates."""
    env = build_env(cl_inputs)
    batcher = Batcher(env, env.obs.dim)
    eps = load_episodes(cl_inputs.data / "R2R_train.json", env.graphs)[:4]
    dists = {e["scan"]: Geodesic(env.graphs[e["scan"]]) for e in eps}
    grads = {}
    for on in (True, False):
        model = _model(env, on)
        out = rollout(model, env, batcher, eps, torch.randint(4, 50, (len(eps), 12)), dists, "greedy", collect=True)
        stops = torch.cat([lg[:, 0] for lg, _, _ in out["steps"]])
        stops[stops > torch.finfo(stops.dtype).min].sum().backward()  # finished agents' rows are a constant
        grads[on] = model.act_head[-1].weight.grad
    assert (grads[False] is None or grads[False].abs().sum() == 0) and grads[True].abs().sum() > 0


def test_checkpoints_record_it_only_when_on(cl_inputs, tmp_path):
    """A default checkpoint has no stop_here field (the frozen benchmark's bytes); one with it resumes only with it."""
    quick = {"train.eval_every": 10**9, "train.eval_episodes": 1}
    plain, here = tmp_path / "plain" / "model.pt", tmp_path / "here" / "model.pt"
    train_base(cl_inputs, "tiny", plain, iterations=2, progress=False, sets=quick)
    train_base(cl_inputs, "tiny", here, iterations=2, progress=False, sets={"model.stop_here": True, **quick})
    assert "stop_here" not in load_checkpoint(plain)["model_config"]
    st = load_checkpoint(here)
    assert st["model_config"]["stop_here"] is True
    assert set(st["model"]) == set(load_checkpoint(plain)["model"])  # no weights of its own
    with pytest.raises(VlnclError, match=r"stop_here: checkpoint True, expected False"):
        train_base(cl_inputs, "tiny", here, iterations=3, progress=False, sets=quick)
