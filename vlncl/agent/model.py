"""A structured-transformer navigator in the style of TD-STP (Zhao et al. 2022).

Tokens at each step, all of width ``hidden``:

* the instruction: word embeddings through a transformer, encoded once per episode;
  the sentence embedding is the output at ``<cls>``;
* a global token, initialised from the sentence embedding;
* history tokens, one per visited node: panorama feature + the action (sin/cos of
  heading and elevation) that reached it + time step + position (relative to the start);
* the 36 view features of the current panorama, with their angles;
* candidate tokens: the view feature towards each navigable neighbour, with its
  relative heading, elevation and distance;
* the 5 x 5 grid of target tokens, 6 m apart around the start, each a positional
  encoding of the cell centre multiplied by the sentence embedding.

The cross-modal layers self-attend over the non-text tokens and cross-attend to
the instruction. Among history tokens, attention is masked by the adjacency of
the visited graph with self-loops (M_H <- M_H * E). The action head scores the
global action space (stop, the candidates, and the visited nodes); the target
head scores the grid cells with an MLP on token * global token.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn


@dataclass
class ModelConfig:
    """Sizes of the navigator (the defaults train on a 2-core CPU; scale hidden/layers up for a GPU)."""

    vocab_size: int
    feat_dim: int = 1280  # image feature size (efficientnet-lite0)
    hidden: int = 128  # token width
    heads: int = 4
    text_layers: int = 2  # instruction encoder depth
    cross_layers: int = 2  # cross-modal depth
    dropout: float = 0.1  # on the residual branches of the transformer layers
    feat_dropout: float = 0.3  # EnvDrop-style: per-episode channel dropout of the image features (training only)
    max_text: int = 80  # tokenizer max length
    max_steps: int = 16  # time-step embeddings (max actions + 1)
    grid: int = 5  # target grid is grid x grid cells
    grid_spacing: float = 6.0  # metres between target cells
    # Frame of the history positions and the target grid: "world" (x east, y north, relative to the start)
    # or "start" (x right, y forward of the start heading). Every other input is egocentric, so in the
    # world frame the target at step 0 depends on the house's orientation, which an agent can only
    # memorise; "start" is the frame in which an instruction describes where the goal is.
    frame: str = "world"
    # Outputs of the candidate-attribute head (vlncl.agent.attributes; 0: no head). Set by the run from
    # weights.attr, not by hand.
    attr_dim: int = 0
    # Also score the stop as the current node: the stop logit adds the action head's score of the current
    # viewpoint's history token against the global token (as a candidate is scored), so the evidence that a
    # neighbour is where the instruction leads is also evidence about here. Off: the stop is the global token's
    # alone, as in the frozen benchmark's base agent. No weights of its own.
    stop_here: bool = False
    # A progress monitor (the Self-Monitoring agent, Ma et al. 2019): a head on the global token that
    # estimates how much of the way to the goal has been walked. Set by the run from weights.progress, not by hand.
    progress_monitor: bool = False
    # An instruction-trajectory matching head (the matching task of AuxRN, Zhu et al. 2020, and HAMT's ITM):
    # from the global token at the end of the teacher's path, is this the instruction of the path walked? Set by
    # the run from weights.match, not by hand.
    match_head: bool = False


def config_problems(cfg: ModelConfig, max_actions: int | None = None) -> list[str]:
    """What makes a model config unbuildable or unrunnable (empty: fine). ``max_actions`` is the run's episode cap."""
    out = []
    if cfg.hidden % cfg.heads:
        out.append(f"hidden={cfg.hidden} is not divisible by heads={cfg.heads}")
    if cfg.hidden % 4:
        out.append(f"hidden={cfg.hidden} is not divisible by 4 (the 2-D position encoding takes hidden/4 per part)")
    if cfg.max_text < 3:
        out.append(f"max_text={cfg.max_text}: an instruction needs at least 3 tokens (<cls>, a word, <sep>)")
    if cfg.frame not in ("world", "start"):
        out.append(f"frame={cfg.frame!r}: expected 'world' or 'start'")
    if max_actions is not None and cfg.max_steps < max_actions + 1:
        out.append(f"max_steps={cfg.max_steps} is below max_actions + 1 = {max_actions + 1} (one step embedding per action)")
    return out


