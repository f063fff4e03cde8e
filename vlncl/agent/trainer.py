"""Training and evaluation of the base agent: ``vlncl train-base`` and ``vlncl evaluate``.

Each iteration draws a batch of train instructions and runs two rollouts on
it: teacher forcing (IL + HT + T) and student forcing with sampled actions
(RL + HT + T); the weighted sum is minimised with AdamW. Batches come from an
RNG seeded by (seed, iteration), so a run resumed from a checkpoint draws the
same batches as an uninterrupted one. Checkpoints are written atomically and
loaded with ``weights_only=True``. Multi-process training uses
torch.distributed (``torchrun``; gloo on CPU, nccl on GPU) with
DistributedDataParallel: each rank takes its slice of every batch.
"""

from __future__ import annotations

import io
import json
import math
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch

from ..errors import VlnclError
from ..io import atomic_write_bytes
from ..metrics import Geodesic, episode_metrics, summarise
from .env import NavEnv
from ..values import check_setting
from .model import ModelConfig, Navigator, config_problems
from .rollout import Batcher, LossWeights, rollout


@dataclass
class TrainConfig:
    """One train-base run."""

    iterations: int = 1500  # optimiser steps
    batch_size: int = 16  # instructions per step (across all ranks)
    lr: float = 5e-4  # AdamW learning rate
    # "constant", or "cosine": lr * (1 + cos(pi * i / iterations)) / 2 at step i, from lr down to 0 at the last step
    lr_schedule: str = "constant"
    weight_decay: float = 0.01
    grad_clip: float = 2.0  # gradient-norm clip
    eval_every: int = 250  # iterations between evaluations on val_seen / val_unseen
    eval_episodes: int = 200  # instructions per evaluation split (0 = all)
    ckpt_every: int = 100  # iterations between checkpoints
    max_actions: int = 15
    seed: int = 0
    blind: bool = False  # blank the instruction (the instruction-blind baseline)
    word_dropout: float = 0.0  # share of an instruction's words replaced by <unk> in each training rollout
    # Decay of an exponential moving average of the weights (Polyak averaging), bias-corrected: after step t the
    # average is sum_s d^(t-s) w_s / sum_s d^(t-s), so it holds no trace of the initial weights. 0: off. When on,
    # the checkpoint's "model" is the average (what evaluate and run-continual load) and "train_model" holds the
    # raw weights that training goes on from. It draws no random numbers: training is the same with it or without.
    ema: float = 0.0
    weights: LossWeights = field(default_factory=LossWeights)


LR_SCHEDULES = ("constant", "cosine")


def lr_at(cfg: TrainConfig, step: int) -> float:
    """The learning rate of optimiser step ``step`` (0-based): a function of the step alone, so a resumed run
    takes the same rates as one that never stopped."""
    if cfg.lr_schedule == "cosine":
        return cfg.lr * 0.5 * (1.0 + math.cos(math.pi * step / max(cfg.iterations, 1)))
    return cfg.lr


def set_seed(seed: int) -> None:
    torch.manual_seed(seed)
    np.random.seed(seed % (2**32))  # only for third-party code; ours passes Generators explicitly


def instructions_of(episodes: list[dict]) -> list[dict]:
    from ..data.r2r import expand_instructions

    return expand_instructions(episodes)


def encode_batch(tok, items: list[dict], blind: bool, device: str) -> torch.Tensor:
    ids = [tok.encode("" if blind else it["instruction"]) for it in items]
    return torch.tensor(tok.pad(ids), dtype=torch.long, device=device)


def drop_words(tokens: torch.Tensor, tok, p: float, generator: torch.Generator) -> torch.Tensor:
    """``tokens`` with each word (not <cls>, <sep> or padding) replaced by <unk> with probability ``p``.

    A regulariser against leaning on a few words (a common one in VLN training): the agent must
    follow an instruction with some of its words missing, so it learns to use the rest. No draw is
    made at ``p == 0`` or where there are no words (a blind run's blanked instructions), so such a run
    is the same as one without dropout.
    """
    if p <= 0:
        return tokens
    words = (tokens != tok.pad_id) & (tokens != tok.cls_id) & (tokens != tok.sep_id)
    if not words.any():
        return tokens
    hit = torch.rand(tokens.shape, generator=generator) < p
    return torch.where(words & hit, torch.full_like(tokens, tok.unk_id), tokens)


