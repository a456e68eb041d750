"""single_thread pins a process that already loaded numba and torch (the renderer's shading loop is
a parallel numba kernel); THREAD_ENV gives a fresh worker one thread from the start."""

from __future__ import annotations

import os
import subprocess
import sys

from sumodrive.harness.core.threads import THREAD_ENV

_PROBE = "import numba, torch; {pre}print(numba.get_num_threads(), torch.get_num_threads())"


def _probe(pre: str, env: dict) -> list[int]:
    out = subprocess.run([sys.executable, "-c", _PROBE.format(pre=pre)], env=env, capture_output=True, text=True,
                         check=True)  # fmt: skip
    return [int(x) for x in out.stdout.split()]


def test_single_thread_pins_loaded_numba_and_torch():
    env = {k: v for k, v in os.environ.items() if k not in THREAD_ENV}
    env["NUMBA_NUM_THREADS"] = "2"  # a pool of two, as on this 2-core machine by default
    env["OMP_NUM_THREADS"] = "2"
    assert _probe("", env) == [2, 2]
    assert _probe("from harness.core.threads import single_thread; single_thread(); ", env) == [1, 1]


def test_a_worker_spawned_with_thread_env_starts_single_threaded():
    env = {**os.environ, **THREAD_ENV}
    assert _probe("", env) == [1, 1]
