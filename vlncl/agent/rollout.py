"""Rollouts: turning environment states into model inputs, and the IL / RL / HT / T losses.

One rollout runs a batch of episodes for at most ``max_actions`` decisions.
At each step the agent's tokens are rebuilt from the environment (the current
panorama, its candidates, and one history token per visited node), the model
scores stop / candidates / visited nodes, and an action is taken:

* ``mode="teacher"`` (IL, teacher forcing): the agent follows the teacher;
* ``mode="sample"`` (RL, student forcing): the agent samples from its policy;
* ``mode="greedy"`` (evaluation): the agent takes its best action.

The teacher at a node is the action that leads to the goal fastest: stop at
the goal, else the candidate or visited node with the smallest geodesic
distance to the goal. Losses (TD-STP, Zhao et al. 2022; our choices where the
paper is silent are marked):

* IL: cross-entropy to the teacher along the teacher-forced trajectory;
* RL: cross-entropy to the teacher along the sampled trajectory, plus
  REINFORCE on the sampled actions with reward = progress (reduction of the
  geodesic distance to the goal) and +/-2 for a correct / wrong stop, with a
  batch-mean baseline (our choice of reward scale);
* HT, the history teacher: cross-entropy over the visited nodes toward the
  visited node nearest the goal (our reading of "history teacher": it teaches
  which node of the history to return to);
* T, the target loss: cross-entropy of the 5 x 5 target grid toward the cell
  nearest the goal's position relative to the start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F

from ..metrics import Geodesic
from .env import N_HEADINGS, AgentState, NavEnv

ANGLE = math.pi / 6


@dataclass
class LossWeights:
    """L = il * IL + rl * RL + ht * HT + target * T."""

    il: float = 1.0
    rl: float = 0.5
    ht: float = 0.2
    target: float = 0.2


def _view_angles(heading: float) -> np.ndarray:
    """(36, 4) sin/cos of each view's heading relative to the agent, and of its elevation."""
    idx = np.arange(36)
    h = (idx % N_HEADINGS) * ANGLE - heading
    e = (idx // N_HEADINGS - 1) * ANGLE
    return np.stack([np.sin(h), np.cos(h), np.sin(e), np.cos(e)], axis=1).astype(np.float32)


class Batcher:
    """Builds padded model inputs from environment states (features come from the env's observation provider)."""

    def __init__(self, env: NavEnv, feat_dim: int, device: str = "cpu"):
        self.env, self.D, self.device = env, feat_dim, device
        self._pano_mean: dict[tuple[str, str], np.ndarray] = {}

    def pano_mean(self, scan: str, vp: str) -> np.ndarray:
        k = (scan, vp)
        if k not in self._pano_mean:
            self._pano_mean[k] = self.env.obs.features(scan, vp).mean(0)
        return self._pano_mean[k]

    def build(self, states: list[AgentState], steps: int):
        """Returns (obs tensors, per-agent candidate lists, per-agent history node lists)."""
        B = len(states)
        cands = [self.env.candidates(s) for s in states]
        C = max(1, max(len(c) for c in cands))
        H = max(len(s.visited) for s in states)
        D = self.D
        views = np.zeros((B, 36, D), np.float32)
        vang = np.zeros((B, 36, 4), np.float32)
        cf = np.zeros((B, C, D), np.float32)
        ca = np.zeros((B, C, 5), np.float32)
        cm = np.zeros((B, C), bool)
        hf = np.zeros((B, H, D), np.float32)
        ha = np.zeros((B, H, 4), np.float32)
        hs = np.zeros((B, H), np.int64)
        hxy = np.zeros((B, H, 2), np.float32)
        hm = np.zeros((B, H), bool)
        hadj = np.zeros((B, H, H), bool)
        ham = np.zeros((B, H), bool)
        for b, s in enumerate(states):
            g = self.env.graphs[s.scan]
            feats = self.env.features(s)
            views[b] = feats
            vang[b] = _view_angles(s.heading)
            for k, c in enumerate(cands[b]):
                cf[b, k] = feats[c.view_index]
                ca[b, k] = [math.sin(c.heading), math.cos(c.heading), math.sin(c.elevation), math.cos(c.elevation), c.distance / 3.0]
                cm[b, k] = True
            start = np.asarray(g.nodes[s.trajectory[0]]["position"])
            pos = {v: np.asarray(g.nodes[v]["position"]) for v in s.visited}
            for k, v in enumerate(s.visited):
                hf[b, k] = self.pano_mean(s.scan, v)
                hxy[b, k] = (pos[v] - start)[:2]
                hs[b, k] = min(k, steps)
                hm[b, k] = True
                ham[b, k] = v != s.viewpoint and not g.has_edge(s.viewpoint, v)  # neighbours are candidates already
                if k:
                    prev = s.visited[k - 1]
                    d = pos[v] - pos[prev]
                    hh = math.atan2(d[0], d[1]) - s.heading
                    ee = math.atan2(d[2], math.hypot(d[0], d[1]))
                    ha[b, k] = [math.sin(hh), math.cos(hh), math.sin(ee), math.cos(ee)]
                for j, w in enumerate(s.visited):
                    if g.has_edge(v, w):
                        hadj[b, k, j] = True
        t = lambda a: torch.from_numpy(a).to(self.device)  # noqa: E731
        obs = {"views": t(views), "view_angles": t(vang), "cand_feats": t(cf), "cand_angles": t(ca), "cand_mask": t(cm),
               "hist_feats": t(hf), "hist_angles": t(ha), "hist_steps": t(hs), "hist_xy": t(hxy), "hist_mask": t(hm),
               "hist_adj": t(hadj), "hist_action_mask": t(ham)}
        return obs, cands, [list(s.visited) for s in states]


def teacher_index(state: AgentState, cands, hist, dist: Geodesic, goal: str) -> int:
    """Index into [stop, candidates..., history...] of the teacher's action."""
    if state.viewpoint == goal:
        return 0
    options = [(dist(c.viewpoint, goal), 1 + k) for k, c in enumerate(cands)]
    g = state.seen_graph
    for k, v in enumerate(hist):
        if v != state.viewpoint and not any(c.viewpoint == v for c in cands) and v in g:
            options.append((dist(v, goal), 1 + len(cands) + k))
    return min(options)[1] if options else 0


def history_teacher(hist, dist: Geodesic, goal: str) -> int:
    """Index (within the history part) of the visited node nearest the goal."""
    return int(np.argmin([dist(v, goal) for v in hist]))


def to_start_frame(d: np.ndarray, heading: float) -> np.ndarray:
    """World offsets (..., 2) -> (x right, y forward) of a heading (clockwise from +y, Matterport's convention)."""
    c, s = math.cos(heading), math.sin(heading)
    x, y = d[..., 0], d[..., 1]
    return np.stack([x * c - y * s, x * s + y * c], axis=-1).astype(np.float32)


def target_cell(model_grid: torch.Tensor, start_xy: np.ndarray, goal_xy: np.ndarray, heading: float | None = None) -> int:
    """The grid cell nearest the goal relative to the start (in the start heading's frame when ``heading`` is given)."""
    d = np.asarray(goal_xy - start_xy, dtype=np.float32)
    if heading is not None:
        d = to_start_frame(d, heading)
    rel = torch.tensor(d, dtype=model_grid.dtype)
    return int(torch.argmin(((model_grid - rel) ** 2).sum(-1)))


def action_keys(cands, hists, obs, C: int) -> list[list[str | None]]:
    """Per agent, what each position of the padded action space means: ``STOP``, a viewpoint id, or None (invalid)."""
    H = obs["hist_mask"].shape[1]
    ok = (obs["hist_mask"] & obs["hist_action_mask"]).tolist()
    out = []
    for b in range(len(cands)):
        row = [STOP] + [c.viewpoint for c in cands[b]] + [None] * (C - len(cands[b]))
        row += [hists[b][k] if k < len(hists[b]) and ok[b][k] else None for k in range(H)]
        out.append(row)
    return out


STOP = "STOP"


def rollout(model, env: NavEnv, batcher: Batcher, episodes: list[dict], tokens: torch.Tensor, dists: dict,
            mode: str, weights: LossWeights | None = None, generator: torch.Generator | None = None,
            collect: bool = False) -> dict:
    """Run one batch; returns trajectories and (for teacher/sample modes) the losses.

    Args:
        tokens: (B, L) instruction ids.
        dists: scan -> :class:`Geodesic`.
        mode: ``teacher``, ``sample`` or ``greedy``.
        collect: also return ``steps``: per decision, ``(logits, action keys, active)``
            (see :func:`action_keys`), for strategies that distil or score actions.

    Teacher and sample modes also return ``episode_ce`` (B,): each episode's mean
    cross-entropy to the teacher over its steps (its action perplexity is the exp).
    """
    states = env.reset(episodes)
    text = model.encode_text(tokens)
    fmask = model.feature_mask(len(states), generator)
    # Start headings, when the model reads positions in the start frame (ModelConfig.frame).
    start_frame = [float(e["heading"]) for e in episodes] if getattr(model.cfg, "frame", "world") == "start" else None
    goals = [e["path"][-1] for e in episodes]
    il, ht, tl, logps, rewards, alive_mask, steps = [], [], [], [], [], [], []
    B = len(states)
    ce_sum, ce_n = torch.zeros(B), torch.zeros(B)
    for step in range(env.max_actions):
        active = [not s.done for s in states]
        if not any(active):
            break
        obs, cands, hists = batcher.build(states, step)
        if fmask is not None:
            obs["feat_mask"] = fmask
        if start_frame:
            obs["hist_xy"] = torch.from_numpy(np.stack([to_start_frame(obs["hist_xy"][b].numpy(), start_frame[b])
                                                        for b in range(len(states))]))
        out = model(text, obs)
        logits = out["logits"]  # (B, 1 + C + H)
        if torch.isnan(logits).any():
            raise FloatingPointError("nan in the action logits")
        C = obs["cand_mask"].shape[1]
        teach = [teacher_index(s, cands[b], hists[b], dists[s.scan], goals[b]) for b, s in enumerate(states)]
        # Map the teacher's candidate index into the padded layout.
        teach_padded = torch.tensor([t if t <= len(cands[b]) else 1 + C + (t - 1 - len(cands[b])) for b, t in enumerate(teach)])
        act_mask = torch.tensor(active)
        if collect:
            steps.append((logits, action_keys(cands, hists, obs, C), list(active)))
        if mode != "greedy":
            ce = F.cross_entropy(logits, teach_padded, reduction="none")
            ce_sum = ce_sum + ce.detach() * act_mask
            ce_n = ce_n + act_mask
            il.append((ce * act_mask).sum() / max(1, act_mask.sum()))
            ht_t = torch.tensor([history_teacher(hists[b], dists[s.scan], goals[b]) for b, s in enumerate(states)])
            hce = F.cross_entropy(out["hist_scores"], ht_t, reduction="none")
            ht.append((hce * act_mask).sum() / max(1, act_mask.sum()))
            grid = model.grid
            tgt = []
            for b, s in enumerate(states):
                gph = env.graphs[s.scan]
                tgt.append(target_cell(grid, np.asarray(gph.nodes[s.trajectory[0]]["position"])[:2],
                                       np.asarray(gph.nodes[goals[b]]["position"])[:2],
                                       heading=start_frame[b] if start_frame else None))
            tce = F.cross_entropy(out["target_logits"], torch.tensor(tgt), reduction="none")
            tl.append((tce * act_mask).sum() / max(1, act_mask.sum()))
        if mode == "teacher":
            choice = teach_padded
        elif mode == "sample":
            probs = torch.softmax(logits.detach(), dim=-1)
            choice = torch.multinomial(probs, 1, generator=generator).squeeze(1)
            logps.append(torch.log_softmax(logits, -1).gather(1, choice[:, None]).squeeze(1))
        else:
            choice = logits.argmax(-1)
        # Distances before the move, for the progress reward (sampled rollouts only).
        before = [dists[s.scan](s.viewpoint, goals[b]) for b, s in enumerate(states)] if mode == "sample" else []
        actions = []
        for b, s in enumerate(states):
            k = int(choice[b])
            if not active[b]:
                actions.append(None)
            elif k == 0:
                actions.append(None)
            elif k <= C:
                actions.append(cands[b][k - 1].viewpoint if k - 1 < len(cands[b]) else None)
            else:
                hk = k - 1 - C
                actions.append(hists[b][hk] if hk < len(hists[b]) else None)
        env.step(actions)
        if mode == "sample":
            r = []
            for b, s in enumerate(states):
                if not active[b]:
                    r.append(0.0)
                elif actions[b] is None:
                    r.append(2.0 if before[b] < 3.0 else -2.0)
                else:
                    r.append(before[b] - dists[s.scan](s.viewpoint, goals[b]))
            rewards.append(torch.tensor(r))
            alive_mask.append(act_mask.float())
    for s in states:
        s.done = True
    result = {"trajectories": [list(s.trajectory) for s in states], "states": states}
    if collect:
        result["steps"] = steps
    if mode == "greedy":
        return result
    result["episode_ce"] = ce_sum / ce_n.clamp(min=1)
    w = weights or LossWeights()
    IL = torch.stack(il).mean() if il else torch.zeros(())
    HT = torch.stack(ht).mean() if ht else torch.zeros(())
    T = torch.stack(tl).mean() if tl else torch.zeros(())
    if mode == "sample" and logps:
        R = torch.stack(rewards)  # (T, B)
        M = torch.stack(alive_mask)
        returns = torch.zeros_like(R)
        acc = torch.zeros(B)
        for t in range(R.shape[0] - 1, -1, -1):
            acc = R[t] + 0.9 * acc * M[t]
            returns[t] = acc
        adv = (returns - (returns * M).sum() / M.sum().clamp(min=1)) * M
        pg = -(torch.stack(logps) * adv).sum() / M.sum().clamp(min=1)
        result["losses"] = {"rl": IL + pg, "ht": HT, "target": T}
        result["loss"] = w.rl * (IL + pg) + w.ht * HT + w.target * T
    else:
        result["losses"] = {"il": IL, "ht": HT, "target": T}
        result["loss"] = w.il * IL + w.ht * HT + w.target * T
    return result
