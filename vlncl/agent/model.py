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


class CrossModalLayer(nn.Module):
    """Masked self-attention over the state tokens, cross-attention to the instruction, then an FFN."""

    def __init__(self, hidden: int, heads: int, dropout: float):
        super().__init__()
        self.heads = heads
        # Dropout only on the residual branches: attention-weight and FFN-inner dropout cost a third of a CPU
        # training step (random numbers for every (head, query, key) and every 4h-wide unit) and were not needed.
        self.self_attn = nn.MultiheadAttention(hidden, heads, batch_first=True)
        self.cross_attn = nn.MultiheadAttention(hidden, heads, batch_first=True)
        self.ffn = nn.Sequential(nn.Linear(hidden, 4 * hidden), nn.GELU(), nn.Linear(4 * hidden, hidden))
        self.n1, self.n2, self.n3 = nn.LayerNorm(hidden), nn.LayerNorm(hidden), nn.LayerNorm(hidden)
        self.drop = nn.Dropout(dropout)

    def forward(self, x, allowed, text=None, text_pad=None):
        # x: (B, T, h); allowed: (B, T, T) bool; text: (B, L, h); text_pad: (B, L) bool, True = padding.
        mask = (~allowed).repeat_interleave(self.heads, dim=0)  # (B*heads, T, T), True = blocked
        y, _ = self.self_attn(x, x, x, attn_mask=mask, need_weights=False)
        x = self.n1(x + self.drop(y))
        if text is not None:
            y, _ = self.cross_attn(x, text, text, key_padding_mask=text_pad, need_weights=False)
            x = self.n2(x + self.drop(y))
        return self.n3(x + self.drop(self.ffn(x)))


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
        return keep.to(self.word.weight.dtype) / (1 - p)

    def encode_text(self, ids: torch.Tensor):
        """(B, L) ids -> (B, L, h) word states, (B, L) padding mask, (B, h) sentence embedding."""
        pad = ids == 0
        pos = torch.arange(ids.shape[1], device=ids.device)[None]
        x = self.word(ids) + self.word_pos(pos)
        x = self.text_encoder(x, src_key_padding_mask=pad)
        return x, pad, x[:, 0]

    def forward(self, text, obs: dict) -> dict:
        """One decision step.

        Args:
            text: (words, padding, sentence) from :meth:`encode_text`.
            obs: batched tensors:
                ``views`` (B, 36, D), ``view_angles`` (B, 36, 4);
                ``cand_feats`` (B, C, D), ``cand_angles`` (B, C, 5), ``cand_mask`` (B, C);
                ``hist_feats`` (B, H, D), ``hist_angles`` (B, H, 4), ``hist_steps`` (B, H) long,
                ``hist_xy`` (B, H, 2), ``hist_mask`` (B, H), ``hist_adj`` (B, H, H), ``hist_action_mask`` (B, H);
                optionally ``feat_mask`` (B, D) from :meth:`feature_mask`.

        Returns:
            ``logits`` (B, 1 + C + H): stop, candidates, visited nodes (invalid ones at the dtype's minimum);
            ``hist_scores`` (B, H): the visited nodes' scores before the action mask (for the history teacher);
            ``target_logits`` (B, grid*grid).
        """
        words, pad, sent = text
        B = sent.shape[0]
        h = self.cfg.hidden
        te = self.type_emb.weight
        fm = obs.get("feat_mask")
        img = self.img if fm is None else (lambda f: self.img(f * fm[:, None].to(f.device)))
        glob = (sent + te[0])[:, None]  # (B, 1, h)
        hist = (img(obs["hist_feats"]) + self.hist_angle(obs["hist_angles"]) + self.step_emb(obs["hist_steps"])
                + self.hist_pos(sincos_position(obs["hist_xy"], h)) + te[1])  # (B, H, h)
        views = img(obs["views"]) + self.view_angle(obs["view_angles"]) + te[2]  # (B, 36, h)
        cands = img(obs["cand_feats"]) + self.cand_angle(obs["cand_angles"]) + te[3]  # (B, C, h)
        tgt = self.target_pos(sincos_position(self.grid, h))[None] * sent[:, None] + te[4]  # (B, 25, h)
        x = torch.cat([glob, hist, views, cands, tgt], dim=1)
        H, C, G = hist.shape[1], cands.shape[1], tgt.shape[1]
        ones = lambda n: torch.ones(B, n, dtype=torch.bool, device=x.device)  # noqa: E731
        valid = torch.cat([ones(1), obs["hist_mask"], ones(36), obs["cand_mask"], ones(G)], dim=1)
        hs = slice(1, 1 + H)
        allowed = build_attention_mask(valid, hs, obs["hist_adj"])
        for layer in self.layers:
            x = layer(x, allowed, words, pad)
        g = x[:, 0]  # (B, h)
        c0 = 1 + H + 36
        cand_tok, hist_tok, tgt_tok = x[:, c0 : c0 + C], x[:, hs], x[:, c0 + C :]
        stop = self.stop_head(g)  # (B, 1)
        cand_logit = self.act_head(cand_tok * g[:, None]).squeeze(-1)  # (B, C)
        hist_logit = self.act_head(hist_tok * g[:, None]).squeeze(-1)  # (B, H)
        neg = torch.finfo(x.dtype).min
        cand_logit = cand_logit.masked_fill(~obs["cand_mask"], neg)
        hist_scores = hist_logit.masked_fill(~obs["hist_mask"], neg)  # every visited node (history teacher)
        hist_logit = hist_logit.masked_fill(~(obs["hist_mask"] & obs["hist_action_mask"]), neg)
        return {
            "logits": torch.cat([stop, cand_logit, hist_logit], dim=1),
            "hist_scores": hist_scores,
            "target_logits": self.target_head(tgt_tok * g[:, None]).squeeze(-1),
        }
