"""Progress bars of long work, one look for every command: tqdm on stderr, as wide as the terminal,
with the work's unit; a command's ``--no-progress`` turns its bars off (``enabled=False``: a bar
that shows nothing and costs nothing). Bars are context managers, closed before an error is printed."""

from __future__ import annotations

import sys

from tqdm import tqdm


def progress_bar(
    total: int | None, desc: str, unit: str, enabled: bool = True, initial: int = 0, smoothing: float = 0.3
) -> tqdm:
    """A bar over ``total`` ``unit``s (None: count without a total) labelled ``desc``, starting at
    ``initial``; ``smoothing`` as tqdm's (0: the average rate so far, 1: the latest)."""
    return tqdm(total=total, desc=desc, unit=unit, initial=initial, smoothing=smoothing, file=sys.stderr,
                dynamic_ncols=True, disable=not enabled)  # fmt: skip
