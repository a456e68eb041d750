"""render.jit: numba's cache follows the renderer's source, and AVX-512 hosts get 512-bit vectors."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import llvmlite.binding as llvm
import numba

import sumodrive.render as render
from sumodrive.render import jit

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
    code = "import numba, sumodrive.render; print(numba.config.CACHE_DIR)"
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"} | {"SUMODRIVE_CACHE": str(tmp_path / "c")}

    def cache_of(root: Path) -> str:
        out = subprocess.run([sys.executable, "-c", code], cwd=root, env=env | {"PYTHONPATH": str(root)},
                             capture_output=True, text=True, check=True)  # fmt: skip
        return out.stdout.strip()

    copy = tmp_path / "pkg"  # a source tree: sumodrive/ and render/ side by side
    (copy / "render").mkdir(parents=True)
    (copy / "sumodrive").mkdir()
    (copy / "sumodrive" / "__init__.py").write_bytes((RENDER_DIR.parent / "sumodrive" / "__init__.py").read_bytes())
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


_SHADE_ROW = """
import sys
import numpy as np
from sumodrive.harness.core.config import get_weather
from sumodrive.render.shading import lighting_from_weather, shade
z = np.load(sys.argv[1])
light = lighting_from_weather(get_weather("ClearNoon"))
rgb = shade(z["fidx"], z["depth"], z["records"], z["camera_to_world"], z["K"], light)
sys.stdout.write(rgb.tobytes().hex())
"""


def test_the_process_that_compiles_the_shading_kernel_shades_as_later_ones(tmp_path):
    """Row 103 of a town01 busy frame's central camera (its faces' records, depths, and the camera
    shifted so the row keeps its rays): numba's in-memory build of the fastmath kernel shades one
    pixel of it 1 LSB apart from the build it caches. The first process (empty cache) has a child
    compile the kernel and loads it from the cache, so it shades as the next process does."""
    row = Path(__file__).parent / "data" / "shade_row_town01.npz"
    env = {k: v for k, v in os.environ.items() if k != jit.CHILD_ENV} | {"NUMBA_CACHE_DIR": str(tmp_path / "nc")}
    env |= {"NUMBA_NUM_THREADS": "1", "PYTHONPATH": str(RENDER_DIR.parent)}

    def shade_row() -> str:
        out = subprocess.run([sys.executable, "-c", _SHADE_ROW, str(row)], env=env, capture_output=True, text=True,
                             check=True, cwd=RENDER_DIR.parent)  # fmt: skip
        return out.stdout

    first, second = shade_row(), shade_row()
    assert len(first) == 2 * 300 * 3 and first == second
