"""Elastic weight consolidation (Kirkpatrick et al. 2017), online form (Schwarz et al. 2018).

After each domain, the diagonal empirical Fisher F is estimated from the
squared gradients of the teacher-forced loss (the log-likelihood of the
teacher's actions) over ``fisher_batches`` batches of the domain's stream,
and accumulated as F <- gamma * F + F_new with the anchor theta* <- theta.
The objective is the task loss plus  lambda / 2 * sum F_hat (theta - theta*)^2.

Our choices where the papers are silent or do not fit this optimiser:

* F is the squared gradient of a batch's mean loss (``batch_size`` tasks), averaged
  over ``fisher_batches`` batches, not the mean of per-sample squared gradients that
  the empirical Fisher is: per-sample gradients would take one backward pass per
  episode. The batch form is smaller, by up to the batch size, where samples' gradients
  disagree, and the normalisation below removes its overall scale; what it changes is
  the relative weight of parameters whose per-sample gradients cancel in the mean.
  It is taken with the model in training mode (dropout on), as training sees it.
* F_hat = F / mean(F), so lambda does not depend on the loss scale (raw squared
  gradients here are about 1e-6 per element). With lambda = 1 a parameter of
  average importance feels a unit-curvature spring to its anchor.
* The penalty is not part of the clipped gradient, and its step is implicit. The
  papers add the penalty's gradient to the loss's and take one explicit step. Under
  plain SGD that step oscillates wherever lr * lambda * F_hat > 2 (a stiff spring
  overshoots its anchor), and inside the shared gradient clip a large penalty
  gradient shrinks the task's update with it. So each iteration takes the task's
  clipped SGD step, then the exact minimiser of the penalty's proximal problem,
  theta <- (theta + lr lambda F_hat theta*) / (1 + lr lambda F_hat): the
  proximal-gradient (forward-backward) method for the same objective, equal to the
  explicit step where lr lambda F_hat is small and stable where it is not. The logs
  record the task's ``grad_norm``, the ``penalty`` and ``stiff_share``, the share of
  weights whose explicit step would oscillate.
"""

from __future__ import annotations

import torch

from ..base import Strategy, register


@register("ewc")
class EWC(Strategy):
    version = 2
    defaults = {"lam": 1.0, "gamma": 1.0, "fisher_batches": 4}

    def __init__(self, ctx, params=None):
        super().__init__(ctx, params)
        self.fisher: dict[str, torch.Tensor] = {}
        self.anchor: dict[str, torch.Tensor] = {}
        self.stiff_share = 0.0

    def penalty(self):
        if not self.fisher:
            return None
        total = sum((self.fisher[n] * (p - self.anchor[n]).pow(2)).sum() for n, p in self.ctx.params)
        return 0.5 * self.p["lam"] * total

    def step(self, j, new, rng, gen):
        """The task's clipped SGD step, then the penalty's proximal step (see the module docstring)."""
        loss, logs = self.ctx.loss(new, gen)
        logs["grad_norm"] = self.ctx.backward(loss)
        self.ctx.sgd(self.cfg.lr)
        if self.fisher:
            self._proximal(self.cfg.lr * self.p["lam"])
            with torch.no_grad():
                logs["penalty"] = float(self.penalty())
            logs["stiff_share"] = self.stiff_share
        return logs

    @torch.no_grad()
    def _proximal(self, c: float) -> None:
        """theta <- argmin_x  c / 2 * sum F (x - theta*)^2 + 1 / 2 * |x - theta|^2."""
        for n, p in self.ctx.params:
            k = c * self.fisher[n]
            p.add_(k * self.anchor[n]).div_(1 + k)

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
        flat = torch.cat([v.reshape(-1) for v in self.fisher.values()])
        self.stiff_share = float((self.cfg.lr * self.p["lam"] * flat > 2).float().mean())

    def state_dict(self):
        return {"fisher": self.fisher, "anchor": self.anchor}

    def load_state_dict(self, state):
        self.fisher, self.anchor = dict(state["fisher"]), dict(state["anchor"])
        if self.fisher:
            flat = torch.cat([v.reshape(-1) for v in self.fisher.values()])
            self.stiff_share = float((self.cfg.lr * self.p["lam"] * flat > 2).float().mean())
