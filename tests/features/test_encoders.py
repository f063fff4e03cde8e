"""Encoders: registry, shapes, determinism, and the two backends agreeing."""

from __future__ import annotations

import numpy as np
import pytest

from vlncl.errors import DependencyNotInstalled, VlnclError
from vlncl.features.encoders import Encoder, encoder_names, get_encoder_spec, preprocess


def _images(n=12, size=64, seed=0):
    rng = np.random.default_rng(seed)
    base = rng.integers(0, 255, (n, 8, 8, 3)).astype(np.uint8)
    return np.repeat(np.repeat(base, size // 8, 1), size // 8, 2)  # blocky images, not pure noise


def test_registry_lists_names_on_unknown():
    assert {"efficientnet-lite0", "resnet18", "resnet50"} <= set(encoder_names())
    with pytest.raises(VlnclError, match="unknown encoder 'vit'.*efficientnet-lite0"):
        get_encoder_spec("vit")


def test_resnet_says_what_is_missing():
    try:
        import torchvision  # noqa: F401
    except ImportError:
        with pytest.raises(DependencyNotInstalled, match="torchvision"):
            Encoder("resnet18", backend="torch")
    else:
        with pytest.raises(VlnclError, match="VLNCL_RESNET18_WEIGHTS"):
            Encoder("resnet18", backend="torch")


def test_shape_dtype_determinism(encoder):
    imgs = _images()
    a, b = encoder.encode(imgs), encoder.encode(imgs)
    assert a.shape == (12, 1280) and a.dtype == np.float32
    assert np.array_equal(a, b)
    assert np.abs(a[0] - a[1]).mean() > 1e-3  # different images, different features
    assert (a >= -1.0).all()  # swish outputs, then averaged: bounded below by -0.28 per unit


def test_onnxruntime_agrees_with_torch(encoder):
    imgs = _images(8, 96, seed=1)
    t = Encoder("efficientnet-lite0", backend="torch").encode(imgs)
    o = encoder.encode(imgs)
    assert np.abs(t - o).max() < 1e-3 * max(1.0, np.abs(t).max())
    assert encoder.onnx_path().is_file() and encoder.weights_hash in encoder.onnx_path().name


def test_bad_input_and_backend():
    with pytest.raises(VlnclError, match="uint8 images"):
        preprocess(np.zeros((2, 8, 8), np.uint8))
    with pytest.raises(VlnclError, match="unknown encoder backend"):
        Encoder(backend="tensorrt")


def test_in_graph_normalisation_matches_reference(encoder):
    """The model normalises uint8 input itself; it must equal ImageNet normalisation done in numpy."""
    import torch

    imgs = _images(4, 64, seed=3)
    with torch.inference_mode():
        ref = encoder.core(torch.from_numpy(preprocess(imgs))).numpy()
    assert np.abs(encoder.encode(imgs) - ref).max() < 1e-3 * max(1.0, np.abs(ref).max())
