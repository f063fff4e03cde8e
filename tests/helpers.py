"""Helpers shared by test modules (import as ``from helpers import ...``)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ASSETS = ROOT / "assets" / "scenes"


def committed_scene_dirs() -> list[Path]:
    """Every scene of every committed set (assets/scenes/<set>/scenes.txt)."""
    out = []
    for listing in sorted(ASSETS.glob("*/scenes.txt")):
        out += [listing.parent / sid for sid in listing.read_text().split()]
    return out
TINY_RES = 32  # view size of the test feature store (tests/conftest.py tiny_store)
