"""Fine-tuning: SGD on each new domain's stream and nothing else. The lower bound."""

from __future__ import annotations

from ..base import Strategy, register


@register("finetune")
class Finetune(Strategy):
    """Naive sequential fine-tuning (Avalanche's ``Naive``)."""