# --------------------------------------------------------------------------- checkpoints


def _weights(model) -> dict:
    return {k: v.detach().cpu() for k, v in _unwrap(model).state_dict().items()}


# Fields added after the benchmark was frozen, with their "off" values: a checkpoint records them only when
# they are on, so a checkpoint of the frozen recipe has the bytes it had before they existed (the final runs
# name their base agent by sha256).
LATER_TRAIN_FIELDS = {"ema": 0.0}
LATER_WEIGHT_FIELDS = {"goal": 0.0, "progress": 0.0, "match": 0.0, "stop_contrast": 0.0}
LATER_MODEL_FIELDS = {"stop_here": False, "progress_monitor": False, "match_head": False}


def recorded_model_config(mcfg: ModelConfig) -> dict:
    """The model config a checkpoint records: :data:`LATER_MODEL_FIELDS` are left out where they are off."""
    return {k: v for k, v in asdict(mcfg).items() if not (k in LATER_MODEL_FIELDS and v == LATER_MODEL_FIELDS[k])}


def recorded_train_config(cfg: TrainConfig) -> dict:
    """The train config a checkpoint records: :data:`LATER_TRAIN_FIELDS` and :data:`LATER_WEIGHT_FIELDS` are
    left out where they are off."""
    out = _plain(asdict(cfg))
    for k, off in LATER_TRAIN_FIELDS.items():
        if out.get(k) == off:
            out.pop(k)
    for k, off in LATER_WEIGHT_FIELDS.items():
        if out["weights"].get(k) == off:
            out["weights"].pop(k)
    return out


def save_checkpoint(path: Path, model, optim, step: int, cfg: TrainConfig, mcfg: ModelConfig, extra: dict | None = None,
                    average=None) -> None:
    """Atomic: written to a temporary file in the same folder, then renamed.

    ``average``: the weight average (:attr:`TrainConfig.ema`); then it is the checkpoint's ``model`` and ``model``'s
    own weights go to ``train_model``.
    """
    state = {
        "model": _weights(model if average is None else average),
        **({"train_model": _weights(model)} if average is not None else {}),
        "optim": optim.state_dict() if optim is not None else {},
        "step": int(step),
        "train_config": recorded_train_config(cfg),
        "model_config": recorded_model_config(mcfg),
        "extra": extra or {},
    }
    buf = io.BytesIO()
    torch.save(state, buf)
    atomic_write_bytes(path, buf.getvalue())


def _plain(d):
    return json.loads(json.dumps(d))


