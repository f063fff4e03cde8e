"""Shared fixtures: the committed scene sets, and paths."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ASSETS = ROOT / "assets" / "scenes"


def committed_scene_dirs() -> list[Path]:
    """Every scene of every committed set (assets/scenes/<set>/scenes.txt)."""
    out = []
    for listing in sorted(ASSETS.glob("*/scenes.txt")):
        out += [listing.parent / sid for sid in listing.read_text().split()]
    return out


@pytest.fixture(scope="session")
def tiny_dir() -> Path:
    d = ASSETS / "tiny"
    assert (d / "scenes.txt").is_file(), "assets/scenes/tiny is missing: run `vlncl build-scenes --set tiny --out assets/scenes/tiny`"
    return d


@pytest.fixture(scope="session", autouse=True)
def _isolated_cache(tmp_path_factory):
    """Exported ONNX files go to a per-session folder, not ~/.cache."""
    import os

    old = os.environ.get("VLNCL_CACHE")
    os.environ["VLNCL_CACHE"] = str(tmp_path_factory.mktemp("vlncl-cache"))
    yield
    if old is None:
        os.environ.pop("VLNCL_CACHE", None)
    else:
        os.environ["VLNCL_CACHE"] = old


@pytest.fixture(scope="session")
def encoder():
    from vlncl.features.encoders import Encoder

    return Encoder("efficientnet-lite0", backend="onnxruntime", batch_size=72)
