"""La-MAML (Gupta et al. 2020, "Look-ahead meta learning for continual learning"), first-order, without an outer loop.

Per iteration, with a reservoir memory as in the paper:

1. inner (look-ahead) step on the new tasks: theta' = theta - alpha o g_in;
2. meta-loss on the new tasks plus ``replay_size`` memories, at theta': g_meta;
3. alpha follows the meta-gradient dL_meta/d alpha = -g_meta o g_in
   (see :class:`vlncl.continual.base.LearnedRates` for the log-space step);
4. theta <- theta - alpha o g_meta (the first-order update of the weights).

Departures: the inner step takes the new tasks as one batch rather than one sample
at a time; the paper keeps alpha usable by clipping it with relu in the update, we
keep it positive by its log-space step, normalised per tensor and bounded
(:class:`vlncl.continual.base.LearnedRates`), because the paper's plain SGD step on
alpha would not move it at this model's gradient scale; the gradients are clipped
to norm ``grad_clip`` by the shared optimiser. It costs two gradients per iteration.
"""

from __future__ import annotations

from ..base import LearnedRates, Strategy, register
from ..buffer import ReservoirBuffer


@register("lamaml")
class LaMAML(Strategy):
    version = 2
    defaults = {"meta_lr": 0.02}
    uses_memory = True

    def __init__(self, ctx, params=None):
        super().__init__(ctx, params)
        self.buffer = ReservoirBuffer(self.cfg.memory_size)
        self.rates = LearnedRates(self.cfg.lr, self.p["meta_lr"])
        self.rates.setup(ctx.params)

    def step(self, j, new, rng, gen):
        ctx = self.ctx
        loss_in, _ = ctx.loss(new, gen)
        ctx.backward(loss_in)
        g_in = ctx.grads()
        theta = ctx.weights_copy()
        ctx.sgd(self.rates.alpha, g_in)  # look-ahead weights theta'
        loss_meta, logs = ctx.loss(new + ctx.tasks(self.buffer.sample(self.cfg.replay_size, rng)), gen)
        logs["grad_norm"] = ctx.backward(loss_meta)
        g_meta = ctx.grads()
        ctx.set_weights(theta)
        self.rates.meta_step(g_meta, g_in)
        ctx.sgd(self.rates.alpha, g_meta)
        self.buffer.observe([t["instr_id"] for t in new], rng)
        logs.update(self.rates.summary())
        return logs

    def state_dict(self):
        return {"buffer": self.buffer.state_dict(), **self.rates.state_dict()}

    def load_state_dict(self, state):
        self.buffer.load_state_dict(state["buffer"])
        self.rates.load_state_dict(state)
