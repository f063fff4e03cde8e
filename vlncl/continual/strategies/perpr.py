"""Perplexity replay, PerpR (Jeong et al. 2024, CVLN): keep the episodes the agent found hardest.

At the end of each domain every task of its stream is scored by the perplexity
of the teacher's actions under the agent, exp(mean over steps of the
cross-entropy), and the highest-perplexity ones are kept. The memory is split
equally between the domains seen (``memory_size`` in all); when a domain
arrives, each older domain keeps its highest-perplexity memories. Replay draws
``replay_size`` memories uniformly.

Where CVLN is silent (our choices): the equal split of the memory between the
domains seen; the uniform replay draw; scoring every task of the domain's
adaptation stream once, at the end of the domain, teacher-forced and without
dropout; ties broken by instruction id. Replayed episodes are trained on with the
same loss as new ones.
"""

from __future__ import annotations

import math

import torch

from ..base import Strategy, register


@register("perpr")
class PerplexityReplay(Strategy):
    uses_memory = True

    def __init__(self, ctx, params=None):
        super().__init__(ctx, params)
        self.memory: dict[str, list[list]] = {}  # domain -> [[task id, perplexity], ...], highest first

    def replay(self, rng):
        pool = [tid for mem in self.memory.values() for tid, _ in mem]
        return self.ctx.tasks(self.ctx.sample(pool, self.cfg.replay_size, rng))

    def perplexities(self, items: list[dict]) -> list[float]:
        out = []
        B = self.cfg.eval_batch
        for i in range(0, len(items), B):
            r = self.ctx.teacher(items[i : i + B], grad=False)
            out += [math.exp(float(c)) for c in r["episode_ce"]]
        return out

    def after_domain(self, j, rng):
        items = self.ctx.adapt[j]
        self.ctx.model.eval()  # score without dropout
        with torch.no_grad():
            ppl = self.perplexities(items)
        self.ctx.model.train()
        ranked = sorted(zip((t["instr_id"] for t in items), ppl), key=lambda x: (-x[1], x[0]))
        self.memory[self.ctx.domains[j].scan] = [list(x) for x in ranked]
        q = max(1, self.cfg.memory_size // len(self.memory))
        for k in self.memory:
            self.memory[k] = self.memory[k][:q]

    def state_dict(self):
        return {"memory": self.memory}

    def load_state_dict(self, state):
        self.memory = {k: [list(x) for x in v] for k, v in state["memory"].items()}
