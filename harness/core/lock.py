"""One writer per output folder: an OS file lock held while a command writes the folder.

``evaluate`` (a run folder), ``rescore`` (which writes tables into one) and ``collect`` (a dataset)
hold ``folder_lock(folder)`` for as long as they write: an exclusive ``fcntl.flock`` on
``<folder>/.sumodrive.lock``, which holds the writer's pid. A second writer is refused at once in
one line naming that pid (``SumodriveError``, exit 2), before it writes anything. The kernel
drops the lock when its process dies, even by ``kill -9``, so a killed run never blocks the next
one; a lock file left behind then is harmless (the next writer takes it over). A writer that ends
normally removes the file. No reader takes the lock (``replay``, ``report``, ``train`` read what
is there; every file is replaced atomically).
"""

from __future__ import annotations

import contextlib
import fcntl
import os
from collections.abc import Iterator
from pathlib import Path

from sumodrive.harness.core.errors import SumodriveError

LOCK_NAME = ".sumodrive.lock"


def holder_pid(path: Path) -> int | None:
    """The pid written in a lock file (None: unreadable or not written yet)."""
    try:
        text = Path(path).read_text().strip()
    except OSError:
        return None
    return int(text) if text.isdigit() else None


@contextlib.contextmanager
def folder_lock(folder: str | os.PathLike, fix: str = "wait for it or use another --out") -> Iterator[Path]:
    """Hold the writer's lock of ``folder`` (an existing folder) while inside; a folder another
    process holds is a one-line ``SumodriveError`` ending in ``fix``."""
    path = Path(folder) / LOCK_NAME
    while True:
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise SumodriveError(f"{folder} cannot be locked for writing ({exc.strerror}); pass a writable folder") \
                from None  # fmt: skip
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:  # another process holds it
            os.close(fd)
            pid = holder_pid(path)
            raise SumodriveError(f"{folder} is being written by another sumodrive process "
                                 f"(pid {pid if pid is not None else 'unknown'}); {fix}") from None  # fmt: skip
        # the holder before us may have removed the file between our open and our lock: the lock
        # counts only on the file that is at the path now
        try:
            current = os.stat(path).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            current = False
        if current:
            break
        os.close(fd)
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield path
    finally:
        with contextlib.suppress(OSError):
            os.unlink(path)  # while still holding it: a waiting process then retries on a new file
        os.close(fd)
