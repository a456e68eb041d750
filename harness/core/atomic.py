"""Atomic file writes: a temporary file in the same folder, flushed to disk, then ``os.replace``.

A reader (or a run that is killed half-way) never sees half a file: the path holds either the old
content or the new. Every writer of results, datasets, checkpoints and images goes through here.
An ``OSError`` on the way (a full disk: ``write`` raises one without a file name) names ``path``,
so that the CLI's one-line message says which file could not be written.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO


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
