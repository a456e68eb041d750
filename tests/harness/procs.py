"""Process helpers for the signal tests."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path


def process_group(pgid: int) -> list[int]:
    """Live (not zombie) processes of process group ``pgid`` (Linux ``/proc``)."""
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            pids.append(int(stat.parent.name))
    return pids


def left_behind(pgid: int, within_s: float = 15.0) -> list[int]:
    """The processes of group ``pgid`` still alive after waiting up to ``within_s`` for them to go."""
    gone = time.monotonic() + within_s
    while process_group(pgid) and time.monotonic() < gone:
        time.sleep(0.1)
    return process_group(pgid)


def kill_group(pgid: int) -> None:
    """SIGKILL whatever of group ``pgid`` is still alive (a test's clean-up)."""
    for pid in process_group(pgid):
        os.kill(pid, signal.SIGKILL)
