"""One thread per numeric library for the processes that run episodes side by side.

A worker process of ``evaluate`` or ``collect`` shares the cores with its siblings: a second
thread of torch, OpenBLAS or numba would only fight them (and spin-waiting thread pools take
cores from whatever runs next). ``THREAD_ENV`` is what a worker is spawned with; ``single_thread``
pins the running process, including what is already loaded: torch's intra-op threads and numba's
parallel kernels (the renderer's shading loop runs under ``prange``), whose thread count is set
at run time with ``numba.set_num_threads`` once numba has read ``NUMBA_NUM_THREADS`` at import.
Results never depend on it: the parallel kernels compute every row on its own.
"""

from __future__ import annotations

import os
import sys

#: Environment of every worker: one thread for every numeric library.
THREAD_ENV = {
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
    "VECLIB_MAXIMUM_THREADS": "1",
    "NUMEXPR_NUM_THREADS": "1",
}


def thread_vars() -> dict[str, str]:
    """``THREAD_ENV`` less ``NUMBA_NUM_THREADS`` once numba is imported: numba re-reads that
    variable and refuses a value other than the one its thread pool started with (its thread
    count is then set at run time instead, see ``single_thread``)."""
    if "numba" in sys.modules:
        return {k: v for k, v in THREAD_ENV.items() if k != "NUMBA_NUM_THREADS"}
    return dict(THREAD_ENV)


def single_thread() -> None:
    """Pin every numeric library of this process to one thread (idempotent)."""
    os.environ.update(thread_vars())
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(1)
    if "numba" in sys.modules:
        sys.modules["numba"].set_num_threads(1)
