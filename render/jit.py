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

* **Every process runs the cached machine code.** The process that compiles a kernel runs numba's
  in-memory build of it, every later one the object code numba cached, and for the fastmath
  shading kernel the two round apart: 1 of 90,000 pixels 1 LSB off in about 1 of 180 frames (town01,
  a fresh cache against a warm one). A rare pixel is enough to move a policy's trajectory, so
  ``cached_first`` has a child process compile (and cache) a kernel that is not in the cache yet,
  and the caller then loads it like everyone else.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

#: Set in the child that compiles a kernel for ``cached_first`` (it compiles in-process).
CHILD_ENV = "SUMODRIVE_KERNEL_CHILD"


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


def cached_first(dispatcher, args: tuple, warm: str) -> None:
    """Before this process first runs ``dispatcher`` (a ``cache=True`` numba function) on ``args``:
    if numba's cache holds no build of it for these argument types, run ``warm`` (Python code that
    calls it with arguments of the same types) in a child process, which compiles and caches it;
    the call that follows then loads it from the cache. Without a usable cache (or in the child
    itself) it does nothing, and the kernel compiles here as usual."""
    import numba

    if os.environ.get(CHILD_ENV):
        return
    sig = tuple(numba.typeof(a) for a in args)
    cache = getattr(dispatcher, "_cache", None)
    if sig in dispatcher.overloads or cache is None:
        return
    if cache.load_overload(sig, dispatcher.targetctx) is not None:
        return
    # the folder holding the sumodrive package this process imported (a checkout, or site-packages),
    # first on the child's path, so that it compiles the same source under the same module names
    root = str(Path(sys.modules[__name__.partition(".")[0]].__file__).resolve().parents[1])
    env = os.environ | {
        CHILD_ENV: "1",
        "PYTHONPATH": os.pathsep.join(filter(None, [root, os.environ.get("PYTHONPATH")])),
    }
    subprocess.run([sys.executable, "-c", warm], env=env, cwd=root, capture_output=True, check=False)


def configure() -> None:
    prefer_wide_vectors()
    cache_by_source()
