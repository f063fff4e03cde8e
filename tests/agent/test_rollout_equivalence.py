"""The fast rollout computes what the straightforward one does.

``reference_rollout`` below is the algorithm as it was before the speed-up
(every agent at every step, every image token projected from its raw feature,
the history rebuilt from the graph at each step, one model call per step). The
rollout the agent uses walks the teacher's trajectory first and scores every
step at once, projects each panorama once, drops finished agents from the
batch and memoises projections during evaluation. With dropout off (eval mode)
the two must agree: losses, per-episode cross-entropies, trajectories, logits
and gradients, to float32 rounding. Sampled rollouts draw from the same
generator only when no agent finishes early, so they are compared one episode
at a time.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from vlncl.agent.env import NavEnv
from vlncl.agent.model import ModelConfig, Navigator, fast_dropout
from vlncl.agent.rollout import Batcher, history_teacher, rollout, target_cell, teacher_index
from vlncl.agent.trainer import encode_batch, instructions_of
from vlncl.data.r2r import Graphs, load_episodes
from vlncl.data.tokenizer import Tokenizer
from vlncl.features.observations import StoreObservations
from vlncl.metrics import Geodesic


def _reference_inputs(env, states, step):
    B = len(states)
    cands = [env.candidates(s) for s in states]
    C = max(1, max(len(c) for c in cands))
    H = max(len(s.visited) for s in states)
    D = env.obs.dim
    o = {k: np.zeros(shape, dt) for k, shape, dt in [
        ("views", (B, 36, D), np.float32), ("view_angles", (B, 36, 4), np.float32), ("cand_feats", (B, C, D), np.float32),
        ("cand_angles", (B, C, 5), np.float32), ("cand_mask", (B, C), bool), ("hist_feats", (B, H, D), np.float32),
        ("hist_angles", (B, H, 4), np.float32), ("hist_steps", (B, H), np.int64), ("hist_xy", (B, H, 2), np.float32),
        ("hist_mask", (B, H), bool), ("hist_adj", (B, H, H), bool), ("hist_action_mask", (B, H), bool)]}
    for b, s in enumerate(states):
        g = env.graphs[s.scan]
        feats = env.features(s)
        o["views"][b] = feats
        for i in range(36):
            h, e = (i % 12) * math.pi / 6 - s.heading, (i // 12 - 1) * math.pi / 6
            o["view_angles"][b, i] = [math.sin(h), math.cos(h), math.sin(e), math.cos(e)]
        for k, c in enumerate(cands[b]):
            o["cand_feats"][b, k] = feats[c.view_index]
            o["cand_angles"][b, k] = [math.sin(c.heading), math.cos(c.heading), math.sin(c.elevation),
                                      math.cos(c.elevation), c.distance / 3.0]
            o["cand_mask"][b, k] = True
        pos = {v: np.asarray(g.nodes[v]["position"]) for v in s.visited}
        start = np.asarray(g.nodes[s.trajectory[0]]["position"])
        for k, v in enumerate(s.visited):
            o["hist_feats"][b, k] = env.obs.features(s.scan, v).mean(0)
            o["hist_xy"][b, k] = (pos[v] - start)[:2]
            o["hist_steps"][b, k] = min(k, step)
            o["hist_mask"][b, k] = True
            o["hist_action_mask"][b, k] = v != s.viewpoint and not g.has_edge(s.viewpoint, v)
            if k:
                d = pos[v] - pos[s.visited[k - 1]]
                hh, ee = math.atan2(d[0], d[1]) - s.heading, math.atan2(d[2], math.hypot(d[0], d[1]))
                o["hist_angles"][b, k] = [math.sin(hh), math.cos(hh), math.sin(ee), math.cos(ee)]
            for j, w in enumerate(s.visited):
                o["hist_adj"][b, k, j] = g.has_edge(v, w)
    return {k: torch.from_numpy(v) for k, v in o.items()}, cands


def reference_rollout(model, env, episodes, tokens, dists, mode, generator=None):
    """Teacher / sample / greedy, one model call per step over every agent (the pre-speed-up algorithm)."""
    states = env.reset(episodes)
    text = model.encode_text(tokens)
    goals = [e["path"][-1] for e in episodes]
    il, ht, tl, logits_per_step, logps, rewards, alive = [], [], [], [], [], [], []
    B = len(states)
    ce_sum, ce_n = torch.zeros(B), torch.zeros(B)
    for step in range(env.max_actions):
        active = torch.tensor([not s.done for s in states])
        if not active.any():
            break
        obs, cands = _reference_inputs(env, states, step)
        hists = [list(s.visited) for s in states]
        out = model(text, obs)
        logits = out["logits"]
        C = obs["cand_mask"].shape[1]
        logits_per_step.append((logits, active.tolist()))
        teach = [teacher_index(s, cands[b], hists[b], dists[s.scan], goals[b]) for b, s in enumerate(states)]
        tp = torch.tensor([t if t <= len(cands[b]) else 1 + C + (t - 1 - len(cands[b])) for b, t in enumerate(teach)])
        if mode != "greedy":
            n = active.sum()
            ce = F.cross_entropy(logits, tp, reduction="none")
            ce_sum, ce_n = ce_sum + ce.detach() * active, ce_n + active
            il.append((ce * active).sum() / n)
            hte = torch.tensor([history_teacher(hists[b], dists[s.scan], goals[b]) for b, s in enumerate(states)])
            ht.append((F.cross_entropy(out["hist_scores"], hte, reduction="none") * active).sum() / n)
            cells = []
            for b, s in enumerate(states):
                g = env.graphs[s.scan]
                cells.append(target_cell(model.grid, np.asarray(g.nodes[s.trajectory[0]]["position"])[:2],
                                         np.asarray(g.nodes[goals[b]]["position"])[:2]))
            tl.append((F.cross_entropy(out["target_logits"], torch.tensor(cells), reduction="none") * active).sum() / n)
        if mode == "teacher":
            choice = tp
        elif mode == "sample":
            choice = torch.multinomial(torch.softmax(logits.detach(), -1), 1, generator=generator).squeeze(1)
            logps.append(torch.log_softmax(logits, -1).gather(1, choice[:, None]).squeeze(1))
        else:
            choice = logits.argmax(-1)
        before = [dists[s.scan](s.viewpoint, goals[b]) for b, s in enumerate(states)]
        acts = []
        for b, s in enumerate(states):
            k = int(choice[b])
            if not active[b] or k == 0:
                acts.append(None)
            elif k <= C:
                acts.append(cands[b][k - 1].viewpoint if k - 1 < len(cands[b]) else None)
            else:
                acts.append(hists[b][k - 1 - C] if k - 1 - C < len(hists[b]) else None)
        env.step(acts)
        if mode == "sample":
            rewards.append(torch.tensor([0.0 if not active[b] else (2.0 if before[b] < 3.0 else -2.0) if acts[b] is None
                                         else before[b] - dists[s.scan](s.viewpoint, goals[b]) for b, s in enumerate(states)]))
            alive.append(active.float())
    res = {"trajectories": [list(s.trajectory) for s in states], "logits": logits_per_step}
    if mode == "greedy":
        return res
    IL, HT, T = torch.stack(il).mean(), torch.stack(ht).mean(), torch.stack(tl).mean()
    res["episode_ce"] = ce_sum / ce_n.clamp(min=1)
    if mode == "sample":
        R, M = torch.stack(rewards), torch.stack(alive)
        ret, acc = torch.zeros_like(R), torch.zeros(B)
        for t in range(R.shape[0] - 1, -1, -1):
            acc = R[t] + 0.9 * acc * M[t]
            ret[t] = acc
        adv = (ret - (ret * M).sum() / M.sum()) * M
        pg = -(torch.stack(logps) * adv).sum() / M.sum()
        res["loss"] = 0.5 * (IL + pg) + 0.2 * HT + 0.2 * T
    else:
        res["loss"] = IL + 0.2 * HT + 0.2 * T
    return res


@pytest.fixture(scope="module")
def setup(tiny_data, tiny_dir, tiny_store):
    graphs = Graphs(tiny_dir)
    tok = Tokenizer.load(tiny_data / "vocab.txt")
    items = instructions_of(load_episodes(tiny_data / "R2R_train.json", graphs))[::7][:8]
    env = NavEnv(graphs, StoreObservations(tiny_store), max_actions=8)
    dists = {it["scan"]: Geodesic(graphs[it["scan"]]) for it in items}
    torch.manual_seed(3)
    model = Navigator(ModelConfig(vocab_size=len(tok), feat_dim=env.obs.dim, hidden=32, heads=4, text_layers=1,
                                  cross_layers=2)).eval()  # eval: no dropout, no feature mask
    return env, tok, items, dists, model


def _grads(model):
    return {n: p.grad.clone() for n, p in model.named_parameters() if p.grad is not None}


def _assert_same_grads(a, b):
    assert a.keys() == b.keys()
    scale = max(float(g.abs().max()) for g in a.values())
    for n in a:
        assert torch.allclose(a[n], b[n], rtol=1e-4, atol=1e-5 * scale), n


def test_teacher_forcing_matches_the_reference(setup):
    env, tok, items, dists, model = setup
    toks = encode_batch(tok, items, False, "cpu")
    model.zero_grad()
    ref = reference_rollout(model, env, items, toks, dists, "teacher")
    ref["loss"].backward()
    g_ref = _grads(model)
    model.zero_grad()
    new = rollout(model, env, Batcher(env, env.obs.dim), items, toks, dists, "teacher", collect=True)
    new["loss"].backward()
    assert new["trajectories"] == ref["trajectories"]
    assert len({len(t) for t in ref["trajectories"]}) > 1  # agents finish at different steps: padding is exercised
    assert torch.allclose(new["loss"], ref["loss"], rtol=1e-5)
    assert torch.allclose(new["episode_ce"], ref["episode_ce"], rtol=1e-5)
    _assert_same_grads(g_ref, _grads(model))
    # Per step, the collected logits of the agents still going equal the reference's at every valid action.
    assert len(new["steps"]) == len(ref["logits"])
    for (lg, keys, active), (rl, ractive) in zip(new["steps"], ref["logits"]):
        assert active == ractive
        for b in range(len(items)):
            if active[b]:
                valid = [k for k, key in enumerate(keys[b]) if key is not None]
                ref_vals = rl[b][rl[b] > torch.finfo(rl.dtype).min]
                assert torch.allclose(lg[b, valid], ref_vals, rtol=1e-4, atol=1e-5)


def test_greedy_and_memoised_evaluation_match_the_reference(setup):
    env, tok, items, dists, model = setup
    toks = encode_batch(tok, items, False, "cpu")
    with torch.no_grad():
        ref = reference_rollout(model, env, items, toks, dists, "greedy")
        new = rollout(model, env, Batcher(env, env.obs.dim), items, toks, dists, "greedy")
        memo: dict = {}
        again = rollout(model, env, Batcher(env, env.obs.dim), items, toks, dists, "greedy", memo=memo)
    assert new["trajectories"] == ref["trajectories"] == again["trajectories"]
    assert memo and all(scan in dists for scan, _ in memo)  # used, and keyed by (scan, viewpoint)


def test_sampled_rollouts_match_the_reference_one_episode_at_a_time(setup):
    env, tok, items, dists, model = setup
    for i in range(4):
        one, toks = items[i : i + 1], encode_batch(tok, items[i : i + 1], False, "cpu")
        model.zero_grad()
        ref = reference_rollout(model, env, one, toks, dists, "sample", torch.Generator().manual_seed(i))
        ref["loss"].backward()
        g_ref = _grads(model)
        model.zero_grad()
        new = rollout(model, env, Batcher(env, env.obs.dim), one, toks, dists, "sample", generator=torch.Generator().manual_seed(i))
        new["loss"].backward()
        assert new["trajectories"] == ref["trajectories"]
        assert torch.allclose(new["loss"], ref["loss"], rtol=1e-5, atol=1e-6)
        _assert_same_grads(g_ref, _grads(model))


def test_fast_dropout_is_inverted_dropout_at_rate_p():
    torch.manual_seed(0)
    x = torch.ones(200_000)
    for p in (0.1, 0.3):
        y = fast_dropout(x, p, True)
        dropped = float((y == 0).float().mean())
        assert abs(dropped - p) < 0.005, (p, dropped)
        assert abs(float(y.mean()) - 1.0) < 0.01  # expectation kept
        assert torch.allclose(y[y != 0], torch.full_like(y[y != 0], 65536 / (65536 - round(p * 65536))))
    assert fast_dropout(x, 0.1, False) is x
    a, b = fast_dropout(x, 0.5, True), fast_dropout(x, 0.5, True)
    assert not torch.equal(a, b)  # fresh masks per call
    torch.manual_seed(1)
    c = fast_dropout(x, 0.5, True)
    torch.manual_seed(1)
    assert torch.equal(c, fast_dropout(x, 0.5, True))  # from torch's seeded generator: resumable runs stay exact