def sincos_position(xy: torch.Tensor, dim: int, scale: float = 10.0) -> torch.Tensor:
    """Sinusoidal encoding of 2D positions in metres: (..., 2) -> (..., dim)."""
    quarter = dim // 4
    freqs = torch.exp(torch.arange(quarter, dtype=xy.dtype, device=xy.device) * (-math.log(scale * 100) / max(quarter, 1)))
    parts = []
    for k in range(2):
        a = xy[..., k : k + 1] * freqs  # (..., quarter)
        parts += [torch.sin(a), torch.cos(a)]
    out = torch.cat(parts, dim=-1)
    if out.shape[-1] < dim:
        out = torch.nn.functional.pad(out, (0, dim - out.shape[-1]))
    return out


def grid_centres(cfg: ModelConfig) -> torch.Tensor:
    """(grid*grid, 2) cell centres around the start, e.g. x, y in {-12, -6, 0, 6, 12} m; not rotated."""
    r = (torch.arange(cfg.grid, dtype=torch.float32) - (cfg.grid - 1) / 2) * cfg.grid_spacing
    yy, xx = torch.meshgrid(r, r, indexing="ij")
    return torch.stack([xx.reshape(-1), yy.reshape(-1)], dim=-1)


def build_attention_mask(valid: torch.Tensor, hist_slice: slice, hist_adj: torch.Tensor) -> torch.Tensor:
    """Allowed-attention matrix (B, T, T), True = may attend.

    Every valid token may attend to every valid token, except that history
    tokens attend to each other only along edges of the visited graph, plus
    self-loops: M_H <- M_H * (E + I).

    Args:
        valid: (B, T) bool, real (non-padding) tokens.
        hist_slice: where the history tokens sit in the sequence.
        hist_adj: (B, H, H) bool adjacency of the visited nodes (H = hist_slice length).
    """
    B, T = valid.shape
    allowed = valid[:, :, None] & valid[:, None, :]  # (B, T, T)
    H = hist_adj.shape[-1]
    eye = torch.eye(H, dtype=torch.bool, device=valid.device)[None]
    hist_ok = (hist_adj | eye) & valid[:, hist_slice, None] & valid[:, None, hist_slice]
    allowed[:, hist_slice, hist_slice] = hist_ok
    # A padding token attends to itself only, so no row is empty (softmax stays finite).
    allowed |= torch.eye(T, dtype=torch.bool, device=valid.device)[None] & ~valid[:, :, None]
    return allowed


def attention_bias(allowed: torch.Tensor, dtype: torch.dtype = torch.float32) -> torch.Tensor:
    """(B, T, T) allowed -> (B, 1, T, T) additive bias, 0 or -inf: made once per step, shared by every head and layer."""
    bias = torch.zeros(allowed.shape, dtype=dtype, device=allowed.device)
    return bias.masked_fill_(~allowed, float("-inf"))[:, None]


