"""Atomic file writes: a temporary file in the same folder, flushed to disk, then ``os.replace``.

A reader (or a run that is killed half-way) never sees half a file: the path holds either the old
content or the new. Every writer of results, datasets, checkpoints and images goes through here.
An ``OSError`` on the way (a full disk: ``write`` raises one without a file name) names ``path``,
so that the CLI's one-line message says which file could not be written.

**Modes.** A file written here gets the mode ``open()`` would give a new file: ``0o666`` less the
process's umask (``-rw-r--r--`` under the usual ``022``), not ``tempfile.mkstemp``'s ``0o600``, so
that colleagues and web servers can read results and reports wherever the umask lets them. A file
replaced gets it too (``open()`` would keep the old file's mode; a table rewritten after every
episode follows the umask of the command that wrote it last). The
umask is read from ``/proc/self/status`` (Linux: no side effect, safe beside other threads) at
each write, so a umask the process changes is honoured as ``open()`` honours it; where that file
has no ``Umask:`` line it is read once, when this module is imported, by setting and restoring it.
Folders are made with ``Path.mkdir``, which the umask governs already.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO

FILE_MODE = 0o666  # what open() asks for; the umask takes its bits away


def _proc_umask() -> int | None:
    """The umask from ``/proc/self/status`` (Linux 4.7+); None where it cannot be read."""
    try:
        with open("/proc/self/status", encoding="ascii", errors="replace") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    return None


def _swapped_umask() -> int:
    """The umask by setting it and setting it back: not safe while other threads create files, so
    done once, at import (a fallback where ``/proc`` has none)."""
    mask = os.umask(0o077)
    os.umask(mask)
    return mask


_proc = _proc_umask()
_IMPORT_UMASK: int = _swapped_umask() if _proc is None else _proc
del _proc


def current_umask() -> int:
    """The process's umask, read without changing it where ``/proc`` allows (see the module)."""
    mask = _proc_umask()
    return _IMPORT_UMASK if mask is None else mask


def new_file_mode() -> int:
    """The permission bits ``open()`` gives a new file: ``0o666 & ~umask``."""
    return FILE_MODE & ~current_umask()


@contextmanager
def atomic_file(path: str | os.PathLike, mode: str = "wb") -> Iterator[IO]:
    """Open a temporary file next to ``path`` for writing; on success it replaces ``path``.

    On an exception the temporary file is removed and ``path`` is left as it was."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as exc:
        raise named(exc, path) from None
    try:
        text = {} if "b" in mode else {"encoding": "utf-8", "newline": ""}
        with os.fdopen(fd, mode, **text) as f:
            with contextlib.suppress(PermissionError):  # a file system that keeps no modes: as mkstemp made it
                os.fchmod(f.fileno(), new_file_mode())  # mkstemp makes 0o600: the mode open() would give
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise named(exc, path) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def named(exc: OSError, path: str | os.PathLike) -> OSError:
    """``exc``, with ``path`` as its file name where it has none."""
    if exc.filename is not None or exc.errno is None:
        return exc
    return type(exc)(exc.errno, exc.strerror or os.strerror(exc.errno), str(path))


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    try:
        with atomic_file(path, "wb") as f:
            f.write(data)
    except OSError as exc:
        raise named(exc, path) from None


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    try:
        with atomic_file(path, "w") as f:
            f.write(text)
    except OSError as exc:
        raise named(exc, path) from None
