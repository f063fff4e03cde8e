"""Elastic weight consolidation (Kirkpatrick et al. 2017), online form (Schwarz et al. 2018).

After each domain, the diagonal empirical Fisher F is estimated from the
squared gradients of the teacher-forced loss (the log-likelihood of the
teacher's actions) over ``fisher_batches`` batches of the domain's stream,
and accumulated as F <- gamma * F + F_new with the anchor theta* <- theta.
Training adds  lambda / 2 * sum F_hat (theta - theta*)^2.

Our choice: F_hat = F / mean(F), so lambda does not depend on the loss scale
(raw squared gradients here are about 1e-6 per element). With lambda = 1 a
parameter of average importance feels a unit-curvature spring to its anchor.
"""

from __future__ import annotations

import torch

from ..base import Strategy, register


@register("ewc")
class EWC(Strategy):
    defaults = {"lam": 1.0, "gamma": 1.0, "fisher_batches": 4}

    def __init__(self, ctx, params=None):
        super().__init__(ctx, params)
        self.fisher: dict[str, torch.Tensor] = {}
        self.anchor: dict[str, torch.Tensor] = {}

    def penalty(self):
        if not self.fisher:
            return None
        total = sum((self.fisher[n] * (p - self.anchor[n]).pow(2)).sum() for n, p in self.ctx.params)
        return 0.5 * self.p["lam"] * total

    def after_domain(self, j, rng):
        new = {n: torch.zeros_like(p) for n, p in self.ctx.params}
        k = max(1, int(self.p["fisher_batches"]))
        for _ in range(k):
            items = self.ctx.sample(self.ctx.adapt[j], self.cfg.batch_size, rng)
            self.ctx.model.zero_grad(set_to_none=True)
            self.ctx.teacher(items)["losses"]["il"].backward()
            for n, p in self.ctx.params:
                if p.grad is not None:
                    new[n] += p.grad.detach().pow(2) / k
        self.ctx.model.zero_grad(set_to_none=True)
        mean = torch.cat([v.reshape(-1) for v in new.values()]).mean().clamp(min=1e-30)
        for n in new:
            new[n] /= mean
            self.fisher[n] = self.p["gamma"] * self.fisher[n] + new[n] if n in self.fisher else new[n]
        self.anchor = self.ctx.weights_copy()

    def state_dict(self):
        return {"fisher": self.fisher, "anchor": self.anchor}

    def load_state_dict(self, state):
        self.fisher, self.anchor = dict(state["fisher"]), dict(state["anchor"])
