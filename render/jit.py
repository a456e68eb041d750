"""How numba builds and caches the renderer's kernels; ``configure`` runs once, on importing ``render``.

* **512-bit vectors on AVX-512 hosts.** LLVM tunes many AVX-512 CPUs to prefer 256-bit vectors
  (a guard against the clock drop of early AVX-512 parts); the shading kernel's pixel loop runs
  ~1.4x faster with 512-bit ones on this project's machines (``benchmarks/render_bench.py``). The
  host CPU is asked for with that preference lifted, unless the user chose a target
  (``NUMBA_CPU_NAME`` / ``NUMBA_CPU_FEATURES``).
* **A cache keyed by the renderer's source.** Numba keys a cached function by its own file only,
  but a kernel carries the code of the functions it calls from other files inlined (the camera
  pass in ``renderer.py`` holds the rasterizer of ``raster.py``): an edit to a callee's file would
  leave the caller's cached code stale. Unless ``NUMBA_CACHE_DIR`` is set, the kernels are cached
  under ``<user cache>/numba/<digest of render/*.py>``, so any change to the renderer's source
  compiles them all afresh.

Both must be set before numba compiles or loads its first function; numba's cache also keys code
by CPU name and features, so code built under another choice is never loaded by mistake.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path


def user_cache_dir() -> Path:
    """The user cache folder (``$SUMODRIVE_CACHE`` or ``$XDG_CACHE_HOME/sumodrive``)."""
    env = os.environ.get("SUMODRIVE_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "sumodrive"


def source_digest() -> str:
    """Digest of the renderer's source files (``render/*.py``)."""
    h = hashlib.sha256()
    for p in sorted(Path(__file__).parent.glob("*.py")):
        h.update(p.name.encode() + b"\0" + p.read_bytes())
    return h.hexdigest()[:16]


def prefer_wide_vectors() -> bool:
    """Lift LLVM's 256-bit preference on AVX-512 hosts; True when the setting was made."""
    import llvmlite.binding as llvm
    import numba

    if numba.config.CPU_NAME or numba.config.CPU_FEATURES:
        return False
    features = llvm.get_host_cpu_features()
    if not features.get("avx512f", False):
        return False
    numba.config.CPU_NAME = llvm.get_host_cpu_name()
    numba.config.CPU_FEATURES = features.flatten() + ",-prefer-256-bit"
    return True


def cache_by_source() -> Path | None:
    """Point numba's cache at ``<user cache>/numba/<source digest>``; None when the user set
    ``NUMBA_CACHE_DIR`` (theirs is used) or the folder cannot be made (numba's default is)."""
    import numba

    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    folder = user_cache_dir() / "numba" / source_digest()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    numba.config.CACHE_DIR = str(folder)
    return folder


def configure() -> None:
    prefer_wide_vectors()
    cache_by_source()