def fast_dropout(x: torch.Tensor, p: float, training: bool) -> torch.Tensor:
    """Inverted dropout whose keep-mask comes from 16-bit random integers, four to a 64-bit draw.

    On a CPU this is about 3.5 times cheaper than ``torch.nn.functional.dropout``
    (0.28 against 0.97 ms on a (16, 75, 128) tensor, 2 cores), whose Bernoulli
    draws were a tenth of a training step. The drop probability is rounded to a
    multiple of 1/65536 (0.1 -> 0.100006) and the scale uses the rounded value, so
    the expectation is exact. Other devices use torch's own dropout.
    """
    if not training or p <= 0:
        return x
    if x.device.type != "cpu":
        return F.dropout(x, p, True)
    cut = round(p * 65536)
    n = x.numel()
    bits = torch.randint(-(2**63), 2**63 - 1, ((n + 3) // 4,), dtype=torch.int64).view(torch.int16)[:n].view(x.shape)
    keep = bits >= cut - 32768
    return x * (keep.to(x.dtype) * (65536.0 / (65536 - cut)))


def _split(t: torch.Tensor, heads: int) -> torch.Tensor:
    """(N, T, h) -> (N, heads, T, h / heads)."""
    N, T, h = t.shape
    return t.view(N, T, heads, h // heads).transpose(1, 2)


def _merge(t: torch.Tensor) -> torch.Tensor:
    """(N, heads, T, d) -> (N, T, heads * d)."""
    N, H, T, d = t.shape
    return t.transpose(1, 2).reshape(N, T, H * d)


class CrossModalLayer(nn.Module):
    """Masked self-attention over the state tokens, cross-attention to the instruction, then an FFN.

    The two ``nn.MultiheadAttention`` modules hold the weights (so checkpoints keep their names);
    attention runs through ``scaled_dot_product_attention`` directly, which lets the instruction's
    keys and values be projected once per rollout (:meth:`text_keys`) instead of at every step.
    """

    def __init__(self, hidden: int, heads: int, dropout: float):
        super().__init__()
        self.heads = heads
        self.p = dropout
        # Dropout only on the residual branches: attention-weight and FFN-inner dropout cost a third of a CPU
        # training step (random numbers for every (head, query, key) and every 4h-wide unit) and were not needed.
        self.self_attn = nn.MultiheadAttention(hidden, heads, batch_first=True)
        self.cross_attn = nn.MultiheadAttention(hidden, heads, batch_first=True)
        self.ffn = nn.Sequential(nn.Linear(hidden, 4 * hidden), nn.GELU(), nn.Linear(4 * hidden, hidden))
        self.n1, self.n2, self.n3 = nn.LayerNorm(hidden), nn.LayerNorm(hidden), nn.LayerNorm(hidden)

    def text_keys(self, words: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(B, L, h) instruction states -> this layer's cross-attention keys and values, each (B, heads, L, d)."""
        h = words.shape[-1]
        ca = self.cross_attn
        k, v = F.linear(words, ca.in_proj_weight[h:], ca.in_proj_bias[h:]).chunk(2, dim=-1)
        return _split(k, self.heads), _split(v, self.heads)

    def forward(self, x, bias, text=None, text_bias=None):
        """x: (N, T, h); bias: (N, 1, T, T) from :func:`attention_bias`; text: (keys, values) from
        :meth:`text_keys` for the same N rows; text_bias: (N, 1, 1, L), -inf at the instruction's padding."""
        h = x.shape[-1]
        sa = self.self_attn
        q, k, v = (_split(t, self.heads) for t in F.linear(x, sa.in_proj_weight, sa.in_proj_bias).chunk(3, dim=-1))
        y = sa.out_proj(_merge(F.scaled_dot_product_attention(q, k, v, attn_mask=bias)))
        x = self.n1(x + fast_dropout(y, self.p, self.training))
        if text is not None:
            ca = self.cross_attn
            q = _split(F.linear(x, ca.in_proj_weight[:h], ca.in_proj_bias[:h]), self.heads)
            y = ca.out_proj(_merge(F.scaled_dot_product_attention(q, text[0], text[1], attn_mask=text_bias)))
            x = self.n2(x + fast_dropout(y, self.p, self.training))
        return self.n3(x + fast_dropout(self.ffn(x), self.p, self.training))


@dataclass
class TextState:
    """An instruction batch encoded once per rollout: what every decision step reads of it."""

    words: torch.Tensor  # (B, L, h) word states
    pad: torch.Tensor  # (B, L) bool, True = padding
    sent: torch.Tensor  # (B, h) sentence embedding (the output at <cls>)
    keys: list  # per cross-modal layer, (keys, values) of the cross-attention, each (B, heads, L, d)
    bias: torch.Tensor  # (B, 1, 1, L) additive cross-attention bias (-inf at padding)
    targets: torch.Tensor  # (B, grid*grid, h) target tokens (cell encoding x sentence embedding)

    def take(self, rows: torch.Tensor | None) -> "TextState":
        """The rows of some episodes, in the given order (``None``: all, as they are)."""
        if rows is None:
            return self
        # index_select, not t[rows]: rows repeat (one per step of an agent), and the backward of advanced indexing
        # with repeated indices accumulates in a thread-dependent order on a CPU (two identical runs differed).
        sel = lambda t: t.index_select(0, rows)  # noqa: E731
        return TextState(sel(self.words), sel(self.pad), sel(self.sent), [(sel(k), sel(v)) for k, v in self.keys],
                         sel(self.bias), sel(self.targets))


class Navigator(nn.Module):
    """The structured-transformer agent. See the module docstring for the tokens and heads."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.cfg = cfg
        h = cfg.hidden
        self.word = nn.Embedding(cfg.vocab_size, h, padding_idx=0)
        self.word_pos = nn.Embedding(cfg.max_text, h)
        layer = nn.TransformerEncoderLayer(h, cfg.heads, 4 * h, cfg.dropout, batch_first=True, activation="gelu")
        self.text_encoder = nn.TransformerEncoder(layer, cfg.text_layers, enable_nested_tensor=False)
        self.img = nn.Sequential(nn.Linear(cfg.feat_dim, h), nn.LayerNorm(h))
        self.view_angle = nn.Linear(4, h)
        self.cand_angle = nn.Linear(5, h)
        self.hist_angle = nn.Linear(4, h)
        self.step_emb = nn.Embedding(cfg.max_steps, h)
        self.hist_pos = nn.Linear(h, h)
        self.target_pos = nn.Linear(h, h)
        self.type_emb = nn.Embedding(5, h)  # global, history, view, candidate, target
        self.layers = nn.ModuleList(CrossModalLayer(h, cfg.heads, cfg.dropout) for _ in range(cfg.cross_layers))
        self.stop_head = nn.Linear(h, 1)
        self.act_head = nn.Sequential(nn.Linear(h, h), nn.GELU(), nn.Linear(h, 1))
        self.target_head = nn.Sequential(nn.Linear(h, h), nn.GELU(), nn.Linear(h, 1))
        if cfg.attr_dim:  # only then: checkpoints of models without it keep loading strictly
            self.attr_head = nn.Linear(h, cfg.attr_dim)
        if cfg.progress_monitor:  # made last, so that every other weight draws the initial values it draws without it
            self.progress_head = nn.Linear(h, 1)
        if cfg.match_head:  # after it, for the same reason
            self.match_head = nn.Linear(h, 1)
        self.register_buffer("grid", grid_centres(cfg), persistent=False)

    def feature_mask(self, batch: int, generator: torch.Generator | None = None) -> torch.Tensor | None:
        """(B, feat_dim) channel-dropout mask for one rollout, or None when not training.

        The same image-feature channels are dropped for every view, candidate and
        history token of an episode, as EnvDrop's environmental dropout does
        (Tan et al. 2019): it looks like one consistent, different-looking house
        rather than per-pixel noise, which is what closes the seen/unseen gap.
        """
        p = self.cfg.feat_dropout
        if not self.training or p <= 0:
            return None
        keep = torch.rand(batch, self.cfg.feat_dim, generator=generator) >= p
        return (keep.to(self.word.weight.dtype) / (1 - p)).to(self.word.weight.device)

    def encode_text(self, ids: torch.Tensor) -> TextState:
        """(B, L) ids -> the instruction's states, its cross-attention keys per layer and the target tokens."""
        pad = ids == 0
        pos = torch.arange(ids.shape[1], device=ids.device)[None]
        x = self.word(ids) + self.word_pos(pos)
        x = self.text_encoder(x, src_key_padding_mask=pad)
        sent = x[:, 0]
        bias = torch.zeros(pad.shape, dtype=x.dtype, device=x.device).masked_fill_(pad, float("-inf"))[:, None, None]
        h = self.cfg.hidden
        targets = self.target_pos(sincos_position(self.grid, h))[None] * sent[:, None] + self.type_emb.weight[4]
        return TextState(x, pad, sent, [layer.text_keys(x) for layer in self.layers], bias, targets)

    def project(self, feats: torch.Tensor, feat_mask: torch.Tensor | None = None) -> torch.Tensor:
        """(N, K, D) image features -> (N, K, h), the image projection's linear part (before its LayerNorm).

        It is affine, so the projection of a panorama's mean feature is the mean of its views'
        projections: a rollout projects each panorama's 36 views once and takes the candidates
        (a subset of the views) and the history token (the mean) from them.
        """
        if feat_mask is not None:
            feats = feats * feat_mask[:, None]
        return self.img[0](feats)

    def image_tokens(self, projected: torch.Tensor) -> torch.Tensor:
        """The LayerNorm that finishes the image projection."""
        return self.img[1](projected)

    def forward(self, text: TextState, obs: dict) -> dict:
        """One decision step from raw features (the reference path; rollouts call :meth:`decide`).

        Args:
            text: from :meth:`encode_text`.
            obs: batched tensors:
                ``views`` (B, 36, D), ``view_angles`` (B, 36, 4);
                ``cand_feats`` (B, C, D), ``cand_angles`` (B, C, 5), ``cand_mask`` (B, C);
                ``hist_feats`` (B, H, D) (each visited node's mean view feature), ``hist_angles`` (B, H, 4),
                ``hist_steps`` (B, H) long, ``hist_xy`` (B, H, 2), ``hist_mask`` (B, H), ``hist_adj`` (B, H, H),
                ``hist_action_mask`` (B, H); optionally ``feat_mask`` (B, D) from :meth:`feature_mask`;
                ``hist_here`` (B,) long, the current viewpoint's history slot, when ``cfg.stop_here``.

        Returns: as :meth:`decide`.
        """
        fm = obs.get("feat_mask")
        tok = lambda f: self.image_tokens(self.project(f, fm))  # noqa: E731
        return self.decide(text, {**obs, "view_img": tok(obs["views"]), "cand_img": tok(obs["cand_feats"]),
                                  "hist_img": tok(obs["hist_feats"])})

    def decide(self, text: TextState, p: dict) -> dict:
        """One decision step of N agents whose image tokens are already projected.

        Args:
            text: from :meth:`encode_text`; ``p["rows"]`` (N,) long, if present, picks each agent's
                instruction row (a rollout's active agents, or every step of a teacher-forced rollout at once).
            p: ``view_img`` (N, 36, h), ``cand_img`` (N, C, h), ``hist_img`` (N, H, h) image tokens
                (:meth:`image_tokens`), and the angles, steps, positions and masks named in :meth:`forward`.

        Returns:
            ``logits`` (N, 1 + C + H): stop, candidates, visited nodes (invalid ones at the dtype's minimum);
            ``hist_scores`` (N, H): the visited nodes' scores before the action mask (for the history teacher);
            ``target_logits`` (N, grid*grid);
            ``attr_logits`` (N, C, attr_dim), when the model has the candidate-attribute head;
            ``goal_attr_logits`` (N, attr_dim), the same head on the global token, when ``p["goal_attr"]``;
            ``progress`` (N,) in (-1, 1), the progress monitor's estimate, when the model has it;
            ``match`` (N,), the logit that the instruction is the walked path's, when the model has the matching head.
        """
        t = text.take(p.get("rows"))
        N = t.sent.shape[0]
        h = self.cfg.hidden
        te = self.type_emb.weight
        glob = (t.sent + te[0])[:, None]  # (N, 1, h)
        hist = (p["hist_img"] + self.hist_angle(p["hist_angles"]) + self.step_emb(p["hist_steps"])
                + self.hist_pos(sincos_position(p["hist_xy"], h)) + te[1])  # (N, H, h)
        views = p["view_img"] + self.view_angle(p["view_angles"]) + te[2]  # (N, 36, h)
        cands = p["cand_img"] + self.cand_angle(p["cand_angles"]) + te[3]  # (N, C, h)
        x = torch.cat([glob, hist, views, cands, t.targets], dim=1)
        H, C, G = hist.shape[1], cands.shape[1], t.targets.shape[1]
        ones = lambda n: torch.ones(N, n, dtype=torch.bool, device=x.device)  # noqa: E731
        valid = torch.cat([ones(1), p["hist_mask"], ones(36), p["cand_mask"], ones(G)], dim=1)
        hs = slice(1, 1 + H)
        bias = attention_bias(build_attention_mask(valid, hs, p["hist_adj"]), x.dtype)
        for layer, kv in zip(self.layers, t.keys):
            x = layer(x, bias, kv, t.bias)
        g = x[:, 0]  # (N, h)
        c0 = 1 + H + 36
        cand_tok, hist_tok, tgt_tok = x[:, c0 : c0 + C], x[:, hs], x[:, c0 + C :]
        stop = self.stop_head(g)  # (N, 1)
        if self.cfg.stop_here:  # the current node scored as a candidate is: is here where the instruction leads?
            here = hist_tok.gather(1, p["hist_here"].view(N, 1, 1).expand(-1, 1, h)).squeeze(1)  # (N, h)
            stop = stop + self.act_head(here * g)
        cand_logit = self.act_head(cand_tok * g[:, None]).squeeze(-1)  # (N, C)
        hist_logit = self.act_head(hist_tok * g[:, None]).squeeze(-1)  # (N, H)
        neg = torch.finfo(x.dtype).min
        cand_logit = cand_logit.masked_fill(~p["cand_mask"], neg)
        hist_scores = hist_logit.masked_fill(~p["hist_mask"], neg)  # every visited node (history teacher)
        hist_logit = hist_logit.masked_fill(~(p["hist_mask"] & p["hist_action_mask"]), neg)
        out = {
            "logits": torch.cat([stop, cand_logit, hist_logit], dim=1),
            "hist_scores": hist_scores,
            "target_logits": self.target_head(tgt_tok * g[:, None]).squeeze(-1),
        }
        if self.cfg.attr_dim:
            out["attr_logits"] = self.attr_head(cand_tok)
            if p.get("goal_attr"):  # the goal-attribute loss: what the global token expects the goal to show
                out["goal_attr_logits"] = self.attr_head(g)
        if self.cfg.progress_monitor:
            out["progress"] = torch.tanh(self.progress_head(g)).squeeze(-1)
        if self.cfg.match_head:
            out["match"] = self.match_head(g).squeeze(-1)
        return out