def load_checkpoint(path: Path, mcfg: ModelConfig | None = None) -> dict:
    """Load with ``weights_only=True``; a model config that differs from ``mcfg`` is an error listing the fields."""
    path = Path(path)
    if not path.is_file():
        raise VlnclError(f"{path}: checkpoint not found")
    with open(path, "rb") as f:
        head = f.read(4)
    if not (head.startswith(b"PK\x03\x04") or head[:1] == b"\x80"):  # torch.save writes a zip (or, before 1.6, a pickle)
        raise VlnclError(f"{path}: not a vlncl checkpoint (not a file torch.save wrote: it starts with {head!r})")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # unpickling errors come in many types
        first = (str(e).strip().splitlines() or [""])[0]  # torch's unpickling messages run to a dozen lines
        raise VlnclError(f"{path}: not a readable vlncl checkpoint ({type(e).__name__}: {first})") from None
    if not isinstance(state, dict) or not isinstance(state.get("model"), dict) or not isinstance(state.get("model_config"), dict):
        raise VlnclError(f"{path}: not a vlncl checkpoint (expected a train-base checkpoint: a dict with 'model' "
                         f"weights and a 'model_config'; got {type(state).__name__}"
                         f"{' with keys ' + ', '.join(map(str, list(state)[:5])) if isinstance(state, dict) else ''})")
    for k, want in (("step", int), ("train_config", dict), ("extra", dict)):
        if k in state and not isinstance(state[k], want):
            raise VlnclError(f"{path}: field {k!r} is {type(state[k]).__name__}, expected {want.__name__}")
    if "train_model" in state and not isinstance(state["train_model"], dict):
        raise VlnclError(f"{path}: field 'train_model' is {type(state['train_model']).__name__}, expected dict")
    weight_sets = [k for k in ("model", "train_model") if k in state]
    bad = [(s, k) for s in weight_sets for k, v in state[s].items() if not isinstance(v, torch.Tensor)]
    if bad:
        raise VlnclError(f"{path}: weight {bad[0][1]!r} of {bad[0][0]!r} is not a tensor")
    tc = state.get("train_config", {})
    for k, default in (("max_actions", 15), ("blind", False)):
        if k in tc:
            check_setting(k, tc[k], default, f"{path}: train_config")
    if "max_actions" in tc and tc["max_actions"] < 1:
        raise VlnclError(f"{path}: train_config max_actions={tc['max_actions']}: expected at least 1")
    bad = [(s, k) for s in weight_sets for k, v in state[s].items() if v.is_floating_point() and not torch.isfinite(v).all()]
    if bad:
        raise VlnclError(f"{path}: weight {bad[0][1]!r} of {bad[0][0]!r} holds NaN or infinite values ({len(bad)} such tensors)")
    model_config(path, state)  # unknown fields or values of the wrong type fail here
    _check_feature_record_shape(path, state.get("extra", {}).get("features"))
    _check_weights_fit(path, state)  # here, not after the inputs are built: a wrong checkpoint costs nothing
    if mcfg is not None:
        # A field the checkpoint predates takes its default (new fields default to the old behaviour).
        defaults = asdict(ModelConfig(vocab_size=mcfg.vocab_size))
        saved = {**defaults, **state.get("model_config", {})}
        diff = [f"{k}: checkpoint {saved.get(k)!r}, expected {v!r}" for k, v in asdict(mcfg).items() if saved.get(k) != v]
        if diff:
            hint = ""
            if saved.get("attr_dim") != mcfg.attr_dim:
                hint = ("; attr_dim follows weights.attr, so resume with the weights.attr the run began with"
                        if not (saved.get("attr_dim") and mcfg.attr_dim) else
                        "; attr_dim is the size of the attribute vocabulary (vlncl.agent.attributes.ATTRIBUTES), which "
                        "grew with generator 4's kinds of objects: a run begun before that cannot be resumed")
            raise VlnclError(f"{path}: made with another model config ({'; '.join(diff)}){hint}")
    return state


def _check_feature_record_shape(path, rec) -> None:
    """The checkpoint's record of its features (``extra.features``): absent, or settings of plain values."""
    if rec is None:
        return
    if not isinstance(rec, dict):
        raise VlnclError(f"{path}: field 'extra.features' is {type(rec).__name__}, expected the record of the "
                         "features it was trained on (an object of settings)")
    for k, v in rec.items():
        if not isinstance(v, (str, int, float, bool)) and v is not None:
            raise VlnclError(f"{path}: field 'extra.features.{k}' is {type(v).__name__}, expected a string or a number")


def _check_weights_fit(path, state: dict) -> None:
    """Every weight of the model that ``model_config`` describes is in the checkpoint with its shape, and no other
    (the model is built to read its shapes: a fraction of a second, where the meta device's first use takes 14 s)."""
    want = Navigator(model_config(path, state)).state_dict()
    have = state["model"]
    missing = [k for k in want if k not in have]
    extra = [k for k in have if k not in want]
    wrong = [k for k in want if k in have and tuple(have[k].shape) != tuple(want[k].shape)]
    if missing or extra or wrong:
        what = (f"size mismatch for {wrong[0]}: the checkpoint has {tuple(have[wrong[0]].shape)}, the model "
                f"{tuple(want[wrong[0]].shape)}" if wrong else
                f"missing {', '.join(missing[:3])}" if missing else f"unexpected {', '.join(extra[:3])}")
        n = len(missing) + len(extra) + len(wrong)
        raise VlnclError(f"{path}: its weights do not fit the model its model_config describes ({what}"
                         f"{f'; {n} such weights' if n > 1 else ''})")


