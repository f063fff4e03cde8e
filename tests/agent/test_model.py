"""The navigator's shapes, and the history attention mask following the visited graph."""

from __future__ import annotations

import torch

from vlncl.agent.model import CrossModalLayer, ModelConfig, Navigator, attention_bias, build_attention_mask, grid_centres


def _obs(B=2, C=3, H=4, D=32):
    g = torch.Generator().manual_seed(0)
    adj = torch.zeros(B, H, H, dtype=torch.bool)
    for i in range(H - 1):  # a chain 0-1-2-3
        adj[:, i, i + 1] = adj[:, i + 1, i] = True
    return {
        "views": torch.randn(B, 36, D, generator=g), "view_angles": torch.randn(B, 36, 4, generator=g),
        "cand_feats": torch.randn(B, C, D, generator=g), "cand_angles": torch.randn(B, C, 5, generator=g),
        "cand_mask": torch.tensor([[True, True, False]] * B),
        "hist_feats": torch.randn(B, H, D, generator=g), "hist_angles": torch.randn(B, H, 4, generator=g),
        "hist_steps": torch.arange(H).repeat(B, 1), "hist_xy": torch.randn(B, H, 2, generator=g),
        "hist_mask": torch.tensor([[True] * H, [True] * (H - 1) + [False]]), "hist_adj": adj,
        "hist_action_mask": torch.tensor([[True] * (H - 1) + [False]] * B),
    }


def test_output_shapes_and_masking():
    cfg = ModelConfig(vocab_size=50, feat_dim=32, hidden=32, heads=4)
    m = Navigator(cfg).eval()
    ids = torch.tensor([[2, 5, 6, 7, 3, 0], [2, 8, 3, 0, 0, 0]])
    out = m(m.encode_text(ids), _obs())
    assert out["logits"].shape == (2, 1 + 3 + 4) and out["target_logits"].shape == (2, 25)
    neg = torch.finfo(torch.float32).min
    assert (out["logits"][:, 3] == neg).all()  # padded candidate
    assert out["logits"][1, 1 + 3 + 3] == neg  # padded history node
    assert (out["logits"][:, 1 + 3 + 3] == neg).all()  # the current node is not a jump target
    assert torch.isfinite(out["logits"][:, :3]).all()
    assert grid_centres(cfg)[:, 0].unique().tolist() == [-12.0, -6.0, 0.0, 6.0, 12.0]


def test_attention_mask_follows_adjacency():
    # Hand-made visited graph: 0-1, 1-2, 0-3 (no 1-3, 2-3, 0-2).
    H = 4
    adj = torch.zeros(1, H, H, dtype=torch.bool)
    for a, b in [(0, 1), (1, 2), (0, 3)]:
        adj[0, a, b] = adj[0, b, a] = True
    valid = torch.ones(1, 1 + H + 2, dtype=torch.bool)
    allowed = build_attention_mask(valid, slice(1, 1 + H), adj)[0]
    hist = allowed[1 : 1 + H, 1 : 1 + H]
    expect = adj[0] | torch.eye(H, dtype=torch.bool)
    assert torch.equal(hist, expect)
    assert allowed[0].all() and allowed[:, 0].all()  # the global token sees and is seen by all


def test_masked_history_attention_blocks_non_neighbours():
    """Perturbing a node that is not adjacent to node 0 leaves node 0's output unchanged; a neighbour changes it."""
    torch.manual_seed(0)
    H, h = 4, 16
    layer = CrossModalLayer(h, 2, dropout=0.0).eval()
    adj = torch.zeros(1, H, H, dtype=torch.bool)
    for a, b in [(0, 1), (1, 2), (2, 3)]:
        adj[0, a, b] = adj[0, b, a] = True
    allowed = build_attention_mask(torch.ones(1, H, dtype=torch.bool), slice(0, H), adj)
    x = torch.randn(1, H, h)
    bias = attention_bias(allowed)
    base = layer(x, bias)[0, 0]
    far = x.clone()
    far[0, 3] += 5.0
    near = x.clone()
    near[0, 1] += 5.0
    assert torch.allclose(layer(far, bias)[0, 0], base, atol=1e-6)
    assert not torch.allclose(layer(near, bias)[0, 0], base, atol=1e-3)


def test_start_frame_rotates_by_the_start_heading():
    """(x right, y forward) of the start heading: a goal straight ahead is +y whatever way the agent faces."""
    import math

    import numpy as np

    from vlncl.agent.rollout import target_cell, to_start_frame

    for h in (0.0, math.pi / 2, math.pi, 4.0):
        ahead = np.array([math.sin(h), math.cos(h)]) * 6.0  # 6 m along the heading (clockwise from +y)
        right = np.array([math.cos(h), -math.sin(h)]) * 6.0
        assert np.allclose(to_start_frame(ahead, h), [0, 6], atol=1e-5)
        assert np.allclose(to_start_frame(right, h), [6, 0], atol=1e-5)
    import torch

    grid = torch.tensor([[x, y] for y in (-6.0, 0.0, 6.0) for x in (-6.0, 0.0, 6.0)])
    # facing east (pi/2), a goal 6 m east is straight ahead: the cell (0, +6)
    assert target_cell(grid, np.zeros(2), np.array([6.0, 0.0]), heading=math.pi / 2) == 7
    assert target_cell(grid, np.zeros(2), np.array([6.0, 0.0])) == 5  # world frame: (+6, 0)
