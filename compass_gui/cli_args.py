"""What compass-cli's commands share about their arguments: ranged numbers, the deflector's range.

Its own module so that the commands' modules (cli_field, cli_book, …) and
``compass_gui.cli``, which imports them, can all use it without a cycle.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable
from typing import Any

__all__ = ["FORCE_RATIO_RANGE", "ranged"]

# Aboard, a deflector reads λ·h times what it reads ashore: about 0.5–1.2 on real ships;
# beyond this range the readings are of another instrument or mistyped.
FORCE_RATIO_RANGE = (0.02, 10.0)


def ranged(
    convert: Callable[[str], float],
    what: str,
    kind: str,
    low: float,
    high: float,
    between: str,
    *,
    example: str = "",
    high_open: bool = False,
) -> Callable[[str], Any]:
    """An argparse type: ``convert`` the text, refuse it outside [low, high] with one line.

    ``example`` is added to the message for a text that is no number
    ("write it like 2026.95"); ``high_open``: the range is [low, high).
    A typographic minus (−) reads as "-".
    """

    def parse(text: str) -> Any:
        try:
            value = convert(text.replace("\u2212", "-"))
        except ValueError:
            like = f"; write it like {example}" if example else ""
            raise argparse.ArgumentTypeError(f"{what} must be {kind}, got {text!r}{like}") from None
        above = value >= high if high_open else value > high
        if not math.isfinite(value) or value < low or above:
            raise argparse.ArgumentTypeError(f"{what} must be between {between}, got {text}")
        return value

    return parse
