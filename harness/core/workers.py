"""Worker processes that go when their run goes, and a main process that stops cleanly on a signal.

``evaluate`` and ``collect`` run episodes in spawned worker processes. Each worker calls
``worker_guard`` first: it ignores SIGINT (Ctrl-C reaches the whole process group; the main
process alone answers it, by shutting the pool down, so no worker prints a ``KeyboardInterrupt``
traceback), and it asks the kernel to SIGKILL it when the process that spawned it dies
(``prctl(PR_SET_PDEATHSIG)``, Linux): a ``kill -9`` of the main process no longer leaves workers
running for ever, nor multiprocessing's resource tracker, which exits once nobody holds its pipe.
The main process turns SIGTERM into ``Terminated`` (``terminate_on_sigterm``), so that a plain
``kill`` unwinds through the same clean-up as Ctrl-C, and that clean-up (``end_pool``) kills the
workers rather than waiting for the episodes they are driving: a run told to stop stops now, not
after its longest episode in flight. Whatever was recorded stays: episodes and dataset files are
written atomically (an episode in flight is not), and the same command again resumes.
A signal sent to the whole group (a closed terminal, the end of a session) also reaches the
training's data-loader workers, and PyTorch's SIGCHLD handler reports their death by that signal
as an error of its own; once the run is stopping, ``terminate_on_sigterm`` puts SIGCHLD back to
a handler that does nothing, so the stop stays one line.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
from collections.abc import Iterator

_PR_SET_PDEATHSIG = 1


class Terminated(BaseException):
    """Raised in the main process by SIGTERM (like ``KeyboardInterrupt`` for SIGINT)."""


def worker_guard(parent_pid: int | None = None) -> None:
    """Call first in a worker process: ignore SIGINT, die with the parent (see the module doc)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        import ctypes

        try:
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # no prctl: the worker may outlive a killed parent
            pass
    if parent_pid is not None and os.getppid() != parent_pid:  # the parent died before prctl
        os._exit(1)


def end_pool(pool) -> None:
    """Stop a ``ProcessPoolExecutor`` at once: nothing queued starts and its worker processes are
    killed, so the pool's own exit (``with``) has no episode to wait for. For a run that is ending
    on a signal or an error; what the workers had not returned is lost, as it would be on ``kill -9``."""
    procs = list((getattr(pool, "_processes", None) or {}).values())  # shutdown() drops this table
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in procs:
        with contextlib.suppress(OSError, ValueError):  # already gone, or already closed
            proc.kill()
    for proc in procs:
        with contextlib.suppress(OSError, ValueError, AssertionError):
            proc.join(timeout=5.0)


def _ignore(signum, frame) -> None:
    return None


@contextlib.contextmanager
def terminate_on_sigterm() -> Iterator[None]:
    """While inside, SIGTERM raises ``Terminated`` in the main thread (then the old handler is back)."""

    def handler(signum, frame):
        # the run is ending: a child that dies of the same signal is no separate error (see the
        # module doc). A handler that does nothing, not SIG_DFL, under which a SIGCHLD already
        # pending would be reported as "ignored due to race condition"
        with contextlib.suppress(ValueError, AttributeError):
            signal.signal(signal.SIGCHLD, _ignore)
        raise Terminated()

    try:
        old = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread: leave SIGTERM alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)
