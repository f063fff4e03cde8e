"""Dual-loop Scenario Replay, Dual-SR (the seed paper, Algorithm 1), and its ablations.

* Inner loop, every iteration: theta <- theta - alpha o grad L(theta; B_t u B_M),
  with B_t the new tasks and B_M ``replay_size`` (rs) tasks replayed from the
  multi-scenario memory (:class:`vlncl.continual.buffer.DomainBuffer`: balanced
  over past domains, Z = ``memory_size``, the paper's every-Z-th-task
  replacement rule).
* alpha: a learned per-element learning rate of theta's shape, kept positive.
  It follows the meta-gradient through the inner step, as La-MAML's alpha
  does: the loss after the step theta_k+1 = theta_k - alpha o g_k is the next
  iteration's loss, whose gradient with respect to alpha is -g_k+1 o g_k.
  Our choice where the paper is silent: the paper's update uses one gradient on
  B_t u B_M per iteration and no look-ahead, so we take alpha's meta-gradient
  online from consecutive inner steps (hypergradient descent, Baydin et al.
  2018) rather than from a second, look-ahead batch (that is ``lamaml``).
  Each iteration therefore costs one gradient, as fine-tuning does. The step
  on alpha is taken in log space (:class:`vlncl.continual.base.LearnedRates`).
  The online meta-gradient restarts at each domain.
* Outer loop, at the end of each domain: theta <- theta + beta (theta' - theta),
  theta the weights before the domain's inner loop and theta' after it
  (Reptile, Nichol et al. 2018).

Defaults and why:

* ``lr`` (alpha's initial value) comes from the shared budget so that
  ``dual-sr-fixed-alpha`` is exactly the same SGD step as the other methods;
* ``beta = 0.5``: Reptile's outer step; 1 keeps the inner loop's weights
  (no outer loop), 0 discards the domain. Half-way keeps half of each domain's
  change, the paper's "balance the new and old weights";
* ``meta_lr = 0.02``: alpha changes by at most 2% per iteration, so over a
  30-iteration domain it can move by a factor of 0.55 to 1.8;
* Z and rs: the shared ``memory_size`` and ``replay_size``.

Ablations (registered names): ``dual-sr-no-outer`` (beta fixed at 1, so no
outer step), ``dual-sr-fixed-alpha`` (alpha stays at its initial value),
``dual-sr-unbalanced`` (a plain reservoir buffer over the stream instead of the
balanced multi-scenario one).
"""

from __future__ import annotations

import torch

from ..base import LearnedRates, Strategy, register
from ..buffer import DomainBuffer, ReservoirBuffer


@register("dual-sr-unbalanced", buffer="reservoir")
@register("dual-sr-fixed-alpha", learn_alpha=False)
@register("dual-sr-no-outer", outer=False)
@register("dual-sr")
class DualSR(Strategy):
    version = 2
    defaults = {"beta": 0.5, "meta_lr": 0.02, "outer": True, "learn_alpha": True, "buffer": "balanced"}
    choices = {"buffer": ("balanced", "reservoir")}
    uses_memory = True

    def __init__(self, ctx, params=None):
        super().__init__(ctx, params)
        self.buffer = DomainBuffer(self.cfg.memory_size) if self.p["buffer"] == "balanced" else ReservoirBuffer(self.cfg.memory_size)
        self.rates = LearnedRates(self.cfg.lr, self.p["meta_lr"])
        self.rates.setup(ctx.params)
        self.prev_grad = None
        self.theta_start = None

    def before_domain(self, j, rng):
        self.theta_start = self.ctx.weights_copy()
        self.prev_grad = None

    def replay(self, rng):
        return self.ctx.tasks(self.buffer.sample(self.cfg.replay_size, rng))

    def step(self, j, new, rng, gen):
        ctx = self.ctx
        loss, logs = ctx.loss(new + self.replay(rng), gen)
        logs["grad_norm"] = ctx.backward(loss)
        g = ctx.grads()
        if self.p["learn_alpha"] and self.prev_grad is not None:
            self.rates.meta_step(g, self.prev_grad)
        ctx.sgd(self.rates.alpha, g)
        self.prev_grad = g
        ids = [t["instr_id"] for t in new]
        if isinstance(self.buffer, DomainBuffer):
            self.buffer.observe(ids, ctx.domains[j].scan, rng)
        else:
            self.buffer.observe(ids, rng)
        logs.update(self.rates.summary())
        return logs

    def outer_step(self, beta: float) -> None:
        """theta <- theta_start + beta (theta' - theta_start), theta' the current weights."""
        now = self.ctx.weights_copy()
        # torch.lerp is exact at both ends: beta = 1 gives theta' and beta = 0 gives theta, bit for bit.
        self.ctx.set_weights({n: torch.lerp(self.theta_start[n], now[n], beta) for n in now})

    def after_domain(self, j, rng):
        if self.p["outer"]:
            self.outer_step(float(self.p["beta"]))
        if isinstance(self.buffer, DomainBuffer):
            self.buffer.commit(rng)
        self.prev_grad = None

    def state_dict(self):
        return {"buffer": self.buffer.state_dict(), **self.rates.state_dict()}

    def load_state_dict(self, state):
        self.buffer.load_state_dict(state["buffer"])
        self.rates.load_state_dict(state)