def model_config(path, state: dict) -> ModelConfig:
    """The checkpoint's :class:`ModelConfig`: each field known and of its type (a field it predates takes its default)."""
    from dataclasses import fields

    saved = state["model_config"]
    known = {f.name: f.default for f in fields(ModelConfig)}
    unknown = sorted(set(saved) - set(known))
    if unknown:
        raise VlnclError(f"{path}: model_config has unknown field(s) {', '.join(map(repr, unknown))} "
                         f"(made by a newer vlncl, or not by vlncl; known: {', '.join(known)})")
    if "vocab_size" not in saved:
        raise VlnclError(f"{path}: model_config has no 'vocab_size'")
    out = {}
    for k, v in saved.items():
        default = known[k] if k != "vocab_size" else 1
        out[k] = check_setting(k, v, default, f"{path}: model_config")
        if isinstance(v, (int, float)) and not isinstance(v, bool) and k not in ("dropout", "feat_dropout", "attr_dim") and not v > 0:
            raise VlnclError(f"{path}: model_config {k}={v!r}: expected a number above 0")
    cfg = ModelConfig(**out)
    problems = config_problems(cfg, state.get("train_config", {}).get("max_actions"))
    if problems:
        raise VlnclError(f"{path}: model_config cannot be built: {'; '.join(problems)}")
    return cfg


def load_navigator(path, state: dict, device: str = "cpu") -> Navigator:
    """The checkpoint's navigator, its weights loaded; weights that do not fit the config are an error naming the file."""
    nav = Navigator(model_config(path, state))
    load_weights(nav, path, state)
    return nav.to(device)


def load_weights(nav: Navigator, path, state: dict, key: str = "model") -> None:
    """Load a checkpoint's weights (``key``: ``model``, or ``train_model``, the raw weights of a run with a weight
    average) into ``nav``; weights that do not fit its config are an error naming the file."""
    try:
        nav.load_state_dict(state[key])
    except RuntimeError as e:
        lines = [x.strip() for x in str(e).splitlines() if x.strip()]
        raise VlnclError(f"{path}: its weights do not fit the model its model_config describes "
                         f"({lines[1] if len(lines) > 1 else lines[0] if lines else 'load_state_dict failed'})") from e


def read_log(path: Path) -> list[dict]:
    """A train-base log (JSONL, one record per iteration), checked to be one: a foreign file beside a checkpoint is
    refused rather than appended to."""
    from ..io import read_lines

    recs = []
    for n, line in enumerate(read_lines(path, "training log"), 1):
        try:
            r = json.loads(line)
        except json.JSONDecodeError:
            r = None
        if not (isinstance(r, dict) and isinstance(r.get("iter"), int) and not isinstance(r.get("iter"), bool)):
            raise VlnclError(f"{path} line {n}: not a train-base log record (a JSON object with 'iter'); this file is "
                             "not vlncl's: move it aside or choose another --out")
        recs.append(r)
    return recs


def _where(obs) -> str:
    """How to name an observation provider's features in a message."""
    store = getattr(obs, "store", None)
    return str(store.path) if store is not None else "live rendering"


def check_features(path, state: dict, obs) -> None:
    """Refuse features other than those the checkpoint at ``path`` recorded (see ``check_feature_record``)."""
    from ..features.observations import check_feature_record

    check_feature_record(path, state.get("extra", {}).get("features"), obs, _where(obs))


def _unwrap(model):
    return model.module if hasattr(model, "module") else model


# --------------------------------------------------------------------------- evaluation


def evaluate(model, env: NavEnv, batcher: Batcher, tok, episodes: list[dict], batch_size: int = 16,
             limit: int = 0, blind: bool = False, decisions: dict | None = None) -> tuple[dict, list[dict]]:
    """Greedy rollouts; returns (summary metrics, R2R-format trajectories).

    ``decisions``, when a dict is given, is filled with each instruction's decision steps:
    ``instr_id -> [{"at": viewpoint, "node": k, "actions": [[key, p, kind], ...]}, ...]``, the model's
    action distribution at each step, made at trajectory node ``k`` (its ``DECISION_TOP`` most likely
    actions; ``key`` is ``STOP`` or a viewpoint, ``kind`` is ``stop``, ``candidate`` (a neighbour) or
    ``jump`` (back to a visited node, walked along the graph)).
    """
    model.eval()
    items = instructions_of(episodes)
    if limit:
        items = items[:limit]
    dists = {s: Geodesic(env.graphs[s]) for s in sorted({it["scan"] for it in items})}
    per, traj = [], []
    memo: dict = {}  # viewpoint -> its projected image tokens, made once per evaluation (the weights are fixed here)
    with torch.inference_mode():
        for i in range(0, len(items), batch_size):
            chunk = items[i : i + batch_size]
            out = rollout(_unwrap(model), env, batcher, chunk, encode_batch(tok, chunk, blind, "cpu"), dists, "greedy",
                          memo=memo, collect=decisions is not None)
            if decisions is not None:
                _record_decisions(decisions, chunk, out["steps"], out["trajectories"], env.graphs)
            for it, path, st in zip(chunk, out["trajectories"], out["states"]):
                g = env.graphs[it["scan"]]
                per.append(episode_metrics(g, dists[it["scan"]], path, it["path"]))
                traj.append({"instr_id": it["instr_id"], "trajectory": [[v, 0.0, 0.0] for v in path]})
    model.train()
    return summarise(per), traj


