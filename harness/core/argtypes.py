"""The bounds of every numeric flag, in one place: argparse ``type=`` functions.

Each takes the flag's text and returns the number or raises ``argparse.ArgumentTypeError`` with
what the flag must be and what it got; the parser prints that as one ``error:`` line, exit 2.
Every number is finite and within a range wide enough for any real use and narrow enough that no
request allocates or loops without end (``collect --hours 1e9``, ``train --hours inf``,
``replay --fps 0``, ``train --loader-workers -1`` are refused before anything runs).
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

#: The largest seed: SUMO's ``--seed`` is a C int.
MAX_SEED = 2**31 - 1


def _bounds(lo, hi, lo_open: bool) -> str:
    low = f"> {lo:g}" if lo_open else f">= {lo:g}"
    return f"{low} and <= {hi:g}" if hi is not None else low


def integer(lo: int, hi: int | None = None, what: str | None = None) -> Callable[[str], int]:
    """An integer in ``lo..hi`` (``hi`` None: no upper bound)."""
    what = what or {0: "a non-negative integer", 1: "a positive integer"}.get(lo, "an integer")

    def parse(text: str) -> int:
        try:
            value = int(text.strip())
        except ValueError:
            value = None
        if value is None or value < lo or (hi is not None and value > hi):
            raise argparse.ArgumentTypeError(f"must be {what} {_bounds(lo, hi, False)}, got {text!r}")
        return value

    parse.__name__ = "integer"
    return parse


def number(lo: float, hi: float | None = None, lo_open: bool = False, what: str = "a number") -> Callable[[str], float]:
    """A finite number in ``[lo, hi]`` (``(lo, hi]`` with ``lo_open``)."""

    def parse(text: str) -> float:
        try:
            value = float(text.strip())
        except ValueError:
            value = math.nan
        low_ok = value > lo if lo_open else value >= lo
        if not (math.isfinite(value) and low_ok and (hi is None or value <= hi)):
            raise argparse.ArgumentTypeError(f"must be {what} {_bounds(lo, hi, lo_open)}, got {text!r}")
        return value

    parse.__name__ = "number"
    return parse


def nonnegative_int(text: str) -> int:
    """Seeds and step counts: 0..``MAX_SEED``."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if not 0 <= value <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"must be a non-negative integer <= {MAX_SEED}, got {text!r}")
    return value


def probability(text: str) -> float:
    return number(0.0, 1.0, what="a probability")(text)


def fraction(text: str) -> float:
    """A share in (0, 1] (``--standstill-keep``)."""
    return number(0.0, 1.0, lo_open=True, what="a fraction")(text)


def weight(text: str) -> float:
    """A loss weight: 0 (off) up to 1e6."""
    return number(0.0, 1e6, what="a weight")(text)


def out_path(text: str) -> str:
    """An ``--out``: any path but the empty string (which would write into the current folder)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("must name a folder, got an empty string; pass e.g. --out results/my_run")
    return text


def file_path(text: str) -> str:
    """A file to write (``--video``, ``--out`` of a figure): not the empty string."""
    if not text.strip():
        raise argparse.ArgumentTypeError("must name a file, got an empty string")
    return text


#: The usual bounds, named: the flags of every subcommand use these.
WORKERS = integer(1, 1024)
WORKERS_OR_INLINE = integer(0, 1024, what="a non-negative integer (0: in this process)")
LOADER_WORKERS = integer(0, 64)
THREADS = integer(1, 1024)
EPOCHS = integer(1, 100_000)
BATCH = integer(1, 65_536)
STRIDE = integer(1, 10_000)
HOURS = number(0.0, 10_000.0, lo_open=True, what="a number of hours")
