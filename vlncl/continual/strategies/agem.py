"""Averaged GEM (Chaudhry et al. 2019, "Efficient lifelong learning with A-GEM").

The new tasks' gradient g is projected when it conflicts with the gradient
g_ref of a replay batch from a reservoir memory:
g <- g - (g . g_ref) / (g_ref . g_ref) * g_ref  if  g . g_ref < 0.

Departures from the paper:

* The memory is a reservoir of ``memory_size`` distinct tasks over the whole stream
  (as er's), not an episodic memory filled per task; g_ref is the gradient of one
  batch of ``replay_size`` memories drawn uniformly from it, as in the paper.
* Both gradients come from the shared optimiser's backward pass, so each is clipped
  to norm ``grad_clip`` (2) before the projection; the paper does not clip. The
  projected g is then applied by the same plain SGD step as every method's.
* The projection is over the whole parameter vector, as in the paper.
"""

from __future__ import annotations

from ..base import Strategy, register
from ..buffer import ReservoirBuffer


@register("agem")
class AGEM(Strategy):
    version = 2
    uses_memory = True

    def __init__(self, ctx, params=None):
        super().__init__(ctx, params)
        self.buffer = ReservoirBuffer(self.cfg.memory_size)
        self.projections = 0

    def step(self, j, new, rng, gen):
        ref = self.ctx.tasks(self.buffer.sample(self.cfg.replay_size, rng))
        g_ref = None
        if ref:
            loss_ref, _ = self.ctx.loss(ref, gen)
            self.ctx.backward(loss_ref)
            g_ref = self.ctx.grads()
        loss, logs = self.ctx.loss(new, gen)
        logs["grad_norm"] = self.ctx.backward(loss)
        g = self.ctx.grads()
        if g_ref is not None:
            dot = sum(float((g[n] * g_ref[n]).sum()) for n in g)
            if dot < 0:
                ref_sq = sum(float(g_ref[n].pow(2).sum()) for n in g) or 1.0
                g = {n: g[n] - (dot / ref_sq) * g_ref[n] for n in g}
                self.projections += 1
            logs["projected"] = float(dot < 0)
        self.ctx.sgd(self.cfg.lr, g)
        self.buffer.observe([t["instr_id"] for t in new], rng)
        return logs

    def state_dict(self):
        return {"buffer": self.buffer.state_dict(), "projections": self.projections}

    def load_state_dict(self, state):
        self.buffer.load_state_dict(state["buffer"])
        self.projections = int(state["projections"])

