"""Checks of every number a user or a file can give: command-line options and ``--set`` values.

A bad value is an error naming the option and what was expected; nothing is silently replaced
by a default, and NaN and infinities are refused everywhere.
"""

from __future__ import annotations

import argparse
import math

from .errors import VlnclError


def count(minimum: int = 0, maximum: int | None = None):
    """An argparse ``type`` for an integer in [minimum, maximum]."""

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if v < minimum or (maximum is not None and v > maximum):
            upper = f" and at most {maximum}" if maximum is not None else ""
            raise argparse.ArgumentTypeError(f"expected a whole number of at least {minimum}{upper}, got {v}")
        return v

    parse.__name__ = "count"
    return parse


def real(low: float | None = None, high: float | None = None, low_open: bool = False):
    """An argparse ``type`` for a finite number in [low, high] (``(low, high]`` with ``low_open``)."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
        too_low = low is not None and (v <= low if low_open else v < low)
        if too_low or (high is not None and v > high):
            lo = "" if low is None else f"{'above' if low_open else 'at least'} {low:g}"
            hi = "" if high is None else f"at most {high:g}"
            raise argparse.ArgumentTypeError(f"expected a number {' and '.join(x for x in (lo, hi) if x)}, got {v:g}")
        return v

    parse.__name__ = "number"
    return parse


def check_setting(name: str, value, default, where: str = "--set"):
    """A ``--set`` value checked against its default: the same type, finite, not negative; fractions below 1.

    ``bool`` is its own type (``true`` is not a number), an ``int`` may stand for a ``float``, and a
    setting whose name says it is a dropout rate must lie in [0, 1).
    """
    kind = type(default)
    ok = (isinstance(value, bool) if kind is bool
          else (isinstance(value, (int, float)) and not isinstance(value, bool)) if kind is float
          else (isinstance(value, int) and not isinstance(value, bool)) if kind is int
          else isinstance(value, kind))
    if not ok:
        article = "an" if kind.__name__[0] in "aeiou" else "a"
        raise VlnclError(f"{where} {name}={value!r}: expected {article} {kind.__name__} (like its default, {default!r})")
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if not math.isfinite(value):
            raise VlnclError(f"{where} {name}={value!r}: expected a finite number")
        if value < 0:
            raise VlnclError(f"{where} {name}={value!r}: expected a number of at least 0")
        if "dropout" in name and not value < 1:
            raise VlnclError(f"{where} {name}={value!r}: a dropout rate must be below 1")
        if kind is float:
            value = float(value)
    return value
