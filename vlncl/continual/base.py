"""The shared pieces of every continual strategy: the budget, the training context, the hooks and the registry.

A strategy is one small class in ``vlncl/continual/strategies/`` registered by
name with :func:`register`. The protocol loop (:mod:`vlncl.continual.protocol`)
calls its hooks in this order::

    for each domain j:
        before_domain(j)
        for each iteration:
            new = draw(j, rng)             # batch_size tasks of the adaptation stream
            logs = step(j, new, rng, gen)  # default: SGD on L(new + replay(rng)), then observe(new)
        after_domain(j)                    # buffers, Fisher, outer steps ...
        (every domain is evaluated)

Fairness: every strategy gets the same base checkpoint, iterations per domain,
batch size (new tasks per iteration), replay size and memory size, and the
same optimiser: plain SGD with learning rate ``lr`` and gradient-norm clipping.
Plain SGD is the paper's own inner update (theta <- theta - alpha o grad); for
the methods that learn alpha, ``lr`` is alpha's initial value.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
import torch

from ..errors import VlnclError


@dataclass
class ContinualConfig:
    """The budget every strategy shares (recorded in ``results.json``)."""

    iterations: int = 30  # optimiser steps per domain
    batch_size: int = 8  # new tasks (instructions) per iteration
    replay_size: int = 8  # rs: replayed tasks added to each batch by the replay methods
    memory_size: int = 64  # Z: memories a replay method may keep (tasks)
    lr: float = 0.05  # SGD learning rate; alpha's initial value for the methods that learn it
    grad_clip: float = 2.0  # gradient-norm clip
    adapt_ratio: float = 0.5  # share of each domain's paths in its adaptation stream (the rest are held out)
    data_seed: int = 0  # fixes the adapt / held-out split, so every seed scores the same episodes
    eval_batch: int = 16
    # Held-out paths scored per domain after each domain (0 = all). The (T + 1) x T evaluation grows with
    # T^2; on a CPU, the 46-48-domain seen splits of the default benchmark need a cap to be affordable.
    # The first N of each domain's seeded held-out list, so every method and seed scores the same ones.
    eval_paths: int = 0


# Fields added after results.json schema 1; left out of a run's fingerprint while at their default,
# so runs made before a field existed still resume and are still recognised as finished.
LATER_FIELDS = ("eval_paths",)

# The shared budget a control may change with ``run-continual --set budget.<field>=<value>``: such a run
# is its own row of the report (e.g. ``er (budget.lr=0.025)``), in its own run folder. The split of the
# domains and the evaluation (adapt_ratio, data_seed, eval_batch, eval_paths) are the benchmark's, not a
# budget, and stay out.
BUDGET_FIELDS = {"iterations": 1, "batch_size": 1, "replay_size": 0, "memory_size": 1, "lr": 0.0, "grad_clip": 0.0}


def apply_budget(cfg: "ContinualConfig", changes: dict, where: str = "--set") -> tuple["ContinualConfig", dict]:
    """``cfg`` with the budget ``changes`` applied, and the changes that differ from it (checked: names, types, ranges)."""
    from dataclasses import replace

    from ..values import check_setting

    unknown = sorted(set(changes) - set(BUDGET_FIELDS))
    if unknown:
        raise VlnclError(f"{where} {', '.join('budget.' + k for k in unknown)}: not a budget setting; the shared budget "
                         f"is {', '.join('budget.' + k for k in BUDGET_FIELDS)}")
    out = {}
    for k, raw in changes.items():
        v = check_setting(f"budget.{k}", raw, getattr(cfg, k), where)
        low = BUDGET_FIELDS[k]
        if (v <= 0) if isinstance(low, float) else (v < low):
            raise VlnclError(f"{where} budget.{k}={raw!r}: expected " + ("a number above 0" if isinstance(low, float)
                                                                      else f"a whole number of at least {low}"))
        if v != getattr(cfg, k):
            out[k] = v
    return replace(cfg, **out), out


def check_choice(cls, k: str, v, where: str) -> None:
    """A named value of a strategy's parameter (``cls.choices``) is one of its names."""
    names = getattr(cls, "choices", {}).get(k)
    if names is not None and v not in names:
        raise VlnclError(f"{where}: {k} must be one of {', '.join(map(repr, names))}, got {v!r}")


