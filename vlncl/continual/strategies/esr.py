"""Episodic self-replay, ESR (Jeong et al. 2024, CVLN): distil the agent's own past action distributions.

At the end of each domain, a random selection of its tasks (an equal share of
``memory_size`` per domain seen) is stored together with the agent's action
distribution at every step of the teacher-forced episode, keyed by what each
action means (stop, or the viewpoint it moves to) so that it can be matched
again later whatever the padding. Each later iteration adds
``weight * KL(stored || current)`` averaged over the steps of ``replay_size``
replayed episodes, at temperature ``temperature`` (our defaults: 1.0 and 2.0,
as in knowledge distillation, Hinton et al. 2015).
"""

from __future__ import annotations

import torch

from ..base import Strategy, register


@register("esr")
class EpisodicSelfReplay(Strategy):
    defaults = {"weight": 1.0, "temperature": 2.0}
    uses_memory = True

    def __init__(self, ctx, params=None):
        super().__init__(ctx, params)
        self.memory: dict[str, list[str]] = {}  # domain -> task ids
        self.targets: dict[str, list[dict[str, float]]] = {}  # task id -> per step {action key: probability}

    def _distributions(self, items):
        out = {}
        B = self.cfg.eval_batch
        T = self.p["temperature"]
        for i in range(0, len(items), B):
            chunk = items[i : i + B]
            r = self.ctx.teacher(chunk, collect=True, grad=False)
            for b, it in enumerate(chunk):
                seq = []
                for logits, keys, active in r["steps"]:
                    if not active[b]:
                        continue
                    valid = [k for k, key in enumerate(keys[b]) if key is not None]
                    probs = torch.softmax(logits[b, valid] / T, -1).tolist()
                    seq.append({keys[b][k]: p for k, p in zip(valid, probs)})
                out[it["instr_id"]] = seq
        return out

    def after_domain(self, j, rng):
        self.ctx.model.eval()
        scan = self.ctx.domains[j].scan
        q = max(1, self.cfg.memory_size // (len(self.memory) + 1))
        chosen = self.ctx.sample(self.ctx.adapt[j], q, rng)
        self.targets.update(self._distributions(chosen))
        self.memory[scan] = [t["instr_id"] for t in chosen]
        for k, ids in self.memory.items():
            if len(ids) > q:
                keep = sorted(rng.choice(len(ids), size=q, replace=False))
                self.memory[k] = [ids[i] for i in keep]
        live = {i for ids in self.memory.values() for i in ids}
        self.targets = {k: v for k, v in self.targets.items() if k in live}
        self.ctx.model.train()

    def distillation(self, rng) -> torch.Tensor | None:
        pool = [i for ids in self.memory.values() for i in ids]
        ids = self.ctx.sample(pool, self.cfg.replay_size, rng)
        if not ids:
            return None
        r = self.ctx.teacher(self.ctx.tasks(ids), collect=True)
        T = self.p["temperature"]
        terms = []
        for b, tid in enumerate(ids):
            target = self.targets[tid]
            s = 0
            for logits, keys, active in r["steps"]:
                if not active[b] or s >= len(target):
                    continue
                q = target[s]
                s += 1
                pos = [k for k, key in enumerate(keys[b]) if key is not None and key in q]
                if not pos:
                    continue
                tq = torch.tensor([q[keys[b][k]] for k in pos], device=logits.device)
                tq = tq / tq.sum()
                logp = torch.log_softmax(logits[b, pos] / T, -1)
                terms.append((tq * (tq.clamp(min=1e-12).log() - logp)).sum())
        if not terms:
            return None
        return self.p["weight"] * (T * T) * torch.stack(terms).mean()

    def step(self, j, new, rng, gen):
        loss, logs = self.ctx.loss(new, gen)
        kd = self.distillation(rng)
        if kd is not None:
            loss = loss + kd
            logs["distill"] = float(kd.detach())
        logs["grad_norm"] = self.ctx.backward(loss)
        self.ctx.sgd(self.cfg.lr)
        return logs

    def state_dict(self):
        return {"memory": self.memory, "targets": self.targets}

    def load_state_dict(self, state):
        self.memory = {k: list(v) for k, v in state["memory"].items()}
        self.targets = {k: [dict(d) for d in v] for k, v in state["targets"].items()}
