"""What every command shares: NAME=VALUE pairs, argument types, and the usage error."""
from __future__ import annotations

import argparse
import sys
from typing import Mapping

from ..analyses.assessment import safety_line


class UsageError(ValueError):
    """A command-line argument that cannot be used; the message names the option."""


def parse_set(items: list[str] | None, flag: str = "--set") -> dict[str, float]:
    """NAME=VALUE pairs of the option `flag` to a dict (values in SI units); UsageError naming
    the option and the item for one that is not NAME=VALUE with a number."""
    out = {}
    for item in items or []:
        if "=" not in item:
            raise UsageError(f"{flag} {item!r}: expected NAME=VALUE")
        k, v = item.split("=", 1)
        try:
            out[k.strip()] = float(v)
        except ValueError:
            raise UsageError(f"{flag} {item!r}: {v!r} is not a number") from None
    return out


def print_safety(s: Mapping) -> None:
    """Y/Q, Nadal's limit and the wheel unloading on one line (a wheel_safety result), then each
    of its warnings as a `warning:` line on stderr."""
    print(f"safety   {safety_line(s)}")
    for w in s["warnings"]:
        print(f"warning: {w}", file=sys.stderr)


def positive(kind):
    """An argparse type: `kind` (int or float) > 0."""
    def conv(s: str):
        try:
            x = kind(s)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{s!r} is not a number") from None
        if not x > 0:
            raise argparse.ArgumentTypeError(f"{s!r} must be > 0")
        return x
    return conv
