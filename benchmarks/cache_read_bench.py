"""Reading training samples from the cache: bytes pulled from storage and µs per sample.

A training epoch reads its samples in a shuffled order, scattered over hundreds of episode caches
(``images.npy``, ``(F, 3, H, W, 3)`` uint8, 83 KB a frame at 96 px). The dataset reads a sample's row
with one ``os.preadv`` on a descriptor told ``POSIX_FADV_RANDOM`` (``model.dataset.NpyRows``, the
value); the baseline is what it did before: ``np.load(mmap_mode="r")`` and a copy of the row, whose
page faults read the block device's readahead window around each row (``read_ahead_kb``).

Both read the same rows in the same order from the same files, with their set-up (header parse,
``np.load``) outside the timing, and every row is compared between them. Each measurement starts
cold: the files' pages are dropped first (``POSIX_FADV_DONTNEED``, these files only); the warm pass
reads the same rows again at once. Storage bytes come from ``/proc/self/io`` ``read_bytes``, so they
do not depend on what else the machine runs; the times do.

Usage: python benchmarks/cache_read_bench.py [--episodes 16] [--frames 400] [--share 0.1] [--repeats 3] [--dir D]
The last line is a JSON object: metric cold_storage_bytes_per_row (NpyRows), baseline the memory
map's, ratio = baseline / value (> 1: fewer bytes read), the row size and the µs per row of each.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np


def _read_bytes() -> int:
    for line in Path("/proc/self/io").read_text().splitlines():
        if line.startswith("read_bytes:"):
            return int(line.split()[1])
    raise RuntimeError("/proc/self/io has no read_bytes")


def _drop(paths: list[Path]) -> None:
    for p in paths:
        fd = os.open(p, os.O_RDONLY)
        try:
            os.fsync(fd)
            os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
        finally:
            os.close(fd)


def _pass(readers: list, rows: list[tuple[int, int]], copy: bool) -> tuple[float, int, list[np.ndarray]]:
    b0, t0 = _read_bytes(), time.perf_counter()
    out = [np.array(readers[e][f]) if copy else readers[e][f] for e, f in rows]
    return time.perf_counter() - t0, _read_bytes() - b0, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=16)
    ap.add_argument("--frames", type=int, default=400, help="frames per episode (a 40 s episode at 10 Hz)")
    ap.add_argument("--size", type=int, default=96, help="image side in px (the cpu preset's)")
    ap.add_argument("--share", type=float, default=0.1, help="share of all frames one pass reads")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--dir", default=None, help="where to write the synthetic caches (default: a temp folder)")
    args = ap.parse_args()

    from sumodrive.model.dataset import NpyRows

    root = Path(tempfile.mkdtemp(prefix="cache-read-", dir=args.dir))
    try:
        rng = np.random.default_rng(0)
        paths = []
        for e in range(args.episodes):
            p = root / f"ep{e:03d}" / "images.npy"
            p.parent.mkdir()
            a = np.lib.format.open_memmap(p, mode="w+", dtype=np.uint8, shape=(args.frames, 3, args.size, args.size, 3))
            for f in range(args.frames):
                a[f] = rng.integers(0, 256, size=a.shape[1:], dtype=np.uint8)
            a.flush()
            del a
            paths.append(p)
        everything = [(e, f) for e in range(args.episodes) for f in range(args.frames)]
        n = max(1, round(args.share * len(everything)))
        rows = [everything[i] for i in rng.choice(len(everything), size=n, replace=False)]
        row_bytes = 3 * args.size * args.size * 3
        dev = os.stat(paths[0]).st_dev
        ra = Path(f"/sys/dev/block/{os.major(dev)}:{os.minor(dev)}/queue/read_ahead_kb")
        ra_kb = ra.read_text().strip() if ra.exists() else "?"
        total_mb = len(everything) * row_bytes / 1e6
        print(f"{args.episodes} episodes x {args.frames} frames of {row_bytes} B ({total_mb:.0f} MB), "
              f"{n} rows per pass ({args.share:.0%}), shuffled; read_ahead_kb {ra_kb}")  # fmt: skip

        res = {k: {"cold_s": [], "cold_b": [], "warm_s": [], "warm_b": []} for k in ("mmap", "pread")}
        for r in range(args.repeats):  # interleaved
            for name, opener, copy in (("mmap", lambda p: np.load(p, mmap_mode="r"), True), ("pread", NpyRows, False)):
                _drop(paths)  # before the maps exist: mapped pages would stay
                readers = [opener(p) for p in paths]  # set-up outside the timing, for both
                s, b, out = _pass(readers, rows, copy)
                res[name]["cold_s"].append(s)
                res[name]["cold_b"].append(b)
                s, b, _ = _pass(readers, rows, copy)
                res[name]["warm_s"].append(s)
                res[name]["warm_b"].append(b)
                del readers
                if name == "mmap":
                    ref = out
                else:
                    bad = sum(not np.array_equal(x, y) for x, y in zip(ref, out, strict=True))
                    print(f"repeat {r}: rows that differ between the readers: {bad} of {n}")
                    if bad:
                        raise SystemExit("the readers disagree")
        fig = {}
        for name, m in res.items():
            cold_b = min(m["cold_b"]) / n
            fig[name] = {"cold_bytes_per_row": cold_b, "cold_us_per_row": 1e6 * min(m["cold_s"]) / n,
                         "warm_us_per_row": 1e6 * min(m["warm_s"]) / n, "warm_bytes": max(m["warm_b"])}  # fmt: skip
            f_ = fig[name]
            print(f"{name:6s} cold: {cold_b / 1e3:8.1f} KB from storage per row ({cold_b / row_bytes:5.2f}x the row), "
                  f"{f_['cold_us_per_row']:7.1f} µs per row; warm: {f_['warm_us_per_row']:6.1f} µs per row, "
                  f"{f_['warm_bytes']} B from storage")  # fmt: skip
        v, base = fig["pread"]["cold_bytes_per_row"], fig["mmap"]["cold_bytes_per_row"]
        print(json.dumps({"metric": "cold_storage_bytes_per_row", "value": v, "unit": "B", "baseline": base,
                          "ratio": base / v if v else float("inf"), "row_bytes": row_bytes, "read_ahead_kb": ra_kb,
                          "rows": n, "figures": fig}))  # fmt: skip
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main()