def variant_tag(params: dict, defaults: dict, budget: dict) -> str:
    """The run-folder tag of a run whose parameters or budget differ from the defaults ('' when none does).

    ``{beta: 0.25}`` -> ``-beta0.25``; ``budget {lr: 0.025}`` -> ``-budget.lr0.025``.
    """
    import re

    def word(v) -> str:
        return ("true" if v else "false") if isinstance(v, bool) else f"{v:g}" if isinstance(v, float) else str(v)

    parts = [f"{k}{word(v)}" for k, v in sorted(params.items()) if k in defaults and v != defaults[k]]
    parts += [f"budget.{k}{word(v)}" for k, v in sorted(budget.items())]
    return "".join("-" + re.sub(r"[^\w.+-]", "_", p) for p in parts)


PRESET_CONTINUAL = {
    "tiny": ContinualConfig(iterations=3, batch_size=4, replay_size=4, memory_size=8),
    "default": ContinualConfig(iterations=30, batch_size=8, replay_size=8, memory_size=64),
    # The paper runs 1k iterations per domain with a batch of 20 on two V100s; memory is not stated.
    "paper": ContinualConfig(iterations=1000, batch_size=20, replay_size=20, memory_size=500),
}


class Context:
    """What a strategy may use: the model, the loss on a batch of tasks, gradients and SGD steps."""

    def __init__(self, model, env, batcher, tok, dists, weights, cfg: ContinualConfig, domains, items_by_id):
        self.model, self.env, self.batcher, self.tok = model, env, batcher, tok
        self.dists, self.weights, self.cfg = dists, weights, cfg
        self.domains = domains  # list of Domain, in the order learned
        self.items_by_id = items_by_id  # instr_id -> task (adaptation tasks of every domain)
        from ..data.r2r import expand_instructions

        self.adapt = [expand_instructions(d.adapt) for d in domains]  # per domain, its adaptation tasks
        self.params = [(n, p) for n, p in model.named_parameters() if p.requires_grad]

    def tasks(self, ids: list[str]) -> list[dict]:
        return [self.items_by_id[i] for i in ids]

    def tokens(self, items):
        from ..agent.trainer import encode_batch

        return encode_batch(self.tok, items, False, "cpu")

    def loss(self, items: list[dict], gen: torch.Generator) -> tuple[torch.Tensor, dict]:
        """The base agent's training loss on a batch: a teacher-forced and a sampled rollout (IL + RL + HT + T)."""
        from ..agent.rollout import rollout

        self.model.train()
        toks = self.tokens(items)
        t = rollout(self.model, self.env, self.batcher, items, toks, self.dists, "teacher", self.weights)
        s = rollout(self.model, self.env, self.batcher, items, toks, self.dists, "sample", self.weights, gen)
        logs = {k: float(v.detach()) for k, v in {**t["losses"], **s["losses"]}.items()}
        loss = t["loss"] + s["loss"]
        if not torch.isfinite(loss):
            raise VlnclError(f"continual loss became {float(loss)}; stopped (the last domain checkpoint is kept)")
        return loss, logs

    def teacher(self, items: list[dict], collect: bool = False, grad: bool = True) -> dict:
        """One teacher-forced rollout (IL + HT + T), optionally with the per-step logits (see ``rollout(collect=)``)."""
        from ..agent.rollout import rollout

        with torch.set_grad_enabled(grad):
            return rollout(self.model, self.env, self.batcher, items, self.tokens(items), self.dists, "teacher",
                           self.weights, collect=collect)

    def backward(self, loss: torch.Tensor) -> float:
        """Gradients of ``loss`` into ``.grad`` (cleared first), clipped; returns the norm before clipping."""
        self.model.zero_grad(set_to_none=True)
        loss.backward()
        return float(torch.nn.utils.clip_grad_norm_([p for _, p in self.params], self.cfg.grad_clip))

    def grads(self) -> dict[str, torch.Tensor]:
        """A copy of the current gradients (zeros where a parameter got none)."""
        return {n: (p.grad.detach().clone() if p.grad is not None else torch.zeros_like(p)) for n, p in self.params}

    def weights_copy(self) -> dict[str, torch.Tensor]:
        return {n: p.detach().clone() for n, p in self.params}

    @torch.no_grad()
    def set_weights(self, w: dict[str, torch.Tensor]) -> None:
        for n, p in self.params:
            p.copy_(w[n])

    @torch.no_grad()
    def sgd(self, lr: float | dict[str, torch.Tensor], grads: dict[str, torch.Tensor] | None = None) -> None:
        """theta <- theta - lr * g, with a scalar or a per-element (alpha) learning rate; g defaults to ``.grad``."""
        for n, p in self.params:
            g = grads[n] if grads is not None else p.grad
            if g is None:
                continue
            if isinstance(lr, dict):
                p.sub_(lr[n] * g)
            else:
                p.sub_(g, alpha=lr)

    def sample(self, items: list, n: int, rng: np.random.Generator) -> list:
        if not items:
            return []
        idx = rng.choice(len(items), size=min(n, len(items)), replace=False)
        return [items[i] for i in idx]


