"""Fixtures for the continual tests (the tiny base checkpoint and inputs are in tests/conftest.py)."""

from __future__ import annotations

import pytest


@pytest.fixture
def cl_cfg():
    from vlncl.continual import ContinualConfig

    return ContinualConfig(iterations=2, batch_size=3, replay_size=3, memory_size=6, eval_batch=16)