DECISION_TOP = 8  # actions kept per decision step in an evaluation's decisions


def _record_decisions(into: dict, chunk: list[dict], steps: list, trajectories: list[list[str]], graphs) -> None:
    """Each agent's per-step action distribution (see :func:`evaluate`), from a greedy rollout's ``steps``."""
    from .rollout import STOP

    where = [0] * len(chunk)  # per agent, the trajectory index it stands at (a jump walks several nodes)
    for logits, keys, active in steps:
        probs = torch.softmax(logits.float(), dim=-1).cpu().numpy()
        for b, on in enumerate(active):
            if not on:
                continue
            traj, merged = trajectories[b], {}
            here = traj[min(where[b], len(traj) - 1)]
            near = graphs[chunk[b]["scan"]].adj[here]
            for i, k in enumerate(keys[b]):
                if k is None:
                    continue
                kind = "stop" if k == STOP else ("candidate" if k in near else "jump")
                p, _ = merged.get(k, (0.0, kind))
                merged[k] = (p + float(probs[b, i]), kind)
            top = sorted(merged.items(), key=lambda kv: -kv[1][0])[:DECISION_TOP]
            into.setdefault(chunk[b]["instr_id"], []).append(
                {"at": here, "node": where[b], "actions": [[k, round(p, 4), kind] for k, (p, kind) in top]})
            best = top[0][0]
            if best != STOP:  # advance to the chosen node's (last) place in the trajectory
                later = [i for i in range(where[b] + 1, len(traj)) if traj[i] == best]
                if later:
                    where[b] = later[0]


# --------------------------------------------------------------------------- training


def _dist_info():
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    return world, rank


def init_distributed(device: str = "cpu") -> torch.device:
    """Under torchrun, join the process group (once) and take this rank's device; alone, just the device."""
    world, _ = _dist_info()
    dev = torch.device(device)
    if world > 1 and dev.type == "cuda":
        dev = torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
        torch.cuda.set_device(dev)
    if world > 1 and not torch.distributed.is_initialized():
        torch.distributed.init_process_group("nccl" if dev.type == "cuda" else "gloo")
    return dev


def rank0_first(build, device: str = "cpu"):
    """``build()`` on rank 0 while the other ranks wait, then on the others (which find everything built).

    Under torchrun two ranks building one work folder would race on the same feature parts and
    episode files; here rank 0 builds what is missing, tells the others whether it succeeded, and
    only then do they resolve the (now existing) inputs. A failure on rank 0 becomes one error on every rank.
    """
    world, rank = _dist_info()
    if world == 1:
        return build()
    init_distributed(device)
    status: list = [None]
    out, error = None, None
    if rank == 0:
        try:
            out = build()
            status = ["ok"]
        except VlnclError as e:
            status, error = [str(e)], e
    torch.distributed.broadcast_object_list(status, src=0)
    if status[0] != "ok":
        # torchrun stops the other ranks as soon as one exits, so the other ranks say their line first, and
        # rank 0 (which says its line through the command's error path) leaves only after them.
        if rank != 0:
            import sys

            print(f"vlncl: error: rank {rank}: rank 0 could not build the inputs: {status[0]}", file=sys.stderr, flush=True)
        torch.distributed.barrier()
        torch.distributed.destroy_process_group()
        if rank != 0:
            raise SystemExit(VlnclError.exit_code)
        raise error
    return out if rank == 0 else build()


