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
  nearest the goal's position relative to the start;
* P, the progress monitor (optional; the Self-Monitoring agent, Ma et al. 2019):
  the squared error of the global token's estimate of the progress made,
  1 - d(here, goal) / d(start, goal) in geodesic metres, at every
  teacher-forced step;
* M, instruction-trajectory matching (optional; the matching task of AuxRN,
  Zhu et al. 2020, and HAMT's ITM, Chen et al. 2021): at the last decision of
  the teacher-forced path, the global token's logit that the instruction is
  the walked path's, as a binary cross-entropy against the same decision read
  with another episode's instruction (the next agent of the batch whose goal
  is in another house or at least 3 m away);
* S, the counterfactual stop (optional; our choice): at the same decision, read
  with that other instruction, -log(1 - p(stop)): here is the goal of the
  episode's own instruction, not of another path's, so the stop must come from
  the instruction and not from the place alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F

from ..errors import VlnclError
from ..metrics import Geodesic
from .env import N_HEADINGS, AgentState, NavEnv

ANGLE = math.pi / 6


@dataclass
class LossWeights:
    """L = il * IL + rl * RL + ht * HT + target * T (+ attr * A, the candidate-attribute auxiliary loss,
    + goal * G, the goal-attribute auxiliary loss, + progress * P, the progress monitor, + match * M,
    instruction-trajectory matching, + stop_contrast * S, the counterfactual stop)."""

    il: float = 1.0
    rl: float = 0.5
    ht: float = 0.2
    target: float = 0.2
    attr: float = 0.0  # > 0: predict what each candidate's viewpoint shows (vlncl.agent.attributes)
    # > 0: predict, from the global token at every step, what the goal's viewpoint shows, with the same head as
    # the candidates' (so the global token and the candidate tokens meet in one attribute space). Only the
    # instruction says where the goal is: the instruction-blind agent can learn no more than the prior.
    goal: float = 0.0
    # > 0: the progress monitor (Ma et al. 2019): from the global token at every teacher-forced step, estimate
    # 1 - d(here, goal) / d(start, goal). The instruction says how long the way is; the instruction-blind agent
    # knows only how far it has come.
    progress: float = 0.0
    # > 0: instruction-trajectory matching (AuxRN's matching task, HAMT's ITM): at the teacher's last decision,
    # tell the episode's own instruction from another path's. Blank instructions are all alike, so the
    # instruction-blind agent gets no signal from it.
    match: float = 0.0
    # > 0: the counterfactual stop: at the teacher's last decision (the goal, where IL teaches the stop), read with
    # another path's instruction, -log(1 - p(stop)). An instruction-blind agent reads the same blank either way, so
    # for it this only contradicts IL: its baseline is trained without it, as word dropout has no words to drop there.
    stop_contrast: float = 0.0


@dataclass
class Decision:
    """One agent at one step: what the model reads there, and (when training) the teachers' answers."""

    agent: int  # row in the rollout's batch
    scan: str
    viewpoint: str
    step: int
    record: int  # this decision's number within the rollout; its panorama's history token is row ``record``
    feats: np.ndarray  # (36, D) view features of the current viewpoint
    heading: float
    cands: list  # list[Candidate]
    hist: list[str]  # visited nodes, in order of first visit (the current one included)
    hist_rec: list[int]  # per visited node, the record whose panorama gives its history token
    hist_angles: np.ndarray  # (H, 4)
    hist_xy: np.ndarray  # (H, 2), in the model's frame
    hist_adj: np.ndarray  # (H, H) bool
    hist_action: np.ndarray  # (H,) bool: a visited node that is a jump target (not here, not a candidate)
    teacher: int = 0  # index into [stop, candidates..., history...]
    hist_teacher: int = 0  # index into the history

    def action(self, k: int) -> str | None:
        """The viewpoint that an unpadded action index means (``None`` = stop)."""
        if k == 0:
            return None
        if k <= len(self.cands):
            return self.cands[k - 1].viewpoint
        return self.hist[k - 1 - len(self.cands)]

    def padded_action(self, k: int, C: int) -> str | None:
        """The viewpoint that index ``k`` of the padded layout [stop, C candidates, history] means (None: stop or padding)."""
        if k == 0:
            return None
        if k <= C:
            return self.cands[k - 1].viewpoint if k - 1 < len(self.cands) else None
        return self.hist[k - 1 - C] if k - 1 - C < len(self.hist) else None

    def keys(self, C: int, H: int) -> list[str | None]:
        """What each position of a padded action space of C candidates and H history slots means."""
        row = [STOP] + [c.viewpoint for c in self.cands] + [None] * (C - len(self.cands))
        return row + [self.hist[k] if k < len(self.hist) and self.hist_action[k] else None for k in range(H)]