class Strategy:
    """Base class: plain fine-tuning with optional replay; subclasses override hooks.

    Class attributes:
        name: the registered name.
        defaults: the strategy's own hyper-parameters (overridable with ``--set key=value``).
        uses_memory: whether it keeps replay memory (then ``memory_size`` bounds it).
        offline: it sees every domain from the start (the ``joint`` upper bound), so the sequential
            metrics (ST, UT, BWT, FWT, forgetting, Table 4's curve) are not defined for it.
    """

    name = ""
    defaults: dict = {}
    fixed: dict = {}  # defaults an ablation pins (not overridable)
    choices: dict = {}  # a parameter whose values are names: the names it takes
    uses_memory = False
    offline = False  # trains on every domain at once (joint): its matrix rows are not a sequence of domains
    # Bumped when a strategy's algorithm changes, so that a run folder of the old algorithm is not taken for a
    # finished run of the new one (recorded in the fingerprint from 2 on). 2 (2026-12-17): memories hold distinct
    # tasks (every replay method), EWC's proximal penalty step, ESR in DER++ form, joint offline.
    version = 1

    def __init__(self, ctx: Context, params: dict | None = None):
        self.ctx = ctx
        self.cfg = ctx.cfg
        unknown = sorted(set(params or {}) - set(self.defaults))
        if unknown:
            known = ", ".join(sorted(self.defaults)) or "none"
            raise VlnclError(f"strategy {self.name!r} has no parameter {', '.join(unknown)} (its parameters: {known})")
        pinned = sorted(set(params or {}) & set(self.fixed))
        if pinned:
            raise VlnclError(f"strategy {self.name!r} fixes {', '.join(pinned)} (it is an ablation); use the full method to change it")
        from ..values import check_setting

        self.p = {**self.defaults, **{k: check_setting(k, v, self.defaults[k], f"strategy {self.name!r}: --set")
                                      for k, v in (params or {}).items()}}
        for k, v in self.p.items():
            check_choice(type(self), k, v, f"strategy {self.name!r}")

    # ------------------------------------------------------------------ hooks
    # ------------------------------------------------------------------ hooks
    def before_domain(self, j: int, rng: np.random.Generator) -> None:
        pass

    def draw(self, j: int, rng: np.random.Generator) -> list[dict]:
        """The new tasks of one iteration: ``batch_size`` of domain j's adaptation stream."""
        return self.ctx.sample(self.ctx.adapt[j], self.cfg.batch_size, rng)

    def replay(self, rng: np.random.Generator) -> list[dict]:
        """Replayed tasks to add to the batch (none by default)."""
        return []

    def observe(self, new: list[dict], j: int, rng: np.random.Generator) -> None:
        """Called after each step with the new tasks (online memories insert here)."""

    def penalty(self) -> torch.Tensor | None:
        """An extra loss term (regularisers)."""
        return None

    def step(self, j: int, new: list[dict], rng: np.random.Generator, gen: torch.Generator) -> dict:
        """One iteration: SGD on L(new + replay) (+ penalty)."""
        batch = new + self.replay(rng)
        loss, logs = self.ctx.loss(batch, gen)
        pen = self.penalty()
        if pen is not None:
            loss = loss + pen
            logs["penalty"] = float(pen.detach())
        logs["grad_norm"] = self.ctx.backward(loss)
        self.ctx.sgd(self.cfg.lr)
        self.observe(new, j, rng)
        return logs

    def after_domain(self, j: int, rng: np.random.Generator) -> None:
        pass

    # ------------------------------------------------------------------ state (for resuming)
    def state_dict(self) -> dict:
        """Everything needed to resume at a domain boundary: JSON-able values and tensors only."""
        return {}

    def load_state_dict(self, state: dict) -> None:
        pass

    def resolved_params(self) -> dict:
        return dict(self.p)