class IterationLoss(torch.nn.Module):
    """One training iteration's loss as a module, so DistributedDataParallel wraps exactly one forward per backward.

    ``forward`` runs the teacher-forced and the sampled rollout of one batch and
    returns the summed loss; the navigator inside is called once per step.
    """

    def __init__(self, navigator: Navigator):
        super().__init__()
        self.nav = navigator

    def forward(self, env, batcher, items, tokens, dists, weights, gen):
        t_out = rollout(self.nav, env, batcher, items, tokens, dists, "teacher", weights)
        s_out = rollout(self.nav, env, batcher, items, tokens, dists, "sample", weights, gen)
        logs = {**t_out["losses"], **s_out["losses"]}
        return t_out["loss"] + s_out["loss"], {k: float(v.detach()) for k, v in logs.items()}


def train(model_cfg: ModelConfig, cfg: TrainConfig, env: NavEnv, tok, train_eps: list[dict], out: Path,
          val: dict[str, list[dict]] | None = None, progress: bool = True, log_path: Path | None = None,
          stop_after: int | None = None, device: str = "cpu", episode_version: int | None = None,
          attributes: dict | None = None) -> dict:
    """Train (or resume) the navigator; writes ``out`` (the checkpoint) and a JSONL log beside it.

    ``episode_version``: the version of the episodes' generator (recorded, and checked when resuming);
    by default the current generator's, for episodes made by this code. ``attributes``: the targets of the
    attribute losses (:func:`vlncl.agent.attributes.viewpoint_targets`), needed when ``cfg.weights.attr > 0`` or
    ``cfg.weights.goal > 0``.

    Args:
        stop_after: stop after this many iterations of this call (to test resuming).
        device: where the model runs (``cpu``, ``cuda``; under torchrun on GPUs each rank takes ``cuda:LOCAL_RANK``).
    """
    world, rank = _dist_info()
    dev = init_distributed(device)
    set_seed(cfg.seed)
    nav = Navigator(model_cfg).to(dev)
    optim = torch.optim.AdamW(nav.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    start = 0
    out = Path(out)
    from ..features.observations import feature_record

    features = feature_record(env.obs)
    if episode_version is None:
        from ..data.episodes import EPISODE_VERSION as episode_version
    if out.is_file():
        state = load_checkpoint(out, model_cfg)
        check_features(out, state, env.obs)
        from ..data.episodes import recorded_episode_version

        had = recorded_episode_version(out, state)
        if had != episode_version:
            raise VlnclError(f"{out}: trained on episodes of version {had}, not {episode_version}; it cannot go on "
                             "training on these (move it aside, or name another --out)")
        recorded_ema = float(state.get("train_config", {}).get("ema", 0.0) or 0.0)
        if ("train_model" in state) != (cfg.ema > 0) or recorded_ema != cfg.ema:
            raise VlnclError(f"{out}: trained with train.ema={recorded_ema}, not {cfg.ema}; a weight average cannot be "
                             "switched on, off or changed in the middle of a run (move it aside, or name another --out)")
        load_weights(nav, out, state, "train_model" if cfg.ema > 0 else "model")
        if state["optim"]:
            optim.load_state_dict(state["optim"])
        start = state["step"]
    average = None
    if cfg.ema > 0 and rank == 0:  # only rank 0 evaluates and saves
        import copy

        average = copy.deepcopy(nav).eval()
        if out.is_file():
            load_weights(average, out, state)
        for q in average.parameters():
            q.requires_grad_(False)
    step_loss = IterationLoss(nav)
    if world > 1:
        step_loss = torch.nn.parallel.DistributedDataParallel(step_loss, find_unused_parameters=True,
                                                              device_ids=[dev.index] if dev.type == "cuda" else None)
    wants_attr = cfg.weights.attr > 0 or cfg.weights.goal > 0
    if wants_attr and (attributes is None or not model_cfg.attr_dim):
        raise VlnclError("weights.attr > 0 or weights.goal > 0 needs the attribute targets and a model with attr_dim > 0")
    batcher = Batcher(env, model_cfg.feat_dim, str(dev), attributes if wants_attr else None)
    items = instructions_of(train_eps)
    dists = {s: Geodesic(env.graphs[s]) for s in sorted({it["scan"] for it in items})}
    log_path = log_path or out.with_suffix(".jsonl")
    from tqdm import tqdm

    if rank == 0:  # the log keeps what the checkpoint holds: lines after its step (a kill after them) are dropped
        from ..io import atomic_write_text

        kept = [r for r in read_log(log_path) if r["iter"] <= start]
        atomic_write_text(log_path, "".join(json.dumps(r) + "\n" for r in kept))
    bar = tqdm(total=cfg.iterations, initial=start, desc="train-base", disable=not progress or rank != 0)
    last_eval: dict = {}
    it, done_now = start, 0
    t0 = time.perf_counter()
    while it < cfg.iterations:
        rng = np.random.default_rng([cfg.seed, it])
        idx = rng.choice(len(items), size=min(cfg.batch_size, len(items)), replace=False)
        mine = [items[i] for i in idx[rank::world]]
        gen = torch.Generator().manual_seed(int(rng.integers(2**31)) + rank)
        # Dropout draws from torch's global RNG; reseeding it per iteration makes a resumed run exact.
        torch.manual_seed(int(rng.integers(2**31)) + rank)
        nav.train()
        try:
            tokens = drop_words(encode_batch(tok, mine, cfg.blind, "cpu"), tok, cfg.word_dropout, gen)
            loss, logs = step_loss(env, batcher, mine, tokens, dists, cfg.weights, gen)
        except FloatingPointError:
            loss, logs = torch.tensor(float("nan")), {}
        if not torch.isfinite(loss):
            raise VlnclError(f"loss became {loss.item()} at iteration {it}; stopped, keeping the last good checkpoint {out}")
        optim.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(nav.parameters(), cfg.grad_clip)
        if cfg.lr_schedule != "constant":
            for group in optim.param_groups:
                group["lr"] = lr_at(cfg, it)
        optim.step()
        it += 1
        done_now += 1
        if average is not None:  # step it of the bias-corrected average: w = (1 - d) / (1 - d^it)
            w = (1.0 - cfg.ema) / (1.0 - cfg.ema ** it)
            with torch.no_grad():
                for q, p in zip(average.parameters(), nav.parameters()):
                    q.lerp_(p.detach(), w)
        logs = {"loss": float(loss.detach()), **{f"loss/{k}": v for k, v in logs.items()}}
        if world > 1:  # each rank's losses are of its slice of the batch: the log gets the mean over the ranks
            keys = sorted(logs)  # the same keys on every rank (they follow the config)
            vals = torch.tensor([logs[k] for k in keys], dtype=torch.float64)
            torch.distributed.all_reduce(vals)
            logs = dict(zip(keys, (vals / world).tolist()))
        rec = {"iter": it, **{k: round(v, 5) for k, v in logs.items()}}
        if val and rank == 0 and (it % cfg.eval_every == 0 or it == cfg.iterations):
            for split, eps in val.items():
                m, _ = evaluate(nav if average is None else average, env, batcher, tok, eps, limit=cfg.eval_episodes, blind=cfg.blind)
                last_eval[split] = m
                rec.update({f"eval/{split}/{k}": round(v, 3) for k, v in m.items()})
        if rank == 0:
            with open(log_path, "a") as f:
                f.write(json.dumps(rec) + "\n")
            if it % cfg.ckpt_every == 0 or it == cfg.iterations:
                save_checkpoint(out, nav, optim, it, cfg, model_cfg, {"eval": last_eval, "features": features,
                                                                   "episodes": {"version": episode_version}}, average)
            bar.set_postfix(loss=f"{logs['loss']:.3f}", sr=f"{last_eval.get('val_unseen', {}).get('sr', float('nan')):.1f}")
            bar.update()
        if stop_after is not None and done_now >= stop_after:
            break
    bar.close()
    if rank == 0 and it % cfg.ckpt_every != 0:
        save_checkpoint(out, nav, optim, it, cfg, model_cfg, {"eval": last_eval, "features": features,
                                                                   "episodes": {"version": episode_version}}, average)
    return {"iterations": it, "seconds": round(time.perf_counter() - t0, 2), "eval": last_eval,
            "model": nav if average is None else average}
