"""Joint training: every iteration draws from the adaptation streams of all domains seen so far. The upper bound.

It gets the same gradient budget per iteration as the replay methods
(batch_size + replay_size tasks) but no memory limit.
"""

from __future__ import annotations

from ..base import Strategy, register


@register("joint")
class Joint(Strategy):
    """Cumulative training on the union of the seen domains' streams."""

    def draw(self, j, rng):
        pool = [t for d in range(j + 1) for t in self.ctx.adapt[d]]
        return self.ctx.sample(pool, self.cfg.batch_size + self.cfg.replay_size, rng)