class _Track:
    """Per agent and rollout: the visited nodes' positions and adjacency, grown as the agent visits more."""

    def __init__(self, n_max: int):
        self.adj = np.zeros((n_max, n_max), bool)
        self.pos: list[np.ndarray] = []


class Batcher:
    """Builds the model's per-step inputs from environment states (features come from the env's observation provider).

    :meth:`decision` gathers one agent's step; :meth:`collate` pads a list of them into arrays.
    The visited graph's adjacency and positions grow incrementally per agent (:class:`_Track`),
    rather than being rebuilt from the graph at every step.
    """

    def __init__(self, env: NavEnv, feat_dim: int, device: str = "cpu", attributes: dict | None = None):
        self.env, self.D, self.device = env, feat_dim, torch.device(device)
        self._pos: dict[tuple[str, str], np.ndarray] = {}
        # (scan, viewpoint) -> multi-hot targets of the candidate-attribute loss (vlncl.agent.attributes), or None.
        self.attributes = attributes

    def position(self, scan: str, vp: str) -> np.ndarray:
        k = (scan, vp)
        p = self._pos.get(k)
        if p is None:
            p = self._pos[k] = np.asarray(self.env.graphs[scan].nodes[vp]["position"], dtype=np.float64)
        return p

    def decision(self, b: int, st: AgentState, step: int, record: int, pano_of: dict, track: _Track,
                 frame: float | None, teach: tuple | None) -> Decision:
        """Agent ``b``'s inputs at ``step``; ``teach`` = (geodesic, goal) also computes the teachers' answers."""
        g = self.env.graphs[st.scan]
        pano_of.setdefault((b, st.viewpoint), record)
        cands = self.env.candidates(st)
        vis = st.visited
        n, k0 = len(vis), len(track.pos)
        for k in range(k0, n):
            track.pos.append(self.position(st.scan, vis[k]))
            for j in range(k):
                if g.has_edge(vis[k], vis[j]):
                    track.adj[k, j] = track.adj[j, k] = True
        P = np.stack(track.pos)
        xy = (P - self.position(st.scan, st.trajectory[0]))[:, :2].astype(np.float32)
        if frame is not None:
            xy = to_start_frame(xy, frame)
        ha = np.zeros((n, 4), np.float32)
        if n > 1:
            d = P[1:] - P[:-1]
            hh = np.arctan2(d[:, 0], d[:, 1]) - st.heading
            ee = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
            ha[1:] = np.stack([np.sin(hh), np.cos(hh), np.sin(ee), np.cos(ee)], axis=1)
        near = {c.viewpoint for c in cands}
        ham = np.array([v != st.viewpoint and v not in near for v in vis], bool)  # neighbours are candidates already
        dec = Decision(b, st.scan, st.viewpoint, step, record, self.env.features(st), st.heading, cands, list(vis),
                       [pano_of[(b, v)] for v in vis], ha, xy, track.adj[:n, :n].copy(), ham)
        if teach is not None:
            dist, goal = teach
            dec.teacher = teacher_index(st, cands, dec.hist, dist, goal)
            dec.hist_teacher = history_teacher(dec.hist, dist, goal)
        return dec

    def collate(self, decs: list[Decision], attributes: bool = False, here: bool = False) -> dict:
        """Pad decisions into arrays (numpy): the candidates as view indices, the history as record indices (-1 = padding);
        with ``attributes``, also ``cand_attr`` (N, C, A), the candidates' targets of the candidate-attribute loss; with
        ``here``, also ``hist_here`` (N,), each decision's current history slot (``ModelConfig.stop_here``)."""
        N = len(decs)
        C = max(1, max(len(d.cands) for d in decs))
        H = max(len(d.hist) for d in decs)
        cv = np.zeros((N, C), np.int64)
        ca = np.zeros((N, C, 5), np.float32)
        cm = np.zeros((N, C), bool)
        hr = np.full((N, H), -1, np.int64)
        ha = np.zeros((N, H, 4), np.float32)
        hs = np.zeros((N, H), np.int64)
        hxy = np.zeros((N, H, 2), np.float32)
        hm = np.zeros((N, H), bool)
        hadj = np.zeros((N, H, H), bool)
        ham = np.zeros((N, H), bool)
        for i, d in enumerate(decs):
            for k, c in enumerate(d.cands):
                cv[i, k] = c.view_index
                ca[i, k] = [math.sin(c.heading), math.cos(c.heading), math.sin(c.elevation), math.cos(c.elevation), c.distance / 3.0]
            cm[i, : len(d.cands)] = True
            n = len(d.hist)
            hr[i, :n] = d.hist_rec
            ha[i, :n] = d.hist_angles
            hs[i, :n] = np.minimum(np.arange(n), d.step)
            hxy[i, :n] = d.hist_xy
            hm[i, :n] = True
            hadj[i, :n, :n] = d.hist_adj
            ham[i, :n] = d.hist_action
        heading = np.array([d.heading for d in decs], np.float64)
        idx = np.arange(36)
        vh = (idx % N_HEADINGS) * ANGLE - heading[:, None]  # (N, 36)
        ve = np.broadcast_to((idx // N_HEADINGS - 1) * ANGLE, vh.shape)
        vang = np.stack([np.sin(vh), np.cos(vh), np.sin(ve), np.cos(ve)], axis=-1).astype(np.float32)
        out = {"view_angles": vang, "cand_view": cv, "cand_angles": ca,
               "cand_mask": cm, "hist_rec": hr, "hist_angles": ha, "hist_steps": hs, "hist_xy": hxy, "hist_mask": hm,
               "hist_adj": hadj, "hist_action_mask": ham, "rows": np.array([d.agent for d in decs], np.int64)}
        if here:
            out["hist_here"] = np.array([d.hist.index(d.viewpoint) for d in decs], np.int64)
        if attributes:
            A = len(next(iter(self.attributes.values())))
            cat = np.zeros((N, C, A), np.float32)
            for i, d in enumerate(decs):
                for k, c in enumerate(d.cands):
                    cat[i, k] = self.attribute_target(d.scan, c.viewpoint)
            out["cand_attr"] = cat
        return out

    def attribute_target(self, scan: str, viewpoint: str) -> np.ndarray:
        """The multi-hot attributes of what a viewpoint shows (the targets of the attribute losses)."""
        t = self.attributes.get((scan, viewpoint))
        if t is None:
            raise VlnclError(f"no attribute targets for viewpoint {viewpoint!r} of scan {scan!r}")
        return t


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


STOP = "STOP"


class _Rollout:
    """The model side of one rollout: the instruction encoded once, the panoramas projected once, the losses."""

    def __init__(self, model, batcher: Batcher, states, text, fmask, frames, goals, dists, teach: bool, memo: dict | None,
                 attributes: bool = False, goal: bool = False, progress: bool = False):
        self.model, self.batcher, self.states, self.text, self.fmask = model, batcher, states, text, fmask
        self.attributes = attributes  # score the candidate-attribute loss
        self.goal = goal  # score the goal-attribute loss
        self.progress = progress  # score the progress monitor
        self.memo = memo if fmask is None else None
        self.frames, self.goals, self.dists, self.teach = frames, goals, dists, teach
        self.B = len(states)
        n_max = batcher.env.max_actions + 2
        self.tracks = [_Track(n_max) for _ in states]
        self.pano_of: dict[tuple[int, str], int] = {}
        self.panos: list[torch.Tensor] = []  # per forward call, the (N, h) panorama tokens of its decisions
        self.records = 0
        self.dev = batcher.device

    def decisions(self, step: int) -> list[Decision]:
        """The step's decisions of every agent that is still going."""
        out = []
        for b, s in enumerate(self.states):
            if s.done:
                continue
            teach = (self.dists[s.scan], self.goals[b]) if self.teach else None
            out.append(self.batcher.decision(b, s, step, self.records, self.pano_of, self.tracks[b], self.frames[b], teach))
            self.records += 1
        return out

    def forward(self, decs: list[Decision], text_rows: list[int] | None = None) -> tuple[dict, int, int]:
        """Score a list of decisions in one call of the model; returns (outputs, C, H).

        ``text_rows``: per decision, whose instruction it reads (default: its own agent's). A call with them
        reads decisions already scored, so it adds no panorama tokens and no teachers' targets.
        """
        a = self.batcher.collate(decs, self.attributes and text_rows is None, self.model.cfg.stop_here)
        t = lambda x: torch.from_numpy(x).to(self.dev)  # noqa: E731
        rows = t(a["rows"])
        m = self.model
        view_img, pano_now = self.images(decs, rows)
        if text_rows is None:
            self.panos.append(pano_now)
        h = view_img.shape[-1]
        pano = torch.cat(self.panos + [view_img.new_zeros(1, h)])  # the last row pads
        hr = t(a["hist_rec"])
        hr = torch.where(hr < 0, pano.shape[0] - 1, hr)
        hist_img = pano.index_select(0, hr.reshape(-1)).view(*hr.shape, h)  # index_select: a deterministic backward
        cv = t(a["cand_view"])
        cand_img = view_img.gather(1, cv[..., None].expand(-1, -1, h))
        read = a["rows"] if text_rows is None else np.asarray(text_rows, dtype=a["rows"].dtype)
        same = len(decs) == self.B and bool((read == np.arange(self.B)).all())
        parts = {"rows": None if same else t(read), "view_img": view_img, "cand_img": cand_img, "hist_img": hist_img,
                 **{k: t(a[k]) for k in ("view_angles", "cand_angles", "cand_mask", "hist_angles", "hist_steps", "hist_xy",
                                         "hist_mask", "hist_adj", "hist_action_mask")},
                 **({"hist_here": t(a["hist_here"])} if "hist_here" in a else {}),
                 **({"goal_attr": True} if self.goal and text_rows is None else {})}
        out = m.decide(self.text, parts)
        if torch.isnan(out["logits"]).any():
            raise FloatingPointError("nan in the action logits")
        if text_rows is not None:
            return out, a["cand_mask"].shape[1], a["hist_mask"].shape[1]
        if "cand_attr" in a:
            out["cand_attr"], out["cand_mask"] = t(a["cand_attr"]), parts["cand_mask"]
        if self.goal:
            out["goal_attr"] = t(np.stack([self.batcher.attribute_target(d.scan, self.goals[d.agent]) for d in decs]))
        if self.progress:
            out["progress_target"] = t(np.array([self.progress_target(d) for d in decs], np.float32))
        return out, a["cand_mask"].shape[1], a["hist_mask"].shape[1]

    def images(self, decs: list[Decision], rows: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(N, 36, h) view tokens and (N, h) panorama tokens of the decisions' viewpoints.

        Each panorama's 36 views go through the image projection once per decision; the history
        token is the projection of the panorama's mean feature, which (the projection being affine)
        is the mean of the views' projections. With a memo (evaluation: no feature mask, fixed
        weights), each viewpoint is projected once per evaluation.
        """
        m, dev = self.model, self.dev
        if self.memo is None:
            fm = None if self.fmask is None else self.fmask[rows]
            lin = m.project(torch.from_numpy(np.stack([d.feats for d in decs])).to(dev), fm)
            return m.image_tokens(lin), m.image_tokens(lin.mean(1))
        keys = [(d.scan, d.viewpoint) for d in decs]
        new = {k: d.feats for k, d in zip(keys, decs) if k not in self.memo}
        if new:
            lin = m.project(torch.from_numpy(np.stack(list(new.values()))).to(dev))
            views, panos = m.image_tokens(lin), m.image_tokens(lin.mean(1))
            for i, k in enumerate(new):
                self.memo[k] = (views[i], panos[i])
        return torch.stack([self.memo[k][0] for k in keys]), torch.stack([self.memo[k][1] for k in keys])

    def progress_target(self, d: Decision) -> float:
        """1 - d(here, goal) / d(start, goal): 0 at the start, 1 at the goal (negative further away than the start)."""
        dist, goal = self.dists[d.scan], self.goals[d.agent]
        whole = dist(self.states[d.agent].trajectory[0], goal)
        return 1.0 - dist(d.viewpoint, goal) / whole if whole > 0 else 1.0

    def contrast(self, decs: list[Decision]) -> tuple[list[Decision], list[Decision], list[int]]:
        """Each agent's last teacher-forced decision where the teacher stops (its goal), and the pairs of such a
        decision with another episode's instruction: the next agent of the batch, in order, whose goal is in another
        house or at least 3 m from this one (none when no agent qualifies; an agent on the same path never does)."""
        last: dict[int, Decision] = {}
        for d in decs:  # in step order: the last one kept is the agent's last decision
            last[d.agent] = d
        finals = [last[b] for b in sorted(last) if last[b].teacher == 0]  # the teacher stops there: the goal
        neg_decs, neg_rows = [], []
        for i, d in enumerate(finals):
            for k in range(1, len(finals)):
                other = finals[(i + k) % len(finals)].agent
                if self.states[other].scan != d.scan or self.dists[d.scan](d.viewpoint, self.goals[other]) >= 3.0:
                    neg_decs.append(d)
                    neg_rows.append(other)
                    break
        return finals, neg_decs, neg_rows

    def match_loss(self, finals: list[Decision], neg_decs: list[Decision], neg_rows: list[int]) -> torch.Tensor:
        """Instruction-trajectory matching: each final decision read with its own instruction (label 1) and its
        negatives with the other instruction (label 0), in one call of the model; the mean binary cross-entropy
        of the ``match`` logits."""
        out, _, _ = self.forward(finals + neg_decs, [d.agent for d in finals] + neg_rows)
        labels = torch.cat([torch.ones(len(finals)), torch.zeros(len(neg_decs))]).to(out["match"])
        return F.binary_cross_entropy_with_logits(out["match"], labels)

    def stop_contrast_loss(self, neg_decs: list[Decision], neg_rows: list[int]) -> torch.Tensor:
        """The counterfactual stop: the mean over the negatives of -log(1 - p(stop)), p from the softmax over
        [stop, candidates, visited nodes] of the decision read with the other instruction (0 without negatives)."""
        if not neg_decs:
            return torch.zeros((), device=self.dev)
        logits = self.forward(neg_decs, neg_rows)[0]["logits"]
        return (torch.logsumexp(logits, -1) - torch.logsumexp(logits[:, 1:], -1)).mean()

    def teacher_targets(self, decs: list[Decision], C: int) -> torch.Tensor:
        """The teacher's action of each decision, in the padded layout [stop, C candidates, history]."""
        return torch.tensor([d.teacher if d.teacher <= len(d.cands) else 1 + C + (d.teacher - 1 - len(d.cands))
                             for d in decs], device=self.dev)

    def losses(self, out: dict, decs: list[Decision], C: int, cells: torch.Tensor) -> tuple:
        """Per decision: cross-entropy to the teacher, to the history teacher, and to the target cell; the
        candidate-attribute loss (binary cross-entropy over the real candidates' attributes; zeros without it);
        the goal-attribute loss (binary cross-entropy of the goal's attributes; zeros without it); and the progress
        monitor's squared error (None without it)."""
        rows = torch.tensor([d.agent for d in decs], device=self.dev)
        ce = F.cross_entropy(out["logits"], self.teacher_targets(decs, C), reduction="none")
        hce = F.cross_entropy(out["hist_scores"], torch.tensor([d.hist_teacher for d in decs], device=self.dev), reduction="none")
        tce = F.cross_entropy(out["target_logits"], cells[rows], reduction="none")
        if "attr_logits" in out and "cand_attr" in out:
            bce = F.binary_cross_entropy_with_logits(out["attr_logits"], out["cand_attr"], reduction="none").mean(-1)
            m = out["cand_mask"].to(bce.dtype)
            ace = (bce * m).sum(1) / m.sum(1).clamp(min=1)
        else:
            ace = torch.zeros_like(ce)
        if "goal_attr_logits" in out and "goal_attr" in out:
            gce = F.binary_cross_entropy_with_logits(out["goal_attr_logits"], out["goal_attr"], reduction="none").mean(-1)
        else:
            gce = torch.zeros_like(ce)
        pse = (out["progress"] - out["progress_target"]) ** 2 if "progress_target" in out else None
        return ce, hce, tce, ace, gce, pse

    def step_logits(self, out: dict, decs: list[Decision], C: int, H: int) -> list:
        """Per step: the (B, 1 + C + H) logits (rows of finished agents at the minimum), action keys, active flags."""
        neg = torch.finfo(out["logits"].dtype).min
        by_step: dict[int, list[int]] = {}
        for i, d in enumerate(decs):
            by_step.setdefault(d.step, []).append(i)
        res = []
        for s in sorted(by_step):
            idx = by_step[s]
            agents = [decs[i].agent for i in idx]
            full = out["logits"].new_full((self.B, 1 + C + H), neg)
            rows = out["logits"].index_select(0, torch.tensor(idx, device=self.dev))
            full = full.index_copy(0, torch.tensor(agents, device=self.dev), rows)
            keys: list = [[None] * (1 + C + H) for _ in range(self.B)]
            for i, b in zip(idx, agents):
                keys[b] = decs[i].keys(C, H)
            active = [False] * self.B
            for b in agents:
                active[b] = True
            res.append((full, keys, active))
        return res


def _split_by_step(decs: list[Decision], parts: int = 2) -> list[list[Decision]]:
    """Cut a teacher-forced trajectory's decisions (in step order) at step boundaries into about equal parts.

    Each part pads its history and candidates to its own longest, not the whole rollout's: the early
    steps have short histories. A part only refers back to earlier parts' panoramas.
    """
    if len(decs) < 2 * parts:
        return [decs] if decs else []
    out, start = [], 0
    for k in range(1, parts):
        cut = k * len(decs) // parts
        while cut < len(decs) and cut > start and decs[cut].step == decs[cut - 1].step:
            cut += 1
        if start < cut < len(decs):
            out.append(decs[start:cut])
            start = cut
    out.append(decs[start:])
    return out


def _per_step_mean(x: torch.Tensor, steps: torch.Tensor) -> torch.Tensor:
    """The mean over steps of the mean over the agents active at that step (the losses' reduction)."""
    if x.numel() == 0:
        return x.new_zeros(())
    n_steps = int(steps.max()) + 1
    count = torch.zeros(n_steps, device=x.device).index_add_(0, steps, torch.ones_like(x))
    used = count > 0
    return (x / count[steps]).sum() / used.sum()


def rollout(model, env: NavEnv, batcher: Batcher, episodes: list[dict], tokens: torch.Tensor, dists: dict,
            mode: str, weights: LossWeights | None = None, generator: torch.Generator | None = None,
            collect: bool = False, memo: dict | None = None) -> dict:
    """Run one batch; returns trajectories and (for teacher/sample modes) the losses.

    Args:
        tokens: (B, L) instruction ids.
        dists: scan -> :class:`Geodesic`.
        mode: ``teacher``, ``sample`` or ``greedy``.
        collect: also return ``steps``: per decision step, ``(logits, action keys, active)``: the
            (B, 1 + C + H) logits (finished agents' rows at the dtype's minimum), per agent what each
            position means (``STOP``, a viewpoint id, or None), and which agents were still going.
        memo: a dict kept across the rollouts of one evaluation: each viewpoint's projected image
            tokens, made once (only used when the model draws no feature mask, i.e. not training).

    Teacher and sample modes also return ``episode_ce`` (B,): each episode's mean
    cross-entropy to the teacher over its steps (its action perplexity is the exp).

    Teacher forcing does not depend on the model's choices, so its whole trajectory is walked
    first and its steps are scored in two calls of the model (early and late steps, each padded
    to its own longest history). Sampled and greedy
    rollouts call the model once per step, on the agents that are still going.
    """
    if mode not in ("teacher", "sample", "greedy"):
        raise ValueError(f"rollout mode {mode!r}: expected teacher, sample or greedy")
    states = env.reset(episodes)
    dev = batcher.device
    text = model.encode_text(tokens.to(dev))
    B = len(states)
    fmask = model.feature_mask(B, generator)
    # Start headings, when the model reads positions in the start frame (ModelConfig.frame).
    start = getattr(model.cfg, "frame", "world") == "start"
    frames = [float(e["heading"]) if start else None for e in episodes]
    goals = [e["path"][-1] for e in episodes]
    teach = mode != "greedy"
    w = weights or LossWeights()
    # The candidate-attribute loss joins when it is weighted and the batcher has its targets. It is the
    # teacher-forced rollout's (the reference path's candidates), as IL is.
    aux = mode == "teacher" and w.attr > 0 and batcher.attributes is not None
    goal_aux = mode == "teacher" and w.goal > 0 and batcher.attributes is not None
    prog_aux = mode == "teacher" and w.progress > 0 and getattr(model.cfg, "progress_monitor", False)
    match_aux = mode == "teacher" and w.match > 0 and getattr(model.cfg, "match_head", False)
    stop_aux = mode == "teacher" and w.stop_contrast > 0
    run = _Rollout(model, batcher, states, text, fmask, frames, goals, dists, teach, memo, aux, goal_aux, prog_aux)
    cells = None
    if teach:
        cells, grid = [], model.grid.cpu()
        for b, s in enumerate(states):
            pos = batcher.position
            cells.append(target_cell(grid, pos(s.scan, s.trajectory[0])[:2], pos(s.scan, goals[b])[:2], heading=frames[b]))
        cells = torch.tensor(cells, device=dev)
    per_rec: list[tuple] = []  # (ce, hce, tce, ace, gce, pse, decisions) per model call
    logps, rewards, alive, steps_out = [], [], [], []
    if mode == "teacher":
        decs: list[Decision] = []
        for step in range(env.max_actions):
            now = run.decisions(step)
            if not now:
                break
            decs += now
            acts: list = [None] * B
            for d in now:
                acts[d.agent] = d.action(d.teacher)
            env.step(acts)
        for part in _split_by_step(decs):
            out, C, H = run.forward(part)
            per_rec.append((*run.losses(out, part, C, cells), part))
            if collect:
                steps_out += run.step_logits(out, part, C, H)
        if (match_aux or stop_aux) and decs:
            finals, neg_decs, neg_rows = run.contrast(decs)
            if match_aux:
                M = run.match_loss(finals, neg_decs, neg_rows)
            if stop_aux:
                S = run.stop_contrast_loss(neg_decs, neg_rows)
    else:
        for step in range(env.max_actions):
            now = run.decisions(step)
            if not now:
                break
            out, C, H = run.forward(now)
            logits = out["logits"]
            if collect:
                steps_out += run.step_logits(out, now, C, H)
            if teach:
                per_rec.append((*run.losses(out, now, C, cells), now))
            if mode == "sample":
                probs = torch.softmax(logits.detach(), dim=-1).cpu()
                choice = torch.multinomial(probs, 1, generator=generator).squeeze(1)
                lp = torch.log_softmax(logits, -1).gather(1, choice.to(dev)[:, None]).squeeze(1)
                rows = torch.tensor([d.agent for d in now], device=dev)
                logps.append(lp.new_zeros(B).index_copy(0, rows, lp))
            else:
                choice = logits.argmax(-1).cpu()
            acts = [None] * B
            for d, k in zip(now, choice.tolist()):
                acts[d.agent] = d.padded_action(k, C)
            before = [dists[s.scan](s.viewpoint, goals[b]) for b, s in enumerate(states)] if mode == "sample" else []
            active = [not s.done for s in states]
            env.step(acts)
            if mode == "sample":
                r = []
                for b, s in enumerate(states):
                    if not active[b]:
                        r.append(0.0)
                    elif acts[b] is None:
                        r.append(2.0 if before[b] < 3.0 else -2.0)
                    else:
                        r.append(before[b] - dists[s.scan](s.viewpoint, goals[b]))
                rewards.append(torch.tensor(r, device=dev))
                alive.append(torch.tensor(active, dtype=torch.float32, device=dev))
    for s in states:
        s.done = True
    result = {"trajectories": [list(s.trajectory) for s in states], "states": states}
    if collect:
        result["steps"] = steps_out
    if not teach:
        return result
    zero = torch.zeros((), device=dev)
    if per_rec:
        ce, hce, tce, ace, gce = (torch.cat([r[i] for r in per_rec]) for i in range(5))
        decs_all = [d for r in per_rec for d in r[6]]
        steps = torch.tensor([d.step for d in decs_all], device=dev)
        agents = torch.tensor([d.agent for d in decs_all], device=dev)
        IL, HT, T, A = (_per_step_mean(x, steps) for x in (ce, hce, tce, ace))
        G = _per_step_mean(gce, steps) if goal_aux else zero
        P = _per_step_mean(torch.cat([r[5] for r in per_rec]), steps) if prog_aux else zero
        ce_sum = torch.zeros(B, device=dev).index_add_(0, agents, ce.detach())
        ce_n = torch.zeros(B, device=dev).index_add_(0, agents, torch.ones_like(ce))
    else:
        IL = HT = T = A = G = P = zero
        ce_sum = ce_n = torch.zeros(B, device=dev)
    result["episode_ce"] = (ce_sum / ce_n.clamp(min=1)).cpu()
    if mode == "sample" and logps:
        R = torch.stack(rewards)  # (T, B)
        M = torch.stack(alive)
        returns = torch.zeros_like(R)
        acc = torch.zeros(B, device=dev)
        for t in range(R.shape[0] - 1, -1, -1):
            acc = R[t] + 0.9 * acc * M[t]
            returns[t] = acc
        adv = (returns - (returns * M).sum() / M.sum().clamp(min=1)) * M
        pg = -(torch.stack(logps) * adv).sum() / M.sum().clamp(min=1)
        result["losses"] = {"rl": IL + pg, "ht": HT, "target": T}
        result["loss"] = w.rl * (IL + pg) + w.ht * HT + w.target * T
    elif mode == "sample":
        result["losses"] = {"rl": IL, "ht": HT, "target": T}
        result["loss"] = w.rl * IL + w.ht * HT + w.target * T
    else:
        result["losses"] = {"il": IL, "ht": HT, "target": T, **({"attr": A} if aux else {}),
                            **({"goal": G} if goal_aux else {}), **({"progress": P} if prog_aux else {}),
                            **({"match": M} if match_aux and per_rec else {}),
                            **({"stop_contrast": S} if stop_aux and per_rec else {})}
        result["loss"] = w.il * IL + w.ht * HT + w.target * T
        if aux:
            result["loss"] = result["loss"] + w.attr * A
        if goal_aux:
            result["loss"] = result["loss"] + w.goal * G
        if prog_aux:
            result["loss"] = result["loss"] + w.progress * P
        if match_aux and per_rec:
            result["loss"] = result["loss"] + w.match * M
        if stop_aux and per_rec:
            result["loss"] = result["loss"] + w.stop_contrast * S
    return result
