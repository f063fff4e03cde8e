"""Continual learning over task domains: the protocol loop, the memories and the registered strategies.

``vlncl run-continual`` drives :func:`vlncl.continual.protocol.run_continual`;
strategies live in :mod:`vlncl.continual.strategies`, one small file each.
"""

from .base import PRESET_CONTINUAL, ContinualConfig, Strategy, available, get_strategy, register

__all__ = ["PRESET_CONTINUAL", "ContinualConfig", "Strategy", "available", "get_strategy", "register"]