STRATEGIES: dict[str, type[Strategy]] = {}


def register(name: str, **overrides):
    """Class decorator: register a strategy under ``name``; ``overrides`` fix some of its defaults (ablations)."""

    def deco(cls):
        if name in STRATEGIES:
            raise RuntimeError(f"strategy {name!r} registered twice")
        sub = type(cls.__name__ if not overrides else f"{cls.__name__}_{name.replace('-', '_')}", (cls,),
                   {"name": name, "defaults": {**cls.defaults, **overrides}, "fixed": dict(overrides),
                    "__module__": cls.__module__, "__doc__": cls.__doc__})
        STRATEGIES[name] = sub
        return cls

    return deco


def available() -> list[str]:
    from . import strategies  # noqa: F401  (registers them)

    return list(STRATEGIES)


def get_strategy(name: str) -> type[Strategy]:
    names = available()
    if name not in STRATEGIES:
        raise VlnclError(f"unknown method {name!r}; known methods: {', '.join(names)}")
    return STRATEGIES[name]


def config_dict(cfg: ContinualConfig) -> dict:
    return asdict(cfg)


@dataclass
class LearnedRates:
    """alpha: a learned, positive, per-element learning rate of the parameters' shapes (La-MAML, Dual-SR).

    The meta-gradient of the loss after an inner step theta' = theta - alpha o g
    with respect to alpha is  dL(theta')/d alpha = -g' o g  (g' the gradient at
    theta'): alpha should grow where the two gradients agree and shrink where
    they disagree. La-MAML takes an SGD step on alpha with a meta learning rate
    of about 0.1; at this model's gradient scale (per-element g' o g of about
    1e-6) that step moves alpha by a millionth of its value, so it would never
    learn. We take the same meta-gradient in log space, normalised per tensor
    and clipped to [-1, 1]:

        alpha <- clamp(alpha * exp(eta * clip(g' o g / (rms(g') rms(g)), -1, 1)), lo, hi)

    which keeps alpha positive by construction and changes it by at most a
    factor e^eta per step.
    """

    init: float
    meta_lr: float  # eta
    lo_factor: float = 0.01  # alpha stays within [init * lo_factor, init * hi_factor]
    hi_factor: float = 10.0
    alpha: dict[str, torch.Tensor] = field(default_factory=dict)

    def setup(self, params) -> None:
        if not self.alpha:
            self.alpha = {n: torch.full_like(p, self.init) for n, p in params}

    @torch.no_grad()
    def meta_step(self, g_after: dict[str, torch.Tensor], g_before: dict[str, torch.Tensor]) -> None:
        lo, hi = self.init * self.lo_factor, self.init * self.hi_factor
        for n, a in self.alpha.items():
            prod = g_after[n] * g_before[n]
            scale = g_after[n].pow(2).mean().sqrt() * g_before[n].pow(2).mean().sqrt()
            if float(scale) == 0.0:
                continue
            a.mul_(torch.exp(self.meta_lr * (prod / scale).clamp(-1.0, 1.0))).clamp_(lo, hi)

    def state_dict(self) -> dict:
        return {"alpha": {n: a.clone() for n, a in self.alpha.items()}}

    def load_state_dict(self, d: dict) -> None:
        self.alpha = {n: a.clone() for n, a in d["alpha"].items()}

    def summary(self) -> dict:
        flat = torch.cat([a.reshape(-1) for a in self.alpha.values()])
        return {"alpha_mean": float(flat.mean()), "alpha_min": float(flat.min()), "alpha_max": float(flat.max())}
