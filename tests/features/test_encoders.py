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
    # ReLU6 outputs, then averaged: in [0, 6]. Swish (the wrongly wired network) goes negative.
    assert (a >= 0.0).all() and (a <= 6.0).all()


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
    """The model normalises uint8 input itself; it must equal the Lite scaling (x - 127) / 128 done in numpy."""
    import torch

    imgs = _images(4, 64, seed=3)
    x = (imgs.astype(np.float32) - 127.0) / 128.0
    assert np.allclose(preprocess(imgs, encoder.spec.mean, encoder.spec.std), x.transpose(0, 3, 1, 2), atol=1e-6)
    with torch.inference_mode():
        ref = encoder.core(torch.from_numpy(np.ascontiguousarray(x.transpose(0, 3, 1, 2)))).numpy()
    assert np.abs(encoder.encode(imgs) - ref).max() < 1e-3 * max(1.0, np.abs(ref).max())


def test_lite0_is_the_pretrained_network():
    """ReLU6 everywhere (no Swish), the head loaded, and a version that sets it apart from the Swish-wired v1."""
    import torch

    e = Encoder("efficientnet-lite0", backend="torch")
    acts = {type(m).__name__ for m in e.core.modules() if "swish" in type(m).__name__.lower() or isinstance(m, torch.nn.ReLU6)}
    assert acts == {"ReLU6"}, acts
    w, b = e.head
    assert w.shape == (1000, 1280) and b.shape == (1000,)
    assert e.describe()["encoder_version"] == 2 and "-v2-" in e.onnx_path().name


def test_imagenet_class_names():
    from vlncl.features.encoders import imagenet_classes

    names = imagenet_classes()
    assert len(names) == 1000 and names[258] == "Samoyed" and names[894] == "wardrobe" and names[861] == "toilet_seat"
