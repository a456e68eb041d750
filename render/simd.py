"""Code generation for the renderer's numba kernels: 512-bit vectors on CPUs with AVX-512.

LLVM tunes many AVX-512 CPUs to prefer 256-bit vectors (a guard against the clock drop of early
AVX-512 parts); the shading kernel's pixel loop runs ~1.4x faster with 512-bit ones on this
project's machines (``benchmarks/render_bench.py``). ``prefer_wide_vectors`` asks numba for the
host CPU with that preference lifted, unless the user chose a target (``NUMBA_CPU_NAME`` /
``NUMBA_CPU_FEATURES``). It must run before numba compiles or loads its first function: the
``render`` package calls it on import. Numba's cache keys compiled code by CPU name and features,
so code built under another choice is never loaded by mistake.
"""

from __future__ import annotations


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
