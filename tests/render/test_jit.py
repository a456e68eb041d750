"""render.jit: numba's cache follows the renderer's source, and AVX-512 hosts get 512-bit vectors."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import llvmlite.binding as llvm
import numba

import render
from render import jit

RENDER_DIR = Path(render.__file__).parent


def test_the_kernel_cache_is_keyed_by_the_renderers_source():
    h = hashlib.sha256()
    for p in sorted(RENDER_DIR.glob("*.py")):
        h.update(p.name.encode() + b"\0" + p.read_bytes())
    assert jit.source_digest() == h.hexdigest()[:16]
    if os.environ.get("NUMBA_CACHE_DIR"):  # the user's choice is kept
        assert numba.config.CACHE_DIR == os.environ["NUMBA_CACHE_DIR"]
    else:
        assert Path(numba.config.CACHE_DIR) == jit.user_cache_dir() / "numba" / jit.source_digest()


def test_a_changed_render_source_gets_another_cache(tmp_path):
    """A copy of the package with one file edited is cached elsewhere: its kernels compile afresh."""
    code = "import numba, render; print(numba.config.CACHE_DIR)"
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"} | {"SUMODRIVE_CACHE": str(tmp_path / "c")}

    def cache_of(root: Path) -> str:
        out = subprocess.run([sys.executable, "-c", code], cwd=root, env=env | {"PYTHONPATH": str(root)},
                             capture_output=True, text=True, check=True)  # fmt: skip
        return out.stdout.strip()

    copy = tmp_path / "pkg"
    (copy / "render").mkdir(parents=True)
    for p in RENDER_DIR.glob("*.py"):
        (copy / "render" / p.name).write_bytes(p.read_bytes())
    before = cache_of(copy)
    with open(copy / "render" / "raster.py", "a") as fh:
        fh.write("\n# an edit\n")
    after = cache_of(copy)
    assert before != after and Path(before).parent == Path(after).parent == tmp_path / "c" / "numba"


def test_avx512_hosts_lift_the_256_bit_preference():
    if os.environ.get("NUMBA_CPU_NAME") or os.environ.get("NUMBA_CPU_FEATURES"):  # the user's target is kept
        assert (numba.config.CPU_FEATURES or "") == os.environ.get("NUMBA_CPU_FEATURES", "")
    elif llvm.get_host_cpu_features().get("avx512f", False):
        assert numba.config.CPU_FEATURES.endswith(",-prefer-256-bit")
        assert numba.config.CPU_NAME == llvm.get_host_cpu_name()
    else:
        assert not numba.config.CPU_FEATURES
